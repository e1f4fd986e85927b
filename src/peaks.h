/* peaks.h: peak transmissibility of every mass and observable, refined
 * between grid points. */
#ifndef WC_PEAKS_H
#define WC_PEAKS_H

#include <gsl/gsl_min.h>

#include "assemble.h"
#include "frf.h"
#include "grid.h"
#include "model.h"

typedef struct {
    double peak;    /* largest |T| found, dimensionless */
    double freq_hz; /* where, Hz */
    double phase_deg; /* phase of T there, degrees in (-180, 180] */
    int edge;       /* 1: the maximum is at an end of the range */
    int undamped;   /* 1: an undamped resonance: peak is infinite at
                       freq_hz and phase_deg undefined (NaN) */
} wc_peak_t;

/* Number of series: one per mass, then one per observable. */
size_t wc_peaks_count(const wc_model_t *model);

/* Relative tolerance on |T| of a refined peak. */
#define WC_PEAKS_RTOL 1e-10

/* For each series, the largest |T| in [first, last grid frequency],
 * whatever the grid: every interior grid maximum is refined on its
 * bracketing interval, and from the damped natural frequency of every
 * under-damped complex mode in range the series' local maximum is climbed
 * to and refined, so a resonance narrower than the grid step is found.
 * Refinement (Brent's method, gsl_min_fminimizer_brent) stops when the
 * bracket's ends are within WC_PEAKS_RTOL of the best |T| (a tolerance on
 * |T|, not on the frequency).  out has wc_peaks_count() entries.  Returns
 * WC_OK, WC_EFAIL or WC_EINPUT (bad grid). */
int wc_peaks_find(wc_frf_t *frf, const wc_model_t *model,
                  const wc_grid_t *grid, wc_peak_t *out);

/* Marks the series that an undamped resonance in [fmin, fmax] makes
 * infinite: an undamped mode u (K u = w^2 M u, mass-normalised) with
 * u^T C u = 0 (damping ratio below 1e-12; C is semi-definite, so C u = 0)
 * that the ground excites (kg^T u != 0) and the series sees (u of its mass
 * != 0; for a ratio to another mass, that mass's u = 0).  Such a series
 * gets peak = INFINITY at the lowest such mode, undamped = 1.  *modes_hit
 * gets the number of such modes in range.  Returns WC_OK or WC_EFAIL. */
int wc_peaks_undamped(const wc_model_t *model, const wc_system_t *sys,
                      double fmin, double fmax, wc_peak_t *out,
                      size_t *modes_hit, double *first_hz);

/* Workspace for repeated peak searches on grids of up to ngrid points. */
typedef struct {
    size_t nseries, ngrid;
    double *mag;            /* nseries * ngrid magnitudes */
    gsl_vector_complex *Y;  /* n_mass */
    gsl_min_fminimizer *mz; /* Brent */
} wc_peaks_workspace_t;

/* Allocates a workspace for model's series and grids up to ngrid points.
 * Returns WC_OK or WC_EFAIL; on failure *out is NULL. */
int wc_peaks_workspace_alloc(const wc_model_t *model, size_t ngrid,
                             wc_peaks_workspace_t **out);

/* Frees; NULL is a no-op. */
void wc_peaks_workspace_free(wc_peaks_workspace_t *w);

/* As wc_peaks_find for series first .. first + count - 1 only (out has
 * count entries), allocating nothing. */
int wc_peaks_find_ws(wc_frf_t *frf, const wc_model_t *model,
                     const wc_grid_t *grid, wc_peaks_workspace_t *w,
                     size_t first, size_t count, wc_peak_t *out);

/* The local maximum of series s nearest f0 (Hz) within [fmin, fmax]: walks
 * uphill from f0 in growing steps until bracketed, then refines as
 * wc_peaks_find.  For small parameter changes (finite differences), where
 * a grid scan would be wasted work; not a global search.  Allocates
 * nothing. */
int wc_peaks_local(wc_frf_t *frf, const wc_model_t *model,
                   wc_peaks_workspace_t *w, size_t s, double f0, double fmin,
                   double fmax, wc_peak_t *out);

/* |T| of series s (mass index, or n_mass + observable index) given the
 * mass responses Y; phase in degrees stored in *phase_deg if not NULL. */
double wc_series_value(const wc_model_t *model, size_t s,
                       const gsl_vector_complex *Y, double *phase_deg);

#endif
