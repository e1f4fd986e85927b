/* calc_sweep.c: a grid sweep as the command line runs it, behind a handle
 * (see calc.h): the axes checked and set up by wc_sweep_axis_init, every
 * observable by default, wc_sweep_run, and the table with the command
 * line's column names. */
#include "calc.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "grid.h"
#include "series.h"
#include "sweep.h"

typedef struct {
    char *path;
    double lo, hi;
    size_t n;
    int logscale;
} axis_spec_t;

struct wc_calc_sweep {
    wc_model_t *model;       /* a copy */
    axis_spec_t axis[WC_SWEEP_MAX_AXES];
    size_t naxes;
    size_t series[WC_SWEEP_MAX_SERIES];
    size_t nseries;
    double fmin, fmax, df;   /* Hz */
    int peak_grid, ran;
    size_t npoints, ncol;
    char **col;              /* ncol names */
    double *table;           /* npoints x ncol */
};

int wc_calc_sweep_alloc(const wc_model_t *model, wc_calc_sweep_t **out)
{
    wc_calc_sweep_t *s = calloc(1, sizeof *s);
    int status;
    *out = NULL;
    if (!s)
        return wc_error(WC_EFAIL, "out of memory");
    if ((status = wc_model_copy(model, &s->model))) {
        free(s);
        return status;
    }
    s->fmin = 0.5;
    s->fmax = 15;
    s->df = 0.05;
    *out = s;
    return WC_OK;
}

void wc_calc_sweep_free(wc_calc_sweep_t *s)
{
    if (!s)
        return;
    for (size_t a = 0; a < s->naxes; a++)
        free(s->axis[a].path);
    for (size_t j = 0; s->col && j < s->ncol; j++)
        free(s->col[j]);
    free(s->col);
    free(s->table);
    wc_model_free(s->model);
    free(s);
}

int wc_calc_sweep_axis(wc_calc_sweep_t *s, const char *path, double lo, double hi, size_t n,
                       int logscale)
{
    if (s->ran)
        return wc_error(WC_EINPUT, "%s: the sweep has run: add axes before it", path);
    if (s->naxes == WC_SWEEP_MAX_AXES)
        return wc_error(WC_EINPUT, "%s: more than %d axes", path, WC_SWEEP_MAX_AXES);
    wc_sweep_axis_t ax;
    int status = wc_sweep_axis_init(s->model, path, lo, hi, n, logscale, &ax);
    if (status)
        return status;
    free(ax.path); /* checked; set up again at the run */
    axis_spec_t *a = &s->axis[s->naxes];
    if (!(a->path = strdup(path)))
        return wc_error(WC_EFAIL, "out of memory");
    a->lo = lo, a->hi = hi, a->n = n, a->logscale = logscale != 0;
    s->naxes++;
    return WC_OK;
}

int wc_calc_sweep_series(wc_calc_sweep_t *s, size_t series)
{
    if (series >= wc_series_count(s->model))
        return wc_error(WC_EINPUT, "series %zu: the model has %zu", series,
                        wc_series_count(s->model));
    if (s->nseries == WC_SWEEP_MAX_SERIES)
        return wc_error(WC_EINPUT, "more than %d series", WC_SWEEP_MAX_SERIES);
    s->series[s->nseries++] = series;
    return WC_OK;
}

int wc_calc_sweep_grid(wc_calc_sweep_t *s, double fmin, double fmax, double df)
{
    s->fmin = fmin, s->fmax = fmax, s->df = df;
    return WC_OK;
}

void wc_calc_sweep_peak_grid(wc_calc_sweep_t *s, int grid_only)
{
    s->peak_grid = grid_only != 0;
}

/* The table's column names into s->col. */
static int name_columns(wc_calc_sweep_t *s)
{
    static const char *const part[] = {"peak", "freq_hz", "phase_deg"};
    s->ncol = s->naxes + 3 * s->nseries + 1;
    if (!(s->col = calloc(s->ncol, sizeof *s->col)))
        return wc_error(WC_EFAIL, "out of memory");
    size_t j = 0;
    for (size_t a = 0; a < s->naxes; a++)
        s->col[j++] = strdup(s->axis[a].path);
    for (size_t q = 0; q < s->nseries; q++)
        for (int k = 0; k < 3; k++) {
            const char *name = wc_series_name(s->model, s->series[q]);
            size_t len = strlen(name) + strlen(part[k]) + 2;
            if ((s->col[j] = malloc(len)))
                snprintf(s->col[j], len, "%s_%s", name, part[k]);
            j++;
        }
    s->col[j++] = strdup("f1_hz");
    for (j = 0; j < s->ncol; j++)
        if (!s->col[j])
            return wc_error(WC_EFAIL, "out of memory");
    return WC_OK;
}

