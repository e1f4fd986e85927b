/* peaks.h: peak transmissibility of every mass and observable, refined
 * between grid points. */
#ifndef WC_PEAKS_H
#define WC_PEAKS_H

#include "frf.h"
#include "grid.h"
#include "model.h"

typedef struct {
    double peak;    /* largest |T| found, dimensionless */
    double freq_hz; /* where, Hz */
    double phase_deg; /* phase of T there, degrees in (-180, 180] */
    int edge;       /* 1: the maximum is at an end of the range */
} wc_peak_t;

/* Number of series: one per mass, then one per observable. */
size_t wc_peaks_count(const wc_model_t *model);

/* For each series, the grid maximum of |T| over grid, refined by Brent's
 * method (gsl_min_fminimizer_brent) on the bracketing grid interval to a
 * relative frequency tolerance of 1e-10.  out has wc_peaks_count() entries.
 * Returns WC_OK, WC_EFAIL or WC_EINPUT (bad grid). */
int wc_peaks_find(wc_frf_t *frf, const wc_model_t *model,
                  const wc_grid_t *grid, wc_peak_t *out);

/* |T| of series s (mass index, or n_mass + observable index) given the
 * mass responses Y; phase in degrees stored in *phase_deg if not NULL. */
double wc_series_value(const wc_model_t *model, size_t s,
                       const gsl_vector_complex *Y, double *phase_deg);

#endif
