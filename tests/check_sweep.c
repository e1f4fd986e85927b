/* check_sweep.c: sweeps: the low-rank fast path equals the direct path,
 * sampling, determinism across threads and shards. */
#include <check.h>
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "frf.h"
#include "grid.h"
#include "modes.h"
#include "peaks.h"
#include "suites.h"
#include "series.h"
#include "spec.h"
#include "sweep.h"
#include "testutil.h"

static wc_sweep_t *make(wc_model_t *m, const char *const *vary, size_t nv,
                        wc_sample_t sample, size_t nsamples, const size_t *series,
                        size_t ns, double fmin, double fmax, double df)
{
    wc_sweep_axis_t axes[WC_SWEEP_MAX_AXES];
    wc_grid_t g;
    wc_sweep_t *sw = NULL;
    for (size_t a = 0; a < nv; a++)
        ck_assert_msg(wc_cli_axis(m, vary[a], sample == WC_SAMPLE_GRID,
                                          &axes[a]) == WC_OK,
                      "%s: %s", vary[a], wc_error_message());
    ck_assert_int_eq(wc_grid_step(&g, fmin, fmax, df), WC_OK);
    ck_assert_msg(wc_sweep_alloc(m, axes, nv, sample, nsamples, 7, series, ns, &g,
                                 &sw) == WC_OK,
                  "%s", wc_error_message());
    wc_grid_clear(&g);
    return sw;
}

static double *run(wc_sweep_t *sw, wc_sweep_method_t method, size_t threads,
                   unsigned long *fallbacks)
{
    size_t n = wc_sweep_npoints(sw) * wc_sweep_nvalues(sw), done = 0;
    double *out = malloc(n * sizeof *out);
    ck_assert_int_eq(wc_sweep_run(sw, method, threads, 0, 1, out, &done, fallbacks,
                                  NULL),
                     WC_OK);
    ck_assert_uint_eq(done, wc_sweep_npoints(sw));
    return out;
}

/* Largest difference of two sweeps' values: relative, but phases (every
 * third value of a series) in degrees, absolute, modulo 360. */
static double worst_rel(const wc_sweep_t *sw, const double *a, const double *b,
                        size_t n)
{
    size_t nv = wc_sweep_nvalues(sw);
    double w = 0;
    for (size_t i = 0; i < n; i++) {
        size_t v = i % nv;
        if (v + 1 < nv && v % 3 == 2) {
            double d = fabs(a[i] - b[i]);
            w = fmax(w, fmin(d, 360 - d) * 1e-3); /* 1e-6 deg counts as 1e-9 */
        } else {
            w = fmax(w, fabs(a[i] - b[i]) / fmax(fabs(b[i]), 1e-300));
        }
    }
    return w;
}

/* The low-rank update (Sherman-Morrison / Woodbury) = direct to 1e-9
 * relative, for one element (the cushion's k and c), several elements
 * (links between masses, links to ground, masses) and every observable
 * and mass series; and the default method (which takes the update where
 * it is cheaper) = direct. */
START_TEST(test_fast_equals_direct)
{
    static const char *const one[] = {"cushion.k=1e4:1e6:12:log",
                                      "cushion.c=1e2:1e4:9:log"};
    static const char *const many[] = {"cushion.k=2e4:8e5:4:log",
                                       "pelvis_seat.k=1e4:1e5:3:log",
                                       "rear_tire_ground.k=2e3:6e4:3:log",
                                       "front_tire_ground.c=100:2000:2",
                                       "pelvis.m=20:40:3", "head_back.c=1000:8000:2"};
    wc_model_t *m = tu_foam;
    size_t all[12];
    for (size_t i = 0; i < 12; i++)
        all[i] = i;
    struct {
        const char *const *vary;
        size_t nv;
        size_t ns;
    } cases[] = {{one, 2, 1}, {one, 2, 12}, {many, 6, 12}, {many, 2, 1}};
    const size_t series1[] = {11};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        wc_sweep_t *sw = make(m, cases[c].vary, cases[c].nv, WC_SAMPLE_GRID, 0,
                              cases[c].ns == 1 ? series1 : all, cases[c].ns, 0.5, 15,
                              0.1);
        unsigned long fb = 0;
        ck_assert(wc_sweep_lowrank(sw, NULL));
        double *f = run(sw, WC_SWEEP_LOWRANK, 1, &fb), *d = run(sw, WC_SWEEP_DIRECT, 1, NULL);
        double *q = run(sw, WC_SWEEP_FAST, 1, NULL);
        size_t n = wc_sweep_npoints(sw) * wc_sweep_nvalues(sw);
        double w = worst_rel(sw, f, d, n), wq = worst_rel(sw, q, d, n);
        fprintf(stderr, "sweep: case %zu, %zu points: low-rank vs direct worst %.2g, "
                        "fallbacks %lu; default (%s) %.2g\n",
                c, wc_sweep_npoints(sw), w, fb, wc_sweep_fast(sw) ? "low-rank" : "direct", wq);
        ck_assert_msg(w < 1e-9 && wq < 1e-9, "case %zu: worst relative difference %g, %g", c,
                      w, wq);
        free(f);
        free(d);
        free(q);
        wc_sweep_free(sw);
    }
}
END_TEST

