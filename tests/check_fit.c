/* check_fit.c: the fit: analytic Jacobian vs finite differences, recovery of
 * known parameters from synthetic data, peak data, model write-back. */
#include <check.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "assemble.h"
#include "data.h"
#include "error.h"
#include "fit.h"
#include "frf.h"
#include "grid.h"
#include "peaks.h"
#include "spec.h"
#include "suites.h"
#include "testutil.h"

static char *const cushion[] = {"cushion.k", "cushion.c"};

/* wc_fit_alloc of paths[np] with the bounds the command line gives them
 * (its defaults for cushion.k and cushion.c, then bounds[nb], "PATH=LO:HI"):
 * the fits here are the ones "wcfit fit" runs. */
static int fit_alloc(wc_model_t *m, const wc_data_t *d, size_t series,
                     char *const *paths, size_t np, char *const *bounds, size_t nb,
                     const wc_fit_options_t *opt, wc_fit_t **fit)
{
    wc_fit_spec_t *spec = NULL;
    int *def = NULL;
    size_t n = 0;
    *fit = NULL;
    int status = wc_cli_fit_specs(paths, np, bounds, nb, &spec, &n, &def);
    if (!status)
        status = wc_fit_alloc(m, d, series, spec, n, opt, fit);
    free(spec);
    free(def);
    return status;
}


static wc_data_t *data_of(const char *csv)
{
    wc_data_t *d = NULL;
    ck_assert_int_eq(wc_data_parse("synthetic.csv", csv, strlen(csv), &d), WC_OK);
    return d;
}

static size_t obs_series(const wc_model_t *m)
{
    return m->n_mass + wc_model_find_observable(m, "seat_transmissibility");
}

/* The fit's analytic Jacobian at p against central differences (step
 * step p: 1e-6, or 1e-4 for the apparent mass, whose kg residuals are far
 * above its derivatives by a tissue damper, so that 1e-6's rounding noise
 * would pass the tolerance; its truncation error, 1e-8, does not), each column's error relative to the column (in d r / d ln p)
 * plus the rounding noise of the differences, about 1e-16 |r| / 1e-6
 * (columns that are zero stay within that: below the frame, the tires do
 * not change seat/frame at all); every error below tol, named by what and
 * the path.  Returns the worst. */
static double jacobian_check(wc_fit_t *fit, char *const *P, size_t np, const double *p,
                             double step, double tol, const char *what)
{
    size_t n = wc_fit_nresiduals(fit);
    double q[16], worst = 0, *r = malloc(n * sizeof *r), *r1 = malloc(n * sizeof *r1),
                  *r2 = malloc(n * sizeof *r2), *J = malloc(n * np * sizeof *J);
    ck_assert(np <= 16);
    ck_assert_int_eq(wc_fit_eval(fit, p, r, J), WC_OK);
    for (size_t j = 0; j < np; j++) {
        double h = step * p[j], scale = 0, rmax = 1;
        memcpy(q, p, np * sizeof *q);
        q[j] = p[j] + h;
        ck_assert_int_eq(wc_fit_eval(fit, q, r1, NULL), WC_OK);
        q[j] = p[j] - h;
        ck_assert_int_eq(wc_fit_eval(fit, q, r2, NULL), WC_OK);
        for (size_t i = 0; i < n; i++) {
            scale = fmax(scale, fabs(J[i * np + j]) * p[j]);
            rmax = fmax(rmax, fabs(r[i]));
        }
        for (size_t i = 0; i < n; i++) {
            double fd = (r1[i] - r2[i]) / (2 * h);
            double e = fabs(fd - J[i * np + j]) * p[j] / (scale + 1e-2 * rmax);
            worst = fmax(worst, e);
            ck_assert_msg(e < tol, "%s %s, residual %zu: analytic %g, fd %g", what, P[j], i,
                          J[i * np + j], fd);
        }
    }
    free(r);
    free(r1);
    free(r2);
    free(J);
    return worst;
}

/* The analytic Jacobian dY/dp = Z^-1 (dF/dp - dZ/dp Y) against central
 * differences, for masses, links between masses, links to ground (dF/dp is
 * not zero there), and for a ratio observable, a plain mass series and the
 * apparent mass (whose masses change with a mass parameter too). */
