/* check_peaks.c: refined peaks against the closed-form peak of a
 * base-excited one-mass oscillator. */
#include <check.h>
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "grid.h"
#include "peaks.h"
#include "series.h"
#include "suites.h"
#include "testutil.h"
#include "zeros.h"

/* T^2 = (1 + (2 z r)^2) / ((1 - r^2)^2 + (2 z r)^2) is largest at
 * r^2 = (sqrt(1 + 8 z^2) - 1) / (4 z^2). */
START_TEST(test_one_mass_peak)
{
    wc_model_t *m = tu_model("masses: [{name: a, m: 2}]\n"
                             "links: [{name: s, between: [a, ground], k: 800, c: 16}]\n");
    wc_system_t *s = tu_system(m);
    const double wn = 20, z = 0.2;
    double r2 = (sqrt(1 + 8 * z * z) - 1) / (4 * z * z);
    double fpk = wn * sqrt(r2) / (2 * M_PI);
    double T2 = (1 + 4 * z * z * r2) / ((1 - r2) * (1 - r2) + 4 * z * z * r2);
    const double df[] = {0.2, 0.01, 0.37};
    for (int t = 0; t < 2; t++) {
        wc_frf_t *f = NULL;
        ck_assert_int_eq(wc_frf_alloc(t ? wc_frf_modal : wc_frf_direct, s, &f),
                         WC_OK);
        for (size_t i = 0; i < 3; i++) {
            wc_grid_t g;
            wc_peak_t pk;
            ck_assert_int_eq(wc_grid_step(&g, 0.5, 15, df[i]), WC_OK);
            ck_assert_int_eq(wc_peaks_find(f, m, &g, &pk), WC_OK);
            ck_assert_double_eq_tol(pk.peak, sqrt(T2), 1e-12 * sqrt(T2));
            ck_assert_double_eq_tol(pk.freq_hz, fpk, 1e-7 * fpk);
            ck_assert_int_eq(pk.edge, 0);
            wc_grid_clear(&g);
        }
        wc_frf_free(f);
    }
    wc_system_free(s);
    wc_model_free(m);
}
END_TEST

/* Above resonance |T| falls: the maximum is at fmin and flagged. */
START_TEST(test_edge)
{
    wc_model_t *m = tu_model("masses: [{name: a, m: 2}]\n"
                             "links: [{name: s, between: [a, ground], k: 800, c: 16}]\n"
                             "observables: {t: {num: a}}\n");
    wc_system_t *s = tu_system(m);
    wc_frf_t *f = NULL;
    wc_grid_t g;
    wc_peak_t pk[2];
    ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, s, &f), WC_OK);
    ck_assert_int_eq(wc_grid_step(&g, 10, 15, 0.1), WC_OK);
    ck_assert_uint_eq(wc_series_count(m), 2);
    ck_assert_int_eq(wc_peaks_find(f, m, &g, pk), WC_OK);
    for (int i = 0; i < 2; i++) {
        ck_assert_int_eq(pk[i].edge, 1);
        ck_assert_double_eq(pk[i].freq_hz, 10);
    }
    wc_grid_clear(&g);
    wc_frf_free(f);
    wc_system_free(s);
    wc_model_free(m);
}
END_TEST

/* A resonance narrower than the grid step, between grid points, with a
 * damping ratio from 1e-2 down to 1e-6, on grids of 0.01 to 1 Hz: found
 * (seeded from the complex modes, and, as fits search, from the undamped
 * modes), its peak to 1e-8 of the closed form
 * T^2 = (1 + 4 z^2 r^2) / ((1 - r^2)^2 + 4 z^2 r^2) at r^2 = 2 / (s + 1),
 * s = sqrt(1 + 8 z^2) (so 1 - r^2 = 8 z^2 / (s + 1)^2, without
 * cancellation). */
