/* grid.c: frequency grids (linear step, linear or log count, base-ten
 * third-octave centres per IEC 61260-1:2014, eq. 1: f = 10^(x/10) Hz). */
#include "grid.h"

#include <math.h>
#include <stdlib.h>

#include "csv.h"
#include "error.h"

static int check_range(double fmin, double fmax)
{
    if (!isfinite(fmin) || !isfinite(fmax) || !(fmin > 0))
        return wc_error(WC_EINPUT, "fmin must be > 0 Hz, got %s", WC_G(fmin));
    if (!(fmax >= fmin))
        return wc_error(WC_EINPUT,
                        "empty frequency range: fmax %g Hz is below fmin %g Hz",
                        fmax, fmin);
    if (fmin < WC_GRID_FMIN || fmax > WC_GRID_FMAX)
        return wc_error(WC_EINPUT, "frequencies must be within %g..%g Hz, got "
                        "%g..%g", WC_GRID_FMIN, WC_GRID_FMAX, fmin, fmax);
    return WC_OK;
}

static int alloc_grid(wc_grid_t *g, size_t n)
{
    g->n = 0;
    g->f = NULL;
    if (n == 0 || n > WC_GRID_MAX_POINTS)
        return wc_error(WC_EINPUT, "frequency grid of %zu points (limit %d)",
                        n, WC_GRID_MAX_POINTS);
    g->f = wc_malloc_n(n, 1, sizeof *g->f);
    if (!g->f)
        return wc_error(WC_EFAIL, "out of memory");
    g->n = n;
    return WC_OK;
}

int wc_grid_step(wc_grid_t *g, double fmin, double fmax, double df)
{
    int status = check_range(fmin, fmax);
    if (status)
        return status;
    if (!(df > 0) || !isfinite(df))
        return wc_error(WC_EINPUT, "frequency step df must be > 0 Hz, got %s", WC_G(df));
    double steps = floor((fmax - fmin) / df + 1e-9);
    if (steps >= WC_GRID_MAX_POINTS)
        return wc_error(WC_EINPUT, "frequency grid of more than %d points",
                        WC_GRID_MAX_POINTS);
    if ((status = alloc_grid(g, (size_t) steps + 1)))
        return status;
    for (size_t i = 0; i < g->n; i++)
        g->f[i] = fmin + (double) i * df;
    return WC_OK;
}

int wc_grid_points(wc_grid_t *g, double fmin, double fmax, size_t n,
                   int logspace)
{
    int status = check_range(fmin, fmax);
    if (status)
        return status;
    if (n < 2 && !(n == 1 && fmin == fmax))
        return wc_error(WC_EINPUT, "a grid of points needs at least 2, got %zu", n);
    if ((status = alloc_grid(g, n)))
        return status;
    for (size_t i = 0; i < n; i++) {
        double t = n > 1 ? (double) i / (double) (n - 1) : 0.0;
        g->f[i] = logspace ? exp(log(fmin) + t * (log(fmax) - log(fmin)))
                           : fmin + t * (fmax - fmin);
    }
    g->f[n - 1] = fmax;
    return WC_OK;
}

int wc_grid_third_octave(wc_grid_t *g, double fmin, double fmax)
{
    int status = check_range(fmin, fmax);
    if (status)
        return status;
    long k0 = (long) ceil(10 * log10(fmin) - 1e-9);
    long k1 = (long) floor(10 * log10(fmax) + 1e-9);
    if (k1 < k0)
        return wc_error(WC_EINPUT,
                        "no third-octave centre between %g and %g Hz", fmin,
                        fmax);
    if ((status = alloc_grid(g, (size_t) (k1 - k0 + 1))))
        return status;
    for (long k = k0; k <= k1; k++)
        g->f[k - k0] = pow(10.0, (double) k / 10.0);
    return WC_OK;
}

void wc_grid_clear(wc_grid_t *g)
{
    if (!g)
        return;
    free(g->f);
    g->f = NULL;
    g->n = 0;
}