START_TEST(test_jacobian_vs_finite_differences)
{
    char *paths[] = {"cushion.k",          "cushion.c",          "frame.m",
                     "rear_tire_ground.k", "rear_tire_ground.c", "head_back.c",
                     "seat.m",             "occupant.body_mass"};
    /* with the tissue scaled, the body mass scales head_back.c: not both */
    char *paths2[] = {"cushion.k", "cushion.c",          "frame.m",
                      "rear_tire_ground.k", "rear_tire_ground.c", "seat.m",
                      "occupant.body_mass"};
    /* with the body mass set and the tissue scaled, a segment mass moves
       every mass and tissue link of the occupant, a tissue k is scaled */
    char *paths3[] = {"pelvis.m", "head.m", "pelvis_seat.k", "head_back.c",
                      "cushion.k", "seat.m"};
    wc_model_t *m = tu_foam;
    size_t series[6] = {obs_series(m), wc_model_find_mass(m, "head"),
                        wc_model_find_mass(m, "pelvis"), obs_series(m),
                        WC_SERIES_APPARENT_MASS, WC_SERIES_APPARENT_MASS};
    for (int si = 0; si < 6; si++) {
        if (si == 2) /* the body mass scaling the tissue too */
            ck_assert_int_eq(wc_model_set(m, "occupant.scale_tissue", 1), WC_OK);
        if (si == 3)
            ck_assert_int_eq(wc_model_set(m, "occupant.body_mass", 70), WC_OK);
        /* the apparent mass (sum m_i Y_i, its masses' own derivatives too):
           with the body mass set and the tissue scaled, segment masses,
           then the body mass and plain masses */
        char **P = si == 3 || si == 4 ? paths3 : si == 2 || si == 5 ? paths2 : paths;
        size_t np = si == 3 || si == 4   ? sizeof paths3 / sizeof paths3[0]
                    : si == 2 || si == 5 ? sizeof paths2 / sizeof paths2[0]
                                         : sizeof paths / sizeof paths[0];
        char *csv = tu_synthetic_csv(m, series[si], 25, 0, NULL);
        wc_data_t *d = data_of(csv);
        wc_fit_options_t opt;
        wc_fit_t *fit = NULL;
        wc_fit_options_default(&opt);
        ck_assert_int_eq(fit_alloc(m, d, series[si], P, np, NULL, 0, &opt, &fit),
                         WC_OK);
        double p[8];
        for (size_t j = 0; j < np; j++) {
            double *v;
            ck_assert_int_eq(wc_model_param(m, P[j], &v), WC_OK);
            p[j] = *v * (1.3 + 0.1 * (double) j); /* away from the data's values */
        }
        double worst = jacobian_check(fit, P, np, p, si >= 4 ? 1e-4 : 1e-6, 1e-6, "magnitude");
        fprintf(stderr, "fit: Jacobian vs central differences (%s): worst %.2g\n",
                wc_series_name(m, series[si]), worst);
        wc_fit_free(fit);
        wc_data_free(d);
        free(csv);
    }
}
END_TEST

/* The phase's residuals and Jacobian (--fit phase and both): d arg T =
 * Im(conj T dT) / |T|^2 against central differences, for the ratio
 * observable, a mass and the apparent mass, with a link to ground among the parameters; the
 * residuals are the wrapped phase difference over phase_sd_deg, stacked
 * after |T|'s for both; a phase fit without a phase column is refused. */
START_TEST(test_phase_jacobian)
{
    char *P[] = {"cushion.k", "cushion.c", "frame.m", "rear_tire_ground.c", "head_back.c"};
    const size_t np = sizeof P / sizeof P[0];
    wc_model_t *m = tu_foam;
    size_t series[3] = {obs_series(m), wc_model_find_mass(m, "head"), WC_SERIES_APPARENT_MASS};
    for (int si = 0; si < 3; si++)
        for (int what = WC_FIT_PHASE; what <= WC_FIT_BOTH; what++) {
            /* the model's own phase, shifted by 3 degrees, as data */
            wc_system_t *sys = tu_system(m);
            wc_frf_t *frf = NULL;
            gsl_vector_complex *Y = gsl_vector_complex_alloc(sys->n);
            ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, sys, &frf), WC_OK);
            size_t cap = 4096, len = 0;
            char *csv = malloc(cap);
            len += (size_t) snprintf(csv, cap, "freq_hz,transmissibility,sd,phase_deg,phase_sd_deg\n");
            for (int i = 0; i < 20; i++) {
                double f = 0.5 + 0.7 * i, ph;
                ck_assert_int_eq(wc_frf_eval(frf, f, Y), WC_OK);
                double mag = wc_series_value(m, series[si], Y, &ph);
                len += (size_t) snprintf(csv + len, cap - len, "%.12g,%.17g,0.01,%.17g,%g\n", f,
                                         mag, ph + 3, 0.5 + 0.1 * i);
            }
            wc_frf_free(frf);
            gsl_vector_complex_free(Y);
            wc_system_free(sys);
            wc_data_t *d = data_of(csv);
            wc_fit_options_t opt;
            wc_fit_t *fit = NULL;
            wc_fit_options_default(&opt);
            opt.what = &wc_fit_whats[what];
            ck_assert_int_eq(opt.what->kind, what);
            ck_assert_int_eq(fit_alloc(m, d, series[si], P, np, NULL, 0, &opt, &fit), WC_OK);
            size_t n = wc_fit_nresiduals(fit);
            ck_assert_uint_eq(n, what == WC_FIT_BOTH ? 40 : 20);
            double p[8], *r = malloc(n * sizeof *r);
            for (size_t j = 0; j < np; j++) {
                double *v;
                ck_assert_int_eq(wc_model_param(m, P[j], &v), WC_OK);
                p[j] = *v;
            }
            /* at the data's own model: every phase residual is -3 deg / sd */
            ck_assert_int_eq(wc_fit_eval(fit, p, r, NULL), WC_OK);
            size_t off = what == WC_FIT_BOTH ? 20 : 0;
            for (size_t i = 0; i < 20; i++) {
                ck_assert_double_eq_tol(r[off + i], -3 / (0.5 + 0.1 * (double) i), 1e-8);
                if (off)
                    ck_assert_double_eq_tol(r[i], 0, 1e-8);
            }
            for (size_t j = 0; j < np; j++)
                p[j] *= 1.2 + 0.05 * (double) j;
            jacobian_check(fit, P, np, p, 1e-6, 1e-5, opt.what->name);
            free(r);
            wc_fit_free(fit);
            wc_data_free(d);
            free(csv);
        }
    /* no phase column: refused, by name of the column */
    char *csv = tu_synthetic_csv(m, series[0], 25, 0, NULL);
    wc_data_t *d = data_of(csv);
    wc_fit_options_t opt;
    wc_fit_t *fit = NULL;
    wc_fit_options_default(&opt);
    opt.what = wc_fit_what_lookup("phase");
    ck_assert_int_eq(fit_alloc(m, d, series[0], P, 2, NULL, 0, &opt, &fit), WC_EINPUT);
    ck_assert_ptr_nonnull(strstr(wc_error_message(), "phase_deg column"));
    ck_assert_ptr_null(wc_fit_what_lookup("real"));
    wc_data_free(d);
    free(csv);
}
END_TEST

