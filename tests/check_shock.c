/* check_shock.c: ISO 2631-5:2018 (shock.h): Formula (1)'s unit gain at DC
 * and its peak (about 1.59 near 4.7 Hz), the spinal response of a steady
 * sinusoid against |H| times the conditioning's gain, its independence of
 * an offset, Formula (3) for one and for n equal peaks in closed form,
 * Annex C's R for one year in closed form and Table C.2's R at 10, 50 and
 * 90 % risk from alpha and beta. */
#include <check.h>
#include <math.h>
#include <stdio.h>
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

/* Annex D, Table D.1: the 12-tap recursive filter at 256 Hz that realises
 * Formula (1) (its coefficients as jmrplens/phonometry's reference data
 * transcribe them): its magnitude within Clause 5.2's tolerance of
 * Formula (1)'s, 0.04 up to 40 Hz and 0.08 up to 80 Hz. */
START_TEST(test_annex_d)
{
    static const double b[12] = {-0.000005710, 0.000020010, 0.001373900, 0.014541920,
                                 0.025152310, -0.014242050, -0.044262840, -0.008888510,
                                 0.017715720, 0.010216420, 0.002030740, 0.000055980};
    static const double a[12] = {1.000000000, -3.323217600, 4.256126150, -1.980417270,
                                 -1.488735470, 3.329511290, -2.949072140, 1.653403410,
                                 -0.635677800, 0.167519420, -0.028076980, 0.002348730};
    double worst40 = 0, worst80 = 0;
    for (double f = 0.5; f <= 80 + 1e-9; f += 0.25) {
        double w = 2 * M_PI * f / 256, nr = 0, ni = 0, dr = 0, di = 0;
        for (int k = 0; k < 12; k++) {
            nr += b[k] * cos(k * w), ni -= b[k] * sin(k * w);
            dr += a[k] * cos(k * w), di -= a[k] * sin(k * w);
        }
        double hd = sqrt((nr * nr + ni * ni) / (dr * dr + di * di)), re, im;
        wc_shock_transfer(f, &re, &im);
        double d = fabs(hd - hypot(re, im));
        if (f <= 40)
            worst40 = fmax(worst40, d);
        worst80 = fmax(worst80, d);
    }
    fprintf(stderr, "shock: Formula (1) vs Annex D's filter: %.3g to 40 Hz, %.3g to 80 Hz\n",
            worst40, worst80);
    ck_assert_msg(worst40 <= 0.04 && worst80 <= 0.08, "Annex D: %g (to 40 Hz), %g (to 80 Hz)",
                  worst40, worst80);
}
END_TEST

/* Annex C's worked example: five response peaks of 40 m/s^2 a day, a male
 * exposed from 20 for 20 years at 120 days a year: Dzd 55.97 m/s^2, R 1.22,
 * P 0.37 as printed; its NOTE 5, the same for a female: Sd 1.40 MPa, and R
 * 0.962 (printed 0.97, a last digit off; jmrplens/phonometry's reference
 * data note it). */
START_TEST(test_annex_c_example)
{
    double az[10] = {40, -1, 40, -1, 40, -1, 40, -1, 40, -1};
    size_t np;
    double dz = wc_shock_dose(az, 10, &np, NULL);
    ck_assert_uint_eq(np, 5);
    ck_assert_msg(fabs(dz - 55.97) < 0.005, "Dzd %.6g, printed 55.97", dz);
    const wc_shock_annex_t *m = wc_shock_annex(WC_SHOCK_MALE), *f = wc_shock_annex(WC_SHOCK_FEMALE);
    double r = wc_shock_r(m, m->mz * dz, 120, 20, 20);
    ck_assert_msg(fabs(r - 1.22) < 0.005, "R %.6g, printed 1.22", r);
    ck_assert_msg(fabs(wc_shock_risk(m, r) - 0.37) < 0.005, "P %.6g, printed 0.37",
                  wc_shock_risk(m, r));
    ck_assert_msg(fabs(f->mz * dz - 1.40) < 0.005, "Sd %.6g, printed 1.40", f->mz * dz);
    double rf = wc_shock_r(f, f->mz * dz, 120, 20, 20);
    ck_assert_msg(fabs(rf - 0.962) < 0.0005, "R %.6g, recomputed 0.962 (printed 0.97)", rf);
}
END_TEST

/* Formula (5): one condition is Formula (4); several add as sixth powers
 * weighted by their daily times over their measured ones. */
START_TEST(test_daily)
{
    double dz1 = 12, tm1 = 60, td1 = 7200;
    ck_assert_double_eq_tol(wc_shock_daily(&dz1, &tm1, &td1, 1), 12 * pow(120, 1.0 / 6), 1e-12);
    double dz[3] = {12, 30, 0}, tm[3] = {60, 10, 5}, td[3] = {7200, 1800, 3600};
    double want = pow(pow(12, 6) * 120 + pow(30, 6) * 180, 1.0 / 6);
    ck_assert_double_eq_tol(wc_shock_daily(dz, tm, td, 3), want, 1e-12 * want);
    double big[2] = {1e60, 1e60}, t1[2] = {1, 1};
    ck_assert_double_eq_tol(wc_shock_daily(big, t1, t1, 2), 1e60 * pow(2, 1.0 / 6), 1e48);
    td[1] = 0;
    ck_assert(isnan(wc_shock_daily(dz, tm, td, 3)));
    ck_assert(isnan(wc_shock_daily(dz, tm, td, 0)));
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
    tcase_add_test(tc0, test_annex_d);
    tcase_add_test(tc0, test_annex_c_example);
    tcase_add_test(tc0, test_daily);
    suite_add_tcase(s, tc0);
    return s;
}
