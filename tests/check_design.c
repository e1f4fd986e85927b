/* check_design.c: the design search against closed-form optima: a tuned
 * mass damper on a one-mass structure under base excitation against Den
 * Hartog's optimum (to the accuracy of that approximation) and against the
 * exact H-infinity optimum of Nishihara and Asami (J. Vib. Acoust. 124,
 * 2002); the 11-DOF model against a dense grid refined locally; static
 * deflection against m g / k; constraints and infeasibility. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "design.h"
#include "error.h"
#include "grid.h"
#include "ride.h"
#include "suites.h"
#include "testutil.h"

/* primary m = 100 kg on k = 4e4 N/m (undamped: w_p = 20 rad/s), absorber
 * md = mu m; the ground moves the primary through k alone, so |X / y0| is
 * the force-excited magnification factor of the fixed-points literature */
#define MU 0.05
static const double mp = 100, kp = 4e4;

static wc_model_t *tmd_model(void)
{
    return tu_model("masses: [{name: primary, m: 100}, {name: absorber, m: 5}]\n"
                    "links:\n"
                    "  - {name: support, between: [primary, ground], k: 40000}\n"
                    "  - {name: tmd, between: [absorber, primary], k: 1800, c: 25}\n"
                    "observables: {motion: {num: primary}}\n");
}

static void axis(wc_model_t *m, const char *path, double lo, double hi, wc_sweep_axis_t *a)
{
    ck_assert_int_eq(wc_sweep_axis_init(m, path, lo, hi, 1, 1, a), WC_OK);
}

/* The default options, peaks over fmin..fmax on grid g (step df). */
static void options(wc_design_options_t *opt, wc_grid_t *g, double fmin, double fmax, double df)
{
    ck_assert_int_eq(wc_grid_step(g, fmin, fmax, df), WC_OK);
    wc_design_options_default(opt);
    opt->grid = g;
}

START_TEST(test_tmd_hinf)
{
    const double mu = MU, md = mu * mp, wp = sqrt(kp / mp);
    /* Nishihara & Asami's exact H-infinity optimum (undamped primary) */
    double g_na = 2 / (1 + mu) *
                  sqrt(2 * (16 + 23 * mu + 9 * mu * mu + 2 * (2 + mu) * sqrt(4 + 3 * mu)) /
                       (3 * (64 + 80 * mu + 27 * mu * mu)));
    double z_na = 0.25 * sqrt((8 + 9 * mu - 4 * sqrt(4 + 3 * mu)) / (1 + mu));
    /* Den Hartog's fixed-points approximation */
    double g_dh = 1 / (1 + mu), z_dh = sqrt(3 * mu / (8 * pow(1 + mu, 3)));
    double k_na = md * pow(g_na * wp, 2), c_na = 2 * z_na * md * g_na * wp;
    double k_dh = md * pow(g_dh * wp, 2);
    wc_model_t *m = tmd_model();
    wc_sweep_axis_t par[2];
    axis(m, "tmd.k", 0.5 * k_dh, 2 * k_dh, &par[0]);
    axis(m, "tmd.c", 0.2 * c_na, 5 * c_na, &par[1]);
    wc_design_term_t term;
    ck_assert_int_eq(wc_quantity_parse(m, "motion_peak", &term.q), WC_OK);
    term.weight = 1;
    wc_grid_t g;
    wc_design_options_t opt;
    options(&opt, &g, 1.5, 5, 0.01);
    opt.starts = 4;
    wc_design_t *d = NULL;
    ck_assert_int_eq(wc_design_alloc(m, par, 2, &term, 1, NULL, 0, &opt, &d), WC_OK);
    wc_design_result_t r;
    ck_assert_int_eq(wc_design_run(d, &r), WC_OK);
    ck_assert(r.feasible);
    /* the objective at the closed-form optimum, by the same peak search */
    double at_na, p_na[2] = {k_na, c_na};
    ck_assert_int_eq(wc_design_eval(d, p_na, &at_na, NULL), WC_OK);
    double g_got = sqrt(r.p[0] / md) / wp, z_got = r.p[1] / (2 * md * g_got * wp);
    fprintf(stderr, "design: TMD mu %g: gamma %.10g (exact %.10g, Den Hartog %.10g), zeta %.10g "
            "(exact %.10g, Den Hartog %.10g), H %.12g (at the exact optimum %.12g), %zu evals\n",
            mu, g_got, g_na, g_dh, z_got, z_na, z_dh, r.objective, at_na, r.evals);
    /* the minimax is attained to 1e-9, and it is no lower than at the
       exact optimum (which it could be only by a search or peak error) */
    ck_assert_msg(r.objective <= at_na * (1 + 1e-9), "%.15g above %.15g", r.objective, at_na);
    ck_assert_msg(r.objective >= at_na * (1 - 1e-9), "%.15g below %.15g", r.objective, at_na);
    ck_assert_msg(fabs(g_got - g_na) < 1e-5 * g_na, "gamma %.10g, exact %.10g", g_got, g_na);
    ck_assert_msg(fabs(z_got - z_na) < 1e-4 * z_na, "zeta %.10g, exact %.10g", z_got, z_na);
    /* Den Hartog: the tuning to 1e-4 (his 1/(1+mu) is within 1e-5 of the
       exact one here), the damping within his approximation's 6 % */
    ck_assert(fabs(g_got - g_dh) < 1e-4 * g_dh);
    ck_assert(fabs(z_got - z_dh) < 0.06 * z_dh);
    wc_design_result_clear(&r);
    wc_design_free(d);
    wc_grid_clear(&g);
    for (int j = 0; j < 2; j++)
        free(par[j].path);
    wc_model_free(m);
}
END_TEST