static void set2(wc_model_t *m, double k, double c)
{
    ck_assert_int_eq(wc_model_set(m, "cushion.k", k), WC_OK);
    ck_assert_int_eq(wc_model_set(m, "cushion.c", c), WC_OK);
}

/* Data made by the model with known (k, c) plus seeded noise: the fit from
 * a start a factor 2 away recovers them within 3 standard errors. */
static const double truth[][2] = {
    {1e4, 1e2}, {1e4, 1e4}, {1e5, 1e3}, {2e5, 2e3}, {1e6, 1e2}, {1e6, 1e4}, {3e4, 5e3},
};

START_TEST(test_synthetic_recovery)
{
    const double k = truth[_i][0], c = truth[_i][1], sd = 0.005;
    wc_model_t *m = tu_foam;
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 20261213 + (unsigned long) _i);
    set2(m, k, c);
    char *csv = tu_synthetic_csv(m, obs_series(m), 30, sd, rng);
    wc_data_t *d = data_of(csv);
    set2(m, 2 * k, c / 2);
    wc_fit_options_t opt;
    wc_fit_t *fit = NULL;
    wc_fit_result_t res;
    wc_fit_options_default(&opt);
    ck_assert_int_eq(fit_alloc(m, d, obs_series(m), cushion, 2, NULL, 0, &opt, &fit),
                     WC_OK);
    ck_assert_int_eq(wc_fit_run(fit, &res), WC_OK);
    ck_assert_msg(res.converged, "(%g, %g): %s", k, c, res.stop);
    /* the fit's chi2 is no worse than the truth's (a real minimum) */
    double dchi2;
    {
        wc_fit_t *f2 = NULL;
        double p[2] = {k, c}, *r = malloc(d->n * sizeof *r), chi2 = 0;
        ck_assert_int_eq(fit_alloc(m, d, obs_series(m), cushion, 2, NULL, 0, &opt, &f2),
                         WC_OK);
        ck_assert_int_eq(wc_fit_eval(f2, p, r, NULL), WC_OK);
        for (size_t i = 0; i < d->n; i++)
            chi2 += r[i] * r[i];
        ck_assert_msg(res.gof_after.chi2 <= chi2 * (1 + 1e-9),
                      "(%g, %g): fitted chi2 %g > chi2 at the truth %g (fit: %g, %g)",
                      k, c, res.gof_after.chi2, chi2, res.param[0].value,
                      res.param[1].value);
        dchi2 = chi2 - res.gof_after.chi2;
        free(r);
        wc_fit_free(f2);
        set2(m, res.param[0].value, res.param[1].value);
    }
    ck_assert_int_eq(res.have_covar, 1);
    for (int j = 0; j < 2; j++) {
        const wc_fit_param_t *q = &res.param[j];
        double want = j ? c : k;
        ck_assert_double_eq(q->start, j ? c / 2 : 2 * k);
        ck_assert_msg(isfinite(q->stderr_) && q->stderr_ > 0, "%s stderr %g", q->path,
                      q->stderr_);
        /* Within 3 standard errors; for a poorly determined parameter
         * (stderr > 10 %, flagged in the report), whose linearised error is
         * optimistic, the likelihood-ratio form of the same bound: chi2 at
         * the truth within 11.83 (3 sigma, 2 parameters) of the minimum. */
        int poor = q->stderr_ > 0.1 * q->value;
        ck_assert_msg(fabs(q->value - want) <= 3 * q->stderr_ || (poor && dchi2 < 11.83),
                      "(%g, %g): %s = %g +- %g, truth %g (chi2 at truth - min = %g)",
                      k, c, q->path, q->value, q->stderr_, want, dchi2);
    }
    /* the model is left at the fitted values */
    double *v;
    wc_model_param(m, "cushion.k", &v);
    ck_assert_double_eq(*v, res.param[0].value);
    ck_assert(res.gof_after.chi2 < res.gof_before.chi2);
    /* with sd = noise level, reduced chi2 is about 1 */
    ck_assert_msg(res.gof_after.chi2_red > 0.3 && res.gof_after.chi2_red < 2.5,
                  "chi2_red %g", res.gof_after.chi2_red);
    wc_fit_result_clear(&res);
    wc_fit_free(fit);
    wc_data_free(d);
    free(csv);
    gsl_rng_free(rng);
}
END_TEST

