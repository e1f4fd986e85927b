/* check_ci.c: confidence intervals: the profile interval of a linear model
 * is its covariance interval; the 2-sigma profile interval of a fitted
 * cushion covers the truth about 95 % of the time; the bootstrap is
 * reproducible from its seed and the same on any number of threads. */
#include <check.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ci.h"
#include "data.h"
#include "error.h"
#include "fit.h"
#include "suites.h"
#include "testutil.h"

/* y = a x + b with noise: the profile chi2 of a, minimised over b in
 * closed form. */
typedef struct {
    size_t n;
    double x[40], y[40];
} line_t;

static double line_chi2_at(const line_t *L, double a)
{
    double b = 0, s = 0;
    for (size_t i = 0; i < L->n; i++)
        b += (L->y[i] - a * L->x[i]) / (double) L->n;
    for (size_t i = 0; i < L->n; i++) {
        double r = L->y[i] - a * L->x[i] - b;
        s += r * r;
    }
    return s;
}

static int line_chi2(void *ctx, double a, double *chi2)
{
    *chi2 = line_chi2_at(ctx, a);
    return WC_OK;
}

START_TEST(test_linear_profile_is_covariance)
{
    line_t L = {40, {0}, {0}};
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 11);
    double mx = 0, my = 0, sxx = 0, sxy = 0;
    for (size_t i = 0; i < L.n; i++) {
        L.x[i] = 0.25 * (double) i;
        L.y[i] = 1.7 * L.x[i] - 0.4 + gsl_ran_gaussian(rng, 0.3);
        mx += L.x[i] / (double) L.n;
        my += L.y[i] / (double) L.n;
    }
    for (size_t i = 0; i < L.n; i++) {
        sxx += (L.x[i] - mx) * (L.x[i] - mx);
        sxy += (L.x[i] - mx) * (L.y[i] - my);
    }
    double a = sxy / sxx, chi2 = line_chi2_at(&L, a), nu = (double) L.n - 2;
    double se = sqrt(chi2 / nu / sxx);
    wc_ci_t ci;
    ck_assert_int_eq(wc_ci_profile(line_chi2, &L, a, chi2, L.n, 2, 0, se, a - 100, a + 100, &ci),
                     WC_OK);
    for (int l = 0; l < WC_CI_NLEVELS; l++) {
        double t = gsl_cdf_tdist_Pinv(0.5 * (1 + wc_ci_probability(l + 1.0)), nu);
        ck_assert_msg(fabs(ci.lo[l] - (a - t * se)) <= 1e-9 * t * se &&
                          fabs(ci.hi[l] - (a + t * se)) <= 1e-9 * t * se,
                      "level %d: profile %.15g..%.15g, covariance %.15g..%.15g", l + 1,
                      ci.lo[l], ci.hi[l], a - t * se, a + t * se);
        ck_assert_int_eq(ci.at_lo[l] + ci.at_hi[l], 0);
    }
    /* a limit inside the interval is reported as reached */
    ck_assert_int_eq(wc_ci_profile(line_chi2, &L, a, chi2, L.n, 2, 0, se, a - 0.5 * se, a + 100,
                                   &ci),
                     WC_OK);
    ck_assert_double_eq(ci.lo[0], a - 0.5 * se);
    ck_assert_int_eq(ci.at_lo[0] && ci.at_lo[2], 1);
    ck_assert_int_eq(ci.at_hi[0], 0);
    gsl_rng_free(rng);
}
END_TEST

/* Fits cushion k and c (truth 6e4 N/m, 900 N s/m) to 30 points with noise
 * sd from rng; res gets the fit, *d the data (free both). */
