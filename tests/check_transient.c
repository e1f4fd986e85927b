/* check_transient.c: time response against the analytic step response of
 * a one-mass oscillator, the static limit, and the inverse FFT of the FRF
 * for a smooth bump. */
#include <check.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_fft_complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "error.h"
#include "frf.h"
#include "suites.h"
#include "testutil.h"
#include "transient.h"

/* m y'' + c y' + k y = k H + c H delta(t): with s = c / 2m, wd the damped
 * frequency, y = H (1 - e^-st (cos wd t - (s/wd) sin wd t)). */
START_TEST(test_step_one_mass)
{
    const double m = 2, k = 800, c = 16, H = 0.01;
    wc_model_t *md = tu_model("masses: [{name: a, m: 2}]\n"
                              "links: [{name: s, between: [a, ground], k: 800, c: 16}]\n");
    wc_system_t *sys = tu_system(md);
    wc_input_t in;
    ck_assert_int_eq(wc_input_parse("step:0.01", &in), WC_OK);
    double T = 2, dt = 0.01;
    size_t nt = wc_transient_points(T, dt);
    ck_assert_uint_eq(nt, 201);
    double *y = malloc(nt * sizeof *y), *a = malloc(nt * sizeof *a);
    ck_assert_int_eq(wc_transient_run(md, sys, &in, 0, T, dt, y, a), WC_OK);
    double s = c / (2 * m), wd = sqrt(k / m - s * s), worst = 0;
    for (size_t i = 0; i < nt; i++) {
        double t = (double) i * dt, e = exp(-s * t);
        double yt = H * (1 - e * (cos(wd * t) - s / wd * sin(wd * t)));
        double vt = H * e * (2 * s * cos(wd * t) + (wd - s * s / wd) * sin(wd * t));
        double at = (k * (H - yt) - c * vt) / m;
        worst = fmax(worst, fabs(y[i] - yt) / H);
        ck_assert_msg(fabs(y[i] - yt) < 1e-10 * H, "y at %g s: %.12g vs %.12g", t, y[i], yt);
        ck_assert_msg(fabs(a[i] - at) < 1e-8 * (k * H / m), "a at %g s: %.12g vs %.12g", t,
                      a[i], at);
    }
    fprintf(stderr, "transient: step vs analytic, worst %.2g of H\n", worst);
    free(y);
    free(a);
    wc_input_free(&in);
    wc_system_free(sys);
    wc_model_free(md);
}
END_TEST

/* After a kerb drop everything settles where the ground went. */
START_TEST(test_static_limit)
{
    wc_model_t *md = tu_model_file("params/foam.yaml");
    wc_system_t *sys = tu_system(md);
    wc_input_t in;
    ck_assert_int_eq(wc_input_parse("step:-0.05", &in), WC_OK);
    double T = 30, dt = 0.01;
    size_t nt = wc_transient_points(T, dt), n = sys->n;
    double *y = malloc(nt * n * sizeof *y), *a = malloc(nt * n * sizeof *a);
    ck_assert_int_eq(wc_transient_run(md, sys, &in, 0.3, T, dt, y, a), WC_OK);
    for (size_t i = 0; i < n; i++) {
        ck_assert_double_eq_tol(y[(nt - 1) * n + i], -0.05, 1e-8);
        ck_assert_double_eq_tol(a[(nt - 1) * n + i], 0, 1e-6);
    }
    free(y);
    free(a);
    wc_input_free(&in);
    wc_system_free(sys);
    wc_model_free(md);
}
END_TEST

/* A smooth bump (raised cosine, 0.25 s, 1 cm) as a recorded profile: the
 * time response equals the inverse FFT of FRF x input spectrum. */