/* Zero noise: the fit lands on the truth and epsilon = 1 within 1e-9, for
 * every trust-region method. */
START_TEST(test_zero_noise)
{
    wc_model_t *m = tu_foam;
    set2(m, 6e4, 900);
    char *csv = tu_synthetic_csv(m, obs_series(m), 30, 0, NULL);
    wc_data_t *d = data_of(csv);
    for (size_t t = 0; wc_fit_methods[t].name; t++) {
        wc_fit_options_t opt;
        wc_fit_t *fit = NULL;
        wc_fit_result_t res;
        wc_fit_options_default(&opt);
        opt.method = &wc_fit_methods[t];
        set2(m, 1.2e5, 450);
        ck_assert_int_eq(fit_alloc(m, d, obs_series(m), cushion, 2, NULL, 0, &opt, &fit),
                         WC_OK);
        ck_assert_int_eq(wc_fit_run(fit, &res), WC_OK);
        ck_assert_msg(fabs(res.gof_after.epsilon - 1) < 1e-9, "%s: epsilon %.12g",
                      opt.method->name, res.gof_after.epsilon);
        ck_assert(res.gof_before.epsilon < 0.99);
        ck_assert_double_eq_tol(res.param[0].value, 6e4, 6e4 * 1e-6);
        ck_assert_double_eq_tol(res.param[1].value, 900, 900 * 1e-6);
        wc_fit_result_clear(&res);
        wc_fit_free(fit);
    }
    ck_assert_ptr_eq(wc_fit_method_lookup("dogleg"), &wc_fit_methods[2]);
    ck_assert_ptr_null(wc_fit_method_lookup("simplex"));
    wc_data_free(d);
    free(csv);
}
END_TEST

/* Bounds: a fit pushed against a bound stops there and says so; a bad or
 * inconsistent bound is an input error. */