START_TEST(test_narrow_one_mass)
{
    const double fn = 8.4256, wn = 2 * M_PI * fn, zetas[] = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6};
    const double dfs[] = {0.01, 0.1, 0.37, 1.0};
    double worst = 0;
    for (size_t iz = 0; iz < 5; iz++) {
        double z = zetas[iz], k = wn * wn, c = 2 * z * wn;
        char yaml[256];
        snprintf(yaml, sizeof yaml,
                 "masses: [{name: a, m: 1}]\n"
                 "links: [{name: s, between: [a, ground], k: %.17g, c: %.17g}]\n", k, c);
        wc_model_t *m = tu_model(yaml);
        wc_system_t *sy = tu_system(m);
        double sq = sqrt(1 + 8 * z * z), r2 = 2 / (sq + 1), d = 8 * z * z / ((sq + 1) * (sq + 1));
        double T = sqrt((1 + 4 * z * z * r2) / (d * d + 4 * z * z * r2));
        double fpk = fn * sqrt(r2);
        for (int t = 0; t < 2; t++) {
            wc_frf_t *f = NULL;
            ck_assert_int_eq(wc_frf_alloc(t ? wc_frf_modal : wc_frf_direct, sy, &f), WC_OK);
            for (size_t id = 0; id < 4; id++) {
                wc_grid_t g;
                wc_peak_t pk;
                ck_assert_int_eq(wc_grid_step(&g, 0.5, 15, dfs[id]), WC_OK);
                ck_assert_int_eq(wc_peaks_find(f, m, &g, &pk), WC_OK);
                /* the fit's search: seeds from the undamped modes only */
                wc_peaks_workspace_t *ws = NULL;
                wc_peak_t pu;
                ck_assert_int_eq(wc_peaks_workspace_alloc(m, g.n, &ws), WC_OK);
                ck_assert_int_eq(wc_peaks_find_ws(f, m, &g, ws, 0, 1, &pu), WC_OK);
                wc_peaks_workspace_free(ws);
                ck_assert_msg(fabs(pu.peak - T) < 1e-8 * T,
                              "zeta %g, df %g, undamped seeds: peak %.15g, closed form %.15g",
                              z, dfs[id], pu.peak, T);
                double e = fabs(pk.peak - T) / T;
                worst = fmax(worst, e);
                ck_assert_msg(e < 1e-8, "zeta %g, df %g, %s: peak %.15g, closed form %.15g",
                              z, dfs[id], t ? "modal" : "direct", pk.peak, T);
                ck_assert_msg(fabs(pk.freq_hz - fpk) < 1e-4 * z * fpk,
                              "zeta %g, df %g: at %.15g Hz, closed form %.15g Hz", z,
                              dfs[id], pk.freq_hz, fpk);
                ck_assert_int_eq(pk.edge, 0);
                wc_grid_clear(&g);
            }
            wc_frf_free(f);
        }
        wc_system_free(sy);
        wc_model_free(m);
    }
    fprintf(stderr, "peaks: narrow one-mass resonances, worst %.2g of the closed form\n",
            worst);
}
END_TEST

