/* check_modes.c: undamped and damped modes against closed forms and
 * orthogonality. */
#include <check.h>
#include <gsl/gsl_complex_math.h>
#include <math.h>

#include "modes.h"
#include "suites.h"
#include "testutil.h"

static wc_modes_t *modes_of(const wc_system_t *s, int damped)
{
    wc_modes_t *w = NULL;
    ck_assert_int_eq(wc_modes_alloc(s->n, &w), WC_OK);
    ck_assert_int_eq(wc_modes_undamped(w, s), WC_OK);
    if (damped)
        ck_assert_int_eq(wc_modes_damped(w, s), WC_OK);
    return w;
}

START_TEST(test_one_mass)
{
    wc_model_t *m = tu_model("masses: [{name: a, m: 2}]\n"
                             "links: [{name: s, between: [a, ground], k: 800, c: 16}]\n");
    wc_system_t *s = tu_system(m);
    wc_modes_t *w = modes_of(s, 1);
    double wn = 20, zeta = 16 / (2 * sqrt(800 * 2)); /* c / (2 sqrt(k m)) */
    ck_assert_double_eq_tol(gsl_vector_get(w->freq_hz, 0), wn / (2 * M_PI),
                            1e-12 * wn);
    ck_assert_double_eq_tol(gsl_matrix_get(w->U, 0, 0), 1 / sqrt(2), 1e-15);
    wc_damped_mode_t dm[2];
    size_t count;
    wc_modes_damped_summary(w, dm, &count);
    ck_assert_uint_eq(count, 1);
    ck_assert_int_eq(dm[0].underdamped, 1);
    ck_assert_double_eq_tol(dm[0].natural_hz, wn / (2 * M_PI), 1e-12);
    ck_assert_double_eq_tol(dm[0].zeta, zeta, 1e-12);
    ck_assert_double_eq_tol(dm[0].re, -zeta * wn, 1e-11);
    ck_assert_double_eq_tol(dm[0].im, wn * sqrt(1 - zeta * zeta), 1e-11);
    wc_modes_free(w);
    wc_system_free(s);
    wc_model_free(m);
}
END_TEST

START_TEST(test_one_mass_overdamped)
{
    /* zeta = 2: real poles -wn (zeta -+ sqrt(zeta^2 - 1)) */
    wc_model_t *m = tu_model("masses: [{name: a, m: 1}]\n"
                             "links: [{name: s, between: [a, ground], k: 100, c: 40}]\n");
    wc_system_t *s = tu_system(m);
    wc_modes_t *w = modes_of(s, 1);
    wc_damped_mode_t dm[2];
    size_t count;
    wc_modes_damped_summary(w, dm, &count);
    ck_assert_uint_eq(count, 2);
    double r1 = -10 * (2 - sqrt(3)), r2 = -10 * (2 + sqrt(3));
    ck_assert_int_eq(dm[0].underdamped, 0);
    ck_assert_int_eq(dm[1].underdamped, 0);
    ck_assert_double_eq_tol(dm[0].re, r1, 1e-12);
    ck_assert_double_eq_tol(dm[1].re, r2, 1e-11);
    ck_assert_double_eq(dm[0].zeta, 1);
    wc_modes_free(w);
    wc_system_free(s);
    wc_model_free(m);
}
END_TEST

START_TEST(test_two_mass_chain)
{
    const double m1 = 3, m2 = 1.5, k1 = 2000, k2 = 500;
    wc_model_t *m = tu_model("masses: [{name: a, m: 3}, {name: b, m: 1.5}]\n"
                             "links:\n"
                             "  - {name: g, between: [a, ground], k: 2000}\n"
                             "  - {name: ab, between: [a, b], k: 500}\n");
    wc_system_t *s = tu_system(m);
    wc_modes_t *w = modes_of(s, 0);
    /* det(K - w^2 M) = m1 m2 L^2 - (m1 k2 + m2 (k1 + k2)) L + k1 k2 = 0 */
    double a = m1 * m2, b = -(m1 * k2 + m2 * (k1 + k2)), c = k1 * k2;
    double disc = sqrt(b * b - 4 * a * c);
    double L1 = (-b - disc) / (2 * a), L2 = (-b + disc) / (2 * a);
    ck_assert_double_eq_tol(gsl_vector_get(w->freq_hz, 0),
                            sqrt(L1) / (2 * M_PI), 1e-12);
    ck_assert_double_eq_tol(gsl_vector_get(w->freq_hz, 1),
                            sqrt(L2) / (2 * M_PI), 1e-12);
    /* first mode in phase, shape ratio u2/u1 = k2 / (k2 - m2 L1) */
    double r = gsl_matrix_get(w->U, 1, 0) / gsl_matrix_get(w->U, 0, 0);
    ck_assert_double_eq_tol(r, k2 / (k2 - m2 * L1), 1e-12);
    wc_modes_free(w);
    wc_system_free(s);
    wc_model_free(m);
}
END_TEST

