/* check_exposure.c: ISO 2631-1 values against closed forms.  The digital
 * weightings: a sinusoid's steady-state amplitude through wc_wfilter_run
 * is |H(e^jwT)| (wc_wfilter_error's own response) to 1e-6, and that is
 * within 0.3 % of Annex A's |W(f)| (wc_weighting_eval) for every
 * weighting at 2 kHz below a fifth of the band limit, within 1.5 % up
 * to 0.8 f2 at 1 kHz; a rate at or below 2 f2 is refused.  The values: a
 * sinusoid of amplitude A over whole periods has a_w = A / sqrt 2, peak A,
 * crest sqrt 2, MTVV = a_w, VDV = A (3T/8)^1/4, and an exponential running
 * mean square whose steady maximum is (A^2/2)(1 + 1/sqrt(1 + 4 w^2 tau^2));
 * A(8) by the EU rule; Annex C's reactions at their boundaries. */
#include <check.h>
#include <math.h>
#include <stdlib.h>

#include "error.h"
#include "exposure.h"
#include "suites.h"

START_TEST(test_weighting_response)
{
    for (const wc_weighting_t *w = wc_weightings; w->name; w++) {
        wc_wfilter_t f;
        ck_assert_int_eq(wc_wfilter_init(&f, w, 2000), WC_OK);
        double at;
        ck_assert_msg(wc_wfilter_deviation(&f, 1.25 * w->f1, 0.2 * w->f2, &at) < 3e-3,
                      "%s at 2 kHz: %g at %g Hz", w->name,
                      wc_wfilter_deviation(&f, 1.25 * w->f1, 0.2 * w->f2, &at), at);
        ck_assert_int_eq(wc_wfilter_init(&f, w, 1000), WC_OK);
        ck_assert_msg(wc_wfilter_deviation(&f, 1.25 * w->f1, 0.8 * w->f2, &at) < 1.5e-2,
                      "%s at 1 kHz", w->name);
        /* the filter's output against its own response, at a few frequencies */
        double hz[3] = {2 * w->f1, sqrt(w->f1 * w->f2), 0.5 * w->f2};
        for (int j = 0; j < 3; j++) {
            double fs = 1000, per = 1 / hz[j];
            size_t n = (size_t) (fs * fmax(120 / w->f1, 40 * per));
            double *x = malloc(n * sizeof *x), amp = 0;
            for (size_t i = 0; i < n; i++)
                x[i] = sin(2 * M_PI * hz[j] * (double) i / fs);
            ck_assert_int_eq(wc_wfilter_init(&f, w, fs), WC_OK);
            wc_wfilter_run(&f, x, n, x);
            /* the amplitude over the last 10 periods, by least squares */
            size_t m = (size_t) (10 * per * fs), i0 = n - m;
            double sc = 0, cc = 0, ss = 0, ys = 0, yc = 0;
            for (size_t i = i0; i < n; i++) {
                double t = 2 * M_PI * hz[j] * (double) i / fs, s = sin(t), c = cos(t);
                ss += s * s;
                cc += c * c;
                sc += s * c;
                ys += x[i] * s;
                yc += x[i] * c;
            }
            double det = ss * cc - sc * sc, a = (ys * cc - yc * sc) / det,
                   b = (yc * ss - ys * sc) / det;
            amp = hypot(a, b);
            double want = (1 + wc_wfilter_error(&f, hz[j])) * wc_weighting_eval(w, hz[j]);
            ck_assert_msg(fabs(amp / want - 1) < 1e-6, "%s at %g Hz: %.10g against %.10g",
                          w->name, hz[j], amp, want);
            free(x);
        }
        ck_assert_int_eq(wc_wfilter_init(&f, w, 2 * w->f2), WC_EINPUT);
    }
    wc_wfilter_t f;
    ck_assert_int_eq(wc_wfilter_init(&f, NULL, 100), WC_OK);
    ck_assert_double_eq(wc_wfilter_error(&f, 10), 0);
}
END_TEST

START_TEST(test_sinusoid_values)
{
    double fs = 1000, A = 1.7, hz = 4, T = 60, tau = 1;
    size_t n = (size_t) (fs * T);
    double *x = malloc(n * sizeof *x);
    for (size_t i = 0; i < n; i++) /* cos: sampled at its peaks */
        x[i] = A * cos(2 * M_PI * hz * (double) i / fs);
    wc_exposure_t e;
    wc_exposure_compute(x, n, fs, tau, &e);
    ck_assert_double_eq_tol(e.duration_s, T, 1e-12);
    ck_assert_double_eq_tol(e.rms, A / M_SQRT2, 1e-12);
    ck_assert_double_eq_tol(e.peak, A, 1e-12);
    ck_assert_double_eq_tol(e.crest, M_SQRT2, 1e-12);
    ck_assert_double_eq_tol(e.mtvv, A / M_SQRT2, 1e-10);
    ck_assert_double_eq_tol(e.vdv, A * pow(3 * T / 8, 0.25), 1e-9);
    ck_assert_double_eq_tol(e.mtvv_ratio, 1, 1e-10);
    ck_assert_double_eq_tol(e.vdv_ratio, M_SQRT2 * pow(3.0 / 8, 0.25), 1e-9);
    double w = 2 * M_PI * hz, mmax = A * A / 2 * (1 + 1 / sqrt(1 + 4 * w * w * tau * tau));
    ck_assert_double_eq_tol(e.mtvv_exp, sqrt(mmax), 2e-4 * sqrt(mmax));
    free(x);
    /* shorter than tau: no running r.m.s. (undefined, not a_w); one
       window exactly: the whole record's */
    double y[10] = {1, -1, 1, -1, 1, -1, 1, -1, 1, -1};
    wc_exposure_compute(y, 10, 100, 1, &e);
    ck_assert(isnan(e.mtvv) && isnan(e.mtvv_exp) && isnan(e.mtvv_ratio));
    ck_assert_double_eq(e.rms, 1);
    wc_exposure_compute(y, 10, 10, 1, &e);
    ck_assert_double_eq(e.mtvv, 1);
}
END_TEST