START_TEST(test_bounds)
{
    wc_model_t *m = tu_foam;
    set2(m, 6e4, 900);
    char *csv = tu_synthetic_csv(m, obs_series(m), 30, 0, NULL);
    wc_data_t *d = data_of(csv);
    wc_fit_options_t opt;
    wc_fit_t *fit = NULL;
    wc_fit_result_t res;
    char *b[] = {"cushion.k=1e5:1e6"};
    wc_fit_options_default(&opt);
    set2(m, 2e5, 900);
    ck_assert_int_eq(fit_alloc(m, d, obs_series(m), cushion, 2, b, 1, &opt, &fit), WC_OK);
    ck_assert_int_eq(wc_fit_run(fit, &res), WC_OK);
    ck_assert_int_eq(res.param[0].bounded, 1);
    ck_assert_int_eq(res.param[0].at_bound, 1);
    ck_assert_double_eq_tol(res.param[0].value, 1e5, 1e5 * 1e-3);
    ck_assert_int_eq(res.param[1].bounded, 1); /* the command's default */
    ck_assert_double_eq(res.param[1].lo, 1e1);
    ck_assert_double_eq(res.param[1].hi, 1e5);
    wc_fit_result_clear(&res);
    wc_fit_free(fit);
    const struct {
        char *bound, *msg;
    } bad[] = {
        {"cushion.k=5:1", "cushion.k: the bounds 5..1 need 0 < lo < hi"},
        {"cushion.k=0:10", "cushion.k: the bounds 0..10 need 0 < lo < hi"},
        {"cushion.k=1:x", "expected PATH=LO:HI"},
        {"cushion.k", "expected PATH=LO:HI"},
        {"pelvis.m=1:2", "'pelvis.m' is not a fitted parameter"},
        {"cushion.k=1:10", "cushion.k starts at 100000, outside its bounds 1..10"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        ck_assert_int_eq(fit_alloc(m, d, obs_series(m), cushion, 2, &bad[i].bound, 1,
                                      &opt, &fit),
                         WC_EINPUT);
        ck_assert_msg(strstr(wc_error_message(), bad[i].msg), "%s: %s", bad[i].bound,
                      wc_error_message());
    }
    char *dup[] = {"cushion.k", "cushion.k"}, *unknown[] = {"cushion.q"};
    char *both[] = {"occupant.body_mass", "pelvis.m"}, *sw[] = {"occupant.scale_tissue"};
    ck_assert_int_eq(fit_alloc(m, d, obs_series(m), both, 2, NULL, 0, &opt, &fit),
                     WC_EINPUT);
    ck_assert_int_eq(fit_alloc(m, d, obs_series(m), sw, 1, NULL, 0, &opt, &fit),
                     WC_EINPUT);
    ck_assert_int_eq(fit_alloc(m, d, obs_series(m), dup, 2, NULL, 0, &opt, &fit),
                     WC_EINPUT);
    ck_assert_int_eq(fit_alloc(m, d, obs_series(m), unknown, 1, NULL, 0, &opt, &fit),
                     WC_EINPUT);
    wc_data_free(d);
    free(csv);
    /* too few points for the parameters, and for epsilon */
    d = data_of("1,1\n2,1.1\n");
    ck_assert_int_eq(fit_alloc(m, d, obs_series(m), cushion, 2, NULL, 0, &opt, &fit),
                     WC_EINPUT);
    ck_assert_msg(strstr(wc_error_message(), "2 data points cannot fit 2 parameters"),
                  "%s", wc_error_message());
    ck_assert_int_eq(fit_alloc(m, d, obs_series(m), cushion, 1, NULL, 0, &opt, &fit),
                     WC_EINPUT);
    ck_assert_msg(strstr(wc_error_message(), "needs N > 2"), "%s", wc_error_message());
    wc_data_free(d);
}
END_TEST

/* A parameter the curve does not depend on (the ground amplitude does not
 * change Y/y0) is refused before the fit, named; two the data cannot tell
 * apart (springs in parallel) are flagged by a singular covariance. */
START_TEST(test_not_identifiable)
{
    wc_model_t *m = tu_foam;
    char *csv = tu_synthetic_csv(m, obs_series(m), 20, 0, NULL);
    wc_data_t *d = data_of(csv);
    char *paths[] = {"cushion.k", "ground.amplitude"};
    wc_fit_options_t opt;
    wc_fit_t *fit = NULL;
    wc_fit_result_t res;
    wc_fit_options_default(&opt);
    ck_assert_int_eq(fit_alloc(m, d, obs_series(m), paths, 2, NULL, 0, &opt, &fit),
                     WC_OK);
    ck_assert_int_eq(wc_fit_run(fit, &res), WC_EINPUT);
    ck_assert_msg(strstr(wc_error_message(), "ground.amplitude does not change the fitted curve"),
                  "%s", wc_error_message());
    wc_fit_free(fit);
    wc_data_free(d);
    free(csv);
    wc_model_t *p = tu_model("masses: [{name: a, m: 10}]\n"
                             "links: [{name: g1, between: [a, ground], k: 5000, c: 50},\n"
                             "        {name: g2, between: [a, ground], k: 3000, c: 0}]\n");
    csv = tu_synthetic_csv(p, 0, 20, 0, NULL);
    d = data_of(csv);
    char *par[] = {"g1.k", "g2.k"};
    ck_assert_int_eq(fit_alloc(p, d, 0, par, 2, NULL, 0, &opt, &fit), WC_OK);
    ck_assert_int_eq(wc_fit_run(fit, &res), WC_OK);
    ck_assert_int_eq(res.covar_singular, 1);
    ck_assert(!res.param[0].identifiable || !res.param[1].identifiable);
    ck_assert(isnan(res.param[0].stderr_) || isnan(res.param[1].stderr_));
    wc_fit_result_clear(&res);
    wc_fit_free(fit);
    wc_data_free(d);
    free(csv);
    wc_model_free(p);
}
END_TEST

/* Peak data: a peak the model makes with other cushion values is reached;
 * the published 1.18 at 3.16 Hz is not, by the cushion alone (the model
 * notes: the cushion moves the seat/frame peak only up to about 2.3 Hz),
 * and the screen names the pelvis-seat tissue stiffness k7 as reaching it. */
START_TEST(test_peak_data)
{
    wc_model_t *m = tu_foam;
    size_t s = obs_series(m);
    wc_fit_options_t opt;
    wc_fit_t *fit = NULL;
    wc_fit_result_t res;
    wc_fit_options_default(&opt);
    /* the peak the model has with k = 6e4, c = 700 */
    set2(m, 6e4, 700);
    wc_system_t *sys = tu_system(m);
    wc_frf_t *f = NULL;
    wc_grid_t g;
    wc_peak_t pk[12];
    ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, sys, &f), WC_OK);
    ck_assert_int_eq(wc_grid_step(&g, 0.5, 15, 0.01), WC_OK);
    ck_assert_int_eq(wc_peaks_find(f, m, &g, pk), WC_OK);
    char csv[256];
    snprintf(csv, sizeof csv, "# kind: peak\n%.17g,%.17g\n", pk[s].freq_hz, pk[s].peak);
    wc_grid_clear(&g);
    wc_frf_free(f);
    wc_system_free(sys);
    wc_data_t *d = data_of(csv);
    set2(m, 183200, 1689);
    ck_assert_int_eq(fit_alloc(m, d, s, cushion, 2, NULL, 0, &opt, &fit), WC_OK);
    ck_assert_int_eq(wc_fit_run(fit, &res), WC_OK);
    ck_assert_msg(res.peak_matched, "peak %g at %g, wanted %g at %g", res.peak_after,
                  res.peak_f_after, pk[s].peak, pk[s].freq_hz);
    ck_assert_double_eq_tol(res.param[0].value, 6e4, 6e4 * 1e-3);
    ck_assert_double_eq_tol(res.param[1].value, 700, 700 * 1e-3);
    ck_assert_double_eq_tol(res.peak_f_before, 2.198, 0.001);
    wc_fit_result_clear(&res);
    wc_fit_free(fit);
    wc_data_free(d);

    d = NULL;
    ck_assert_int_eq(wc_data_load(tu_path("data/garcia_mendez.csv"), &d), WC_OK);
    set2(m, 183200, 1689);
    ck_assert_int_eq(fit_alloc(m, d, s, cushion, 2, NULL, 0, &opt, &fit), WC_OK);
    ck_assert_int_eq(wc_fit_run(fit, &res), WC_OK);
    ck_assert_int_eq(res.peak_matched, 0);
    ck_assert_msg(res.peak_f_after > 2.0 && res.peak_f_after < 2.4, "closest at %g Hz",
                  res.peak_f_after);
    for (int j = 0; j < 2; j++)
        wc_model_set(m, cushion[j], res.param[j].start);
    wc_fit_result_clear(&res);
    wc_fit_free(fit);
    wc_fit_reach_t *reach = NULL;
    size_t n = 0, hits = 0;
    wc_fit_spec_t cs[2] = {{"cushion.k", 1, 1e3, 1e7}, {"cushion.c", 1, 1e1, 1e5}};
    ck_assert_int_eq(wc_fit_screen(m, d, s, cs, 2, &opt, 0, &reach, &n), WC_OK);
    ck_assert_uint_eq(n, 11 + 2 * 13 - 2); /* every m, k, c but the cushion's */
    for (size_t i = 0; i < n; i++)
        if (reach[i].matched) {
            hits++;
            ck_assert(fabs(reach[i].peak_f / 3.16 - 1) <= 0.005);
        }
    int k7 = 0;
    for (size_t i = 0; i < n; i++)
        k7 |= strcmp(reach[i].path, "pelvis_seat.k") == 0 && reach[i].matched;
    ck_assert_msg(k7, "pelvis_seat.k does not reach the measured peak");
    ck_assert_uint_ge(hits, 1);
    double *v;
    wc_model_param(m, "pelvis_seat.k", &v);
    ck_assert_double_eq(*v, 25500); /* the screen leaves the model as it was */
    free(reach);
    wc_data_free(d);
}
END_TEST