START_TEST(test_narrow_two_mass)
{
    const double zetas[] = {1e-2, 1e-4, 1e-6}, dfs[] = {0.01, 0.25, 1.0};
    double worst = 0;
    for (size_t iz = 0; iz < 3; iz++) {
        /* k1 k2 c1 c2 m1 m2: the upper mass's link barely damped */
        double p[6] = {4e4, 2e3, 20, 0, 1, 0.5};
        p[3] = 2 * zetas[iz] * sqrt(p[1] * p[5]);
        wc_model_t *m = tu_two_mass_model(p);
        wc_system_t *sy = tu_system(m);
        long double at;
        long double T = tu_two_mass_peak(p, 2 * M_PI * 0.5, 2 * M_PI * 15, &at);
        wc_frf_t *f = NULL;
        ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, sy, &f), WC_OK);
        for (size_t id = 0; id < 3; id++) {
            wc_grid_t g;
            wc_peak_t pk[2];
            ck_assert_int_eq(wc_grid_step(&g, 0.5, 15, dfs[id]), WC_OK);
            ck_assert_int_eq(wc_peaks_find(f, m, &g, pk), WC_OK);
            wc_peaks_workspace_t *ws = NULL;
            wc_peak_t pu;
            ck_assert_int_eq(wc_peaks_workspace_alloc(m, g.n, &ws), WC_OK);
            ck_assert_int_eq(wc_peaks_find_ws(f, m, &g, ws, 1, 1, &pu), WC_OK);
            wc_peaks_workspace_free(ws);
            ck_assert_msg(fabs(pu.peak - (double) T) < 1e-8 * (double) T,
                          "zeta %g, df %g, undamped seeds: peak %.15g, exact %.15Lg",
                          zetas[iz], dfs[id], pu.peak, T);
            double e = fabs(pk[1].peak - (double) T) / (double) T;
            worst = fmax(worst, e);
            ck_assert_msg(e < 1e-8, "zeta %g, df %g: peak %.15g at %.12g Hz, exact %.15Lg at %.12Lg Hz",
                          zetas[iz], dfs[id], pk[1].peak, pk[1].freq_hz, T,
                          at / (2 * M_PI));
            wc_grid_clear(&g);
        }
        wc_frf_free(f);
        wc_system_free(sy);
        wc_model_free(m);
    }
    fprintf(stderr, "peaks: narrow two-mass resonances, worst %.2g of the exact peak\n",
            worst);
}
END_TEST

/* A narrow resonance hidden from the grid: a 3 Hz resonance (zeta 0.02,
 * |T| about 25) dominates the grid, and a light mass tuned to 12.2 Hz with
 * zeta 1e-4 to 1e-6 rides on it: its peak (300 to 30000) lies between grid
 * points whose values are far below 25, so no grid maximum leads to it;
 * the seeds from the modes (complex: wc_peaks_find; undamped: the fit's
 * wc_peaks_find_ws) find it, to 1e-8 of the exact peak. */
START_TEST(test_masked_narrow)
{
    const double zetas[] = {1e-4, 1e-5, 1e-6}, dfs[] = {0.1, 0.5, 1.0};
    double worst = 0;
    for (size_t iz = 0; iz < 3; iz++) {
        double w1 = 2 * M_PI * 3, w2 = 2 * M_PI * 12.2;
        double p[6] = {w1 * w1, 0.01 * w2 * w2, 2 * 0.02 * w1, 0, 1, 0.01};
        p[3] = 2 * zetas[iz] * sqrt(p[1] * p[5]);
        wc_model_t *m = tu_two_mass_model(p);
        wc_system_t *sy = tu_system(m);
        long double at;
        long double T = tu_two_mass_peak(p, 2 * M_PI * 0.5, 2 * M_PI * 15, &at);
        ck_assert_msg(fabs((double) at / (2 * M_PI) - 12.2) < 0.2 && T > 100,
                      "the narrow peak should win: %Lg at %Lg Hz", T, at / (2 * M_PI));
        wc_frf_t *f = NULL;
        ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, sy, &f), WC_OK);
        for (size_t id = 0; id < 3; id++) {
            wc_grid_t g;
            wc_peak_t pk[2], pu;
            wc_peaks_workspace_t *ws = NULL;
            ck_assert_int_eq(wc_grid_step(&g, 0.5, 15, dfs[id]), WC_OK);
            ck_assert_int_eq(wc_peaks_find(f, m, &g, pk), WC_OK);
            ck_assert_int_eq(wc_peaks_workspace_alloc(m, g.n, &ws), WC_OK);
            ck_assert_int_eq(wc_peaks_find_ws(f, m, &g, ws, 1, 1, &pu), WC_OK);
            wc_peaks_workspace_free(ws);
            double e = fabs(pk[1].peak - (double) T) / (double) T;
            double eu = fabs(pu.peak - (double) T) / (double) T;
            worst = fmax(worst, fmax(e, eu));
            ck_assert_msg(e < 1e-8 && eu < 1e-8,
                          "zeta %g, df %g: peak %.15g (undamped seeds %.15g), exact %.15Lg",
                          zetas[iz], dfs[id], pk[1].peak, pu.peak, T);
            wc_grid_clear(&g);
        }
        wc_frf_free(f);
        wc_system_free(sy);
        wc_model_free(m);
    }
    fprintf(stderr, "peaks: masked narrow resonances, worst %.2g of the exact peak\n",
            worst);
}
END_TEST

