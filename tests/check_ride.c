/* check_ride.c: ISO 2631-1 weightings against the standard's table, road
 * spectra, SEAT and VDV against closed forms. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "ride.h"
#include "suites.h"
#include "testutil.h"

typedef struct {
    size_t rows, checked;
} table_ctx_t;

/* One unit of the last digit printed in text ("1039" 1, "88.7" 0.1,
 * "0.64" 0.01). */
static double last_digit(const char *text)
{
    const char *dot = strchr(text, '.');
    return dot ? pow(10.0, -(double) strlen(dot + 1)) : 1.0;
}

/* freq_hz,wk_x1000,wd_x1000: every entry to one unit of its last printed
 * digit, but Wd at 10 Hz (printed 212, the standard's filter gives 201.7;
 * see experiments/iso2631/weights.csv). */
static void check_row(char **f, size_t n, void *vctx)
{
    table_ctx_t *c = vctx;
    const wc_weighting_t *w[2] = {wc_weighting_lookup("Wk"), wc_weighting_lookup("Wd")};
    ck_assert_uint_eq(n, 3);
    double freq = atof(f[0]);
    for (int j = 0; j < 2; j++) {
        double got = 1000 * wc_weighting_eval(w[j], freq), want = atof(f[1 + j]);
        if (j == 1 && freq == 10) {
            ck_assert_msg(fabs(got - 201.7) < 0.05, "Wd(10 Hz) = %g", got);
            fprintf(stderr, "ride: Wd at 10 Hz: table 212, filter %.1f (misprint?)\n", got);
            continue;
        }
        ck_assert_msg(fabs(got - want) <= last_digit(f[1 + j]),
                      "%s at %s Hz: table %s, computed %.4g", w[j]->name, f[0],
                      f[1 + j], got);
        c->checked++;
    }
    c->rows++;
}

START_TEST(test_weighting_table)
{
    table_ctx_t c = {0, 0};
    tu_csv_rows("experiments/iso2631/weights.csv", check_row, &c);
    ck_assert_uint_eq(c.rows, 37);
    ck_assert_uint_eq(c.checked, 73);
}
END_TEST

/* Closed forms: far inside the pass band Wd -> 1 (below f3 = 2 Hz, above
 * f1 = 0.4 Hz it is about 1); Wk's upward step has DC gain (w5/w6)^2 times
 * the ratio of quadratics -> 1 at high frequency; lookups. */
START_TEST(test_weighting_properties)
{
    const wc_weighting_t *wk = wc_weighting_lookup("Wk"), *wf = wc_weighting_lookup("Wf");
    ck_assert_ptr_nonnull(wk);
    ck_assert_ptr_null(wc_weighting_lookup("Wz"));
    ck_assert_double_eq(wc_weighting_eval(NULL, 3.0), 1.0);
    /* |Hh| at f1 is 1/sqrt(2) for a Butterworth high-pass; with f1 far below
     * everything else, a one-term check at 0.4 Hz of Wj (no transition) */
    const wc_weighting_t *wj = wc_weighting_lookup("Wj");
    double hs = wc_weighting_eval(wj, 1e-3); /* ~ (f/f1)^2 (w5/w6)^2 */
    ck_assert_double_eq_tol(hs, pow(1e-3 / 0.4, 2) * pow(3.75 / 5.32, 2),
                            1e-3 * hs);
    /* every weighting falls off at both ends */
    for (size_t i = 0; wc_weightings[i].name; i++) {
        const wc_weighting_t *w = &wc_weightings[i];
        ck_assert(wc_weighting_eval(w, 1e-3) < 1e-2);
        ck_assert(wc_weighting_eval(w, 1e4) < 1e-2);
    }
    ck_assert(wc_weighting_eval(wf, 0.16) > wc_weighting_eval(wf, 2.0));
    ck_assert(wc_weighting_eval(wk, 6.3) > wc_weighting_eval(wk, 1.0));
}
END_TEST

/* ISO 8041:2005's value of each weighting at its reference frequency
 * 100 rad/s (as tabulated by ZETLAB's manual of its ISO 8041 filters,
 * zetlab.com, "Frequency weighting functions", to the digits printed
 * there): Wb 0.8126 (which checks its gain K = 1.024), Wc 0.5145, Wd
 * 0.1261, We 0.06287, Wj 1.019. */
