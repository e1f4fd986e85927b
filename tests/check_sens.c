/* check_sens.c: Sobol and Morris estimators through the library's own
 * designs: the Ishigami function's analytic indices within the bootstrap
 * intervals, additive and linear functions exactly, bad input. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "sens.h"
#include "suites.h"

/* Ishigami & Homma 1990 with a = 7, b = 0.1 on [-pi, pi]^3. */
static double ishigami(const double *u)
{
    double x1 = M_PI * (2 * u[0] - 1), x2 = M_PI * (2 * u[1] - 1), x3 = M_PI * (2 * u[2] - 1);
    return sin(x1) + 7 * sin(x2) * sin(x2) + 0.1 * pow(x3, 4) * sin(x1);
}

START_TEST(test_ishigami_sobol)
{
    const double a = 7, b = 0.1, p4 = pow(M_PI, 4), p8 = pow(M_PI, 8);
    const double V = a * a / 8 + b * p4 / 5 + b * b * p8 / 18 + 0.5;
    const double V1 = 0.5 * (1 + b * p4 / 5) * (1 + b * p4 / 5), V2 = a * a / 8;
    const double V13 = 8 * b * b * p8 / 225;
    const double S1[3] = {V1 / V, V2 / V, 0}, ST[3] = {(V1 + V13) / V, V2 / V, V13 / V};
    const size_t n = 8192, d = 3, runs = wc_sens_runs(WC_SENS_SOBOL, d, n);
    ck_assert_uint_eq(runs, n * 5);
    double *X = malloc(runs * d * sizeof *X), *f = malloc(runs * sizeof *f), var;
    ck_assert_int_eq(wc_sens_design(WC_SENS_SOBOL, d, n, 1, X), WC_OK);
    for (size_t k = 0; k < runs; k++)
        f[k] = ishigami(X + k * d);
    wc_sobol_index_t s[3];
    ck_assert_int_eq(wc_sobol_indices(d, n, f, 1000, 2, &var, s), WC_OK);
    for (size_t i = 0; i < d; i++) {
        fprintf(stderr, "sens: Ishigami x%zu: S1 %.4f [%.4f, %.4f] (exact %.4f), ST %.4f "
                "[%.4f, %.4f] (exact %.4f)\n", i + 1, s[i].S1, s[i].S1_lo, s[i].S1_hi, S1[i],
                s[i].ST, s[i].ST_lo, s[i].ST_hi, ST[i]);
        ck_assert_msg(s[i].S1_lo <= S1[i] && S1[i] <= s[i].S1_hi, "S1 of x%zu", i + 1);
        ck_assert_msg(s[i].ST_lo <= ST[i] && ST[i] <= s[i].ST_hi, "ST of x%zu", i + 1);
    }
    ck_assert_double_eq_tol(var, V, 0.05 * V);
    /* the design is its seed's: the same again, another for another seed */
    double *Y = malloc(runs * d * sizeof *Y);
    ck_assert_int_eq(wc_sens_design(WC_SENS_SOBOL, d, n, 1, Y), WC_OK);
    ck_assert_int_eq(memcmp(X, Y, runs * d * sizeof *X), 0);
    ck_assert_int_eq(wc_sens_design(WC_SENS_SOBOL, d, n, 3, Y), WC_OK);
    ck_assert_int_ne(memcmp(X, Y, runs * d * sizeof *X), 0);
    free(X);
    free(Y);
    free(f);
}
END_TEST

/* f = sum c_i u_i: S1 = ST = c_i^2 / sum c^2 (to sampling error), and
 * every elementary effect is c_i, so mu = mu* = c_i, sigma = 0 exactly. */