/* A springpot's c and alpha are rank-one changes too (the element's
 * change c (i w)^alpha - c0 (i w)^alpha0 per frequency): the low-rank
 * update of the fractional cushion's k, c and alpha, alone and with the
 * pelvis-seat tissue, equals the direct solve to 1e-9. */
START_TEST(test_springpot_lowrank)
{
    static const char *const one[] = {"cushion.alpha=0.3:1:7", "cushion.c=1e3:2e4:5:log"};
    static const char *const two[] = {"cushion.alpha=0.4:0.9:3", "cushion.k=1e5:4e5:3:log",
                                      "pelvis_seat.k=1e4:5e4:3"};
    wc_model_t *m = tu_model_file("params/foam_fractional.yaml");
    size_t all[12];
    for (size_t i = 0; i < 12; i++)
        all[i] = i;
    const size_t series1[] = {11};
    struct {
        const char *const *vary;
        size_t nv, ns;
    } cases[] = {{one, 1, 1}, {one, 2, 1}, {two, 3, 12}};
    for (size_t c = 0; c < 3; c++) {
        wc_sweep_t *sw = make(m, cases[c].vary, cases[c].nv, WC_SAMPLE_GRID, 0,
                              cases[c].ns == 1 ? series1 : all, cases[c].ns, 0.5, 15, 0.1);
        unsigned long fb = 0;
        ck_assert(wc_sweep_lowrank(sw, NULL));
        double *f = run(sw, WC_SWEEP_LOWRANK, 1, &fb), *d = run(sw, WC_SWEEP_DIRECT, 1, NULL);
        size_t n = wc_sweep_npoints(sw) * wc_sweep_nvalues(sw);
        double w = worst_rel(sw, f, d, n);
        fprintf(stderr, "sweep: springpot case %zu: low-rank vs direct worst %.2g, fallbacks %lu\n",
                c, w, fb);
        ck_assert_msg(w < 1e-9, "case %zu: %g", c, w);
        ck_assert_uint_lt(fb, wc_sweep_npoints(sw)); /* the update did the work */
        free(f);
        free(d);
        wc_sweep_free(sw);
    }
    wc_model_free(m);
}
END_TEST

/* Every kind of parameter is a low-rank change: a body mass (the group's
 * seven masses scale with it) with the cushion, a segment mass of a group
 * whose body mass is set (the ratio moves the other six), the tissue
 * switch (the group's eight links scale); low-rank = direct to 1e-9, and
 * so does the default method, which takes the direct path where the
 * update is dearer (on this 11-mass model, seven elements are).  With the
 * tissue scaled too a body mass moves 15 elements: direct only. */
