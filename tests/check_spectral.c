/* check_spectral.c: Welch spectra and estimators against closed forms: a
 * sinusoid's power (Parseval), the periodic windows' values, Welch's
 * equivalent averages for a rectangular window without overlap (K) and a
 * Hann window at 50 % (K / (1 + 2 (1 - 1/K) / 36): its correlation at half
 * a segment is 1/6), and an exact response y = 2 x delayed one sample
 * (|H| = 2, phase -w dt, coherence 1, error 0) by all three estimators. */
#include <check.h>
#include <math.h>
#include <stdlib.h>

#include "error.h"
#include "spectral.h"
#include "suites.h"

START_TEST(test_windows)
{
    double w[8];
    wc_window_fill(WC_WINDOW_HANN, 8, w);
    ck_assert_double_eq_tol(w[0], 0, 1e-15);
    ck_assert_double_eq_tol(w[4], 1, 1e-15);
    ck_assert_double_eq_tol(w[2], 0.5, 1e-15);
    wc_window_fill(WC_WINDOW_HAMMING, 8, w);
    ck_assert_double_eq_tol(w[0], 0.08, 1e-15);
    wc_window_fill(WC_WINDOW_FLATTOP, 8, w);
    /* scipy.signal.get_window('flattop', 8)[4]: the sum of the coefficients */
    ck_assert_double_eq_tol(w[4], 1.000000003, 1e-12);
    ck_assert_ptr_nonnull(wc_window_lookup("boxcar"));
    ck_assert_ptr_null(wc_window_lookup("hanning"));
    ck_assert_ptr_nonnull(wc_estimator_lookup("hv"));
    ck_assert_ptr_nonnull(wc_detrend_lookup("linear"));
}
END_TEST

START_TEST(test_sinusoid_power)
{
    /* amplitude 3 at bin 5 of 64-sample segments, boxcar, no overlap:
       the one-sided density times the bin width is A^2 / 2 at that bin */
    size_t n = 64 * 10, nps = 64;
    double fs = 128, *x = malloc(n * sizeof *x), P[33];
    for (size_t i = 0; i < n; i++)
        x[i] = 3 * sin(2 * M_PI * 5 * (double) i / (double) nps) + 0.7;
    wc_welch_t *w = NULL;
    ck_assert_int_eq(wc_welch_alloc(1, nps, 0, wc_window_lookup("boxcar"),
                                    wc_detrend_lookup("mean"), &w), WC_OK);
    const double *ch[1] = {x};
    ck_assert_uint_eq(wc_welch_add(w, ch, n), 10);
    ck_assert_double_eq_tol(wc_welch_equivalent(w), 10, 1e-12);
    ck_assert_int_eq(wc_welch_spectra(w, fs, 0, P, NULL), WC_OK);
    double df = fs / (double) nps, total = 0;
    for (size_t k = 0; k < 33; k++)
        total += P[k] * df;
    ck_assert_double_eq_tol(P[5] * df, 4.5, 1e-12);
    ck_assert_double_eq_tol(total, 4.5, 1e-12); /* the mean is detrended away */
    wc_welch_free(w);
    free(x);
}
END_TEST

START_TEST(test_exact_response)
{
    size_t n = 4000, nps = 200;
    double fs = 100, *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
    unsigned long s = 12345;
    for (size_t i = 0; i < n; i++) { /* a fixed pseudo-random input */
        s = s * 6364136223846793005UL + 1442695040888963407UL;
        x[i] = (double) (s >> 11) / 9007199254740992.0 - 0.5;
    }
    y[0] = 0;
    for (size_t i = 1; i < n; i++)
        y[i] = 2 * x[i - 1];
    /* the delay wraps within each segment: a circular shift is exact only
       without a window's taper; boxcar segments of y lag x by one sample,
       the first sample of each segment belonging to the one before, so
       compare with y built per segment instead */
    for (size_t start = 0; start + nps <= n; start += nps)
        for (size_t i = 0; i < nps; i++)
            y[start + i] = 2 * x[start + (i + nps - 1) % nps];
    wc_welch_t *w = NULL;
    ck_assert_int_eq(wc_welch_alloc(2, nps, 0, wc_window_lookup("boxcar"),
                                    wc_detrend_lookup("none"), &w), WC_OK);
    const double *ch[2] = {x, y};
    ck_assert_uint_eq(wc_welch_add(w, ch, n), 20);
    size_t nb = wc_welch_bins(w);
    double *pxx = malloc(nb * sizeof *pxx), *pyy = malloc(nb * sizeof *pyy),
           *pxy = malloc(2 * nb * sizeof *pxy);
    ck_assert_int_eq(wc_welch_spectra(w, fs, 0, pxx, NULL), WC_OK);
    ck_assert_int_eq(wc_welch_spectra(w, fs, 1, pyy, pxy), WC_OK);
    for (const wc_estimator_t *e = wc_estimators; e->name; e++)
        for (size_t k = 1; k < nb - 1; k++) {
            double H[2], coh, err, wdt = 2 * M_PI * (double) k / (double) nps;
            wc_estimate_bin(e, pxx[k], pyy[k], pxy + 2 * k, wc_welch_equivalent(w), H, &coh,
                            &err);
            ck_assert_double_eq_tol(hypot(H[0], H[1]), 2, 1e-12);
            ck_assert_double_eq_tol(atan2(H[1], H[0]), -wdt, 1e-12);
            ck_assert_double_eq_tol(coh, 1, 1e-12);
            ck_assert(err < 1e-6);
        }
    free(pxx);
    free(pyy);
    free(pxy);
    wc_welch_free(w);
    free(x);
    free(y);
}
END_TEST