START_TEST(test_additive)
{
    const double c[4] = {1, -2, 0.5, 0};
    const size_t d = 4, n = 4096;
    size_t runs = wc_sens_runs(WC_SENS_SOBOL, d, n);
    double *X = malloc(runs * d * sizeof *X), *f = malloc(runs * sizeof *f), var;
    ck_assert_int_eq(wc_sens_design(WC_SENS_SOBOL, d, n, 5, X), WC_OK);
    for (size_t k = 0; k < runs; k++) {
        f[k] = 0;
        for (size_t i = 0; i < d; i++)
            f[k] += c[i] * X[k * d + i];
    }
    wc_sobol_index_t s[4];
    ck_assert_int_eq(wc_sobol_indices(d, n, f, 0, 0, &var, s), WC_OK);
    for (size_t i = 0; i < d; i++) {
        double want = c[i] * c[i] / 5.25;
        ck_assert_double_eq_tol(s[i].S1, want, 0.03);
        ck_assert_double_eq_tol(s[i].ST, want, 0.03);
        ck_assert(isnan(s[i].S1_lo));
    }
    ck_assert_double_eq(s[3].ST, 0); /* an input f ignores: exactly 0 */
    free(X);
    free(f);
    const size_t r = 10;
    runs = wc_sens_runs(WC_SENS_MORRIS, d, r);
    ck_assert_uint_eq(runs, r * (d + 1));
    X = malloc(runs * d * sizeof *X);
    f = malloc(runs * sizeof *f);
    ck_assert_int_eq(wc_sens_design(WC_SENS_MORRIS, d, r, 9, X), WC_OK);
    for (size_t k = 0; k < runs; k++) {
        f[k] = 0;
        for (size_t i = 0; i < d; i++) {
            ck_assert(X[k * d + i] >= 0 && X[k * d + i] <= 1);
            f[k] += c[i] * X[k * d + i];
        }
    }
    wc_morris_index_t m[4];
    ck_assert_int_eq(wc_morris_indices(d, r, X, f, m), WC_OK);
    for (size_t i = 0; i < d; i++) {
        ck_assert_double_eq_tol(m[i].mu, c[i], 1e-12);
        ck_assert_double_eq_tol(m[i].mu_star, fabs(c[i]), 1e-12);
        ck_assert_double_eq_tol(m[i].sigma, 0, 1e-12);
    }
    /* Ishigami's x3 acts only with x1: mu* of x3 > 0, and x2 dominates */
    double *Xi = malloc(wc_sens_runs(WC_SENS_MORRIS, 3, 200) * 3 * sizeof *Xi);
    double *fi = malloc(wc_sens_runs(WC_SENS_MORRIS, 3, 200) * sizeof *fi);
    ck_assert_int_eq(wc_sens_design(WC_SENS_MORRIS, 3, 200, 4, Xi), WC_OK);
    for (size_t k = 0; k < wc_sens_runs(WC_SENS_MORRIS, 3, 200); k++)
        fi[k] = ishigami(Xi + k * 3);
    ck_assert_int_eq(wc_morris_indices(3, 200, Xi, fi, m), WC_OK);
    ck_assert(m[2].mu_star > 0.1 && m[1].mu_star > m[0].mu_star && m[1].mu_star > m[2].mu_star);
    free(Xi);
    free(fi);
    free(X);
    free(f);
}
END_TEST

START_TEST(test_errors)
{
    double X[3 * 20 * 5] = {0}, f[100] = {0}, var;
    wc_sobol_index_t s[3];
    wc_morris_index_t m[3];
    ck_assert_int_eq(wc_sens_design(WC_SENS_SOBOL, 3, 15, 1, X), WC_EINPUT);
    ck_assert_str_eq(wc_error_message(), "Sobol indices need at least 16 base samples, got 15");
    ck_assert_int_eq(wc_sens_design(WC_SENS_MORRIS, 3, 3, 1, X), WC_EINPUT);
    ck_assert_int_eq(wc_sens_design(WC_SENS_SOBOL, 0, 100, 1, X), WC_EINPUT);
    ck_assert_uint_eq(wc_sens_runs(WC_SENS_SOBOL, 0, 10), 0);
    /* a constant output has no indices */
    ck_assert_int_eq(wc_sobol_indices(3, 20, f, 0, 0, &var, s), WC_EINPUT);
    ck_assert_msg(strstr(wc_error_message(), "does not vary"), "%s", wc_error_message());
    f[7] = NAN;
    ck_assert_int_eq(wc_sobol_indices(3, 20, f, 0, 0, &var, s), WC_EINPUT);
    ck_assert_str_eq(wc_error_message(), "the output is not finite at run 7");
    /* a design that moves no input is not Morris's */
    f[7] = 0;
    ck_assert_int_eq(wc_morris_indices(3, 4, X, f, m), WC_EINPUT);
    ck_assert_ptr_null(wc_sens_method_lookup("fast"));
    ck_assert_int_eq(wc_sens_method_lookup("morris")->kind, WC_SENS_MORRIS);
}
END_TEST

Suite *sens_suite(void)
{
    Suite *s = suite_create("sens");
    TCase *core = tcase_create("core");
    tcase_set_timeout(core, 60);
    tcase_add_test(core, test_ishigami_sobol);
    tcase_add_test(core, test_additive);
    suite_add_tcase(s, core);
    TCase *errors = tcase_create("errors");
    tcase_add_test(errors, test_errors);
    suite_add_tcase(s, errors);
    return s;
}
