/* grid.h: frequency grids for responses and peak searches.
 *
 * Threads: a grid is only read once made: threads may share it. */
#ifndef WC_GRID_H
#define WC_GRID_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define WC_GRID_MAX_POINTS 10000000 /* more points than this: input error */

/* The frequencies any grid may hold, Hz: beyond them w^2 m and w c leave
 * the range where the impedance of a body model means anything (and, far
 * beyond, overflow). */
#define WC_GRID_FMIN 1e-6
#define WC_GRID_FMAX 1e6

typedef struct {
    size_t n;     /* number of frequencies */
    double *f;    /* frequencies, Hz, ascending, owned */
} wc_grid_t;

/* fmin, fmin + df, ... up to fmax (included when within 1e-9 df).
 * Requires 0 < fmin <= fmax, df > 0.  Returns WC_OK, WC_EINPUT or WC_EFAIL. */
int wc_grid_step(wc_grid_t *g, double fmin, double fmax, double df);

/* n points from fmin to fmax inclusive, equally spaced in f, or in log f
 * when logspace is nonzero (n >= 2, or n == 1 with fmin == fmax). */
int wc_grid_points(wc_grid_t *g, double fmin, double fmax, size_t n,
                   int logspace);

/* Exact base-ten one-third-octave band centres 10^(k/10) Hz (IEC 61260-1)
 * within [fmin, fmax]; nominal 2 Hz is 1.9953 Hz. */
int wc_grid_third_octave(wc_grid_t *g, double fmin, double fmax);

/* Frees g->f and zeroes g (caller-owned); NULL or a zeroed grid: no-op. */
void wc_grid_clear(wc_grid_t *g);

#ifdef __cplusplus
}
#endif

#endif