/* U^T M U = I and U^T K U = diag(w^2) for the 11-DOF model. */
START_TEST(test_foam_orthogonality)
{
    wc_model_t *m = tu_model_file("params/foam.yaml");
    wc_system_t *s = tu_system(m);
    wc_modes_t *w = modes_of(s, 0);
    size_t n = s->n;
    for (size_t p = 0; p < n; p++)
        for (size_t q = 0; q < n; q++) {
            double mm = 0, kk = 0;
            for (size_t i = 0; i < n; i++)
                for (size_t j = 0; j < n; j++) {
                    double up = gsl_matrix_get(w->U, i, p);
                    double uq = gsl_matrix_get(w->U, j, q);
                    mm += up * gsl_matrix_get(s->M, i, j) * uq;
                    kk += up * gsl_matrix_get(s->K, i, j) * uq;
                }
            double wq = 2 * M_PI * gsl_vector_get(w->freq_hz, q);
            ck_assert_double_eq_tol(mm, p == q ? 1 : 0, 1e-12);
            ck_assert_double_eq_tol(kk, p == q ? wq * wq : 0, 1e-9 * wq * wq);
        }
    for (size_t j = 1; j < n; j++)
        ck_assert(gsl_vector_get(w->freq_hz, j) > gsl_vector_get(w->freq_hz, j - 1));
    wc_modes_free(w);
    wc_system_free(s);
    wc_model_free(m);
}
END_TEST

/* Each state-space eigenpair satisfies (l^2 M + l C + K) v = 0, and the
 * model has the three under-damped pairs the model notes record. */
START_TEST(test_foam_damped)
{
    wc_model_t *m = tu_model_file("params/foam.yaml");
    wc_system_t *s = tu_system(m);
    wc_modes_t *w = modes_of(s, 1);
    size_t n = s->n;
    for (size_t j = 0; j < 2 * n; j++) {
        gsl_complex l = gsl_vector_complex_get(w->lambda, j);
        gsl_complex l2 = gsl_complex_mul(l, l);
        double res = 0, scale = 0;
        for (size_t i = 0; i < n; i++) {
            gsl_complex sum = GSL_COMPLEX_ZERO;
            for (size_t k = 0; k < n; k++) {
                gsl_complex v = gsl_matrix_complex_get(w->V, k, j);
                gsl_complex a = gsl_complex_add_real(
                    gsl_complex_add(
                        gsl_complex_mul_real(l2, gsl_matrix_get(s->M, i, k)),
                        gsl_complex_mul_real(l, gsl_matrix_get(s->C, i, k))),
                    gsl_matrix_get(s->K, i, k));
                sum = gsl_complex_add(sum, gsl_complex_mul(a, v));
                scale += gsl_complex_abs(a) * gsl_complex_abs(v);
            }
            res += gsl_complex_abs(sum);
        }
        ck_assert_msg(res < 1e-13 * scale, "eigenpair %zu residual %g", j,
                      res / scale);
    }
    wc_damped_mode_t dm[22];
    size_t count, under = 0;
    wc_modes_damped_summary(w, dm, &count);
    const double hz[3] = {1.63, 10.1, 17.8}, tol[3] = {0.005, 0.05, 0.05};
    for (size_t j = 0; j < count; j++)
        if (dm[j].underdamped) {
            ck_assert_uint_lt(under, 3);
            ck_assert_double_eq_tol(dm[j].natural_hz, hz[under], tol[under]);
            if (under == 0)
                ck_assert_double_eq_tol(dm[j].zeta, 0.22, 0.005);
            under++;
        }
    ck_assert_uint_eq(under, 3);
    ck_assert_uint_eq(count, 22 - 3);
    wc_modes_free(w);
    wc_system_free(s);
    wc_model_free(m);
}
END_TEST

START_TEST(test_free_null)
{
    wc_modes_free(NULL);
}
END_TEST

Suite *modes_suite(void)
{
    Suite *s = suite_create("modes");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, test_one_mass);
    tcase_add_test(tc, test_one_mass_overdamped);
    tcase_add_test(tc, test_two_mass_chain);
    tcase_add_test(tc, test_foam_orthogonality);
    tcase_add_test(tc, test_foam_damped);
    tcase_add_test(tc, test_free_null);
    suite_add_tcase(s, tc);
    return s;
}