START_TEST(test_body_mass_fast)
{
    static const char *const bm[] = {"occupant.body_mass=45:130:9",
                                     "cushion.k=2e4:8e5:3:log"};
    static const char *const seg[] = {"pelvis.m=20:30:4"};
    static const char *const st[] = {"occupant.scale_tissue=0:1:2"};
    const size_t series1[] = {11}, all[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
    for (int c = 0; c < 5; c++) {
        wc_model_t *m = tu_model_file("params/foam.yaml");
        if (c == 2 || c == 3)
            ck_assert_int_eq(wc_model_set(m, "occupant.body_mass", 95), WC_OK);
        if (c == 4)
            ck_assert_int_eq(wc_model_set(m, "occupant.scale_tissue", 1), WC_OK);
        const char *const *vary = c == 2 ? seg : c == 3 ? st : bm;
        size_t nv = c == 2 || c == 3 ? 1 : 2, rank = 0;
        wc_sweep_t *sw = make(m, vary, nv, WC_SAMPLE_GRID, 0, c == 1 ? all : series1,
                              c == 1 ? 12 : 1, 0.5, 15, 0.1);
        int low = wc_sweep_lowrank(sw, &rank);
        ck_assert_int_eq(low, c < 4);
        unsigned long fb = 0;
        double *f = run(sw, low ? WC_SWEEP_LOWRANK : WC_SWEEP_FAST, 1, &fb);
        double *q = run(sw, WC_SWEEP_FAST, 1, NULL), *d = run(sw, WC_SWEEP_DIRECT, 1, NULL);
        size_t n = wc_sweep_npoints(sw) * wc_sweep_nvalues(sw);
        double w = worst_rel(sw, f, d, n), wq = worst_rel(sw, q, d, n);
        fprintf(stderr, "sweep: kind case %d: low-rank %d (rank %zu), default %s; vs direct "
                "worst %.2g, %.2g\n", c, low, rank, wc_sweep_fast(sw) ? "low-rank" : "direct",
                w, wq);
        ck_assert_msg(w < 1e-9 && wq < 1e-9, "case %d: worst relative difference %g, %g", c,
                      w, wq);
        free(f);
        free(q);
        free(d);
        wc_sweep_free(sw);
        wc_model_free(m);
    }
}
END_TEST

/* Near-singular updates: a lightly damped two-mass model whose resonance
 * the stiffness sweep moves across the grid frequencies, so Z(w) is nearly
 * singular at some (point, frequency) pairs.  The fast path must still
 * equal the direct one (falling back where the update is unreliable). */
START_TEST(test_near_singular)
{
    wc_model_t *m = tu_model("masses: [{name: a, m: 1}, {name: b, m: 0.5}]\n"
                             "links:\n"
                             "  - {name: g, between: [a, ground], k: 4000, c: 0.01}\n"
                             "  - {name: ab, between: [a, b], k: 2000, c: 0.002}\n"
                             "observables: {ba: {num: b, den: a}}\n");
    static const char *const vary[] = {"ab.k=100:20000:400:log", "ab.c=2e-5:0.002:2"};
    const size_t series[] = {0, 1, 2};
    wc_sweep_t *sw = make(m, vary, 2, WC_SAMPLE_GRID, 0, series, 3, 1, 40, 0.05);
    unsigned long fb = 0;
    double *f = run(sw, WC_SWEEP_LOWRANK, 1, &fb), *d = run(sw, WC_SWEEP_DIRECT, 1, NULL);
    size_t n = wc_sweep_npoints(sw) * wc_sweep_nvalues(sw);
    double w = worst_rel(sw, f, d, n), big = 0;
    for (size_t i = 0; i < n; i++)
        big = fmax(big, d[i]);
    fprintf(stderr, "sweep: near-singular: worst %.2g, fallbacks %lu, largest |T| %.3g\n",
            w, fb, big);
    ck_assert_msg(big > 1e3, "the sweep should cross sharp resonances (max %g)", big);
    ck_assert_msg(w < 1e-9, "worst relative difference %g", w);
    free(f);
    free(d);
    wc_sweep_free(sw);
    /* A nearly undamped absorber (zeta 1.6e-10) tuned exactly to a grid
     * frequency (10 Hz): k_ab = m_b w^2 makes Y_a nearly vanish there, the
     * update cancels, and those (point, frequency) pairs must go to the
     * direct solve. */
    char spec[128];
    double w10 = 2 * M_PI * 10;
    snprintf(spec, sizeof spec, "ab.k=%.17g:3000:2", 0.5 * w10 * w10);
    const char *const tuned[] = {spec, "ab.c=1e-8:0.002:2"};
    sw = make(m, tuned, 2, WC_SAMPLE_GRID, 0, series, 3, 1, 40, 0.5);
    fb = 0;
    f = run(sw, WC_SWEEP_LOWRANK, 1, &fb);
    d = run(sw, WC_SWEEP_DIRECT, 1, NULL);
    n = wc_sweep_npoints(sw) * wc_sweep_nvalues(sw);
    w = worst_rel(sw, f, d, n);
    fprintf(stderr, "sweep: tuned absorber: worst %.2g, fallbacks %lu\n", w, fb);
    ck_assert_msg(fb > 0, "no fallback to the direct solve happened");
    ck_assert_msg(w < 1e-9, "worst relative difference %g", w);
    free(f);
    free(d);
    wc_sweep_free(sw);
    wc_model_free(m);
}
END_TEST

/* The rank-one cases on the foam model: a link, a link to ground, a mass
 * (r1_vary[v], r1_nvary[v] axes), and the series seat / frame (a ratio),
 * 0 and 3 (masses over ground). */
static const char *const r1_link[] = {"cushion.k=1e4:1e6:9:log", "cushion.c=1e2:1e4:7:log"};
static const char *const r1_gnd[] = {"rear_tire_ground.k=2e3:6e4:8:log",
                                     "rear_tire_ground.c=50:5000:5:log"};
static const char *const r1_mass[] = {"pelvis.m=15:45:13"};
static const char *const *const r1_vary[] = {r1_link, r1_gnd, r1_mass};
static const size_t r1_nvary[] = {2, 2, 1}, r1_series[] = {11, 0, 3};

/* The rank-one pass (one element, one series: T = (A + d B) / (C + d D)
 * per frequency) = direct to 1e-9 for every kind of element it takes (a
 * link between masses, a link to ground, which moves the input too, a
 * mass), for a ratio and for a mass over ground (C = 1, D = s), refined
 * and grid-only; on the lightly damped two-mass model for each series
 * alone; and on the absorber tuned to a grid frequency, where the
 * numerator of a (a over ground) and the denominator of b / a cancel: the
 * pass must hand those frequencies to the direct solve. */
START_TEST(test_rank_one_pass)
{
    for (size_t v = 0; v < 3; v++)
        for (size_t s = 0; s < 3; s++)
            for (int grid = 0; grid < 2; grid++) {
                wc_sweep_t *sw = make(tu_foam, r1_vary[v], r1_nvary[v], WC_SAMPLE_GRID, 0,
                                      &r1_series[s], 1, 0.5, 15, 0.05);
                wc_sweep_set_peak_grid(sw, grid);
                size_t rank = 0;
                ck_assert(wc_sweep_lowrank(sw, &rank));
                ck_assert_uint_eq(rank, 1);
                double *f = run(sw, WC_SWEEP_LOWRANK, 1, NULL),
                       *d = run(sw, WC_SWEEP_DIRECT, 1, NULL);
                double w = worst_rel(sw, f, d, wc_sweep_npoints(sw) * wc_sweep_nvalues(sw));
                ck_assert_msg(w < 1e-9, "axes %zu, series %zu, grid %d: worst %g", v,
                              r1_series[s], grid, w);
                free(f);
                free(d);
                wc_sweep_free(sw);
            }
    wc_model_t *m = tu_model("masses: [{name: a, m: 1}, {name: b, m: 0.5}]\n"
                             "links:\n"
                             "  - {name: g, between: [a, ground], k: 4000, c: 0.01}\n"
                             "  - {name: ab, between: [a, b], k: 2000, c: 0.002}\n"
                             "observables: {ba: {num: b, den: a}}\n");
    char spec[128];
    double w10 = 2 * M_PI * 10;
    snprintf(spec, sizeof spec, "ab.k=%.17g:3000:2", 0.5 * w10 * w10);
    static const char *const sharp[] = {"ab.k=100:20000:400:log", "ab.c=2e-5:0.002:2"};
    const char *const tuned[] = {spec, "ab.c=1e-8:0.002:2"};
    for (int c = 0; c < 2; c++)
        for (size_t s = 0; s < 3; s++)
            for (int grid = 0; grid < 2; grid++) {
                wc_sweep_t *sw = make(m, c ? tuned : sharp, 2, WC_SAMPLE_GRID, 0, &s, 1, 1,
                                      40, c ? 0.5 : 0.05);
                wc_sweep_set_peak_grid(sw, grid);
                unsigned long fb = 0;
                double *f = run(sw, WC_SWEEP_LOWRANK, 1, &fb),
                       *d = run(sw, WC_SWEEP_DIRECT, 1, NULL);
                double w = worst_rel(sw, f, d, wc_sweep_npoints(sw) * wc_sweep_nvalues(sw));
                ck_assert_msg(w < 1e-9, "%s, series %zu, grid %d: worst %g",
                              c ? "tuned" : "sharp", s, grid, w);
                if (c && s != 1)
                    ck_assert_msg(fb > 0, "tuned, series %zu: no fallback", s);
                free(f);
                free(d);
                wc_sweep_free(sw);
            }
    wc_model_free(m);
}
END_TEST

/* A sweep (shard of shards) run batched and one by one: status, message, points done and
 * every value (bit for bit); returns the batched run's refinements from
 * batches, and the error message ("" for none) into message[size]. */
static unsigned long same_unbatched(wc_sweep_t *sw, size_t threads, size_t shard,
                                    size_t shards, const char *what, char *message,
                                    size_t size)
{
    size_t n = wc_sweep_npoints(sw) * wc_sweep_nvalues(sw), done[2];
    double *out[2];
    int status[2];
    char msg[2][512];
    unsigned long batched = 0, fb[2];
    for (int u = 0; u < 2; u++) {
        out[u] = malloc(n * sizeof *out[u]);
        ck_assert_ptr_nonnull(out[u]);
        memset(out[u], 0, n * sizeof *out[u]);
        wc_sweep_set_unbatched(sw, u);
        status[u] = wc_sweep_run(sw, WC_SWEEP_LOWRANK, threads, shard, shards, out[u],
                                 &done[u], &fb[u], NULL);
        snprintf(msg[u], sizeof msg[u], "%s", status[u] ? wc_error_message() : "");
        if (u == 0)
            batched = wc_sweep_batched(sw);
        else
            ck_assert_uint_eq(wc_sweep_batched(sw), 0);
    }
    ck_assert_msg(status[0] == status[1], "%s: status %d batched, %d one by one", what,
                  status[0], status[1]);
    ck_assert_msg(!strcmp(msg[0], msg[1]), "%s: '%s' batched, '%s' one by one", what,
                  msg[0], msg[1]);
    ck_assert_uint_eq(done[0], done[1]);
    ck_assert_uint_eq(fb[0], fb[1]);
    size_t nv = wc_sweep_nvalues(sw);
    for (size_t i = 0; i < done[0] * nv; i++)
        ck_assert_msg(!memcmp(&out[0][i], &out[1][i], sizeof out[0][i]),
                      "%s: point %zu value %zu: %.17g batched, %.17g one by one", what,
                      i / nv, i % nv, out[0][i], out[1][i]);
    free(out[0]);
    free(out[1]);
    snprintf(message, size, "%s", msg[0]);
    return batched;
}

/* The refinements' first solves in batches of four systems (SIMD lanes)
 * give the one-by-one numbers to the bit, with their errors at the same
 * point: links, a link to ground and a mass, a ratio and a mass series,
 * one and two threads, point counts that leave a short last group, lanes
 * whose pivots fail the sparse test (the tuned absorber's), a ratio
 * whose grid has many maxima, and a point that fails in the grid or in
 * its refinement. */
#define CHAIN_YAML "masses: [{name: a, m: 10}, {name: b, m: 8}, {name: c, m: 6},\n" \
                        "  {name: d, m: 4}, {name: e, m: 2}, {name: f, m: 0.5},\n" \
                        "  {name: h, m: 0.5}]\n" \
                        "links:\n" \
                        "  - {name: g, between: [a, ground], k: 40000, c: %g}\n" \
                        "  - {name: ab, between: [a, b], k: 30000, c: %g}\n" \
                        "  - {name: bc, between: [b, c], k: 20000, c: %g}\n" \
                        "  - {name: cd, between: [c, d], k: 10000, c: %g}\n" \
                        "  - {name: de, between: [d, e], k: 5000, c: 10}\n" \
                        "  - {name: ef, between: [e, f], k: 1973.9208802178716, c: %g}\n" \
                        "  - {name: hg, between: [h, ground], k: 1973.9208802178716, c: 0.5}\n" \
                        "observables: {fe: {num: f, den: e}}\n"

START_TEST(test_batched_refinements)
{
    char what[128], msg[512];
    for (size_t v = 0; v < 3; v++)
        for (size_t s = 0; s < 3; s++)
            for (size_t t = 1; t <= 2; t++) {
                wc_sweep_t *sw = make(tu_foam, r1_vary[v], r1_nvary[v], WC_SAMPLE_GRID, 0,
                                      &r1_series[s], 1, 0.5, 15, 0.05);
                snprintf(what, sizeof what, "axes %zu, series %zu, %zu threads", v,
                         r1_series[s], t);
                unsigned long b = same_unbatched(sw, t, 0, 1, what, msg, sizeof msg);
                ck_assert_msg(b >= wc_sweep_npoints(sw) / 2, "%s: %lu batched", what, b);
                wc_sweep_free(sw);
            }
    /* a chain of six (sparse) with a lightly damped leaf f and an
       isolated mass h on a spring tuned to 10 Hz: sharp ratio peaks; and
       with c = 0 at every third point (the first of the whole sweep and
       the second of shard 1 of 2) an unbounded resonance found in the
       refinement (de.c: every c is then 0) or a singular grid solve
       (hg.c: h's mode is on the grid) */
    char yaml[1024];
    snprintf(yaml, sizeof yaml, CHAIN_YAML, 200.0, 100.0, 50.0, 30.0, 0.02);
    wc_model_t *m = tu_model(yaml);
    static const char *const leaf[] = {"ef.k=1900:2050:7", "ef.c=0.005:0.05:5:log"};
    static const char *const chain_series[] = {"fe", "a", "f", "h"};
    for (size_t s = 0; s < 4; s++) {
        size_t q = wc_series_find(m, chain_series[s]);
        wc_sweep_t *sw = make(m, leaf, 2, WC_SAMPLE_GRID, 0, &q, 1, 9, 11, 0.002);
        snprintf(what, sizeof what, "chain, %s", chain_series[s]);
        unsigned long b = same_unbatched(sw, 1, 0, 1, what, msg, sizeof msg);
        ck_assert_msg(b >= wc_sweep_npoints(sw) / 2, "%s: %lu batched", what, b);
        wc_sweep_free(sw);
    }
    wc_model_free(m);
    snprintf(yaml, sizeof yaml, CHAIN_YAML, 0.0, 0.0, 0.0, 0.0, 0.0);
    m = tu_model(yaml);
    static const char *const undamped[] = {"ef.k=1900:2050:4", "de.c=0:10:3"};
    static const char *const singular[] = {"hg.k=1973.9208802178716:2500:4", "hg.c=0:1:3"};
    const char *const *uvary[] = {undamped, singular};
    for (int c = 0; c < 2; c++) {
        size_t q = wc_series_find(m, c ? "h" : "b");
        wc_sweep_t *sw = make(m, uvary[c], 2, WC_SAMPLE_GRID, 0, &q, 1, 9, 11, 0.002);
        snprintf(what, sizeof what, "%s", c ? "singular" : "undamped");
        same_unbatched(sw, 1, 0, 1, what, msg, sizeof msg); /* point 0 */
        ck_assert_msg(strstr(msg, "sweep point 0:") != NULL, "%s: '%s'", what, msg);
        same_unbatched(sw, 1, 1, 2, what, msg, sizeof msg); /* its second point */
        ck_assert_msg(strstr(msg, "sweep point 3:") != NULL, "%s: '%s'", what, msg);
        wc_sweep_free(sw);
    }
    wc_model_free(m);
}
END_TEST

/* Grid points: the first axis is slowest, ends are exact, log spacing. */
START_TEST(test_grid_order)
{
    wc_model_t *m = tu_foam;
    static const char *const vary[] = {"cushion.k=1e4:1e6:3:log", "cushion.c=100:300:3"};
    const size_t series[] = {11};
    wc_sweep_t *sw = make(m, vary, 2, WC_SAMPLE_GRID, 0, series, 1, 0.5, 15, 0.5);
    ck_assert_uint_eq(wc_sweep_npoints(sw), 9);
    ck_assert_uint_eq(wc_sweep_nvalues(sw), 4);
    ck_assert_double_eq(wc_sweep_value(sw, 0, 0), 1e4);
    ck_assert_double_eq_tol(wc_sweep_value(sw, 3, 0), 1e5, 1e-6);
    ck_assert_double_eq(wc_sweep_value(sw, 8, 0), 1e6);
    ck_assert_double_eq(wc_sweep_value(sw, 1, 1), 200);
    ck_assert_double_eq(wc_sweep_value(sw, 5, 1), 300);
    /* f1 matches a direct eigen solve at that point */
    double *out = run(sw, WC_SWEEP_FAST, 2, NULL);
    ck_assert_int_eq(wc_model_set(m, "cushion.k", 1e6), WC_OK);
    wc_system_t *s = tu_system(m);
    wc_modes_t *md = NULL;
    ck_assert_int_eq(wc_modes_alloc(s->n, &md), WC_OK);
    ck_assert_int_eq(wc_modes_undamped(md, s), WC_OK);
    ck_assert_double_eq_tol(out[8 * 4 + 3], gsl_vector_get(md->freq_hz, 0), 1e-12);
    wc_modes_free(md);
    wc_system_free(s);
    free(out);
    wc_sweep_free(sw);
}
END_TEST

/* Latin hypercube: each axis has exactly one sample in each of the N
 * equal-probability strata; reproducible from the seed. */
START_TEST(test_lhs)
{
    wc_model_t *m = tu_foam;
    static const char *const vary[] = {"cushion.k=1e4:1e6:log", "cushion.c=100:1000"};
    const size_t series[] = {11}, N = 50;
    wc_sweep_t *sw = make(m, vary, 2, WC_SAMPLE_LHS, N, series, 1, 0.5, 15, 0.5);
    wc_sweep_t *sw2 = make(m, vary, 2, WC_SAMPLE_LHS, N, series, 1, 0.5, 15, 0.5);
    ck_assert_uint_eq(wc_sweep_npoints(sw), N);
    int seen[2][50] = {{0}};
    for (size_t p = 0; p < N; p++) {
        double k = wc_sweep_value(sw, p, 0), c = wc_sweep_value(sw, p, 1);
        ck_assert_double_eq(k, wc_sweep_value(sw2, p, 0));
        ck_assert_double_eq(c, wc_sweep_value(sw2, p, 1));
        size_t sk = (size_t) (N * log(k / 1e4) / log(100.0));
        size_t sc = (size_t) (N * (c - 100) / 900);
        ck_assert_uint_lt(sk, N);
        ck_assert_uint_lt(sc, N);
        seen[0][sk]++;
        seen[1][sc]++;
    }
    for (size_t i = 0; i < N; i++) {
        ck_assert_int_eq(seen[0][i], 1);
        ck_assert_int_eq(seen[1][i], 1);
    }
    wc_sweep_free(sw2);
    wc_sweep_free(sw);
    sw = make(m, vary, 2, WC_SAMPLE_RANDOM, 20, series, 1, 0.5, 15, 0.5);
    for (size_t p = 0; p < 20; p++) {
        double k = wc_sweep_value(sw, p, 0);
        ck_assert(k >= 1e4 && k <= 1e6);
    }
    wc_sweep_free(sw);
}
END_TEST

/* Rows do not depend on threads; shards are the points p = I mod N. */
START_TEST(test_threads_and_shards)
{
    wc_model_t *m = tu_foam;
    static const char *const vary[] = {"cushion.k=1e4:1e6:20:log", "cushion.c=1e2:1e4:13:log"};
    const size_t series[] = {11};
    wc_sweep_t *sw = make(m, vary, 2, WC_SAMPLE_GRID, 0, series, 1, 0.5, 15, 0.05);
    size_t np = wc_sweep_npoints(sw), nv = wc_sweep_nvalues(sw);
    double *a = run(sw, WC_SWEEP_FAST, 1, NULL), *b = run(sw, WC_SWEEP_FAST, 3, NULL);
    ck_assert_int_eq(memcmp(a, b, np * nv * sizeof *a), 0);
    double *sh = malloc(np * nv * sizeof *sh);
    for (size_t i = 0; i < 4; i++) {
        size_t done = 0;
        ck_assert_int_eq(wc_sweep_run(sw, WC_SWEEP_FAST, 2, i, 4, sh, &done, NULL, NULL),
                         WC_OK);
        for (size_t k = 0; k < done; k++)
            ck_assert_int_eq(memcmp(sh + k * nv, a + (i + 4 * k) * nv, nv * sizeof *a), 0);
        ck_assert_uint_eq(done, (np - i + 3) / 4);
    }
    ck_assert_int_eq(wc_sweep_run(sw, WC_SWEEP_FAST, 1, 4, 4, sh, NULL, NULL, NULL),
                     WC_EINPUT);
    free(sh);
    free(a);
    free(b);
    wc_sweep_free(sw);
}
END_TEST

START_TEST(test_bad_axes)
{
    wc_model_t *m = tu_foam;
    wc_sweep_axis_t ax;
    const struct {
        const char *spec, *msg;
    } bad[] = {
        {"cushion.k", "expected PATH=LO:HI:N[:log]"},
        {"cushion.k=1:2", "expected PATH=LO:HI:N[:log]"},
        {"cushion.k=1:x:3", "--vary cushion.k=1:x:3: LO and HI must be finite numbers"},
        {"cushion.k=5:1:3", "--vary cushion.k=5:1:3: cushion.k: the range's end 1 is below its start 5"},
        {"cushion.k=0:1:3:log", "cushion.k: a log axis needs a start > 0, got 0"},
        {"cushion.k=-1:1:3", "cushion.k must be >= 0, got -1"},
        {"head.m=0:1:3", "head.m must be > 0, got 0"},
        {"occupant.body_mass=0:100:3", "occupant.body_mass must be > 0, got 0"},
        {"cushion.k=1:2:3:log:x", "too many fields"},
        {"cushion.k=1:2:log:1", "'log' comes last"},
        {"cushion.k=1:2:3:", "field 4 is empty"},
        {"cushion.k=1::3", "field 2 is empty"},
        {"cushion.k=1:2:0", "N must be a positive integer"},
        {"nothing.k=1:2:3", "unknown path 'nothing.k'"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        ck_assert_int_eq(wc_cli_axis(m, bad[i].spec, 1, &ax), WC_EINPUT);
        ck_assert_msg(strstr(wc_error_message(), bad[i].msg), "%s: %s", bad[i].spec,
                      wc_error_message());
    }
    /* the engine's own messages name the quantities */
    ck_assert_int_eq(wc_sweep_axis_init(m, "cushion.k", 5, 1, 3, 0, &ax), WC_EINPUT);
    ck_assert_str_eq(wc_error_message(), "cushion.k: the range's end 1 is below its start 5");
    ck_assert_int_eq(wc_sweep_axis_init(m, "cushion.c", 1, 2, 0, 0, &ax), WC_EINPUT);
    ck_assert_str_eq(wc_error_message(), "cushion.c: an axis needs at least 1 point");
    ck_assert_int_eq(wc_sweep_axis_init(m, "cushion.c", 1, INFINITY, 2, 0, &ax), WC_EINPUT);
    ck_assert_ptr_null(ax.path);
    /* taking both tire stiffnesses to 0 leaves no path to ground */
    wc_sweep_axis_t axes[2];
    wc_grid_t g;
    wc_sweep_t *sw = NULL;
    size_t series[] = {11};
    /* a switch is varied over 0 and 1 on a grid, nothing else */
    ck_assert_int_eq(wc_grid_step(&g, 1, 2, 0.5), WC_OK);
    const char *const sw_bad[] = {"occupant.scale_tissue=0:1:3",
                                  "occupant.scale_tissue=0:0.5:2"};
    for (size_t i = 0; i < 2; i++) {
        ck_assert_int_eq(wc_cli_axis(m, sw_bad[i], 1, &axes[0]), WC_OK);
        ck_assert_int_eq(wc_sweep_alloc(m, axes, 1, WC_SAMPLE_GRID, 0, 1, series, 1, &g, &sw),
                         WC_EINPUT);
        ck_assert_str_eq(wc_error_message(), "occupant.scale_tissue is a switch (0 or 1): "
                                             "vary it from 0 to 1 on 2 points of a grid");
    }
    ck_assert_int_eq(wc_cli_axis(m, "occupant.scale_tissue=0:1", 0, &axes[0]), WC_OK);
    ck_assert_int_eq(wc_sweep_alloc(m, axes, 1, WC_SAMPLE_LHS, 4, 1, series, 1, &g, &sw),
                     WC_EINPUT);
    wc_grid_clear(&g);
    ck_assert_int_eq(wc_cli_axis(m, "front_tire_ground.k=0:1e4:2", 1, &axes[0]), WC_OK);
    ck_assert_int_eq(wc_cli_axis(m, "rear_tire_ground.k=0:1e4:2", 1, &axes[1]), WC_OK);
    ck_assert_int_eq(wc_grid_step(&g, 1, 2, 0.5), WC_OK);
    ck_assert_int_eq(wc_sweep_alloc(m, axes, 2, WC_SAMPLE_GRID, 0, 1, series, 1, &g, &sw),
                     WC_EINPUT);
    ck_assert_msg(strstr(wc_error_message(), "no path of links with k > 0"), "%s",
                  wc_error_message());
    wc_grid_clear(&g);
}
END_TEST

/* Sweep rows carry the peak wc_peaks_find gives for that point's model:
 * |T| to 1e-10, its frequency to 1e-7 (a flat peak is located only to
 * about sqrt(eps) of its width), for every series of the shipped model
 * over a cushion k x c grid and a Latin hypercube of four kinds of
 * parameter, fast and direct. */
START_TEST(test_refined_equals_peaks)
{
    static const char *const kc[] = {"cushion.k=1e4:1e6:5:log", "cushion.c=1e2:1e4:4:log"};
    static const char *const mix[] = {"cushion.k=2e4:8e5:log", "pelvis.m=15:45",
                                      "rear_tire_ground.k=2e3:6e4:log",
                                      "abdomen_pelvis.c=50:800"};
    size_t all[12];
    for (size_t s = 0; s < 12; s++)
        all[s] = s;
    double worst_p = 0, worst_f = 0;
    for (int c = 0; c < 2; c++) {
        wc_model_t *m = tu_model_file("params/foam.yaml");
        wc_sweep_t *sw = c ? make(m, mix, 4, WC_SAMPLE_LHS, 6, all, 12, 0.5, 15, 0.05)
                           : make(m, kc, 2, WC_SAMPLE_GRID, 0, all, 12, 0.5, 15, 0.05);
        size_t np = wc_sweep_npoints(sw), nv = wc_sweep_nvalues(sw), na = c ? 4 : 2;
        for (int method = 0; method < 2; method++) {
            double *out = run(sw, method ? WC_SWEEP_DIRECT : WC_SWEEP_FAST, 2, NULL);
            wc_grid_t g;
            ck_assert_int_eq(wc_grid_step(&g, 0.5, 15, 0.05), WC_OK);
            for (size_t p = 0; p < np; p++) {
                wc_model_t *q = NULL;
                ck_assert_int_eq(wc_model_copy(m, &q), WC_OK);
                for (size_t a = 0; a < na; a++) {
                    const char *spec = c ? mix[a] : kc[a];
                    char path[64];
                    snprintf(path, sizeof path, "%.*s", (int) (strchr(spec, '=') - spec), spec);
                    ck_assert_int_eq(wc_model_set(q, path, wc_sweep_value(sw, p, a)), WC_OK);
                }
                wc_system_t *sy = tu_system(q);
                wc_frf_t *f = NULL;
                wc_peak_t pk[12];
                ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, sy, &f), WC_OK);
                ck_assert_int_eq(wc_peaks_find(f, q, &g, pk), WC_OK);
                for (size_t s = 0; s < 12; s++) {
                    const double *v = out + p * nv + 3 * s;
                    double ep = fabs(v[0] - pk[s].peak) / pk[s].peak;
                    double ef = fabs(v[1] - pk[s].freq_hz) / pk[s].freq_hz;
                    worst_p = fmax(worst_p, ep);
                    worst_f = fmax(worst_f, ef);
                    ck_assert_msg(ep < 1e-10 && ef < 1e-7,
                                  "case %d method %d point %zu series %zu: sweep %.15g at "
                                  "%.12g Hz, peaks %.15g at %.12g Hz", c, method, p, s,
                                  v[0], v[1], pk[s].peak, pk[s].freq_hz);
                }
                wc_frf_free(f);
                wc_system_free(sy);
                wc_model_free(q);
            }
            wc_grid_clear(&g);
            free(out);
        }
        wc_sweep_free(sw);
        wc_model_free(m);
    }
    fprintf(stderr, "sweep: refined = peaks: worst %.2g (peak), %.2g (frequency)\n",
            worst_p, worst_f);
}
END_TEST