START_TEST(test_vs_fft)
{
    const size_t N = 8192;
    const double dt = 1e-3, D = 0.25, H = 0.01;
    wc_model_t *md = tu_model_file("params/foam.yaml");
    wc_system_t *sys = tu_system(md);
    size_t n = sys->n;
    char path[] = "/tmp/wcfit-bump-XXXXXX";
    int fd = mkstemp(path);
    FILE *fp = fdopen(fd, "w");
    fprintf(fp, "time_s,displacement_m\n");
    double *u = calloc(2 * N, sizeof *u); /* complex, packed */
    for (size_t i = 0; i < N; i++) {
        double t = (double) i * dt;
        double v = t < D ? H * 0.5 * (1 - cos(2 * M_PI * t / D)) : 0;
        u[2 * i] = v;
        if (t <= D + 10 * dt)
            fprintf(fp, "%.17g,%.17g\n", t, v);
    }
    fclose(fp);
    wc_input_t in;
    char spec[64];
    snprintf(spec, sizeof spec, "file:%s", path);
    ck_assert_int_eq(wc_input_parse(spec, &in), WC_OK);
    unlink(path);
    double T = (double) (N - 1) * dt;
    size_t nt = wc_transient_points(T, dt);
    ck_assert_uint_eq(nt, N);
    double *y = malloc(nt * n * sizeof *y), *a = malloc(nt * n * sizeof *a);
    ck_assert_int_eq(wc_transient_run(md, sys, &in, 0, T, dt, y, a), WC_OK);
    /* spectral solution, mass by mass */
    ck_assert_int_eq(gsl_fft_complex_radix2_forward(u, 1, N), 0);
    wc_frf_t *frf = NULL;
    ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, sys, &frf), WC_OK);
    gsl_vector_complex *Yf = gsl_vector_complex_alloc(n);
    double *z = malloc(2 * N * n * sizeof *z);
    for (size_t j = 0; j < N; j++) {
        size_t jj = j <= N / 2 ? j : N - j;
        double f = (double) jj / ((double) N * dt);
        for (size_t i = 0; i < n; i++) {
            gsl_complex h = GSL_COMPLEX_ONE; /* static: every mass follows */
            if (jj > 0) {
                ck_assert_int_eq(wc_frf_eval(frf, f, Yf), WC_OK);
                h = gsl_vector_complex_get(Yf, i);
                if (j > N / 2)
                    h = gsl_complex_conjugate(h);
            }
            gsl_complex uj = gsl_complex_rect(u[2 * j], u[2 * j + 1]);
            gsl_complex p = gsl_complex_mul(h, uj);
            z[i * 2 * N + 2 * j] = GSL_REAL(p);
            z[i * 2 * N + 2 * j + 1] = GSL_IMAG(p);
        }
    }
    double worst = 0, big = 0;
    for (size_t i = 0; i < n; i++) {
        ck_assert_int_eq(gsl_fft_complex_radix2_inverse(z + i * 2 * N, 1, N), 0);
        for (size_t k = 0; k < N; k++) {
            worst = fmax(worst, fabs(z[i * 2 * N + 2 * k] - y[k * n + i]));
            big = fmax(big, fabs(y[k * n + i]));
        }
    }
    fprintf(stderr, "transient: vs inverse FFT of the FRF, worst %.2g of the peak\n",
            worst / big);
    ck_assert_msg(worst < 1e-4 * big, "worst %g, peak %g", worst, big);
    free(z);
    gsl_vector_complex_free(Yf);
    wc_frf_free(frf);
    free(y);
    free(a);
    free(u);
    wc_input_free(&in);
    wc_system_free(sys);
    wc_model_free(md);
}
END_TEST

START_TEST(test_inputs)
{
    wc_input_t in;
    ck_assert_int_eq(wc_input_parse("halfsine:0.02:0.1", &in), WC_OK);
    ck_assert_double_eq_tol(wc_input_value(&in, 0.05), 0.02, 1e-15);
    ck_assert_double_eq(wc_input_value(&in, 0.2), 0);
    ck_assert_double_eq(wc_input_value(&in, -1), 0);
    ck_assert_double_eq_tol(wc_input_slope(&in, 0), 0.02 * M_PI / 0.1, 1e-12);
    const char *bad[] = {"halfsine:0.02", "halfsine:0.02:0", "step", "step:x",
                         "bump:1", "halfsine:1:2:3", "file:/nonexistent.csv"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        ck_assert_msg(wc_input_parse(bad[i], &in) == WC_EINPUT, "%s accepted", bad[i]);
    ck_assert_uint_eq(wc_transient_points(1, 0), 0);
    ck_assert_uint_eq(wc_transient_points(-1, 0.1), 0);
}
END_TEST

Suite *transient_suite(void)
{
    Suite *s = suite_create("transient");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_step_one_mass);
    tcase_add_test(tc, test_static_limit);
    tcase_add_test(tc, test_vs_fft);
    tcase_add_test(tc, test_inputs);
    suite_add_tcase(s, tc);
    return s;
}