/* Static deflection: one mass on a spring deflects m g / k; a chain of two
 * on the ground: the lower spring carries both weights. */
START_TEST(test_deflection)
{
    wc_model_t *m = tu_model("masses: [{name: a, m: 80}, {name: b, m: 20}]\n"
                             "links: [{name: low, between: [b, ground], k: 50000, c: 10},\n"
                             "        {name: up, between: [a, b], model: zener, k: 20000, "
                             "k1: 9000, c1: 300}]\n");
    wc_sweep_axis_t par;
    axis(m, "up.k", 1e4, 1e5, &par);
    wc_design_term_t t;
    wc_design_constraint_t c[2];
    ck_assert_int_eq(wc_quantity_parse(m, "up_deflection_mm", &t.q), WC_OK);
    t.weight = 1;
    ck_assert_int_eq(wc_design_parse_constraint(m, "low_deflection_mm <= 100", &c[0]), WC_OK);
    ck_assert_int_eq(wc_design_parse_constraint(m, "f1_hz>=0.5", &c[1]), WC_OK);
    wc_grid_t g;
    wc_design_options_t opt;
    options(&opt, &g, 0.5, 15, 0.05);
    wc_design_t *d = NULL;
    ck_assert_int_eq(wc_design_alloc(m, &par, 1, &t, 1, c, 2, &opt, &d), WC_OK);
    double p = 20000, obj, cv[2];
    ck_assert_int_eq(wc_design_eval(d, &p, &obj, cv), WC_OK);
    /* the branch carries nothing at rest: k alone holds a */
    ck_assert_double_eq_tol(obj, 1e3 * 80 * WC_DESIGN_GRAVITY / 20000, 1e-12);
    ck_assert_double_eq_tol(cv[0], 1e3 * 100 * WC_DESIGN_GRAVITY / 50000, 1e-12);
    /* least deflection of "up": its stiffest, at the bound */
    wc_design_result_t r;
    ck_assert_int_eq(wc_design_run(d, &r), WC_OK);
    ck_assert(r.feasible);
    ck_assert_double_eq_tol(r.p[0], 1e5, 1e-6 * 1e5);
    ck_assert_int_eq(r.active[0], 0);
    wc_design_result_clear(&r);
    /* infeasible: the lower spring cannot deflect less than 19.6 mm */
    wc_design_set_bound(d, 0, 10);
    ck_assert_int_eq(wc_design_run(d, &r), WC_OK);
    ck_assert_int_eq(r.feasible, 0);
    ck_assert(r.violation > 0.9 && r.violation < 1); /* (19.6 - 10) / 10 */
    wc_design_result_clear(&r);
    wc_design_free(d);
    wc_grid_clear(&g);
    free(par.path);
    wc_model_free(m);
}
END_TEST

/* The 11-DOF model: the cushion's k and c minimising the seat's weighted
 * r.m.s. acceleration on a class C road with the cushion's static
 * deflection at most 8 mm (active: the softest cushion isolates best).
 * Against a dense grid over (k, c), the best feasible point refined by
 * golden sections along the constraint (k at its least) in ln c. */
