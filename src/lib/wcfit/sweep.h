/* sweep.h: parameter studies: peak transmissibility and its frequency, and
 * the lowest undamped natural frequency, at many parameter points.
 *
 * Points are a Cartesian grid over the varied axes (first axis slowest) or
 * N samples of their ranges (Latin hypercube or uniform; log-uniform on
 * log axes) drawn from a seeded generator, so every point and its index are
 * fixed before any is computed: rows do not depend on threads or shards.
 *
 * Fast path: varying a few links or masses changes Z(w) by a low-rank term,
 *   Z = Z0 + E D(w) E^T,  F = F0 + E D(w) g,
 * one column of E per varied element (e_a - e_b for a link, e_a for a link
 * to ground, with g_j = 1, e_i for a mass), D = diag(dk + i w dc - w^2 dm).
 * With U = Z0^-1 E, S = E^T U, w0 = E^T Y0 computed once per frequency, the
 * Woodbury identity gives
 *   Y = Y0 + U (D g - x),  (I + D S) x = D (w0 + S D g),
 * an r x r solve per point and frequency (Hager, SIAM Review 31(2), 1989).
 * A point falls back to the direct solve where that r x r system is
 * ill-conditioned or the update cancels.
 *
 * Threads: a wc_sweep_t is one caller's; wc_sweep_run starts threads
 * of its own. */
#ifndef WC_SWEEP_H
#define WC_SWEEP_H

#include <stddef.h>

#include "grid.h"
#include "model.h"
#include "ride.h"
#include "passage.h"
#include "surface.h"

