/* check_respond.c: the response to a sampled input.  A periodic cosine on
 * a bin comes out as Re(H e^{i w t}) with H the model's FRF, to 1e-12 (one
 * mass on a kelvin cushion, and a fractional one); an impulse, zero-padded,
 * gives the impulse response of the one-mass model, whose DC gain is 1 (the
 * sum of the response of a unit step's samples settles at 1); bad sizes
 * are refused.  Road profiles: by Parseval their mean square over a period
 * is sum A_k^2 / 2 exactly, their spectrum is 0 outside the band, the
 * acceleration is -(2 pi f)^2 times the displacement bin by bin, and a
 * seed gives one profile. */
#include <check.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_fft_real.h>
#include <math.h>
#include <stdlib.h>

#include "assemble.h"
#include "error.h"
#include "frf.h"
#include "respond.h"
#include "ride.h"
#include "suites.h"
#include "testutil.h"

static const char *one[] = {
    "masses: [{name: seat, m: 2}]\n"
    "links: [{name: cushion, between: [seat, ground], k: 4000, c: 30}]\n",
    "masses: [{name: seat, m: 2}]\n"
    "links: [{name: cushion, between: [seat, ground], model: fractional, k: 4000, c: 300,"
    " alpha: 0.3}]\n"};

START_TEST(test_respond_cosine)
{
    wc_model_t *m = tu_model(one[_i]);
    wc_system_t *sys = tu_system(m);
    const size_t n = 1200; /* 2^4 3 5^2 */
    const double fs = 200, f0 = 7 * fs / (double) n;
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
    for (size_t i = 0; i < n; i++)
        x[i] = cos(2 * M_PI * f0 * (double) i / fs);
    size_t mass = 0;
    ck_assert_int_eq(wc_respond(m, sys, x, n, fs, WC_RESPOND_PERIODIC, &mass, 1, y, NULL), WC_OK);
    wc_frf_t *frf = NULL;
    gsl_vector_complex *Y = gsl_vector_complex_alloc(sys->n);
    ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, sys, &frf), WC_OK);
    ck_assert_int_eq(wc_frf_eval(frf, f0, Y), WC_OK);
    gsl_complex h = gsl_vector_complex_get(Y, 0);
    for (size_t i = 0; i < n; i++) {
        double th = 2 * M_PI * f0 * (double) i / fs;
        double want = GSL_REAL(h) * cos(th) - GSL_IMAG(h) * sin(th);
        ck_assert_msg(fabs(y[i] - want) < 1e-12, "sample %zu: %.15g, want %.15g", i, y[i], want);
    }
    /* any length is one period: 1009 (a prime: Bluestein's algorithm) and
       1001 = 7 11 13 (GSL's mixed radix) give the exact steady state too */
    static const size_t lens[] = {1009, 1001};
    for (size_t li = 0; li < 2; li++) {
        size_t np = lens[li];
        double fp = 7 * fs / (double) np;
        for (size_t i = 0; i < np; i++)
            x[i] = cos(2 * M_PI * fp * (double) i / fs);
        ck_assert_int_eq(wc_respond(m, sys, x, np, fs, WC_RESPOND_PERIODIC, &mass, 1, y, NULL),
                         WC_OK);
        ck_assert_int_eq(wc_frf_eval(frf, fp, Y), WC_OK);
        gsl_complex hp = gsl_vector_complex_get(Y, 0);
        for (size_t i = 0; i < np; i++) {
            double th = 2 * M_PI * fp * (double) i / fs;
            double want = GSL_REAL(hp) * cos(th) - GSL_IMAG(hp) * sin(th);
            ck_assert_msg(fabs(y[i] - want) < 1e-11, "n %zu, sample %zu: %.15g, want %.15g", np,
                          i, y[i], want);
        }
    }
    mass = 3;
    ck_assert_int_eq(wc_respond(m, sys, x, n, fs, 0, &mass, 1, y, NULL), WC_EINPUT);
    x[5] = NAN;
    mass = 0;
    ck_assert_int_eq(wc_respond(m, sys, x, n, fs, 0, &mass, 1, y, NULL), WC_EINPUT);
    gsl_vector_complex_free(Y);
    wc_frf_free(frf);
    free(x);
    free(y);
    wc_system_free(sys);
    wc_model_free(m);
}
END_TEST

/* A step, not periodic (padded with a slow return to the first sample):
 * before it the model is at rest, 14 s after it settled at 1 (zeta =
 * 30 / (2 sqrt(8000)) = 0.17), to 1e-6 (a step is not band-limited: the
 * tail of its Gibbs ringing, filtered by the model), up to the last sample
 * (no ringing from the record's end); a constant record gives itself. */
