/* sweep_internal.h: what the sweep's files share (sweep.c: designs and
 * set-up; sweep_lowrank.c: the Woodbury fast path's precomputation and
 * update; sweep_run.c: per-point work and threads).  Not installed; the
 * wci_ names are not exported from the library. */
#ifndef WC_SWEEP_INTERNAL_H
#define WC_SWEEP_INTERNAL_H

#include <complex.h>

#include "sweep.h"

#define COND_TOL 1e-6   /* r x r pivots below this (relative): direct */
#define CANCEL_TOL 1e-6 /* |Y| below this of its terms: direct */
#define BLOCK 64        /* points a thread takes at a time */

typedef double complex cplx;

typedef struct {
    int mass;         /* 1: a mass, 0: a link */
    size_t index;     /* mass or link index */
    size_t a, b;      /* e = e_a - e_b (b = WC_GROUND: e = e_a) */
    int ground;       /* a link to ground: F changes too (g = 1) */
    double k0, c0, m0; /* base values */
    int pot;          /* a fractional link: its c is a springpot's, the
                         change c (i w)^alpha - c0 (i w)^alpha0 */
    double alpha0;    /* base order of the springpot */
} element_t;

struct wc_sweep {
    wc_model_t *model;     /* private copy, base values */
    size_t naxes;
    wc_sweep_axis_t *axis;
    size_t npoints;
    double *values;        /* npoints x naxes */
    size_t nseries;
    size_t *series;
    wc_grid_t grid;
    size_t nel;
    element_t el[WC_SWEEP_MAX_ELEMENTS];
    int fast_ok;           /* the low-rank update applies (few elements) */
    int fast;              /* ... and is cheaper than the direct solve */
    size_t nrows;          /* masses the series need */
    size_t row_mass[2 * WC_SWEEP_MAX_SERIES];
    size_t *snum, *sden;   /* per series: row of num, row of den or -1 */
    int km_axis[WC_SWEEP_MAX_AXES]; /* axis changes K or M */
    /* per frequency, fast path */
    cplx *Y0;              /* nf x nrows */
    cplx *U;               /* nf x nrows x nel */
    cplx *S;               /* nf x nel x nel */
    cplx *W;               /* nf x nel */
    double *r1;            /* R1_STRIDE x r1n: rank 1, one series, by field
                              (field f at frequency k: r1[f r1n + k], see below) */
    size_t r1n;            /* nf rounded up to R1_LANES, the padding the last
                              frequency's copies */
    int precomputed;
    int peak_grid;         /* 1: rows carry the raw grid maximum */
    int unbatched;         /* 1: no batched refinements (sweep_run.c) */
    unsigned long batched; /* the last run's refinements from a batch */
};

/* Rank 1, one series: the update as a ratio of two affine functions of
 * the element's change d = dk - omega^2 dm + i omega dc,
 *   T = (A + d B) / (C + d D),
 * (Sherman-Morrison: (1 + d s) Y_q = Y0_q + d (Y0_q s - u_q w), plus d u_q
 * for a link to ground, whose d also moves the input; a series over
 * ground has C = 1, D = s), per frequency omega, omega^2, A, B, C, D and
 * |A|^2, |B|^2, |C|^2, |D|^2 (the cancellation tests' scales), each field
 * contiguous over the frequencies for a vectorised pass. */
#define R1_LANES 4
enum { R1_OM, R1_OM2, R1_AR, R1_AI, R1_BR, R1_BI, R1_CR, R1_CI, R1_DR, R1_DI,
       R1_A2, R1_B2, R1_C2, R1_D2, R1_STRIDE };

/* The low-rank precomputation, once per sweep: Y0, U = Z0^-1 E, S, w per
 * frequency (and the rank-1 table).  Returns WC_OK or WC_EFAIL. */
int wci_sweep_precompute(wc_sweep_t *sw);

/* The update at grid frequency k for element changes dk, dc, dm (for a
 * springpot element, dc and da hold the point's c and alpha, not changes):
 * |T|^2 of each series into mag2, T's real and imaginary parts (its phase)
 * into re, im.  Returns 1 where the update is unreliable (solve
 * directly). */
int wci_sweep_fast_at(const wc_sweep_t *sw, size_t k, const double *dk, const double *dc,
                      const double *dm, const double *da, double *mag2, double *re,
                      double *im);

/* The low-rank update serves method: WC_SWEEP_FAST where it is cheaper,
 * WC_SWEEP_LOWRANK wherever it applies. */
static inline int wci_sweep_uses_lowrank(const wc_sweep_t *sw, wc_sweep_method_t method)
{
    return (method == WC_SWEEP_FAST && sw->fast) ||
           (method == WC_SWEEP_LOWRANK && sw->fast_ok);
}

/* Per-point work for wci_sweep_each: init(ctx, model, &tls) once per
 * thread on its copy of the model (tls: that thread's workspace, freed by
 * fini even after a failed init), point(ctx, tls, model, r) for run r with
 * the point's axis values set in model. */
typedef struct {
    int (*init)(void *ctx, wc_model_t *model, void **tls);
    int (*point)(void *ctx, void *tls, wc_model_t *model, size_t r);
    void (*fini)(void *tls);
} wci_sweep_ops_t;

/* Runs ops on the points first, first + stride, ... (nruns of them) on
 * threads (0: one per core), progress(r, 0) as run r is taken.  Returns
 * WC_OK or the first failure with its message. */
int wci_sweep_each(const wc_sweep_t *sw, size_t first, size_t stride, size_t nruns,
                   size_t threads, void (*progress)(size_t done, size_t total),
                   const wci_sweep_ops_t *ops, void *ctx);

#endif
