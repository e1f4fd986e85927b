/* check_shock.c: ISO 2631-5:2018 (shock.h): Formula (1)'s unit gain at DC
 * and its peak (about 1.59 near 4.7 Hz), the spinal response of a steady
 * sinusoid against |H| times the conditioning's gain, its independence of
 * an offset, Formula (3) for one and for n equal peaks in closed form,
 * Annex C's R for one year in closed form and Table C.2's R at 10, 50 and
 * 90 % risk from alpha and beta. */
#include <check.h>
#include <math.h>
#include <stdlib.h>

#include "error.h"
#include "shock.h"
#include "suites.h"

START_TEST(test_transfer)
{
    double re, im, best = 0, at = 0;
    wc_shock_transfer(0, &re, &im);
    ck_assert_double_eq_tol(re, 1, 1e-15);
    ck_assert_double_eq_tol(im, 0, 1e-15);
    for (double f = 0.1; f < 30; f += 0.001) {
        wc_shock_transfer(f, &re, &im);
        if (hypot(re, im) > best) {
            best = hypot(re, im);
            at = f;
        }
    }
    ck_assert_msg(fabs(best - 1.59) < 0.01 && fabs(at - 4.7) < 0.1, "peak %g at %g Hz", best, at);
    wc_shock_transfer(200, &re, &im);
    ck_assert(hypot(re, im) < 0.01); /* six poles over one zero: it falls fast */
}
END_TEST

START_TEST(test_response)
{
    /* 60 s of 4 Hz at 1 m/s^2 with a 9.81 offset: in the middle, the
       response's amplitude is |H(4)| (the conditioning's gain at 4 Hz is 1
       to 1e-5) */
    double fs = 256;
    size_t n = 60 * 256;
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y), *z = malloc(n * sizeof *z);
    for (size_t i = 0; i < n; i++)
        x[i] = 9.81 + sin(2 * M_PI * 4 * (double) i / fs);
    ck_assert_int_eq(wc_shock_response(x, n, fs, y), WC_OK);
    double re, im, amp = 0;
    wc_shock_transfer(4, &re, &im);
    for (size_t i = n / 3; i < 2 * n / 3; i++)
        amp = fmax(amp, fabs(y[i]));
    ck_assert_msg(fabs(amp / hypot(re, im) - 1) < 2e-3, "amplitude %g, |H| %g", amp,
                  hypot(re, im));
    for (size_t i = 0; i < n; i++)
        x[i] -= 9.81;
    ck_assert_int_eq(wc_shock_response(x, n, fs, z), WC_OK);
    for (size_t i = 0; i < n; i++)
        ck_assert(fabs(y[i] - z[i]) < 1e-9);
    ck_assert_int_eq(wc_shock_response(x, 1, fs, z), WC_EINPUT);
    free(x);
    free(y);
    free(z);
}
END_TEST

START_TEST(test_dose)
{
    /* one positive run peaking at 3: Dz = 1.07 * 3; n equal peaks: 1.07 A
       n^(1/6); negative runs count for nothing */
    double one[] = {-1, 0.5, 3, 2, -0.5, -2, -1};
    size_t np;
    double top;
    ck_assert_double_eq_tol(wc_shock_dose(one, 7, &np, &top), 1.07 * 3, 1e-14);
    ck_assert_uint_eq(np, 1);
    ck_assert_double_eq(top, 3);
    double many[40];
    for (int i = 0; i < 40; i++)
        many[i] = i % 4 == 1 ? 2.5 : i % 4 == 3 ? -7 : 0.5 * (i % 4 == 2);
    /* runs: [2.5, 0.5] at 1, 2 (peak 2.5), ten of them */
    ck_assert_double_eq_tol(wc_shock_dose(many, 40, &np, NULL), 1.07 * 2.5 * pow(10, 1.0 / 6),
                            1e-13);
    ck_assert_uint_eq(np, 10);
    double ripple[] = {-1, 4, -1, 1e-9, -1e-9, 3e-11, -2}; /* ripple: not counted */
    ck_assert_double_eq_tol(wc_shock_dose(ripple, 7, &np, NULL), 1.07 * 4, 1e-13);
    ck_assert_uint_eq(np, 1);
    double none[] = {-1, -2, 0};
    ck_assert_double_eq(wc_shock_dose(none, 3, &np, NULL), 0);
    ck_assert_uint_eq(np, 0);
    double last[] = {-1, 2}; /* a run at the record's end counts */
    ck_assert_double_eq_tol(wc_shock_dose(last, 2, &np, NULL), 2.14, 1e-14);
}
END_TEST

START_TEST(test_annex_c)
{
    const wc_shock_annex_t *m = wc_shock_annex(WC_SHOCK_MALE), *f = wc_shock_annex(WC_SHOCK_FEMALE);
    ck_assert_double_eq(m->mz, 0.029);
    ck_assert_double_eq(f->mz, 0.025);
    /* one year from age 30: R = Sd N^(1/6) / (6.75 - S_age 30 - m_z 9.81) */
    double sd = 0.5, N = 240;
    double want = sd * pow(N, 1.0 / 6) / (6.75 - 0.052 * 30 - 0.029 * 9.81);
    ck_assert_double_eq_tol(wc_shock_r(m, sd, N, 30, 1), want, 1e-14);
    /* n years: the sixth-power sum over the ages */
    double s = 0;
    for (int i = 0; i < 20; i++)
        s += pow(sd * pow(N, 1.0 / 6) / (6.75 - 0.039 * (25 + i) - 0.025 * 9.81), 6);
    ck_assert_double_eq_tol(wc_shock_r(f, sd, N, 25, 20), pow(s, 1.0 / 6), 1e-13);
    /* past the model's ages: no answer */
    ck_assert(isnan(wc_shock_r(m, sd, N, 150, 1)));
    /* Table C.2: R at 10, 50, 90 % risk, from alpha and beta */
    static const double p[3] = {0.1, 0.5, 0.9}, rm[3] = {0.72, 1.42, 2.17},
                        rf[3] = {0.52, 0.87, 1.20};
    for (int k = 0; k < 3; k++) {
        double r1 = m->alpha * pow(-log(1 - p[k]), 1 / m->beta),
               r2 = f->alpha * pow(-log(1 - p[k]), 1 / f->beta);
        ck_assert_msg(fabs(r1 - rm[k]) < 0.005 && fabs(r2 - rf[k]) < 0.005, "%g %g", r1, r2);
        ck_assert_double_eq_tol(wc_shock_risk(m, r1), p[k], 1e-12);
        ck_assert_double_eq_tol(wc_shock_risk(f, r2), p[k], 1e-12);
    }
}
END_TEST

Suite *shock_suite(void)
{
    Suite *s = suite_create("shock");
    TCase *tc0 = tcase_create("core");
    tcase_add_test(tc0, test_transfer);
    tcase_add_test(tc0, test_response);
    tcase_add_test(tc0, test_dose);
    tcase_add_test(tc0, test_annex_c);
    suite_add_tcase(s, tc0);
    return s;
}