START_TEST(test_weighting_iso8041)
{
    const struct {
        const char *name;
        double want, digit;
    } ref[] = {{"Wb", 0.8126, 1e-4}, {"Wc", 0.5145, 1e-4}, {"Wd", 0.1261, 1e-4},
               {"We", 0.06287, 1e-5}, {"Wj", 1.019, 1e-3}};
    for (size_t i = 0; i < sizeof ref / sizeof ref[0]; i++) {
        const wc_weighting_t *w = wc_weighting_lookup(ref[i].name);
        ck_assert_ptr_nonnull(w);
        double got = wc_weighting_eval(w, 100 / (2 * M_PI));
        ck_assert_msg(fabs(got - ref[i].want) <= 0.5 * ref[i].digit, "%s(100 rad/s) = %.6g, ISO 8041 %g",
                      ref[i].name, got, ref[i].want);
    }
}
END_TEST

START_TEST(test_road)
{
    double gd;
    ck_assert_int_eq(wc_road_class('A', &gd), 0);
    ck_assert_double_eq_tol(gd, 16e-6, 1e-20);
    ck_assert_int_eq(wc_road_class('c', &gd), 0);
    ck_assert_double_eq_tol(gd, 256e-6, 1e-18);
    ck_assert_int_eq(wc_road_class('H', &gd), 0);
    ck_assert_double_eq_tol(gd, 262144e-6, 1e-15);
    ck_assert_int_eq(wc_road_class('I', &gd), -1);
    /* at f = n0 V the temporal PSD is Gd(n0) / V; slope -2 */
    ck_assert_double_eq_tol(wc_road_psd(64e-6, 2.0, 0.2), 32e-6, 1e-18);
    ck_assert_double_eq_tol(wc_road_psd(64e-6, 2.0, 0.4), 8e-6, 1e-18);
}
END_TEST

/* One mass on a cushion (k, c) on a rigid base, white acceleration input
 * G0, no weighting: int_0^inf |T|^2 df = (k/c + c/m) / 4 (from the
 * standard integral int |(b0 + i w b1)/(a0 + i w a1 - w^2 a2)|^2 dw =
 * pi (b0^2 a2 + a0 b1^2) / (a0 a1 a2) over the whole axis).  The
 * band's tails are added back in closed form: |T|^2 ~ 1 below, ~ c^2 /
 * (m^2 w^2) above. */
START_TEST(test_seat_closed_form)
{
    const double m = 1.0, k = 100.0, c = 4.0, G0 = 0.3;
    const double f1 = 1e-4, f2 = 1e4;
    wc_model_t *md = tu_model("masses: [{name: seat, m: 1}]\n"
                              "links: [{name: cushion, between: [seat, ground], k: 100, c: 4}]\n"
                              "observables: {seat_ground: {num: seat}}\n");
    wc_system_t *sys = tu_system(md);
    wc_spectrum_t s = {0, NULL, NULL, 0, 0, NULL, NULL};
    size_t n = 200001;
    s.n = n;
    s.f = malloc(n * sizeof *s.f);
    s.psd = malloc(n * sizeof *s.psd);
    for (size_t i = 0; i < n; i++) {
        s.f[i] = exp(log(f1) + (log(f2) - log(f1)) * (double) i / (double) (n - 1));
        s.psd[i] = G0;
    }
    wc_ride_t r;
    ck_assert_int_eq(wc_ride_compute(md, sys, &s, NULL, 0, WC_GROUND, 0, 1, 60, &r),
                     WC_OK);
    double total = (k / c + c / m) / 4;
    double below = f1, above = c * c / (m * m * 4 * M_PI * M_PI * f2);
    double want = G0 * (total - below - above);
    double got = r.rms[0] * r.rms[0];
    ck_assert_msg(fabs(got / want - 1) < 1e-6, "mean square %.10g, closed form %.10g",
                  got, want);
    /* SEAT against the rigid base: sqrt of the ratio to the input's */
    double seat = 100 * sqrt(want / (G0 * (f2 - f1)));
    ck_assert_double_eq_tol(r.seat_percent, seat, 1e-6 * seat);
    /* VDV of a Gaussian response: (3 a^4 T)^1/4 */
    ck_assert_double_eq_tol(r.vdv[0], pow(3 * got * got * 60, 0.25), 1e-9 * r.vdv[0]);
    ck_assert_double_eq_tol(r.evdv[0], 1.4 * sqrt(got) * pow(60, 0.25), 1e-9);
    wc_ride_clear(&r);
    wc_spectrum_clear(&s);
    wc_system_free(sys);
    wc_model_free(md);
}
END_TEST