static void noisy_fit(wc_model_t *m, gsl_rng *rng, double sd, const wc_fit_spec_t *spec,
                      wc_fit_result_t *res, wc_data_t **d)
{
    size_t obs = m->n_mass;
    ck_assert_int_eq(wc_model_set(m, "cushion.k", 6e4), WC_OK);
    ck_assert_int_eq(wc_model_set(m, "cushion.c", 900), WC_OK);
    char *csv = tu_synthetic_csv(m, obs, 30, sd, rng);
    ck_assert_int_eq(wc_data_parse("noisy.csv", csv, strlen(csv), d), WC_OK);
    free(csv);
    ck_assert_int_eq(wc_model_set(m, "cushion.k", 8e4), WC_OK);
    ck_assert_int_eq(wc_model_set(m, "cushion.c", 700), WC_OK);
    wc_fit_options_t opt;
    wc_fit_t *fit = NULL;
    wc_fit_options_default(&opt);
    ck_assert_int_eq(wc_fit_alloc(m, *d, obs, spec, 2, &opt, &fit), WC_OK);
    ck_assert_int_eq(wc_fit_run(fit, res), WC_OK);
    ck_assert_int_eq(res->converged, 1);
    wc_fit_free(fit);
}

START_TEST(test_profile_coverage)
{
    const wc_fit_spec_t spec[2] = {{"cushion.k", 1, 1e3, 1e7}, {"cushion.c", 1, 1e1, 1e5}};
    const double truth[2] = {6e4, 900};
    wc_model_t *m = tu_foam;
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 2026);
    const size_t runs = 200;
    size_t cover[2] = {0, 0}, cover_cov[2] = {0, 0};
    wc_fit_options_t opt;
    wc_fit_options_default(&opt);
    for (size_t r = 0; r < runs; r++) {
        wc_fit_result_t res;
        wc_data_t *d = NULL;
        wc_ci_t ci[2], cc[2];
        noisy_fit(m, rng, 0.02, spec, &res, &d);
        ck_assert_int_eq(wc_fit_ci(m, d, m->n_mass, spec, 2, &opt, &res, WC_CI_PROFILE, 0, 0, 1,
                                   ci, NULL),
                         WC_OK);
        ck_assert_int_eq(wc_fit_ci(m, d, m->n_mass, spec, 2, &opt, &res, WC_CI_COVARIANCE, 0,
                                   0, 1, cc, NULL),
                         WC_OK);
        for (int j = 0; j < 2; j++) {
            /* nested levels around the value, asymmetric as the model is */
            ck_assert(ci[j].lo[2] < ci[j].lo[1] && ci[j].lo[1] < ci[j].lo[0] &&
                      ci[j].lo[0] < res.param[j].value && res.param[j].value < ci[j].hi[0] &&
                      ci[j].hi[0] < ci[j].hi[1] && ci[j].hi[1] < ci[j].hi[2]);
            cover[j] += ci[j].lo[1] <= truth[j] && truth[j] <= ci[j].hi[1];
            cover_cov[j] += cc[j].lo[1] <= truth[j] && truth[j] <= cc[j].hi[1];
        }
        /* the model is left at the fitted values */
        double *v;
        wc_model_param(m, "cushion.k", &v);
        ck_assert_double_eq(*v, res.param[0].value);
        wc_fit_result_clear(&res);
        wc_data_free(d);
    }
    fprintf(stderr, "ci: 95.45 %% profile intervals cover the truth in %zu and %zu of %zu "
            "fits (k, c); covariance intervals in %zu and %zu\n",
            cover[0], cover[1], runs, cover_cov[0], cover_cov[1]);
    for (int j = 0; j < 2; j++)
        ck_assert_msg(cover[j] >= 0.90 * runs && cover[j] <= 0.99 * runs,
                      "parameter %d: the 95 %% profile interval covered the truth %zu of %zu "
                      "times", j, cover[j], runs);
    gsl_rng_free(rng);
}
END_TEST