#ifdef __cplusplus
extern "C" {
#endif

#define WC_SWEEP_MAX_AXES 64
#define WC_SWEEP_MAX_SERIES 64    /* observables and masses per sweep */
#define WC_SWEEP_MAX_ELEMENTS 8   /* more varied elements: direct path */
#define WC_SWEEP_MAX_POINTS 100000000UL   /* hard limit */
#define WC_SWEEP_MAX_THREADS 256          /* threads wc_sweep_run starts at most */
#define WC_SWEEP_DEFAULT_POINTS 10000000UL /* wcfit sweep's, --max-points */

typedef struct {
    char *path;          /* owned */
    wc_param_ref_t ref;  /* into the sweep's model */
    double lo, hi;       /* range, same unit as the parameter */
    size_t n;            /* grid points on this axis (1 when sampling) */
    int logscale;        /* log spacing / log-uniform sampling */
} wc_sweep_axis_t;

/* GRID: the axes' Cartesian grid; LHS, RANDOM: nsamples points; SOBOL,
 * MORRIS: the sensitivity designs of sens.h for nsamples base samples or
 * trajectories (wc_sens_runs points), mapped onto the axes. */
typedef enum {
    WC_SAMPLE_GRID,
    WC_SAMPLE_LHS,
    WC_SAMPLE_RANDOM,
    WC_SAMPLE_SOBOL,
    WC_SAMPLE_MORRIS
} wc_sample_t;

/* FAST: the low-rank update where it applies and costs less than the
 * sparse direct solve; DIRECT: every point solved in full; LOWRANK: the
 * update wherever it applies (tests, benchmarks). */
typedef enum { WC_SWEEP_FAST, WC_SWEEP_DIRECT, WC_SWEEP_LOWRANK } wc_sweep_method_t;

typedef struct wc_sweep wc_sweep_t;

/* Checks that model is still a model (wc_model_check) at the corner of
 * the ranges of axes (n of them, paths resolved in model) where every
 * stiffness range that starts at 0 is at 0 (a stiffness of 0 may cut a
 * mass from the ground) and every Maxwell branch's k1 range is at its end
 * and c1 range at its start (the largest relaxation rate k1/c1).  The one
 * domain check of a range beyond each value's own (wc_sweep_axis_init);
 * sweeps, sensitivity and designs call it.  model is changed during the
 * call and restored.  Returns WC_OK or WC_EINPUT naming the ranges. */
int wc_sweep_axes_check(wc_model_t *model, const wc_sweep_axis_t *axes, size_t n);

/* Sets axis to vary path (resolved in model; copied) from lo to hi on n
 * points (1 when sampling), log-spaced when logscale, checked against the
 * parameter's domain (the same as wc_model_set's).  On failure nothing is
 * left to free.  Returns WC_OK, WC_EINPUT or WC_EFAIL. */
int wc_sweep_axis_init(wc_model_t *model, const char *path, double lo, double hi,
                       size_t n, int logscale, wc_sweep_axis_t *axis);

/* Sets up a sweep of model (borrowed, not changed) over axes[naxes] (taken
 * over: the sweep frees their paths), with points from sample (nsamples
 * points and seed for LHS and random), on series[nseries] (wc_series_count
 * order) over grid (copied).  Returns WC_OK, WC_EINPUT or WC_EFAIL. */
int wc_sweep_alloc(wc_model_t *model, wc_sweep_axis_t *axes, size_t naxes,
                   wc_sample_t sample, size_t nsamples, unsigned long seed,
                   const size_t *series, size_t nseries, const wc_grid_t *grid,
                   wc_sweep_t **out);

void wc_sweep_free(wc_sweep_t *sweep);

/* grid_only = 1: rows carry the raw grid maximum and its grid frequency
 * (faster, up to a few per cent low), not the refined peak (default). */
void wc_sweep_set_peak_grid(wc_sweep_t *sweep, int grid_only);

/* one_by_one = 1: every refinement solves alone.  By default the refined
 * peaks of a one-element, one-series sweep on the low-rank path solve the
 * first step of four points' refinements at once in SIMD lanes, with the
 * same numbers to the bit (tests compare the two). */
void wc_sweep_set_unbatched(wc_sweep_t *sweep, int one_by_one);

/* How many refinements of the last wc_sweep_run started from a batched
 * solve (0 where none applied or wc_sweep_set_unbatched asked so). */
unsigned long wc_sweep_batched(const wc_sweep_t *sweep);

/* Number of points, and the value of axis a at point p. */
size_t wc_sweep_npoints(const wc_sweep_t *sweep);
double wc_sweep_value(const wc_sweep_t *sweep, size_t p, size_t a);

/* Values per point: 3 per series (peak |T| over the grid's range, its
 * frequency in Hz, the phase of T there in degrees), then the lowest
 * undamped natural frequency (Hz).  Peaks are refined as wc_peaks_find
 * refines them (from the point's grid magnitudes and the seeds of its
 * undamped modes, on its own system), unless wc_sweep_set_peak_grid asks
 * for the raw grid maximum. */
size_t wc_sweep_nvalues(const wc_sweep_t *sweep);

/* 1 when WC_SWEEP_FAST takes the low-rank update: at most
 * WC_SWEEP_MAX_ELEMENTS masses and links move (every kind of parameter:
 * see make_elements in sweep.c), and the update costs less per frequency
 * than the sparse direct solve. */
int wc_sweep_fast(const wc_sweep_t *sweep);

/* 1 when the low-rank update applies at all (WC_SWEEP_LOWRANK); *rank, if
 * not NULL, gets the number of masses and links that move. */
int wc_sweep_lowrank(const wc_sweep_t *sweep, size_t *rank);

/* The ride quantities of nruns points of sweep, first, first + stride,
 * ...: row r of out (row_stride >= 1 + n_mass doubles apart) gets
 * seat_percent, then every mass's weighted r.m.s. acceleration (m/s^2),
 * for input in (borrowed).  Each of threads (0: one per core) works on
 * its own copy of the sweep's model with the point's axis values set, by
 * the rank-one path where the axes are one kelvin link's k and c.
 * progress(r, 0) as run r is taken (NULL: none; from any of the threads).
 * Returns WC_OK, or the first failure with its message. */
int wc_sweep_ride(const wc_sweep_t *sweep, const wc_ride_input_t *in, size_t first,
                  size_t stride, size_t nruns, size_t threads,
                  void (*progress)(size_t done, size_t total), double *out,
                  size_t row_stride);

/* A surface for a sweep's surface columns: the model over it at speed
 * (m/s), the rear wheels wheelbase (m) behind, from start (m; NaN: the
 * default of wc_contact_span) for duration (s; 0: its default), outputs
 * every dt (s), weighted by weighting (NULL: none); the passage values
 * called names[0 .. nnames - 1] (passage.h; the seat's weighted values
 * and dose are its only ones). */
typedef struct {
    const wc_surface_t *surface;
    double speed, wheelbase, start, duration, dt;
    const wc_weighting_t *weighting;
    const char *const *names;
    size_t nnames;
} wc_sweep_surface_t;

/* One run of model (sys filled from it) over in's surface into *p (made
 * here: the caller clears it, after a failure too), its weighted values and
 * doses for mass only (WC_NONE: every mass); loads: 2 (links + 1) doubles
 * of scratch for the static loads and orientations.  The run of a sweep's
 * point and of a design's evaluation.  Returns WC_OK, WC_EINPUT or
 * WC_EFAIL. */
int wc_sweep_surface_run(const wc_model_t *model, const wc_system_t *sys,
                         const wc_sweep_surface_t *in, size_t only, double *loads,
                         wc_passage_t *p);

/* The surface values of nruns points of sweep, first, first + stride,
 * ...: row r of out (row_stride >= in->nnames doubles apart) gets them in
 * the order of in->names (NaN: not defined at that point), each thread
 * running its own copy of the model.  progress as for wc_sweep_ride.
 * Returns WC_OK, or the first failure with its message. */
int wc_sweep_surface(const wc_sweep_t *sweep, const wc_sweep_surface_t *in, size_t first,
                     size_t stride, size_t nruns, size_t threads,
                     void (*progress)(size_t done, size_t total), double *out,
                     size_t row_stride);

/* Computes the points p with p % shard_n == shard_i, in order, into
 * out[k * nvalues ...] for the k-th of them, on threads threads (0: one per
 * core; at most WC_SWEEP_MAX_THREADS and one per 64 points; the values do
 * not depend on it).  progress, if not NULL, is called now and then from the calling
 * thread with (points done, points in total).  *fallbacks, if not NULL,
 * counts (point, frequency) pairs the fast path left to the direct solve.
 * Returns WC_OK or WC_EFAIL (the message names the point); values of points
 * computed before a failure are kept in out, and *done (if not NULL) says
 * how many leading shard points are complete. */
int wc_sweep_run(wc_sweep_t *sweep, wc_sweep_method_t method, size_t threads,
                 size_t shard_i, size_t shard_n, double *out, size_t *done,
                 unsigned long *fallbacks,
                 void (*progress)(size_t done, size_t total));

#ifdef __cplusplus
}
#endif

#endif
