/* check_estimate.c: transmissibility from recordings (estimate.c) on
 * closed forms: a response that is the input times 2 has |H| 2, phase 0
 * and coherence 1 in every bin, its sd floored at 4 eps |H|; a response
 * delayed by d samples has the phase -360 f d / fs (deg) of a pure delay;
 * recordings from arrays (wc_recording_new) checked as files are; every
 * bad estimate refused with a message naming its option. */
#include <check.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "estimate.h"
#include "recording.h"
#include "suites.h"

#define N 4096
#define FS 256.0

/* Channels in, double (2 in) and late (in delayed 2 samples, circularly). */
static wc_recording_t *make_run(unsigned seed)
{
    double *x = malloc(3 * N * sizeof *x);
    unsigned s = seed;
    for (size_t i = 0; i < N; i++) {
        s = s * 1103515245u + 12345u;
        x[i] = ((double) (s >> 8) / (double) (1u << 24)) - 0.5;
    }
    for (size_t i = 0; i < N; i++) {
        x[N + i] = 2 * x[i];
        x[2 * N + i] = x[(i + N - 2) % N];
    }
    const char *names[] = {"in", "double", "late"};
    wc_recording_t *r = NULL;
    ck_assert_int_eq(wc_recording_new("run", FS, NULL, 3, names, N, x, &r), WC_OK);
    free(x);
    return r;
}