/* The paper's model on an ISO road: the cushion attenuates (SEAT < 100 %
 * with Wk, the seat/frame peak sits below the Wk plateau), a rougher road
 * scales every r.m.s. by 2 per class (PSD x 4) and leaves SEAT alone, and
 * the wheelbase delay changes the answer. */
START_TEST(test_seat_model)
{
    wc_model_t *md = tu_foam;
    wc_system_t *sys = tu_system(md);
    size_t seat = wc_model_find_mass(md, "seat"), frame = wc_model_find_mass(md, "frame");
    const wc_weighting_t *wk = wc_weighting_lookup("Wk");
    wc_spectrum_t a, b;
    wc_ride_t ra, rb, rc;
    double gd;
    wc_road_class('B', &gd);
    ck_assert_int_eq(wc_spectrum_road(&a, gd, 1.5, 0.5, 80, 3000), WC_OK);
    wc_road_class('C', &gd);
    ck_assert_int_eq(wc_spectrum_road(&b, gd, 1.5, 0.5, 80, 3000), WC_OK);
    ck_assert_int_eq(wc_ride_compute(md, sys, &a, wk, seat, frame, 0, 1.5, 3600, &ra), WC_OK);
    ck_assert_int_eq(wc_ride_compute(md, sys, &b, wk, seat, frame, 0, 1.5, 3600, &rb), WC_OK);
    ck_assert_int_eq(wc_ride_compute(md, sys, &b, wk, seat, frame, 0.6, 1.5, 3600, &rc), WC_OK);
    ck_assert_double_eq_tol(rb.seat_percent, ra.seat_percent, 1e-9 * ra.seat_percent);
    ck_assert_double_eq_tol(rb.wrms[seat], 2 * ra.wrms[seat], 1e-9 * rb.wrms[seat]);
    ck_assert(ra.seat_percent > 50 && ra.seat_percent < 100);
    ck_assert(fabs(rc.wrms[seat] / rb.wrms[seat] - 1) > 1e-3);
    wc_ride_clear(&ra);
    wc_ride_clear(&rb);
    wc_ride_clear(&rc);
    wc_spectrum_clear(&a);
    wc_spectrum_clear(&b);
    wc_system_free(sys);
}
END_TEST

/* A road's ride quantities by Gauss-Legendre panels against the trapezoid
 * on 2e6 log-spaced points of the same PSD (its error ~ h^2 / 12 with h =
 * ln(160) / 2e6: 1e-12), every mass's weighted and unweighted mean square
 * and SEAT to WC_RIDE_RTOL: the shipped model, its cushion at a tenth and
 * a hundredth of its damping (sharper resonances), and a delayed rear input
 * (wheelbase 1 m at 0.5 m/s: fringes 0.5 Hz apart).  (All agree to 1e-12,
 * the delayed one to 1e-10, the reference's own error.) */
START_TEST(test_ride_quadrature)
{
    const struct {
        double c, wheelbase, speed;
    } cases[] = {{1689, 0, 1}, {168.9, 0, 1}, {16.89, 0, 1}, {1689, 1, 0.5}};
    wc_model_t *md = tu_model_file("params/foam.yaml");
    const wc_weighting_t *wk = wc_weighting_lookup("Wk");
    size_t seat = wc_model_find_mass(md, "seat"), frame = wc_model_find_mass(md, "frame");
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        ck_assert_int_eq(wc_model_set(md, "cushion.c", cases[c].c), WC_OK);
        wc_system_t *sys = tu_system(md);
        wc_spectrum_t road = {0, NULL, NULL, 0, 0, NULL, NULL}, ref = {0, NULL, NULL, 0, 0, NULL, NULL};
        double gd;
        wc_road_class('C', &gd);
        ck_assert_int_eq(wc_spectrum_road(&road, gd, cases[c].speed, 0.5, 80, 4000), WC_OK);
        ck_assert_int_eq(wc_spectrum_road(&ref, gd, cases[c].speed, 0.5, 80, 2000001), WC_OK);
        ref.road_gd = ref.road_speed = 0; /* a table: the trapezoid */
        wc_ride_t a, b;
        ck_assert_int_eq(wc_ride_compute(md, sys, &road, wk, seat, frame, cases[c].wheelbase,
                                         cases[c].speed, 3600, &a), WC_OK);
        ck_assert_int_eq(wc_ride_compute(md, sys, &ref, wk, seat, frame, cases[c].wheelbase,
                                         cases[c].speed, 3600, &b), WC_OK);
        double worst = 0;
        for (size_t k = 0; k < md->n_mass; k++) {
            double e1 = fabs(a.wrms[k] * a.wrms[k] / (b.wrms[k] * b.wrms[k]) - 1);
            double e2 = fabs(a.rms[k] * a.rms[k] / (b.rms[k] * b.rms[k]) - 1);
            worst = fmax(worst, fmax(e1, e2));
            ck_assert_msg(e1 < WC_RIDE_RTOL && e2 < WC_RIDE_RTOL, "case %zu, %s: %.3g, %.3g", c,
                          md->mass[k].name, e1, e2);
        }
        ck_assert_msg(fabs(a.seat_percent / b.seat_percent - 1) < WC_RIDE_RTOL, "SEAT %zu", c);
        ck_assert_msg(fabs(a.input_wrms / b.input_wrms - 1) < WC_RIDE_RTOL, "input %zu", c);
        fprintf(stderr, "ride: Gauss-Legendre against 2e6 points, case %zu: worst %.2g\n", c,
                worst);
        wc_ride_clear(&a);
        wc_ride_clear(&b);
        wc_spectrum_clear(&road);
        wc_spectrum_clear(&ref);
        wc_system_free(sys);
    }
    wc_model_free(md);
}
END_TEST