/* --write-model: the written YAML reads back to the same numbers. */
START_TEST(test_write_model_round_trip)
{
    wc_model_t *m = tu_model_file("params/foam.yaml"), *back = NULL;
    char path[] = "/tmp/wcfit-check-XXXXXX";
    int fd = mkstemp(path);
    ck_assert_int_ge(fd, 0);
    FILE *fp = fdopen(fd, "w");
    ck_assert_int_eq(wc_model_set(m, "cushion.k", 123456.78901234567), WC_OK);
    ck_assert_int_eq(wc_model_set(m, "cushion.c", 0.1 + 0.2), WC_OK);
    ck_assert_int_eq(wc_model_write(m, fp, "round trip\nsecond line"), WC_OK);
    fclose(fp);
    ck_assert_int_eq(wc_model_load(path, &back), WC_OK);
    unlink(path);
    ck_assert_uint_eq(back->n_mass, m->n_mass);
    ck_assert_uint_eq(back->n_link, m->n_link);
    ck_assert_uint_eq(back->n_obs, m->n_obs);
    ck_assert_double_eq(back->y0, m->y0);
    for (size_t i = 0; i < m->n_mass; i++) {
        ck_assert_str_eq(back->mass[i].name, m->mass[i].name);
        ck_assert_double_eq(back->mass[i].m, m->mass[i].m);
    }
    for (size_t j = 0; j < m->n_link; j++) {
        ck_assert_str_eq(back->link[j].name, m->link[j].name);
        ck_assert_uint_eq(back->link[j].a, m->link[j].a);
        ck_assert_uint_eq(back->link[j].b, m->link[j].b);
        ck_assert_double_eq(back->link[j].k, m->link[j].k);
        ck_assert_double_eq(back->link[j].c, m->link[j].c);
    }
    ck_assert_uint_eq(back->obs[0].num, m->obs[0].num);
    ck_assert_uint_eq(back->obs[0].den, m->obs[0].den);
    wc_model_t *copy = NULL;
    ck_assert_int_eq(wc_model_copy(m, &copy), WC_OK);
    ck_assert_double_eq(copy->link[8].k, m->link[8].k);
    ck_assert_str_eq(copy->mass[3].pos.file, m->mass[3].pos.file);
    ck_assert_int_eq(back->mass[0].group, 0); /* groups survive the write */
    ck_assert_str_eq(back->groups[0].name, "occupant");
    ck_assert_int_eq(back->link[7].group, 0);
    ck_assert_double_eq_tol(back->groups[0].body_mass, m->groups[0].body_mass, 1e-12);
    ck_assert_ptr_ne(copy->mass[3].pos.file, m->mass[3].pos.file);
    wc_model_free(copy);
    wc_model_free(back);
    wc_model_free(m);
}
END_TEST

