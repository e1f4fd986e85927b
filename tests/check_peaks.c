/* check_peaks.c: refined peaks against the closed-form peak of a
 * base-excited one-mass oscillator. */
#include <check.h>
#include <math.h>

#include "grid.h"
#include "peaks.h"
#include "suites.h"
#include "testutil.h"

/* T^2 = (1 + (2 z r)^2) / ((1 - r^2)^2 + (2 z r)^2) is largest at
 * r^2 = (sqrt(1 + 8 z^2) - 1) / (4 z^2). */
START_TEST(test_one_mass_peak)
{
    wc_model_t *m = tu_model("masses: [{name: a, m: 2}]\n"
                             "links: [{name: s, between: [a, ground], k: 800, c: 16}]\n");
    wc_system_t *s = tu_system(m);
    const double wn = 20, z = 0.2;
    double r2 = (sqrt(1 + 8 * z * z) - 1) / (4 * z * z);
    double fpk = wn * sqrt(r2) / (2 * M_PI);
    double T2 = (1 + 4 * z * z * r2) / ((1 - r2) * (1 - r2) + 4 * z * z * r2);
    const double df[] = {0.2, 0.01, 0.37};
    for (int t = 0; t < 2; t++) {
        wc_frf_t *f = NULL;
        ck_assert_int_eq(wc_frf_alloc(t ? wc_frf_modal : wc_frf_direct, s, &f),
                         WC_OK);
        for (size_t i = 0; i < 3; i++) {
            wc_grid_t g;
            wc_peak_t pk;
            ck_assert_int_eq(wc_grid_step(&g, 0.5, 15, df[i]), WC_OK);
            ck_assert_int_eq(wc_peaks_find(f, m, &g, &pk), WC_OK);
            ck_assert_double_eq_tol(pk.peak, sqrt(T2), 1e-12 * sqrt(T2));
            ck_assert_double_eq_tol(pk.freq_hz, fpk, 1e-7 * fpk);
            ck_assert_int_eq(pk.edge, 0);
            wc_grid_free(&g);
        }
        wc_frf_free(f);
    }
    wc_system_free(s);
    wc_model_free(m);
}
END_TEST

/* Above resonance |T| falls: the maximum is at fmin and flagged. */
START_TEST(test_edge)
{
    wc_model_t *m = tu_model("masses: [{name: a, m: 2}]\n"
                             "links: [{name: s, between: [a, ground], k: 800, c: 16}]\n"
                             "observables: {t: {num: a}}\n");
    wc_system_t *s = tu_system(m);
    wc_frf_t *f = NULL;
    wc_grid_t g;
    wc_peak_t pk[2];
    ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, s, &f), WC_OK);
    ck_assert_int_eq(wc_grid_step(&g, 10, 15, 0.1), WC_OK);
    ck_assert_uint_eq(wc_peaks_count(m), 2);
    ck_assert_int_eq(wc_peaks_find(f, m, &g, pk), WC_OK);
    for (int i = 0; i < 2; i++) {
        ck_assert_int_eq(pk[i].edge, 1);
        ck_assert_double_eq(pk[i].freq_hz, 10);
    }
    wc_grid_free(&g);
    wc_frf_free(f);
    wc_system_free(s);
    wc_model_free(m);
}
END_TEST

Suite *peaks_suite(void)
{
    Suite *s = suite_create("peaks");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, test_one_mass_peak);
    tcase_add_test(tc, test_edge);
    suite_add_tcase(s, tc);
    return s;
}
