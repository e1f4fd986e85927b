/* peaks.h: peak transmissibility of every mass and observable, refined
 * between grid points.
 *
 * Threads: a wc_peaks_workspace_t is one thread's, and so is the
 * wc_frf_t a search evaluates; the model and the system are only read. */
#ifndef WC_PEAKS_H
#define WC_PEAKS_H

#include "assemble.h"
#include "frf.h"
#include "grid.h"
#include "model.h"
#include "modes.h"
#include "series.h"
#include "zeros.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    double peak;    /* largest |T| found, dimensionless */
    double freq_hz; /* where, Hz */
    double phase_deg; /* phase of T there, degrees in (-180, 180] */
    int edge;       /* 1: the maximum is at an end of the range */
    int undamped;   /* 1: an undamped resonance: peak is infinite at
                       freq_hz and phase_deg undefined (NaN) */
} wc_peak_t;

/* Relative tolerance on |T| of a refined peak: refinement runs until the
 * estimated error of the frequency after the last step is below
 * WC_PEAKS_FTOL of the frequency and of the peak's half-power width (|T|
 * and the phase are then good to rounding), or until |T| is flat to
 * rounding; WC_PEAKS_RTOL is what is promised. */
#define WC_PEAKS_RTOL 1e-10
#define WC_PEAKS_FTOL 1e-10

/* A refined |T| above this is reported as unbounded (undamped = 1, peak
 * INFINITY): the peak of a resonance damped to zeta = 1e-12, below which a
 * mode counts as undamped (wc_peaks_undamped), and near what a double
 * resolves near a pole. */
#define WC_PEAKS_UNBOUNDED 5e11

/* A grid maximum is refined when it is at least this fraction of its
 * series' best (a smaller one cannot win: the grid resolves every peak it
 * sees to a few per cent, and narrower ones are seeded from the modes). */
#define WC_PEAKS_CANDIDATE 0.5

/* The modes whose resonances are seeded: a mode is seeded when its
 * half-power width (2 zeta f) is under WC_PEAKS_SEED_WIDTH grid steps;
 * complex modes are computed for seeding up to WC_PEAKS_COMPLEX_MAX
 * masses (above, undamped modes and their modal damping u^T C u). */
#define WC_PEAKS_SEED_WIDTH 8.0
#define WC_PEAKS_COMPLEX_MAX 200

/* A resonance to search from: frequency (Hz) and the relative half-width
 * it is expected to have (the first step of the climb). */
typedef struct {
    double hz, width;
} wc_peak_seed_t;

/* For each series, the largest |T| in [first, last grid frequency],
 * whatever the grid.  Candidates: every interior grid maximum of at least
 * WC_PEAKS_CANDIDATE of the series' best, and every resonance whose width
 * the grid might not resolve (wc_peaks_seeds), where one solve gives every
 * series and a series climbs to its local maximum if its value there is
 * at least WC_PEAKS_CANDIDATE of its best.  Each is refined by Newton's
 * method on 1/|T|^2 (exact in one step for an isolated resonance, whose
 * |T|^2 is Lorentzian) with a third-derivative correction (cubic
 * convergence), from the minimum of the interpolant of 1/|T|^2 through
 * five grid points, safeguarded by bisection of the bracket, with
 * frequency derivatives of Y from Z Y' = F' - Z' Y, Z Y'' = -2 Z' Y' - Z'' Y,
 * Z Y''' = -3 Z' Y'' - 3 Z'' Y' (one factorisation, four solves).  A series
 * that an undamped resonance in the grid's range makes infinite gets
 * peak = INFINITY and undamped = 1 (as wc_peaks_undamped marks it), as does
 * a ratio whose denominator's response vanishes.  out has
 * wc_series_count() entries.  Returns WC_OK, WC_EFAIL or WC_EINPUT (bad grid). */
int wc_peaks_find(wc_frf_t *frf, const wc_model_t *model,
                  const wc_grid_t *grid, wc_peak_t *out);

/* Marks the series that an undamped resonance in [fmin, fmax] makes
 * infinite: an undamped mode u (K u = w^2 M u, mass-normalised) with
 * u^T C u = 0 (damping ratio below 1e-12; C is semi-definite, so C u = 0)
 * that the ground excites (kg^T u != 0) and the series sees (u of its mass
 * != 0; for a ratio to another mass, that mass's u = 0).  Such a series
 * gets peak = INFINITY at the lowest such mode, undamped = 1 (with
 * springpots, at the mode's frequency with their storage stiffness added,
 * a fixed point exact for one mass and first order in it otherwise).  *modes_hit
 * gets the number of such modes in range.  Returns WC_OK or WC_EFAIL. */
