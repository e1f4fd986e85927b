/* check_gof.c: epsilon (eq. 36) and the fit statistics, by hand. */
#include <check.h>
#include <math.h>

#include "gof.h"
#include "suites.h"

/* tm = 1 2 3 4, tc = 1.1 1.9 3.2 3.8: squared errors 0.01 0.01 0.04 0.04,
 * sum 0.1; epsilon = 1 - sqrt(0.1 / 2) / 2.5 = 1 - 0.0894427191 */
START_TEST(test_hand_example)
{
    const double tm[] = {1, 2, 3, 4}, tc[] = {1.1, 1.9, 3.2, 3.8};
    wc_gof_t g;
    ck_assert_double_eq_tol(wc_gof_epsilon(tm, tc, 4), 0.91055728090000843,
                            1e-14);
    wc_gof_compute(tm, tc, NULL, 4, 2, &g);
    ck_assert_int_eq(g.has_epsilon, 1);
    ck_assert_double_eq_tol(g.epsilon, 0.91055728090000843, 1e-14);
    ck_assert_double_eq_tol(g.rmse, sqrt(0.1 / 4), 1e-15);
    ck_assert_double_eq_tol(g.mae, 0.15, 1e-15);
    ck_assert_double_eq_tol(g.r2, 1 - 0.1 / 5, 1e-14);
    ck_assert_double_eq_tol(g.chi2, 0.1, 1e-15);
    ck_assert_double_eq_tol(g.chi2_red, 0.05, 1e-15);
    ck_assert_double_eq_tol(g.aic, 4 * log(0.025) + 4, 1e-12);
    ck_assert_double_eq_tol(g.bic, 4 * log(0.025) + 2 * log(4), 1e-12);
    /* weights divide the errors */
    const double sd[] = {0.1, 0.1, 0.2, 0.2};
    wc_gof_compute(tm, tc, sd, 4, 2, &g);
    ck_assert_double_eq_tol(g.chi2, 4.0, 1e-12);
    ck_assert_double_eq_tol(g.epsilon, 0.91055728090000843, 1e-14);
}
END_TEST

START_TEST(test_edges)
{
    const double tm[] = {1, 1, 1}, tc[] = {1, 1, 1};
    wc_gof_t g;
    ck_assert(isnan(wc_gof_epsilon(tm, tc, 2))); /* N - 2 = 0 */
    ck_assert_double_eq(wc_gof_epsilon(tm, tc, 3), 1.0);
    wc_gof_compute(tm, tc, NULL, 3, 0, &g);
    ck_assert(isnan(g.r2)); /* constant data */
    ck_assert_double_eq(g.rmse, 0);
    wc_gof_compute(tm, tc, NULL, 3, 3, &g);
    ck_assert(isnan(g.chi2_red)); /* no degrees of freedom */
}
END_TEST

Suite *gof_suite(void)
{
    Suite *s = suite_create("gof");
    TCase *tc0 = tcase_create("core");
    tcase_add_test(tc0, test_hand_example);
    suite_add_tcase(s, tc0);
    TCase *tc1 = tcase_create("limits");
    tcase_add_test(tc1, test_edges);
    suite_add_tcase(s, tc1);
    return s;
}