int wc_calc_sweep_run(wc_calc_sweep_t *s, size_t threads)
{
    wc_sweep_axis_t axes[WC_SWEEP_MAX_AXES];
    wc_sweep_t *sw = NULL;
    wc_grid_t grid = {0, NULL};
    double *out = NULL;
    size_t naxes = 0, done = 0;
    int status = WC_OK;
    if (s->ran)
        return wc_error(WC_EINPUT, "the sweep has run already");
    if (s->naxes == 0)
        return wc_error(WC_EINPUT, "a sweep needs at least one axis");
    if (s->nseries == 0) { /* every observable, as the command line */
        const wc_model_t *m = s->model;
        if (m->n_obs == 0)
            return wc_error(WC_EINPUT, "the model defines no observable: name a series");
        for (size_t q = 0; q < m->n_obs && !status; q++)
            status = wc_calc_sweep_series(s, m->n_mass + q);
        if (status)
            return status;
    }
    for (; naxes < s->naxes; naxes++) {
        const axis_spec_t *a = &s->axis[naxes];
        if ((status = wc_sweep_axis_init(s->model, a->path, a->lo, a->hi, a->n, a->logscale,
                                         &axes[naxes])))
            goto cleanup;
    }
    if ((status = wc_grid_step(&grid, s->fmin, s->fmax, s->df)))
        goto cleanup;
    status = wc_sweep_alloc(s->model, axes, naxes, WC_SAMPLE_GRID, 0, 1, s->series, s->nseries,
                            &grid, &sw);
    naxes = 0; /* the sweep owns the axes now */
    if (status)
        goto cleanup;
    wc_sweep_set_peak_grid(sw, s->peak_grid);
    size_t np = wc_sweep_npoints(sw), nv = wc_sweep_nvalues(sw);
    if ((status = name_columns(s)))
        goto cleanup;
    out = wc_malloc_n(np, nv, sizeof *out);
    s->table = wc_malloc_n(np, s->ncol, sizeof *s->table);
    if (!out || !s->table) {
        status = wc_error(WC_EFAIL, "out of memory for %zu points", np);
        goto cleanup;
    }
    if ((status = wc_sweep_run(sw, WC_SWEEP_FAST, threads, 0, 1, out, &done, NULL, NULL)))
        goto cleanup;
    for (size_t p = 0; p < np; p++) {
        double *row = s->table + p * s->ncol;
        for (size_t a = 0; a < s->naxes; a++)
            row[a] = wc_sweep_value(sw, p, a);
        memcpy(row + s->naxes, out + p * nv, nv * sizeof *out);
    }
    s->npoints = np;
    s->ran = 1;
cleanup:
    if (status) { /* nothing half made stays */
        for (size_t j = 0; s->col && j < s->ncol; j++)
            free(s->col[j]);
        free(s->col);
        free(s->table);
        s->col = NULL;
        s->table = NULL;
        s->ncol = 0;
    }
    for (size_t a = 0; a < naxes; a++)
        free(axes[a].path);
    wc_sweep_free(sw);
    wc_grid_clear(&grid);
    free(out);
    return status;
}

size_t wc_calc_sweep_npoints(const wc_calc_sweep_t *s)
{
    return s->ran ? s->npoints : 0;
}

size_t wc_calc_sweep_ncolumns(const wc_calc_sweep_t *s)
{
    return s->ran ? s->ncol : 0;
}

const char *wc_calc_sweep_column(const wc_calc_sweep_t *s, size_t j)
{
    return s->ran && j < s->ncol ? s->col[j] : NULL;
}

const double *wc_calc_sweep_values(const wc_calc_sweep_t *s)
{
    return s->ran ? s->table : NULL;
}
