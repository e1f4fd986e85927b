/* peaks_internal.h: what the peak search offers callers that solve many
 * systems at once (the sweep): the refinements' first solves, planned from
 * the grid magnitudes, done four systems at a time in SIMD lanes
 * (peaks_batch.c) and handed to the search, which uses them instead of
 * solving.  Not installed; the wci_ names are not exported.
 *
 * Threads: a batch workspace is one thread's. */
#ifndef WC_PEAKS_INTERNAL_H
#define WC_PEAKS_INTERNAL_H

#include "assemble.h"
#include "peaks.h"

/* Solves Z(omega) Y = F into w->Y, and with deriv also Y', Y'' and Y'''
 * (d/d omega) into w->dY, w->d2Y, w->d3Y (see peaks_solve.c); a solve the
 * workspace's plan holds is taken from there.  Returns WC_OK or WC_EFAIL
 * (Z singular). */
int wci_peaks_solve_at(wc_peaks_workspace_t *w, const wc_system_t *sys, double omega,
                       int deriv);

#define WCI_PEAKS_LANES 4 /* systems per batched solve */

typedef struct wci_peaks_batch wci_peaks_batch_t;

/* A batch workspace for systems of sys's structure (its elimination
 * order, copied).  *out is NULL where batching does not apply: a dense
 * system (no elimination order), springpots (whose terms the batch does
 * not build), or more than WCI_PEAKS_BATCH_MAX masses.  Returns WC_OK or
 * WC_EFAIL (out of memory). */
#define WCI_PEAKS_BATCH_MAX 64
int wci_peaks_batch_alloc(const wc_system_t *sys, wci_peaks_batch_t **out);

/* Frees; NULL is a no-op. */
void wci_peaks_batch_free(wci_peaks_batch_t *b);

/* Y, Y', Y'' and Y''' (d/d omega) of sys[j] at omega[j] rad/s for j < nl
 * (nl <= WCI_PEAKS_LANES; every sys[j] of the workspace's structure), into
 * y[j][8 n]: Y, then Y', Y'', Y''' (n complex each, re and im
 * interleaved), with the operations of the search's scalar solve (the
 * sparse L D L^T and its four solves) in the same order, so the same
 * numbers.  ok[j] = 0 where that solve would not take the sparse
 * factorisation (a pivot or the growth test fails): the caller leaves
 * that one to the search.  Allocates nothing. */
void wci_peaks_batch_solve(wci_peaks_batch_t *b, const wc_system_t *const *sys,
                           const double *omega, size_t nl, double *const *y, int *ok);

/* A search's refinements planned from its grid magnitudes: the grid
 * maxima it will refine and where each refinement solves first, and the
 * solves themselves once done. */
#define WCI_PEAKS_PLAN_CAP 4 /* refinements (more: the search plans its own) */
typedef struct wci_peaks_plan {
    const double *mag2;     /* the magnitudes planned from */
    size_t count;           /* their series */
    int have_zeros;         /* the seeds' have_zeros the floor assumed */
    int complete;           /* 1: every refinement of the search is here */
    size_t best[WCI_PEAKS_PLAN_CAP]; /* per series: the grid's argmax */
    size_t n;               /* refinements */
    size_t s[WCI_PEAKS_PLAN_CAP], k[WCI_PEAKS_PLAN_CAP]; /* series, grid index */
    double t0_hz[WCI_PEAKS_PLAN_CAP]; /* refine's trial from the grid */
    double omega[WCI_PEAKS_PLAN_CAP]; /* rad/s of its first solve */
    int ok[WCI_PEAKS_PLAN_CAP]; /* 1: y holds that solve */
    unsigned long used;     /* solves the search took from y */
    double *y;              /* WCI_PEAKS_PLAN_CAP x 8 n (the caller's): each
                               solve's Y, Y', Y'', Y''' as
                               wci_peaks_batch_solve leaves them */
} wci_peaks_plan_t;

/* Plans wc_peaks_search's refinements for these arguments (the floor of
 * a ratio without zeros from the workspace's last seeds: the search
 * plans again where its seeds say otherwise) into plan, whose y the
 * caller has set; no solve is marked done. */
void wci_peaks_plan(const wc_peaks_workspace_t *w, const wc_series_t *ser, size_t count,
                    const wc_grid_t *grid, const double *mag2, wci_peaks_plan_t *plan);

/* Hands the next searches plan (borrowed until the next call; NULL
 * withdraws it): a search of plan's magnitudes refines its grid maxima,
 * and a refinement that solves with derivatives at exactly omega[i] with
 * ok[i] takes y's solve instead (counted in used). */
void wci_peaks_prepare(wc_peaks_workspace_t *w, wci_peaks_plan_t *plan);

#endif