/* One workspace for many evaluations gives, bit for bit, what a fresh
 * wc_ride_compute gives at each, and refuses a model of another size. */
START_TEST(test_ride_workspace)
{
    wc_model_t *md = tu_model_file("params/foam.yaml");
    const wc_weighting_t *wk = wc_weighting_lookup("Wk");
    size_t seat = wc_model_find_mass(md, "seat"), frame = wc_model_find_mass(md, "frame");
    wc_spectrum_t road = {0, NULL, NULL, 0, 0, NULL, NULL};
    double gd;
    wc_road_class('D', &gd);
    ck_assert_int_eq(wc_spectrum_road(&road, gd, 1.5, 0.5, 80, 100), WC_OK);
    wc_ride_ws_t *ws = NULL;
    ck_assert_int_eq(wc_ride_ws_alloc(&road, wk, 0.6, 1.5, md->n_dof, &ws), WC_OK);
    wc_system_t *sys = tu_system(md);
    for (double c = 300; c < 5000; c *= 2.5) {
        ck_assert_int_eq(wc_model_set(md, "cushion.c", c), WC_OK);
        wc_system_fill(sys, md);
        wc_ride_t a, b;
        ck_assert_int_eq(wc_ride_ws_compute(ws, md, sys, seat, frame, 600, &a), WC_OK);
        ck_assert_int_eq(wc_ride_compute(md, sys, &road, wk, seat, frame, 0.6, 1.5, 600, &b),
                         WC_OK);
        for (size_t k = 0; k < md->n_mass; k++) {
            ck_assert_double_eq(a.wrms[k], b.wrms[k]);
            ck_assert_double_eq(a.vdv[k], b.vdv[k]);
        }
        ck_assert_double_eq(a.seat_percent, b.seat_percent);
        wc_ride_clear(&a);
        wc_ride_clear(&b);
    }
    wc_model_t *one = tu_model("masses: [{name: m, m: 1}]\n"
                               "links: [{name: l, between: [m, ground], k: 100, c: 1}]\n");
    wc_system_t *s1 = tu_system(one);
    wc_ride_t r;
    ck_assert_int_eq(wc_ride_ws_compute(ws, one, s1, 0, WC_GROUND, 60, &r), WC_EFAIL);
    wc_system_free(s1);
    wc_model_free(one);
    wc_ride_ws_free(ws);
    wc_ride_ws_free(NULL);
    wc_system_free(sys);
    wc_spectrum_clear(&road);
    wc_model_free(md);
}
END_TEST

/* The rank-one path against the full one: the cushion (between masses) and
 * the rear tyre (to ground, on the delayed rear track) over 1/10..10x their
 * k and c, every mass's weighted r.m.s. and SEAT to 1e-10; a fractional
 * link is refused. */