START_TEST(test_cushion_vs_grid)
{
    wc_model_t *m = tu_foam;
    wc_sweep_axis_t par[2];
    axis(m, "cushion.k", 5e4, 5e5, &par[0]);
    axis(m, "cushion.c", 100, 5000, &par[1]);
    wc_design_term_t t;
    wc_design_constraint_t c;
    size_t nt = 0;
    ck_assert_int_eq(wc_design_parse_objective(m, "seat_wrms_ms2", &t, &nt), WC_OK);
    ck_assert_int_eq(wc_design_parse_constraint(m, "cushion_deflection_mm<=8", &c), WC_OK);
    wc_grid_t g;
    wc_design_options_t opt;
    options(&opt, &g, 0.5, 15, 0.05);
    wc_spectrum_t spec;
    double gd;
    ck_assert_int_eq(wc_road_class('C', &gd), 0);
    ck_assert_int_eq(wc_spectrum_road(&spec, gd, 1.0, 0.5, 80, 1000), WC_OK);
    opt.spec = &spec;
    opt.weighting = wc_weighting_lookup("Wk");
    opt.seat = wc_model_find_mass(m, "seat");
    opt.frame = wc_model_find_mass(m, "frame");
    opt.starts = 3;
    wc_design_t *d = NULL;
    ck_assert_int_eq(wc_design_alloc(m, par, 2, &t, 1, &c, 1, &opt, &d), WC_OK);
    wc_design_result_t r;
    ck_assert_int_eq(wc_design_run(d, &r), WC_OK);
    ck_assert(r.feasible);
    ck_assert_int_eq(r.active[0], 1);
    /* brute force: 60 x 60 log grid */
    double best = INFINITY, bk = 0, bc = 0, p[2], f, cv;
    for (int i = 0; i < 60; i++)
        for (int j = 0; j < 60; j++) {
            p[0] = 5e4 * pow(10, i / 59.0);
            p[1] = 100 * pow(50, j / 59.0);
            ck_assert_int_eq(wc_design_eval(d, p, &f, &cv), WC_OK);
            if (cv <= 8 && f < best)
                best = f, bk = p[0], bc = p[1];
        }
    /* refined: k where the deflection is 8 mm (deflection ~ 1/k: one
       secant step from the grid's), then golden sections in ln c */
    p[1] = bc;
    ck_assert_int_eq(wc_design_eval(d, (double[]){bk, bc}, &f, &cv), WC_OK);
    double kk = bk * cv / 8;
    for (int it = 0; it < 3; it++) {
        ck_assert_int_eq(wc_design_eval(d, (double[]){kk, bc}, &f, &cv), WC_OK);
        kk *= cv / 8;
    }
    double a = log(bc) - 0.2, b = log(bc) + 0.2, gr = (sqrt(5) - 1) / 2;
    for (int it = 0; it < 80; it++) {
        double x1 = b - gr * (b - a), x2 = a + gr * (b - a), f1, f2;
        ck_assert_int_eq(wc_design_eval(d, (double[]){kk, exp(x1)}, &f1, &cv), WC_OK);
        ck_assert_int_eq(wc_design_eval(d, (double[]){kk, exp(x2)}, &f2, &cv), WC_OK);
        if (f1 < f2)
            b = x2;
        else
            a = x1;
    }
    double fref;
    ck_assert_int_eq(wc_design_eval(d, (double[]){kk, exp((a + b) / 2)}, &fref, &cv), WC_OK);
    fprintf(stderr, "design: cushion k %.8g c %.8g, seat wrms %.12g; grid %.10g, refined "
            "%.12g (k %.8g c %.8g); %zu evals\n",
            r.p[0], r.p[1], r.objective, best, fref, kk, exp((a + b) / 2), r.evals);
    ck_assert_msg(fabs(r.objective - fref) <= 1e-6 * fref, "design %.12g, refined grid %.12g",
                  r.objective, fref);
    ck_assert(r.objective <= best * (1 + 1e-9));
    /* the SQP with closed-form derivatives: at least as low as the refined
       grid (to rounding), k where the constraint holds, every start at one
       optimum, in a few evaluations a start */
    ck_assert_str_eq(wc_design_method(d)->name, "sqp");
    ck_assert(wc_design_closed_form(d));
    ck_assert_msg(r.objective <= fref * (1 + 1e-13), "design %.15g, refined %.15g", r.objective,
                  fref);
    ck_assert_msg(fabs(r.p[0] / kk - 1) < 1e-9, "k %.12g, constraint's %.12g", r.p[0], kk);
    ck_assert_uint_eq(r.optima, 1);
    ck_assert_uint_le(r.evals, 20 * r.starts_run);
    double sqp_obj = r.objective;
    wc_design_result_clear(&r);
    wc_design_free(d);
    /* Nelder-Mead on the same problem: no lower */
    opt.method = wc_design_method_lookup("simplex");
    opt.adaptive = 0;
    ck_assert_ptr_nonnull(opt.method);
    ck_assert_int_eq(wc_design_alloc(m, par, 2, &t, 1, &c, 1, &opt, &d), WC_OK);
    ck_assert_int_eq(wc_design_run(d, &r), WC_OK);
    ck_assert_uint_eq(r.starts_run, 3);
    fprintf(stderr, "design: simplex %.15g in %zu evals, sqp %.15g\n", r.objective, r.evals,
            sqp_obj);
    ck_assert(sqp_obj <= r.objective * (1 + 1e-13));
    ck_assert(fabs(sqp_obj - r.objective) <= 1e-9 * sqp_obj);
    ck_assert_ptr_null(wc_design_method_lookup("newton"));
    wc_design_result_clear(&r);
    wc_design_free(d);
    wc_spectrum_clear(&spec);
    wc_grid_clear(&g);
    for (int j = 0; j < 2; j++)
        free(par[j].path);
}
END_TEST