int wc_peaks_undamped(const wc_model_t *model, const wc_system_t *sys,
                      double fmin, double fmax, wc_peak_t *out,
                      size_t *modes_hit, double *first_hz);

/* As wc_peaks_undamped for the series ser[count] with sys's undamped
 * modes md (borrowed); modal_d, if not NULL, holds u^T C u per mode where
 * known (NaN elsewhere: computed), as wc_peaks_seeds leaves it in the
 * workspace's mdamp. */
int wc_peaks_mark_undamped(const wc_modes_t *md, const wc_system_t *sys,
                           const double *modal_d, const wc_series_t *ser,
                           size_t count, double fmin, double fmax, wc_peak_t *out,
                           size_t *modes_hit, double *first_hz);

/* Workspace for repeated peak searches on grids of up to ngrid points. */
typedef struct {
    size_t n, nseries, ngrid;
    double *mag;              /* nseries * ngrid squared magnitudes |T|^2 */
    wc_series_t *series;      /* nseries: the model's, series.h order */
    gsl_vector_complex *Y, *dY, *d2Y, *d3Y, *rhs; /* n: response, derivatives */
    wc_impedance_t *imp;      /* refinement solves */
    wc_modes_t *modes;        /* seeds */
    wc_damped_mode_t *dm;     /* 2n */
    wc_peak_seed_t *seed;     /* 2n */
    size_t nseed;
    double *cu;               /* 2n: scratch (C v) */
    double *mdamp;            /* n: u^T C u of the last seeds' undamped
                                 modes, 1/s (NaN: none were computed) */
    double *sval;             /* nseries: |T| at the seed being searched */
    size_t seedcap;           /* seed's entries: 4 n + 2 n per denominator */
    size_t *den;              /* nden: the distinct denominators (masses)
                                 of the model's ratio series */
    size_t nden;
    wc_zeros_t **zeros;       /* nden: their zeros' workspaces */
    int have_zeros;           /* 1: the last seeds hold every denominator's
                                 zeros (up to WC_PEAKS_COMPLEX_MAX dof) */
    const wc_modes_t *seed_modes; /* the last seeds' undamped modes (the
                                 workspace's or borrowed); NULL: none */
    struct wci_peaks_plan *plan; /* the refinements planned and
                                 solved already (the sweep's batches), or
                                 NULL; borrowed */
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

/* The seeds of sys over the grid's range into w->seed, w->nseed: the
 * damped frequency of every under-damped complex mode whose width is under
 * WC_PEAKS_SEED_WIDTH local grid steps (with use_complex, up to
 * WC_PEAKS_COMPLEX_MAX masses), and of every undamped mode whose width by
 * modal damping, zeta = u^T C u / (2 w), is.  undamped: sys's undamped
 * modes (borrowed; C may have changed since), or NULL to compute them.  A
 * model without modes (K singular) gets no seeds.  Returns WC_OK. */
int wc_peaks_seeds(wc_peaks_workspace_t *w, const wc_system_t *sys,
                   const wc_grid_t *grid, int use_complex,
                   const wc_modes_t *undamped);

/* The search of wc_peaks_find given the grid magnitudes: mag2[s * grid->n
 * + k] is |T|^2 of series ser[s] at grid->f[k]; the seeds are w->seed; sys
 * is the system the magnitudes come from.  out[count]. */
int wc_peaks_search(wc_peaks_workspace_t *w, const wc_system_t *sys,
                    const wc_series_t *ser, size_t count, const wc_grid_t *grid,
                    const double *mag2, wc_peak_t *out);

/* The local maximum of series s nearest f0 (Hz) within [fmin, fmax]: walks
 * uphill from f0 in growing steps until bracketed, then refines as
 * wc_peaks_find.  For small parameter changes (finite differences), where
 * a grid scan would be wasted work; not a global search.  Allocates
 * nothing. */
int wc_peaks_local(wc_frf_t *frf, const wc_model_t *model,
                   wc_peaks_workspace_t *w, size_t s, double f0, double fmin,
                   double fmax, wc_peak_t *out);

#ifdef __cplusplus
}
#endif

#endif