/* A resonance far narrower than the grid step and hidden from it: a 3 Hz
 * resonance (zeta 0.02, |T| about 25) dominates the grid, and a light
 * mass (1/100) on it, damped to zeta about 1e-5, is tuned by a sweep of
 * its stiffness across 10-13 Hz, where its peak (thousands) lies between
 * the points of a 0.5 Hz grid.  Every row has the exact peak (to 1e-8;
 * long double scan and golden sections of the closed form), where the grid
 * maximum is far low. */
START_TEST(test_narrow_in_sweep)
{
    char yaml[320];
    double k1 = 4 * M_PI * M_PI * 9, c1 = 2 * 0.02 * 2 * M_PI * 3, c2 = 1.5e-5;
    snprintf(yaml, sizeof yaml,
             "masses: [{name: a, m: 1}, {name: b, m: 0.01}]\n"
             "links:\n"
             "  - {name: g, between: [a, ground], k: %.17g, c: %.17g}\n"
             "  - {name: ab, between: [a, b], k: 58, c: %.17g}\n", k1, c1, c2);
    wc_model_t *m = tu_model(yaml);
    static const char *const vary[] = {"ab.k=40:70:7"};
    const size_t series[] = {1};
    wc_sweep_t *sw = make(m, vary, 1, WC_SAMPLE_GRID, 0, series, 1, 0.5, 15, 0.5);
    double *fast = run(sw, WC_SWEEP_FAST, 1, NULL);
    wc_sweep_set_peak_grid(sw, 1);
    double *grid = run(sw, WC_SWEEP_FAST, 1, NULL);
    size_t nv = wc_sweep_nvalues(sw);
    double worst = 0, low = 1;
    for (size_t p = 0; p < wc_sweep_npoints(sw); p++) {
        double par[6] = {k1, wc_sweep_value(sw, p, 0), c1, c2, 1, 0.01};
        long double at;
        double T = (double) tu_two_mass_peak(par, 2 * M_PI * 0.5L, 2 * M_PI * 15.0L, &at);
        double e = fabs(fast[p * nv] - T) / T;
        worst = fmax(worst, e);
        low = fmin(low, grid[p * nv] / T);
        ck_assert_msg(e < 1e-8, "point %zu: sweep %.15g, exact %.15g", p, fast[p * nv], T);
    }
    fprintf(stderr, "sweep: narrow resonance: worst %.2g of the exact peak; the grid "
            "maximum was as low as %.2g of it\n", worst, low);
    ck_assert_msg(low < 0.1, "the grid should miss these peaks (%g)", low);
    free(fast);
    free(grid);
    wc_sweep_free(sw);
    wc_model_free(m);
}
END_TEST