/* Two occupants on one cushion: curves made with cushion k = 6e4, c = 900
 * under the model's occupant and under a 60 kg one; the joint fit finds k
 * and c from both at once, its chi2 is the sum of the sets', and a peak
 * data set is refused. */
START_TEST(test_joint)
{
    wc_model_t *a = tu_foam, *b = NULL;
    ck_assert_int_eq(wc_model_copy(a, &b), WC_OK);
    ck_assert_int_eq(wc_model_set(b, "occupant.body_mass", 60), WC_OK);
    wc_model_t *m[2] = {a, b};
    wc_data_t *d[2];
    for (int k = 0; k < 2; k++) {
        set2(m[k], 6e4, 900);
        char *csv = tu_synthetic_csv(m[k], obs_series(m[k]), 20 + 5 * k, 0, NULL);
        d[k] = data_of(csv);
        free(csv);
        set2(m[k], 1.5e5, 2000); /* start elsewhere (the first's values count) */
    }
    const wc_fit_spec_t spec[2] = {{"cushion.k", 1, 1e3, 1e7}, {"cushion.c", 1, 1e1, 1e5}};
    wc_fit_set_t sets[2] = {{a, d[0], obs_series(a)}, {b, d[1], obs_series(b)}};
    wc_fit_options_t opt;
    wc_fit_t *fit = NULL;
    wc_fit_result_t res;
    wc_fit_options_default(&opt);
    ck_assert_int_eq(wc_fit_alloc_joint(sets, 2, spec, 2, &opt, &fit), WC_OK);
    ck_assert_uint_eq(wc_fit_nresiduals(fit), 45);
    ck_assert_int_eq(wc_fit_run(fit, &res), WC_OK);
    ck_assert_int_eq(res.converged, 1);
    ck_assert_double_eq_tol(res.param[0].value, 6e4, 6e4 * 1e-6);
    ck_assert_double_eq_tol(res.param[1].value, 900, 900 * 1e-6);
    ck_assert_uint_eq(res.nsets, 2);
    ck_assert_uint_eq(res.n, 45);
    ck_assert_double_eq_tol(res.gof_after.chi2, res.set_after[0].chi2 + res.set_after[1].chi2,
                            1e-12 * res.gof_before.chi2);
    ck_assert(res.set_before[1].chi2 > 0 && res.set_after[0].r2 > 0.999999);
    /* both models are left at the fitted values */
    double *v;
    wc_model_param(b, "cushion.c", &v);
    ck_assert_double_eq(*v, res.param[1].value);
    wc_fit_result_clear(&res);
    wc_fit_free(fit);
    const char peak[] = "# kind: peak\nfreq_hz,transmissibility\n3.16,1.18\n";
    wc_data_t *pk = data_of(peak);
    sets[1].data = pk;
    ck_assert_int_eq(wc_fit_alloc_joint(sets, 2, spec, 2, &opt, &fit), WC_EINPUT);
    ck_assert_msg(strstr(wc_error_message(), "a joint fit takes curve data"), "%s",
                  wc_error_message());
    wc_data_free(pk);
    wc_data_free(d[0]);
    wc_data_free(d[1]);
    wc_model_free(b);
}
END_TEST