START_TEST(test_respond_step)
{
    wc_model_t *m = tu_model(one[0]);
    wc_system_t *sys = tu_system(m);
    const size_t n = 8000;
    const double fs = 500;
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
    for (size_t i = 0; i < n; i++)
        x[i] = i < 1000 ? 0 : 1;
    size_t mass = 0;
    ck_assert_int_eq(wc_respond(m, sys, x, n, fs, 0, &mass, 1, y, NULL), WC_OK);
    /* a band-limited step rings a little before it (Gibbs): far before, nothing */
    ck_assert_msg(fabs(y[100]) < 1e-3, "before: %g", y[100]);
    for (size_t i = 8000 - 1000; i < n; i++)
        ck_assert_msg(fabs(y[i] - 1) < 1e-6, "settled at %zu: %.12g", i, y[i]);
    for (size_t i = 0; i < n; i++)
        x[i] = 2.5;
    ck_assert_int_eq(wc_respond(m, sys, x, n, fs, 0, &mass, 1, y, NULL), WC_OK);
    for (size_t i = 0; i < n; i++)
        ck_assert_msg(fabs(y[i] - 2.5) < 1e-12, "constant at %zu: %.15g", i, y[i]);
    free(x);
    free(y);
    wc_system_free(sys);
    wc_model_free(m);
}
END_TEST

START_TEST(test_road_profile)
{
    const size_t n = 6000; /* 2^4 3 5^3 */
    const double dt = 0.01, T = (double) n * dt, gd = 256e-6, V = 2, f1 = 0.5, f2 = 20;
    double *y = malloc(n * sizeof *y), *a = malloc(n * sizeof *a), *y2 = malloc(n * sizeof *y2);
    ck_assert_int_eq(wc_road_profile(gd, V, f1, f2, dt, n, 5, 0, y), WC_OK);
    ck_assert_int_eq(wc_road_profile(gd, V, f1, f2, dt, n, 5, 1, a), WC_OK);
    ck_assert_int_eq(wc_road_profile(gd, V, f1, f2, dt, n, 5, 0, y2), WC_OK);
    double ms = 0, want = 0;
    for (size_t i = 0; i < n; i++) {
        ck_assert_double_eq(y[i], y2[i]);
        ms += y[i] * y[i] / (double) n;
    }
    for (size_t k = 1; 2 * k < n; k++) {
        double f = (double) k / T;
        if (f >= f1 && f <= f2)
            want += wc_road_psd(gd, V, f) / T; /* A_k^2 / 2 */
    }
    ck_assert_msg(fabs(ms - want) < 1e-12 * want, "mean square %.15g, want %.15g", ms, want);
    gsl_fft_real_wavetable *rw = gsl_fft_real_wavetable_alloc(n);
    gsl_fft_real_workspace *ws = gsl_fft_real_workspace_alloc(n);
    ck_assert_int_eq(gsl_fft_real_transform(y, 1, n, rw, ws), 0);
    ck_assert_int_eq(gsl_fft_real_transform(a, 1, n, rw, ws), 0);
    double big = 0;
    for (size_t k = 1; 2 * k < n; k++)
        big = fmax(big, hypot(y[2 * k - 1], y[2 * k]));
    for (size_t k = 1; 2 * k < n; k++) {
        double f = (double) k / T, w2 = pow(2 * M_PI * f, 2);
        double mag = hypot(y[2 * k - 1], y[2 * k]);
        if (f < f1 || f > f2)
            ck_assert_msg(mag < 1e-12 * big, "bin %zu (%g Hz) outside the band: %g", k, f, mag);
        else
            ck_assert_msg(fabs(a[2 * k - 1] + w2 * y[2 * k - 1]) < 1e-9 * w2 * big &&
                              fabs(a[2 * k] + w2 * y[2 * k]) < 1e-9 * w2 * big,
                          "acceleration at bin %zu", k);
    }
    ck_assert_int_eq(wc_road_profile(gd, V, f1, 60, dt, n, 5, 0, y), WC_EINPUT); /* > Nyquist */
    ck_assert_uint_eq(wc_fft_length(2401), 2430);
    ck_assert_uint_eq(wc_fft_length(1), 1);
    gsl_fft_real_wavetable_free(rw);
    gsl_fft_real_workspace_free(ws);
    free(y);
    free(y2);
    free(a);
}
END_TEST

Suite *respond_suite(void)
{
    Suite *s = suite_create("respond");
    TCase *tc0 = tcase_create("core");
    tcase_add_loop_test(tc0, test_respond_cosine, 0, 2);
    tcase_add_test(tc0, test_respond_step);
    tcase_add_test(tc0, test_road_profile);
    suite_add_tcase(s, tc0);
    return s;
}