START_TEST(test_ride_lowrank)
{
    const char *links[] = {"cushion", "rear_tire_ground"};
    wc_model_t *md = tu_model_file("params/foam.yaml");
    const wc_weighting_t *wk = wc_weighting_lookup("Wk");
    size_t seat = wc_model_find_mass(md, "seat"), frame = wc_model_find_mass(md, "frame");
    wc_spectrum_t road = {0, NULL, NULL, 0, 0, NULL, NULL};
    double gd;
    wc_road_class('C', &gd);
    ck_assert_int_eq(wc_spectrum_road(&road, gd, 1, 0.5, 80, 100), WC_OK);
    for (int li = 0; li < 2; li++) {
        size_t link = WC_NONE;
        for (size_t j = 0; j < md->n_link; j++)
            if (strcmp(md->link[j].name, links[li]) == 0)
                link = j;
        ck_assert_uint_ne(link, WC_NONE);
        double k0 = md->link[link].k, c0 = md->link[link].c;
        wc_system_t *sys = tu_system(md);
        wc_ride_ws_t *ws = NULL;
        ck_assert_int_eq(wc_ride_ws_alloc(&road, wk, 0.7, 1, md->n_dof, &ws), WC_OK);
        ck_assert_int_eq(wc_ride_ws_lowrank(ws, md, sys, link), WC_OK);
        double worst = 0, dworst = 0;
        for (int t = 0; t < 12; t++) {
            md->link[link].k = k0 * pow(10, -1 + 2 * (t % 4) / 3.0);
            md->link[link].c = c0 * pow(10, -1 + (double) (t / 4));
            wc_system_fill(sys, md);
            wc_ride_t a, b;
            int used;
            size_t n = md->n_dof;
            double dws[2 * 64];
            ck_assert_uint_le(n, 64);
            ck_assert_int_eq(wc_ride_ws_compute_lowrank(ws, md, seat, frame, 600, &used, &a,
                                                        dws), WC_OK);
            ck_assert(used);
            ck_assert_int_eq(wc_ride_ws_compute(ws, md, sys, seat, frame, 600, &b), WC_OK);
            for (size_t k = 0; k < md->n_mass; k++)
                worst = fmax(worst, fabs(a.wrms[k] / b.wrms[k] - 1));
            worst = fmax(worst, fabs(a.seat_percent / b.seat_percent - 1));
            /* the derivatives against central differences of the same path
               (relative steps 1e-5: truncation about 1e-10) */
            for (int p = 0; p < 2; p++) {
                double *v = p ? &md->link[link].c : &md->link[link].k, v0 = *v, h = 1e-5 * v0;
                wc_ride_t up, dn;
                *v = v0 + h;
                ck_assert_int_eq(wc_ride_ws_compute_lowrank(ws, md, seat, frame, 600, &used, &up,
                                                            NULL), WC_OK);
                *v = v0 - h;
                ck_assert_int_eq(wc_ride_ws_compute_lowrank(ws, md, seat, frame, 600, &used, &dn,
                                                            NULL), WC_OK);
                *v = v0;
                for (size_t k = 0; k < md->n_mass; k++) {
                    double fd = (up.wrms[k] * up.wrms[k] - dn.wrms[k] * dn.wrms[k]) / (2 * h);
                    double scale = a.wrms[k] * a.wrms[k] / v0; /* a relative change's */
                    dworst = fmax(dworst, fabs(dws[p * n + k] - fd) / scale);
                }
                wc_ride_clear(&up);
                wc_ride_clear(&dn);
            }
            wc_ride_clear(&a);
            wc_ride_clear(&b);
        }
        ck_assert_msg(worst < 1e-10, "%s: rank-one against full %.3g", links[li], worst);
        ck_assert_msg(dworst < 1e-8, "%s: derivatives against differences %.3g", links[li],
                      dworst);
        fprintf(stderr, "ride: rank-one path (%s): worst %.2g against full, derivatives %.2g "
                "against differences\n", links[li], worst, dworst);
        md->link[link].k = k0;
        md->link[link].c = c0;
        wc_ride_ws_free(ws);
        wc_system_free(sys);
    }
    wc_model_t *fr = tu_model_file("params/foam_fractional.yaml");
    wc_system_t *fs = tu_system(fr);
    wc_ride_ws_t *ws = NULL;
    ck_assert_int_eq(wc_ride_ws_alloc(&road, wk, 0, 1, fr->n_dof, &ws), WC_OK);
    ck_assert_int_eq(wc_ride_ws_lowrank(ws, fr, fs, 0), WC_EINPUT);
    wc_ride_ws_free(ws);
    wc_system_free(fs);
    wc_model_free(fr);
    wc_spectrum_clear(&road);
    wc_model_free(md);
}
END_TEST