/* The largest |T| of series se over [lo, hi] by plain solves, independent
 * of the peak search: a scan of step h, then golden sections around its
 * best point; *hz gets where. */
static double scan_peak(wc_frf_t *f, const wc_model_t *m, size_t se, double lo, double hi,
                        double h, double *hz)
{
    gsl_vector_complex *Y = gsl_vector_complex_alloc(f->sys->n);
    double best = 0, at = lo, v;
    for (double x = lo; x <= hi; x += h) {
        ck_assert_int_eq(wc_frf_eval(f, x, Y), WC_OK);
        if ((v = wc_series_value(m, se, Y, NULL)) > best)
            best = v, at = x;
    }
    double a = at - h, b = at + h, gr = (sqrt(5) - 1) / 2;
    for (int it = 0; it < 60; it++) {
        double x1 = b - gr * (b - a), x2 = a + gr * (b - a), f1, f2;
        ck_assert_int_eq(wc_frf_eval(f, x1, Y), WC_OK);
        f1 = wc_series_value(m, se, Y, NULL);
        ck_assert_int_eq(wc_frf_eval(f, x2, Y), WC_OK);
        f2 = wc_series_value(m, se, Y, NULL);
        if (f1 > f2)
            b = x2;
        else
            a = x1;
    }
    *hz = (a + b) / 2;
    ck_assert_int_eq(wc_frf_eval(f, *hz, Y), WC_OK);
    v = wc_series_value(m, se, Y, NULL);
    gsl_vector_complex_free(Y);
    return v;
}

/* Refined peaks of viscoelastic models (the zener's node; the springpot,
 * whose third derivative of Z is not 0 in the derivative solves) against
 * an independent search: |T| by plain solves on a 1e-3 Hz scan, then
 * golden sections. */
START_TEST(test_viscoelastic_peaks)
{
    static const char *const files[] = {"params/foam_fractional.yaml", "params/foam_zener.yaml",
                                        "params/foam_maxwell.yaml"};
    for (size_t fi = 0; fi < 3; fi++) {
        wc_model_t *m = tu_model_file(files[fi]);
        wc_system_t *s = tu_system(m);
        wc_frf_t *f = NULL;
        wc_grid_t g;
        ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, s, &f), WC_OK);
        ck_assert_int_eq(wc_grid_step(&g, 0.5, 15, 0.05), WC_OK);
        size_t ns = wc_series_count(m);
        wc_peak_t *pk = calloc(ns, sizeof *pk);
        ck_assert_int_eq(wc_peaks_find(f, m, &g, pk), WC_OK);
        const char *names[] = {"seat_transmissibility", "head", "pelvis"};
        for (int q = 0; q < 3; q++) {
            size_t se = wc_series_find(m, names[q]);
            double hz, ref = scan_peak(f, m, se, 0.5, 15, 1e-3, &hz);
            ck_assert_msg(fabs(pk[se].peak - ref) <= 1e-10 * ref, "%s %s: peak %.15g, scan %.15g",
                          files[fi], names[q], pk[se].peak, ref);
            ck_assert_msg(fabs(pk[se].freq_hz - hz) <= 1e-5 * hz, "%s %s: at %.12g Hz, scan %.12g",
                          files[fi], names[q], pk[se].freq_hz, hz);
        }
        free(pk);
        wc_grid_clear(&g);
        wc_frf_free(f);
        wc_system_free(s);
        wc_model_free(m);
    }
}
END_TEST