START_TEST(test_closed_forms)
{
    wc_recording_t *runs[2] = {make_run(1), make_run(2)};
    ck_assert_str_eq(runs[0]->units, "m/s^2");
    ck_assert_uint_eq(runs[0]->clipped[0], 0);
    const char *resp[] = {"double", "late"};
    wc_estimate_opts_t o;
    wc_estimate_opts_default(&o);
    o.segment_s = 1;
    o.all_bins = 1;
    wc_estimate_t *e = NULL;
    ck_assert_int_eq(wc_estimate_make((const wc_recording_t *const *) runs, 2, "in", resp, 2, &o,
                                      &e),
                     WC_OK);
    const wc_estimate_info_t *I = wc_estimate_info(e);
    ck_assert_uint_eq(I->nperseg, 256);
    ck_assert_uint_eq(I->noverlap, 128);
    ck_assert_uint_eq(I->segments, 2 * (N / 128 - 1));
    ck_assert_str_eq(I->win->name, "hann");
    size_t rows = wc_estimate_rows(e, 0), inr, dropped, floored;
    ck_assert_uint_eq(rows, 128); /* 1 .. 128 Hz */
    const double *f = wc_estimate_column(e, 0, WC_EST_FREQ),
                 *mag = wc_estimate_column(e, 0, WC_EST_MAG),
                 *sd = wc_estimate_column(e, 0, WC_EST_SD),
                 *ph = wc_estimate_column(e, 0, WC_EST_PHASE),
                 *coh = wc_estimate_column(e, 0, WC_EST_COHERENCE);
    for (size_t k = 0; k < rows; k++) {
        ck_assert(fabs(f[k] - (double) (k + 1)) < 1e-12);
        ck_assert_msg(fabs(mag[k] - 2) < 1e-12 && fabs(ph[k]) < 1e-9 && fabs(coh[k] - 1) < 1e-12,
                      "bin %zu: |H| %.17g, phase %g, coherence %.17g", k, mag[k], ph[k], coh[k]);
        ck_assert_double_eq(sd[k], 4 * DBL_EPSILON * mag[k]);
    }
    wc_estimate_counts(e, 0, &inr, &dropped, &floored);
    ck_assert(inr == rows && dropped == 0 && floored == rows);
    /* a circular delay of 2 samples: within a segment it is a delay but at
       the segment's start, so the phase is -360 f 2 / fs to leakage */
    const double *lph = wc_estimate_column(e, 1, WC_EST_PHASE),
                 *lf = wc_estimate_column(e, 1, WC_EST_FREQ);
    for (size_t k = 0; k < 20 && k < wc_estimate_rows(e, 1); k++) {
        double want = -360 * lf[k] * 2 / FS;
        ck_assert_msg(fabs(lph[k] - want) < 2, "%g Hz: phase %g, a delay's %g", lf[k], lph[k],
                      want);
    }
    const double *pf, *pp;
    ck_assert_uint_eq(wc_estimate_psd(e, &pf, &pp), 128);
    ck_assert(pp[10] > 0 && pf[10] == lf[10]);
    ck_assert_ptr_null(wc_estimate_column(e, 2, WC_EST_FREQ));
    wc_estimate_free(e);
    wc_estimate_free(NULL);
    /* bad estimates: each message starts with what it is about */
    static const struct {
        const char *input, *resp, *window;
        double segment, resolution, fmin, fmax, min_coh;
        const char *says;
    } bad[] = {
        {"in", "nope", NULL, 1, 0, 0, 0, 0, "response channel nope: run has no such channel"},
        {"nope", "double", NULL, 1, 0, 0, 0, 0, "input channel nope"},
        {"in", "in", NULL, 1, 0, 0, 0, 0, "response channel in is the input channel"},
        {"in", "double", "hanning", 1, 0, 0, 0, 0, "window: unknown window 'hanning'"},
        {"in", "double", NULL, 1, 2, 0, 0, 0, "a segment length or a resolution, not both"},
        {"in", "double", NULL, 100, 0, 0, 0, 0, "segment: a segment of 100 s"},
        {"in", "double", NULL, 0, 1000, 0, 0, 0, "resolution: a segment of 0.001 s"},
        {"in", "double", NULL, 1, 0, 200, 0, 0, "fmin 200 Hz is above"},
        {"in", "double", NULL, 1, 0, 20, 10, 0, "fmin 20 Hz must be below fmax 10 Hz"},
        {"in", "late", NULL, 1, 0, 0, 0, 0.99999999, "late over in: no bin"},
        {"in", "double", NULL, -4, 0, 0, 0, 0, "segment: a length of time > 0 s, got -4"},
        {"in", "double", NULL, NAN, 0, 0, 0, 0, "segment: a length of time > 0 s, got nan"},
        {"in", "double", NULL, 0, -1, 0, 0, 0, "resolution: a bin width > 0 Hz, got -1"},
        {"in", "double", NULL, 1, 0, 0, 0, -1, "min_coherence -1: expected 0 <= min_coherence < 1"},
        {"in", "double", NULL, 1, 0, 0, 0, 1, "min_coherence 1: expected"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        wc_estimate_opts_default(&o);
        o.window = bad[i].window;
        o.segment_s = bad[i].segment;
        o.resolution_hz = bad[i].resolution;
        o.fmin = bad[i].fmin;
        o.fmax = bad[i].fmax;
        o.min_coherence = bad[i].min_coh;
        const char *r1[] = {bad[i].resp};
        ck_assert_int_eq(wc_estimate_make((const wc_recording_t *const *) runs, 1, bad[i].input,
                                          r1, 1, &o, &e),
                         WC_EINPUT);
        ck_assert_ptr_null(e);
        ck_assert_msg(strstr(wc_error_message(), bad[i].says), "case %zu: '%s'", i,
                      wc_error_message());
    }
    /* runs that differ */
    wc_recording_t *r2 = NULL;
    double x[2 * 64] = {0};
    for (int i = 0; i < 128; i++)
        x[i] = sin(i);
    const char *nm[] = {"in", "double"};
    ck_assert_int_eq(wc_recording_new("slow", 100, NULL, 2, nm, 64, x, &r2), WC_OK);
    const wc_recording_t *mix[] = {runs[0], r2};
    const char *r1[] = {"double"};
    ck_assert_int_eq(wc_estimate_make(mix, 2, "in", r1, 1, NULL, &e), WC_EINPUT);
    ck_assert_ptr_nonnull(strstr(wc_error_message(), "share a rate"));
    wc_recording_free(r2);
    /* recordings from arrays refused as files are */
    const char *dup[] = {"a", "a"};
    ck_assert_int_eq(wc_recording_new(NULL, 100, NULL, 2, dup, 64, x, &r2), WC_EINPUT);
    ck_assert_ptr_nonnull(strstr(wc_error_message(), "<arrays>: channel name 'a' twice"));
    ck_assert_int_eq(wc_recording_new("r", 0, NULL, 2, nm, 64, x, &r2), WC_EINPUT);
    ck_assert_int_eq(wc_recording_new("r", 100, NULL, 2, nm, 8, x, &r2), WC_EINPUT);
    x[70] = NAN;
    ck_assert_int_eq(wc_recording_new("r", 100, NULL, 2, nm, 64, x, &r2), WC_EINPUT);
    ck_assert_ptr_nonnull(strstr(wc_error_message(), "channel double, sample 6"));
    ck_assert_ptr_null(r2);
    wc_recording_free(runs[0]);
    wc_recording_free(runs[1]);
}
END_TEST

Suite *estimate_suite(void)
{
    Suite *s = suite_create("estimate");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, test_closed_forms);
    suite_add_tcase(s, tc);
    return s;
}