START_TEST(test_equivalent_averages)
{
    size_t nps = 256, n = 256 * 12;
    double *x = calloc(n, sizeof *x);
    wc_welch_t *w = NULL;
    ck_assert_int_eq(wc_welch_alloc(1, nps, nps / 2, wc_window_lookup("hann"),
                                    wc_detrend_lookup("mean"), &w), WC_OK);
    const double *ch[1] = {x};
    size_t K = wc_welch_add(w, ch, n);
    ck_assert_uint_eq(K, 23);
    double want = (double) K / (1 + 2 * (1 - 1.0 / (double) K) / 36);
    ck_assert_double_eq_tol(wc_welch_equivalent(w), want, 1e-12);
    /* a second run adds its own */
    ck_assert_uint_eq(wc_welch_add(w, ch, 256), 1);
    ck_assert_double_eq_tol(wc_welch_equivalent(w), want + 1, 1e-12);
    ck_assert_uint_eq(wc_welch_add(w, ch, 100), 0);
    ck_assert_uint_eq(wc_welch_segments(w), 24);
    wc_welch_free(w);
    ck_assert_int_eq(wc_welch_alloc(1, 3, 0, wc_window_lookup("hann"),
                                    wc_detrend_lookup("mean"), &w), WC_EINPUT);
    ck_assert_ptr_null(w);
    wc_welch_free(NULL);
    free(x);
}
END_TEST


/* The transforms under Welch's spectra against the DFT's definition, for
   lengths GSL's mixed radix takes (1000, 1001 = 7 11 13) and ones with a
   large prime factor, which Bluestein's algorithm takes (1009, 4093, 2 x
   509, 17): one boxcar segment of two channels x, y, whose auto spectrum is
   |X_k|^2 and cross spectrum conj(X_k) Y_k, times 2/n (1/n at 0 and n/2). */
START_TEST(test_fft_any_length)
{
    static const size_t lens[] = {1000, 1001, 1009, 4093, 1018, 17};
    const wc_window_t *box = wc_window_lookup("boxcar");
    const wc_detrend_t *none = wc_detrend_lookup("none");
    for (size_t li = 0; li < sizeof lens / sizeof lens[0]; li++) {
        size_t n = lens[li], nb = n / 2 + 1;
        double *x = malloc(2 * n * sizeof *x), *pxx = malloc(nb * sizeof *pxx),
               *pxy = malloc(2 * nb * sizeof *pxy);
        unsigned long long s = 99 + n;
        for (size_t i = 0; i < 2 * n; i++) {
            s = s * 6364136223846793005ULL + 1442695040888963407ULL;
            x[i] = (double) (s >> 11) / 9007199254740992.0 - 0.5;
        }
        const double *ch[2] = {x, x + n};
        wc_welch_t *w = NULL;
        ck_assert_int_eq(wc_welch_alloc(2, n, 0, box, none, &w), WC_OK);
        ck_assert_uint_eq(wc_welch_add(w, ch, n), 1);
        ck_assert_int_eq(wc_welch_spectra(w, 1, 0, pxx, NULL), WC_OK);
        ck_assert_int_eq(wc_welch_spectra(w, 1, 1, NULL, pxy), WC_OK);
        double worst = 0;
        for (size_t k = 0; k < nb; k += (k < 20 ? 1 : 37)) {
            long double xr = 0, xi = 0, yr = 0, yi = 0;
            for (size_t j = 0; j < n; j++) {
                long double th = -2 * 3.14159265358979323846264338327950288L *
                                 (long double) ((unsigned long long) j * k % n) / (long double) n;
                xr += x[j] * cosl(th);
                xi += x[j] * sinl(th);
                yr += x[n + j] * cosl(th);
                yi += x[n + j] * sinl(th);
            }
            double d = (k == 0 || 2 * k == n ? 1.0 : 2.0) / (double) n;
            double a = d * (double) (xr * xr + xi * xi), cr = d * (double) (xr * yr + xi * yi),
                   ci = d * (double) (xr * yi - xi * yr);
            worst = fmax(worst, fabs(pxx[k] - a) + fabs(pxy[2 * k] - cr) +
                                    fabs(pxy[2 * k + 1] - ci));
        }
        ck_assert_msg(worst < 1e-12, "n %zu: off the DFT by %g", n, worst);
        wc_welch_free(w);
        free(x);
        free(pxx);
        free(pxy);
    }
}
END_TEST

Suite *spectral_suite(void)
{
    Suite *s = suite_create("spectral");
    TCase *tc0 = tcase_create("core");
    tcase_add_test(tc0, test_windows);
    tcase_add_test(tc0, test_fft_any_length);
    tcase_add_test(tc0, test_sinusoid_power);
    tcase_add_test(tc0, test_exact_response);
    tcase_add_test(tc0, test_equivalent_averages);
    suite_add_tcase(s, tc0);
    return s;
}