/* A ride request resolved (wc_ride_input_init): a road's spectrum is
 * wc_spectrum_road's, the defaults are Wk, an hour and the first
 * observable's masses; every bad request an input error naming what is
 * wrong, with nothing left allocated. */
START_TEST(test_ride_input)
{
    wc_model_t *m = tu_model_file("params/foam.yaml");
    wc_ride_input_t in;
    wc_ride_request_t req = {'C', 3.0, NULL, NULL, NULL, 0.4, 0, 0, 0, 0};
    ck_assert_int_eq(wc_ride_input_init(&in, m, &req), WC_OK);
    wc_spectrum_t ref;
    double gd;
    ck_assert_int_eq(wc_road_class('C', &gd), 0);
    ck_assert_int_eq(wc_spectrum_road(&ref, gd, 3.0, 0.5, 80, 4000), WC_OK);
    ck_assert_uint_eq(in.spec.n, ref.n);
    for (size_t k = 0; k < ref.n; k++)
        ck_assert(in.spec.f[k] == ref.f[k] && in.spec.psd[k] == ref.psd[k]);
    ck_assert_str_eq(in.weighting->name, "Wk");
    ck_assert(in.duration == 3600 && in.speed == 3.0 && in.wheelbase == 0.4);
    ck_assert_uint_eq(in.seat, m->obs[0].num);
    ck_assert_uint_eq(in.frame, m->obs[0].den);
    wc_spectrum_clear(&ref);
    wc_ride_input_clear(&in);
    ck_assert_ptr_null(in.spec.f);
    static const struct {
        wc_ride_request_t req;
        const char *says;
    } bad[] = {
        {{0, 3, NULL, NULL, NULL, 0, 0, 0, 0, 0}, "give one of them"},
        {{'C', 3, "x.csv", NULL, NULL, 0, 0, 0, 0, 0}, "give one of them"},
        {{'Q', 3, NULL, NULL, NULL, 0, 0, 0, 0, 0}, "road class 'Q'"},
        {{'C', 0, NULL, NULL, NULL, 0, 0, 0, 0, 0}, "needs a speed"},
        {{'C', 2e3, NULL, NULL, NULL, 0, 0, 0, 0, 0}, "speed 2000 m/s"},
        {{'C', 3, NULL, NULL, NULL, -1, 0, 0, 0, 0}, "wheelbase -1 m"},
        {{'C', 3, NULL, NULL, NULL, 0, 2e9, 0, 0, 0}, "duration 2e+09 s"},
        {{'C', 3, NULL, NULL, NULL, 0, 0, 10, 5, 0}, "ride band 10 .. 5 Hz"},
        {{'C', 3, NULL, NULL, NULL, 0, 0, 0, 0, 1}, "1 spectrum points"},
        {{'C', 3, NULL, "Wz", NULL, 0, 0, 0, 0, 0}, "unknown weighting 'Wz'"},
        {{'C', 3, NULL, NULL, "nope", 0, 0, 0, 0, 0}, "unknown observable 'nope'"},
        {{0, 0, "/nonexistent/psd.csv", NULL, NULL, 0, 0, 0, 0, 0}, "/nonexistent/psd.csv"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        ck_assert_int_eq(wc_ride_input_init(&in, m, &bad[i].req), WC_EINPUT);
        ck_assert_msg(strstr(wc_error_message(), bad[i].says), "case %zu: '%s'", i,
                      wc_error_message());
        ck_assert_ptr_null(in.spec.f);
    }
    ck_assert_int_eq(wc_weighting_pick("none", &in.weighting), WC_OK);
    ck_assert_ptr_null(in.weighting);
    wc_model_free(m);
}
END_TEST

Suite *ride_suite(void)
{
    Suite *s = suite_create("ride");
    TCase *tc0 = tcase_create("core");
    tcase_set_timeout(tc0, 60);
    tcase_add_checked_fixture(tc0, tu_foam_setup, tu_foam_teardown);
    tcase_add_test(tc0, test_weighting_table);
    tcase_add_test(tc0, test_weighting_properties);
    tcase_add_test(tc0, test_weighting_iso8041);
    tcase_add_test(tc0, test_road);
    tcase_add_test(tc0, test_ride_quadrature);
    tcase_add_test(tc0, test_ride_workspace);
    tcase_add_test(tc0, test_ride_lowrank);
    tcase_add_test(tc0, test_seat_closed_form);
    tcase_add_test(tc0, test_seat_model);
    tcase_add_test(tc0, test_ride_input);
    suite_add_tcase(s, tc0);
    return s;
}