START_TEST(test_bootstrap_reproducible)
{
    const wc_fit_spec_t spec[2] = {{"cushion.k", 1, 1e3, 1e7}, {"cushion.c", 1, 1e1, 1e5}};
    wc_model_t *m = tu_foam;
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 7);
    wc_fit_result_t res;
    wc_data_t *d = NULL;
    noisy_fit(m, rng, 0.02, spec, &res, &d);
    wc_fit_options_t opt;
    wc_fit_options_default(&opt);
    enum { B = 40 };
    double s1[B * 2], s3[B * 2], s9[B * 2];
    wc_ci_t c1[2], c3[2], c9[2];
    ck_assert_int_eq(wc_fit_ci(m, d, m->n_mass, spec, 2, &opt, &res, WC_CI_BOOTSTRAP, B, 5, 1, c1,
                               s1),
                     WC_OK);
    ck_assert_int_eq(wc_fit_ci(m, d, m->n_mass, spec, 2, &opt, &res, WC_CI_BOOTSTRAP, B, 5, 3, c3,
                               s3),
                     WC_OK);
    ck_assert_int_eq(wc_fit_ci(m, d, m->n_mass, spec, 2, &opt, &res, WC_CI_BOOTSTRAP, B, 9, 2, c9,
                               s9),
                     WC_OK);
    ck_assert_int_eq(memcmp(s1, s3, sizeof s1), 0);
    ck_assert_int_eq(memcmp(c1, c3, sizeof c1), 0);
    ck_assert_int_ne(memcmp(s1, s9, sizeof s1), 0);
    for (int j = 0; j < 2; j++) /* the replicates scatter about the fitted value */
        ck_assert(c1[j].lo[0] < res.param[j].value && res.param[j].value < c1[j].hi[0]);
    wc_fit_result_clear(&res);
    wc_data_free(d);
    gsl_rng_free(rng);
}
END_TEST

/* The map at the fitted pair is the fit's chi2 (directly for two
 * parameters, after re-fitting the third for three), and grows away from
 * it; its probability is 0 there and its sigma 1 on the 1-sigma F contour. */
START_TEST(test_chi2_map)
{
    const wc_fit_spec_t spec[3] = {{"cushion.k", 1, 1e3, 1e7}, {"cushion.c", 1, 1e1, 1e5},
                                   {"pelvis_seat.k", 0, 0, 0}};
    wc_model_t *m = tu_foam;
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 12);
    wc_fit_result_t res;
    wc_data_t *d = NULL;
    noisy_fit(m, rng, 0.02, spec, &res, &d);
    wc_fit_options_t opt;
    wc_fit_options_default(&opt);
    double k = res.param[0].value, c = res.param[1].value;
    double xa[3] = {0.98 * k, k, 1.02 * k}, xb[3] = {0.95 * c, c, 1.05 * c}, chi2[9];
    ck_assert_int_eq(wc_fit_chi2_map(m, d, m->n_mass, spec, 2, &opt, &res, 0, 1, xa, 3, xb, 3,
                                     chi2),
                     WC_OK);
    ck_assert_double_eq_tol(chi2[4], res.gof_after.chi2, 1e-12 * res.gof_after.chi2);
    for (int i = 0; i < 9; i++)
        ck_assert(i == 4 || chi2[i] > chi2[4]);
    ck_assert_double_eq(wc_ci_map_probability(chi2[4], chi2[4], d->n, 2, 0), 0);
    double nu = (double) d->n - 2, x1 = gsl_cdf_fdist_Pinv(wc_ci_probability(1), 2, nu);
    double on1 = chi2[4] * (1 + 2 * x1 / nu);
    ck_assert_double_eq_tol(wc_ci_map_sigma(wc_ci_map_probability(on1, chi2[4], d->n, 2, 0)), 1,
                            1e-9);
    double *v;
    wc_model_param(m, "cushion.k", &v);
    ck_assert_double_eq(*v, k);
    wc_fit_result_clear(&res);
    /* three parameters: pelvis_seat.k re-fitted at each point */
    wc_fit_t *fit = NULL;
    ck_assert_int_eq(wc_fit_alloc(m, d, m->n_mass, spec, 3, &opt, &fit), WC_OK);
    ck_assert_int_eq(wc_fit_run(fit, &res), WC_OK);
    wc_fit_free(fit);
    xa[1] = res.param[0].value;
    xb[1] = res.param[1].value;
    ck_assert_int_eq(wc_fit_chi2_map(m, d, m->n_mass, spec, 3, &opt, &res, 0, 1, xa + 1, 1,
                                     xb + 1, 1, chi2),
                     WC_OK);
    ck_assert_double_eq_tol(chi2[0], res.gof_after.chi2, 1e-8 * res.gof_after.chi2);
    ck_assert_int_eq(wc_fit_chi2_map(m, d, m->n_mass, spec, 3, &opt, &res, 1, 1, xa, 1, xb, 1,
                                     chi2),
                     WC_EINPUT);
    wc_fit_result_clear(&res);
    wc_data_free(d);
    gsl_rng_free(rng);
}
END_TEST