/* A lightly damped absorber (zeta 1e-5) on a mass held by a fractional
 * link, masked on coarse grids by the broad resonance below it: the seeds
 * from the relaxed model's undamped modes, their damping with the
 * springpot's at each mode's frequency, find it (it was missed: the peak
 * was reported at 3 Hz, 40 times too low), to 1e-8 of an independent
 * scan with golden sections. */
START_TEST(test_masked_narrow_springpot)
{
    wc_model_t *m = tu_model("masses: [{name: a, m: 1}, {name: b, m: 0.01}]\n"
                             "links:\n"
                             "  - {name: ga, between: [a, ground], model: fractional, k: 355.3, "
                             "c: 3, alpha: 0.5}\n"
                             "  - {name: ab, between: [b, a], k: 58.76, c: 1.533e-5}\n"
                             "observables: {t: {num: b}}\n");
    wc_system_t *s = tu_system(m);
    wc_frf_t *f = NULL;
    ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, s, &f), WC_OK);
    size_t se = wc_series_find(m, "t");
    double hz, ref = scan_peak(f, m, se, 12.0, 12.5, 1e-5, &hz);
    ck_assert(ref > 1000);
    const double dfs[] = {0.1, 0.5, 1.0};
    for (int id = 0; id < 3; id++) {
        wc_grid_t g;
        ck_assert_int_eq(wc_grid_step(&g, 0.5, 15, dfs[id]), WC_OK);
        wc_peak_t pk[3];
        ck_assert_int_eq(wc_peaks_find(f, m, &g, pk), WC_OK);
        ck_assert_msg(fabs(pk[se].peak - ref) <= 1e-8 * ref, "df %g: peak %.12g at %.8g Hz, scan %.12g",
                      dfs[id], pk[se].peak, pk[se].freq_hz, ref);
        wc_grid_clear(&g);
    }
    wc_frf_free(f);
    wc_system_free(s);
    wc_model_free(m);
}
END_TEST

/* Undamped resonances of viscoelastic models are marked: a mass on a
 * spring alone beside a mass on a zener (or fractional) link resonates
 * without bound at sqrt(k/m), a mode no branch or springpot moves; the
 * mode of the mass on the viscoelastic link is damped and not marked. */