/* A constant offset (a DC-coupled accelerometer's 1 g) changes no weighted
   value, with any weighting or none: the filters start at the steady state
   of the first sample and the mean is removed. */
START_TEST(test_offset_invariant)
{
    double fs = 500;
    size_t n = 20000;
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y), *a = malloc(n * sizeof *a),
           *b = malloc(n * sizeof *b);
    unsigned long long s = 12345;
    for (size_t i = 0; i < n; i++) { /* a road-like signal: noise and a shock */
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        x[i] = (double) (s >> 11) / 9007199254740992.0 - 0.5 + (i > 9000 && i < 9050 ? 3 : 0);
        y[i] = x[i] + 9.80665;
    }
    const char *names[] = {"Wk", "Wd", "Wb", "Wc", "We", "Wf", NULL};
    for (int k = 0; k <= 6; k++) {
        const wc_weighting_t *w = names[k] ? wc_weighting_lookup(names[k]) : NULL;
        if (names[k] && !w)
            continue;
        wc_wfilter_t f;
        if (wc_wfilter_init(&f, w, fs) != WC_OK)
            continue;
        double s0, s1;
        double m0 = wc_exposure_weigh(&f, x, n, a, &s0), m1 = wc_exposure_weigh(&f, y, n, b, &s1);
        ck_assert_double_eq_tol(s1, s0, 1e-12);
        ck_assert_double_eq_tol(m1 - m0, 9.80665, 1e-12);
        wc_exposure_t e0, e1;
        wc_exposure_compute(a, n, fs, 1, &e0);
        wc_exposure_compute(b, n, fs, 1, &e1);
        ck_assert_double_eq_tol(e1.rms, e0.rms, 1e-9 * e0.rms);
        ck_assert_double_eq_tol(e1.peak, e0.peak, 1e-9 * e0.peak);
        ck_assert_double_eq_tol(e1.mtvv, e0.mtvv, 1e-9 * e0.mtvv);
        ck_assert_double_eq_tol(e1.vdv, e0.vdv, 1e-9 * e0.vdv);
        ck_assert_double_eq_tol(e1.crest, e0.crest, 1e-9 * e0.crest);
        /* a constant alone weights to nothing */
        if (w) {
            for (size_t i = 0; i < n; i++)
                b[i] = 9.80665;
            wc_wfilter_run(&f, b, n, b);
            for (size_t i = 0; i < n; i++)
                ck_assert(fabs(b[i]) < 1e-12);
        }
    }
    free(x);
    free(y);
    free(a);
    free(b);
}
END_TEST

START_TEST(test_a8_and_comfort)
{
    ck_assert_double_eq_tol(wc_exposure_a8(0.5, 0.2, 0.6, 8), 0.7, 1e-15);
    ck_assert_double_eq_tol(wc_exposure_a8(NAN, NAN, 0.6, 2), 0.3, 1e-15);
    ck_assert_str_eq(wc_exposure_comfort(0.2), "not uncomfortable");
    ck_assert_str_eq(wc_exposure_comfort(0.4), "a little uncomfortable");
    ck_assert_str_eq(wc_exposure_comfort(0.55), "a little uncomfortable to fairly uncomfortable");
    ck_assert_str_eq(wc_exposure_comfort(0.9), "fairly uncomfortable to uncomfortable");
    ck_assert_str_eq(wc_exposure_comfort(1.1), "uncomfortable");
    ck_assert_str_eq(wc_exposure_comfort(2.2), "very uncomfortable to extremely uncomfortable");
    ck_assert_str_eq(wc_exposure_comfort(3), "extremely uncomfortable");
}
END_TEST

Suite *exposure_suite(void)
{
    Suite *s = suite_create("exposure");
    TCase *tc0 = tcase_create("core");
    tcase_set_timeout(tc0, 60);
    tcase_add_test(tc0, test_weighting_response);
    tcase_add_test(tc0, test_sinusoid_values);
    tcase_add_test(tc0, test_offset_invariant);
    tcase_add_test(tc0, test_a8_and_comfort);
    suite_add_tcase(s, tc0);
    return s;
}
