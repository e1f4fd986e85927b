/* check_grid.c: frequency grids. */
#include <check.h>
#include <math.h>

#include "error.h"
#include "grid.h"
#include "suites.h"

START_TEST(test_step)
{
    wc_grid_t g;
    ck_assert_int_eq(wc_grid_step(&g, 0.5, 15, 0.05), WC_OK);
    ck_assert_uint_eq(g.n, 291);
    ck_assert_double_eq(g.f[0], 0.5);
    ck_assert_double_eq_tol(g.f[290], 15, 1e-12);
    wc_grid_clear(&g);
    ck_assert_int_eq(wc_grid_step(&g, 0.5, 15, 0.01), WC_OK);
    ck_assert_uint_eq(g.n, 1451);
    wc_grid_clear(&g);
    ck_assert_int_eq(wc_grid_step(&g, 2, 2, 0.1), WC_OK);
    ck_assert_uint_eq(g.n, 1);
    wc_grid_clear(&g);
}
END_TEST

START_TEST(test_points)
{
    wc_grid_t g;
    ck_assert_int_eq(wc_grid_points(&g, 1, 100, 3, 1), WC_OK);
    ck_assert_double_eq(g.f[0], 1);
    ck_assert_double_eq_tol(g.f[1], 10, 1e-12);
    ck_assert_double_eq(g.f[2], 100);
    wc_grid_clear(&g);
    ck_assert_int_eq(wc_grid_points(&g, 1, 3, 5, 0), WC_OK);
    ck_assert_double_eq(g.f[2], 2);
    wc_grid_clear(&g);
}
END_TEST

START_TEST(test_third_octave)
{
    wc_grid_t g;
    ck_assert_int_eq(wc_grid_third_octave(&g, 0.5, 15), WC_OK);
    ck_assert_uint_eq(g.n, 15); /* 0.5 (10^-0.3) ... 12.5 (10^1.1) */
    ck_assert_double_eq_tol(g.f[0], pow(10, -0.3), 1e-15);
    ck_assert_double_eq_tol(g.f[3], 1.0, 1e-15);
    ck_assert_double_eq_tol(g.f[6], 1.9952623149688795, 1e-15);
    ck_assert_double_eq_tol(g.f[8], 3.1622776601683795, 1e-15);
    ck_assert_double_eq_tol(g.f[14], 12.589254117941673, 1e-14);
    wc_grid_clear(&g);
    ck_assert_int_eq(wc_grid_third_octave(&g, 1, 1), WC_OK);
    ck_assert_uint_eq(g.n, 1);
    wc_grid_clear(&g);
}
END_TEST

START_TEST(test_errors)
{
    wc_grid_t g;
    ck_assert_int_eq(wc_grid_step(&g, 0, 15, 0.1), WC_EINPUT);
    ck_assert_int_eq(wc_grid_step(&g, -1, 15, 0.1), WC_EINPUT);
    ck_assert_int_eq(wc_grid_step(&g, 5, 1, 0.1), WC_EINPUT);
    ck_assert_str_eq(wc_error_message(),
                     "empty frequency range: fmax 1 Hz is below fmin 5 Hz");
    ck_assert_int_eq(wc_grid_step(&g, 1, 2, 0), WC_EINPUT);
    ck_assert_int_eq(wc_grid_step(&g, 1, 2, NAN), WC_EINPUT);
    ck_assert_int_eq(wc_grid_step(&g, 1e-9, 1e9, 1e-9), WC_EINPUT);
    ck_assert_int_eq(wc_grid_points(&g, 1, 2, 1, 0), WC_EINPUT);
    ck_assert_int_eq(wc_grid_third_octave(&g, 1.1, 1.2), WC_EINPUT);
}
END_TEST

Suite *grid_suite(void)
{
    Suite *s = suite_create("grid");
    TCase *tc0 = tcase_create("core");
    tcase_add_test(tc0, test_step);
    tcase_add_test(tc0, test_points);
    tcase_add_test(tc0, test_third_octave);
    suite_add_tcase(s, tc0);
    TCase *tc1 = tcase_create("errors");
    tcase_add_test(tc1, test_errors);
    suite_add_tcase(s, tc1);
    return s;
}