START_TEST(test_undamped_viscoelastic)
{
    static const char *const links[] = {"model: zener, k: 500, k1: 300, c1: 20",
                                        "model: fractional, k: 500, c: 20, alpha: 0.5"};
    for (int t = 0; t < 2; t++) {
        char yaml[400];
        snprintf(yaml, sizeof yaml,
                 "masses: [{name: a, m: 1}, {name: b, m: 2}]\n"
                 "links: [{name: ga, between: [a, ground], %s},\n"
                 "        {name: gb, between: [b, ground], k: 800}]\n",
                 links[t]);
        wc_model_t *m = tu_model(yaml);
        wc_system_t *s = tu_system(m);
        wc_peak_t pk[2];
        size_t hit = 0;
        double first = 0;
        for (int i = 0; i < 2; i++)
            pk[i] = (wc_peak_t){0, 0, 0, 0, 0};
        ck_assert_int_eq(wc_peaks_undamped(m, s, 1, 5, pk, &hit, &first), WC_OK);
        ck_assert_uint_eq(hit, 1);
        ck_assert_double_eq_tol(first, sqrt(400.0) / (2 * M_PI), 1e-12);
        ck_assert_int_eq(pk[0].undamped, 0);
        ck_assert_int_eq(pk[1].undamped, 1);
        /* the searches themselves say so (design and fits use them), by
           both paths; a grid of 1..5 Hz holds the undamped mode at 3.18 */
        wc_frf_t *f = NULL;
        wc_grid_t g;
        wc_peaks_workspace_t *w = NULL;
        wc_peak_t pf[2], pw[2];
        ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, s, &f), WC_OK);
        ck_assert_int_eq(wc_grid_step(&g, 1, 5, 0.05), WC_OK);
        ck_assert_int_eq(wc_peaks_find(f, m, &g, pf), WC_OK);
        ck_assert_int_eq(wc_peaks_workspace_alloc(m, g.n, &w), WC_OK);
        ck_assert_int_eq(wc_peaks_find_ws(f, m, &g, w, 0, 2, pw), WC_OK);
        for (int i = 0; i < 2; i++) {
            const wc_peak_t *p = i ? pw : pf;
            ck_assert(isfinite(p[0].peak) && !p[0].undamped);
            ck_assert(isinf(p[1].peak) && p[1].undamped);
            ck_assert_double_eq_tol(p[1].freq_hz, sqrt(400.0) / (2 * M_PI), 1e-12);
        }
        /* out of range, a finite peak */
        wc_grid_clear(&g);
        ck_assert_int_eq(wc_grid_step(&g, 3.5, 5, 0.05), WC_OK);
        ck_assert_int_eq(wc_peaks_find_ws(f, m, &g, w, 0, 2, pw), WC_OK);
        ck_assert(isfinite(pw[1].peak) && !pw[1].undamped);
        wc_peaks_workspace_free(w);
        wc_grid_clear(&g);
        wc_frf_free(f);
        wc_system_free(s);
        wc_model_free(m);
    }
}
END_TEST

/* A leaf b (m, k, c) on a damped mass a: Y_a vanishes where the leaf is
 * an absorber, s^2 m + s c + k = 0, and the ratio b/a = (k + i w c) /
 * (k - w^2 m + i w c) is the base-excited oscillator's: its peak is the
 * closed form of test_one_mass_peak, 1e4 at zeta 5e-5, narrower than a
 * thousandth of the grid step, which no grid maximum and no mode (the
 * system's poles cancel in the ratio) points to.  Found from the zeros of
 * Y_a by both searches (the exact zeros of wc_peaks_find, the undamped
 * zeros damped to first order of wc_peaks_find_ws); undamped (c = 0), the
 * ratio is unbounded there and marked so. */