START_TEST(test_errors)
{
    const wc_fit_spec_t spec[2] = {{"cushion.k", 1, 1e3, 1e7}, {"cushion.c", 1, 1e1, 1e5}};
    wc_model_t *m = tu_foam;
    wc_data_t *d = NULL;
    wc_fit_options_t opt;
    wc_fit_t *fit = NULL;
    wc_fit_result_t res;
    wc_ci_t ci[2];
    wc_fit_options_default(&opt);
    const char peak[] = "# kind: peak\nfreq_hz,transmissibility\n3.16,1.18\n";
    ck_assert_int_eq(wc_data_parse("peak.csv", peak, strlen(peak), &d), WC_OK);
    ck_assert_int_eq(wc_fit_alloc(m, d, m->n_mass, spec, 2, &opt, &fit), WC_OK);
    ck_assert_int_eq(wc_fit_run(fit, &res), WC_OK);
    for (int k = 0; k < 3; k++) {
        ck_assert_int_eq(wc_fit_ci(m, d, m->n_mass, spec, 2, &opt, &res, (wc_ci_kind_t) k, 100,
                                   1, 1, ci, NULL),
                         WC_EINPUT);
        ck_assert_msg(strstr(wc_error_message(), "intervals need curve data"), "%s",
                      wc_error_message());
    }
    wc_fit_result_clear(&res);
    wc_fit_free(fit);
    wc_data_free(d);
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 3);
    noisy_fit(m, rng, 0.02, spec, &res, &d);
    ck_assert_int_eq(wc_fit_ci(m, d, m->n_mass, spec, 2, &opt, &res, WC_CI_BOOTSTRAP, 9, 1, 1,
                               ci, NULL),
                     WC_EINPUT);
    ck_assert_str_eq(wc_error_message(), "a bootstrap needs at least 10 replicates, got 9");
    ck_assert_ptr_null(wc_ci_method_lookup("jackknife"));
    ck_assert_int_eq(wc_ci_method_lookup("profile")->kind, WC_CI_PROFILE);
    wc_fit_result_clear(&res);
    wc_data_free(d);
    gsl_rng_free(rng);
}
END_TEST

Suite *ci_suite(void)
{
    Suite *s = suite_create("ci");
    TCase *core = tcase_create("core");
    tcase_set_timeout(core, 300);
    tcase_add_checked_fixture(core, tu_foam_setup, tu_foam_teardown);
    tcase_add_test(core, test_linear_profile_is_covariance);
    tcase_add_test(core, test_profile_coverage);
    tcase_add_test(core, test_bootstrap_reproducible);
    tcase_add_test(core, test_chi2_map);
    suite_add_tcase(s, core);
    TCase *errors = tcase_create("errors");
    tcase_add_checked_fixture(errors, tu_foam_setup, tu_foam_teardown);
    tcase_add_test(errors, test_errors);
    suite_add_tcase(s, errors);
    return s;
}