/* Viscoelastic links: the analytic Jacobian of the zener cushion's k, k1,
 * c1, of the maxwell link's k1, c1 (paths to the branch's internal spring
 * and damper) and of the fractional cushion's k, c, alpha (d/dc (i w)^alpha,
 * d/dalpha c (i w)^alpha ln(i w)) against central differences; and fits of
 * three parameters to exact synthetic data recover them to 1e-6. */
START_TEST(test_viscoelastic)
{
    static const struct {
        const char *file;
        char *paths[4];
        size_t np;
        double truth[4];
    } cases[] = {
        {"params/foam_zener.yaml", {"cushion.k", "cushion.k1", "cushion.c1", "pelvis.m"}, 3,
         {150000, 60000, 3000, 0}},
        {"params/foam_maxwell.yaml", {"cushion_relax.k1", "cushion_relax.c1", "cushion.c", "frame.m"},
         3, {40000, 4000, 1689, 0}},
        {"params/foam_fractional.yaml", {"cushion.k", "cushion.c", "cushion.alpha", "pelvis.m"}, 3,
         {183200, 4829, 0.6, 0}},
    };
    for (size_t t = 0; t < 3; t++) {
        wc_model_t *m = tu_model_file(cases[t].file);
        size_t series = obs_series(m);
        char *csv = tu_synthetic_csv(m, series, 25, 0, NULL);
        wc_data_t *d = data_of(csv);
        wc_fit_options_t opt;
        wc_fit_t *fit = NULL;
        wc_fit_options_default(&opt);
        /* the Jacobian over all four paths */
        ck_assert_int_eq(fit_alloc(m, d, series, (char *const *) cases[t].paths, 4, NULL, 0, &opt, &fit),
                         WC_OK);
        double p[4];
        for (size_t j = 0; j < 4; j++) {
            double *v;
            ck_assert_int_eq(wc_model_param(m, cases[t].paths[j], &v), WC_OK);
            p[j] = *v * (1.3 + 0.1 * (double) j);
        }
        jacobian_check(fit, (char *const *) cases[t].paths, 4, p, 1e-6, 1e-6, cases[t].file);
        wc_fit_free(fit);
        /* recovery from 1.5x the truth (the model afresh: the evaluations
           left their values in it) */
        wc_model_free(m);
        m = tu_model_file(cases[t].file);
        for (size_t j = 0; j < cases[t].np; j++)
            ck_assert_int_eq(wc_model_set(m, cases[t].paths[j], 1.5 * cases[t].truth[j]), WC_OK);
        wc_fit_result_t res;
        ck_assert_int_eq(fit_alloc(m, d, series, (char *const *) cases[t].paths, cases[t].np, NULL, 0,
                                   &opt, &fit),
                         WC_OK);
        ck_assert_int_eq(wc_fit_run(fit, &res), WC_OK);
        for (size_t j = 0; j < cases[t].np; j++)
            ck_assert_msg(fabs(res.param[j].value - cases[t].truth[j]) < 1e-6 * cases[t].truth[j],
                          "%s %s: %.12g, truth %g", cases[t].file, cases[t].paths[j],
                          res.param[j].value, cases[t].truth[j]);
        wc_fit_result_clear(&res);
        wc_fit_free(fit);
        wc_data_free(d);
        free(csv);
        wc_model_free(m);
    }
}
END_TEST

Suite *fit_suite(void)
{
    Suite *s = suite_create("fit");
    TCase *tc0 = tcase_create("core");
    tcase_set_timeout(tc0, 60);
    tcase_add_checked_fixture(tc0, tu_foam_setup, tu_foam_teardown);
    tcase_add_test(tc0, test_jacobian_vs_finite_differences);
    tcase_add_test(tc0, test_phase_jacobian);
    tcase_add_loop_test(tc0, test_synthetic_recovery, 0, sizeof truth / sizeof truth[0]);
    tcase_add_test(tc0, test_zero_noise);
    tcase_add_test(tc0, test_bounds);
    tcase_add_test(tc0, test_peak_data);
    tcase_add_test(tc0, test_write_model_round_trip);
    tcase_add_test(tc0, test_joint);
    tcase_add_test(tc0, test_viscoelastic);
    suite_add_tcase(s, tc0);
    TCase *tc1 = tcase_create("errors");
    tcase_set_timeout(tc1, 60);
    tcase_add_checked_fixture(tc1, tu_foam_setup, tu_foam_teardown);
    tcase_add_test(tc1, test_not_identifiable);
    suite_add_tcase(s, tc1);
    return s;
}