START_TEST(test_ratio_peak_at_zero)
{
    const double m = 1, k = 4000, z = 5e-5, wn = sqrt(k / m);
    double r2 = (sqrt(1 + 8 * z * z) - 1) / (4 * z * z);
    double fpk = wn * sqrt(r2) / (2 * M_PI);
    double Tpk = sqrt((1 + 4 * z * z * r2) / ((1 - r2) * (1 - r2) + 4 * z * z * r2));
    for (int undamped = 0; undamped < 2; undamped++) {
        char yaml[400];
        snprintf(yaml, sizeof yaml,
                 "masses: [{name: a, m: 50}, {name: b, m: %g}]\n"
                 "links: [{name: ga, between: [a, ground], k: 1e5, c: 500},\n"
                 "        {name: ab, between: [b, a], k: %g, c: %.17g}]\n"
                 "observables: {r: {num: b, den: a}}\n",
                 m, k, undamped ? 0 : 2 * z * sqrt(k * m));
        wc_model_t *mo = tu_model(yaml);
        wc_system_t *s = tu_system(mo);
        wc_zeros_t *zw = NULL;
        ck_assert_int_eq(wc_zeros_alloc(s->n, &zw), WC_OK);
        ck_assert_int_eq(wc_zeros_compute(zw, s, 0, 1.0), WC_OK);
        /* the ground link's, 1e5 + 500 s = 0, and the leaf's */
        ck_assert_uint_eq(zw->nz, 2);
        gsl_complex z0 = gsl_vector_complex_get(zw->s, 0);
        ck_assert_double_eq_tol(GSL_REAL(z0), -200, 1e-9 * 200);
        ck_assert_double_eq_tol(GSL_IMAG(z0), 0, 1e-9 * 200);
        z0 = gsl_vector_complex_get(zw->s, 1);
        double zt = undamped ? 0 : z;
        ck_assert_double_eq_tol(GSL_REAL(z0), -zt * wn, 1e-9 * wn);
        ck_assert_double_eq_tol(GSL_IMAG(z0), wn * sqrt(1 - zt * zt), 1e-12 * wn);
        ck_assert_int_eq(wc_zeros_undamped(zw, s, 0, 1, 100), WC_OK);
        ck_assert_uint_eq(zw->nz, 1); /* undamped: F = kg has no zero */
        z0 = gsl_vector_complex_get(zw->s, 0);
        ck_assert_double_eq_tol(GSL_REAL(z0), -zt * wn, 1e-9 * wn);
        ck_assert_double_eq_tol(GSL_IMAG(z0), wn, 1e-12 * wn);
        /* only the zeros in the range asked for: none below wn, and wn again
           over the wider range */
        ck_assert_int_eq(wc_zeros_undamped(zw, s, 0, 1, 0.9 * wn), WC_OK);
        ck_assert_uint_eq(zw->nz, 0);
        ck_assert_int_eq(wc_zeros_undamped(zw, s, 0, 1, 100), WC_OK);
        ck_assert_uint_eq(zw->nz, 1);
        z0 = gsl_vector_complex_get(zw->s, 0);
        ck_assert_double_eq_tol(GSL_IMAG(z0), wn, 1e-12 * wn);
        wc_zeros_free(zw);
        wc_frf_t *f = NULL;
        ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, s, &f), WC_OK);
        wc_grid_t g;
        ck_assert_int_eq(wc_grid_step(&g, 0.5, 30, 0.5), WC_OK);
        wc_peak_t pk[3], pw[3];
        wc_peaks_workspace_t *w = NULL;
        ck_assert_int_eq(wc_peaks_find(f, mo, &g, pk), WC_OK);
        ck_assert_int_eq(wc_peaks_workspace_alloc(mo, g.n, &w), WC_OK);
        ck_assert_int_eq(wc_peaks_find_ws(f, mo, &g, w, 0, 3, pw), WC_OK);
        for (int t = 0; t < 2; t++) {
            const wc_peak_t *p = t ? &pw[2] : &pk[2];
            ck_assert_int_eq(p->undamped, undamped);
            if (undamped) {
                ck_assert(isinf(p->peak));
                ck_assert_double_eq_tol(p->freq_hz, wn / (2 * M_PI), 1e-9);
            } else {
                ck_assert_double_eq_tol(p->peak, Tpk, 1e-9 * Tpk);
                ck_assert_double_eq_tol(p->freq_hz, fpk, 1e-9 * fpk);
            }
        }
        wc_peaks_workspace_free(w);
        wc_grid_clear(&g);
        wc_frf_free(f);
        wc_system_free(s);
        wc_model_free(mo);
    }
}
END_TEST

Suite *peaks_suite(void)
{
    Suite *s = suite_create("peaks");
    TCase *tc0 = tcase_create("core");
    tcase_add_test(tc0, test_one_mass_peak);
    tcase_add_test(tc0, test_narrow_one_mass);
    tcase_add_test(tc0, test_narrow_two_mass);
    tcase_add_test(tc0, test_masked_narrow);
    tcase_add_test(tc0, test_viscoelastic_peaks);
    tcase_add_test(tc0, test_masked_narrow_springpot);
    tcase_add_test(tc0, test_undamped_viscoelastic);
    tcase_add_test(tc0, test_ratio_peak_at_zero);
    suite_add_tcase(s, tc0);
    TCase *tc1 = tcase_create("limits");
    tcase_add_test(tc1, test_edge);
    suite_add_tcase(s, tc1);
    return s;
}