Suite *sweep_suite(void)
{
    Suite *s = suite_create("sweep");
    TCase *tc0 = tcase_create("core");
    tcase_set_timeout(tc0, 60);
    tcase_add_checked_fixture(tc0, tu_foam_setup, tu_foam_teardown);
    tcase_add_test(tc0, test_fast_equals_direct);
    tcase_add_test(tc0, test_springpot_lowrank);
    tcase_add_test(tc0, test_body_mass_fast);
    tcase_add_test(tc0, test_grid_order);
    tcase_add_test(tc0, test_lhs);
    tcase_add_test(tc0, test_threads_and_shards);
    tcase_add_test(tc0, test_refined_equals_peaks);
    tcase_add_test(tc0, test_narrow_in_sweep);
    suite_add_tcase(s, tc0);
    TCase *tc1 = tcase_create("limits");
    tcase_set_timeout(tc1, 60);
    tcase_add_checked_fixture(tc1, tu_foam_setup, tu_foam_teardown);
    tcase_add_test(tc1, test_near_singular);
    tcase_add_test(tc1, test_rank_one_pass);
    tcase_add_test(tc1, test_batched_refinements);
    suite_add_tcase(s, tc1);
    TCase *tc2 = tcase_create("errors");
    tcase_set_timeout(tc2, 60);
    tcase_add_checked_fixture(tc2, tu_foam_setup, tu_foam_teardown);
    tcase_add_test(tc2, test_bad_axes);
    suite_add_tcase(s, tc2);
    return s;
}