START_TEST(test_parse_errors)
{
    wc_model_t *m = tu_foam;
    wc_quantity_t q;
    wc_design_term_t t[WC_DESIGN_MAX_TERMS];
    wc_design_constraint_t c;
    size_t n;
    static const struct {
        const char *text, *msg;
    } bad[] = {
        {"seat_wobble", "unknown quantity 'seat_wobble' (expected SERIES_peak"},
        {"nothing_peak", "quantity 'nothing_peak': the model has no mass or observable 'nothing'"},
        {"cushionx_deflection_mm", "the model has no link 'cushionx'"},
        {"f99_hz", "the model has natural frequencies f1_hz to f11_hz"},
        {"frame_wrms_ms2x", "unknown quantity"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        ck_assert_int_eq(wc_quantity_parse(m, bad[i].text, &q), WC_EINPUT);
        ck_assert_msg(strstr(wc_error_message(), bad[i].msg), "%s: %s", bad[i].text,
                      wc_error_message());
    }
    ck_assert_int_eq(wc_design_parse_objective(m, "0.5*seat_wrms_ms2 + 2e+0*head_wrms_ms2", t, &n),
                     WC_OK);
    ck_assert_uint_eq(n, 2);
    ck_assert_double_eq(t[0].weight, 0.5);
    ck_assert_double_eq(t[1].weight, 2);
    ck_assert_int_eq(t[1].q.kind, WC_QTY_WRMS);
    ck_assert_int_eq(wc_design_parse_objective(m, "-1*seat_wrms_ms2", t, &n), WC_EINPUT);
    ck_assert_int_eq(wc_design_parse_objective(m, "seat_wrms_ms2+", t, &n), WC_EINPUT);
    ck_assert_int_eq(wc_design_parse_constraint(m, "seat_transmissibility_peak<1.2", &c), WC_EINPUT);
    ck_assert_ptr_nonnull(strstr(wc_error_message(), "expected QUANTITY<=VALUE or QUANTITY>=VALUE"));
    ck_assert_int_eq(wc_design_parse_constraint(m, "f1_hz>=abc", &c), WC_EINPUT);
    ck_assert_int_eq(wc_design_parse_constraint(m, "f1_hz>= 1.4", &c), WC_OK);
    ck_assert_int_eq(c.upper, 0);
    ck_assert_double_eq(c.bound, 1.4);
    /* a ride quantity without a ride input; a switch as a parameter */
    wc_sweep_axis_t par;
    wc_grid_t g;
    wc_design_options_t opt;
    options(&opt, &g, 0.5, 15, 0.05);
    wc_design_t *d = NULL;
    ck_assert_int_eq(wc_design_parse_objective(m, "seat_percent", t, &n), WC_OK);
    axis(m, "cushion.k", 5e4, 5e5, &par);
    ck_assert_int_eq(wc_design_alloc(m, &par, 1, t, 1, NULL, 0, &opt, &d), WC_EINPUT);
    ck_assert_ptr_nonnull(strstr(wc_error_message(), "need a ride input"));
    free(par.path);
    wc_grid_clear(&g);
}
END_TEST

Suite *design_suite(void)
{
    Suite *s = suite_create("design");
    TCase *tc0 = tcase_create("core");
    tcase_set_timeout(tc0, 120);
    tcase_add_checked_fixture(tc0, tu_foam_setup, tu_foam_teardown);
    tcase_add_test(tc0, test_tmd_hinf);
    tcase_add_test(tc0, test_deflection);
    tcase_add_test(tc0, test_cushion_vs_grid);
    suite_add_tcase(s, tc0);
    TCase *tc1 = tcase_create("errors");
    tcase_add_checked_fixture(tc1, tu_foam_setup, tu_foam_teardown);
    tcase_add_test(tc1, test_parse_errors);
    suite_add_tcase(s, tc1);
    return s;
}
