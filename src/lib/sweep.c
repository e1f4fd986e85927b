/* sweep.c: parameter studies (see sweep.h): axes, designs (the grid, and
 * Latin hypercube sampling: McKay, Beckman & Conover, Technometrics 21(2),
 * 1979; uniform random), the varied elements, set-up.  The fast path is in
 * sweep_lowrank.c, the per-point work and threads in sweep_run.c. */
/* gsl_complex stays the struct of GSL's other modules (same layout as
 * double complex); this file computes in C99 complex arithmetic. */
#define GSL_COMPLEX_LEGACY 1
#include <complex.h>
#include <errno.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "assemble.h"
#include "csv.h"
#include "error.h"
#include "frf.h"
#include "modes.h"
#include "peaks.h"
#include "sens.h"
#include "sweep_internal.h"
#include "model_internal.h"

/* ---- set-up ------------------------------------------------------------ */

int wc_sweep_axis_init(wc_model_t *model, const char *path, double lo, double hi,
                       size_t n, int logscale, wc_sweep_axis_t *axis)
{
    int status;
    memset(axis, 0, sizeof *axis);
    if ((status = wc_model_param_ref(model, path, &axis->ref)))
        return status;
    axis->lo = lo;
    axis->hi = hi;
    axis->n = n;
    axis->logscale = logscale != 0;
    if (!isfinite(lo) || !isfinite(hi))
        return wc_error(WC_EINPUT, "%s: the range %g..%g is not finite", path, lo, hi);
    if (n < 1)
        return wc_error(WC_EINPUT, "%s: an axis needs at least 1 point", path);
    if (hi < lo)
        return wc_error(WC_EINPUT, "%s: the range's end %g is below its start %g", path,
                        hi, lo);
    if (logscale && !(lo > 0))
        return wc_error(WC_EINPUT, "%s: a log axis needs a start > 0, got %s", path, WC_G(lo));
    /* the values wc_model_set takes (a switch's axis is judged by
       wc_sweep_alloc, which knows the design) */
    if (axis->ref.kind != WC_PARAM_SCALE_TISSUE &&
        ((status = wc_model_check_value(model, &axis->ref, path, lo)) ||
         (status = wc_model_check_value(model, &axis->ref, path, hi))))
        return status;
    if (axis->ref.kind == WC_PARAM_AMPLITUDE && lo <= 0 && hi >= 0)
        return wc_error(WC_EINPUT, "%s: the amplitude must not be 0", path);
    if (!(axis->path = strdup(path)))
        return wc_error(WC_EFAIL, "out of memory");
    return WC_OK;
}

/* The end of axis a (ref) that wc_sweep_axes_check tries, or NaN: none.  A
   stiffness from 0 may cut a mass from the ground; a branch's k1 at its
   top and c1 at its bottom make its relaxation rate k1/c1 the largest. */
static double corner(const wc_model_t *m, const wc_param_ref_t *ref, const wc_sweep_axis_t *a)
{
    int branch = ref->index >= m->n_link;
    if (ref->kind == WC_PARAM_K)
        return branch ? a->hi : a->lo == 0 ? 0 : GSL_NAN;
    if (ref->kind == WC_PARAM_C && branch)
        return a->lo;
    return GSL_NAN;
}

int wc_sweep_axes_check(wc_model_t *model, const wc_sweep_axis_t *axes, size_t n)
{
    wc_param_ref_t ref[WC_SWEEP_MAX_AXES];
    double own[WC_SWEEP_MAX_AXES], at[WC_SWEEP_MAX_AXES];
    int status = WC_OK, moved = 0;
    char where[300];
    if (n > WC_SWEEP_MAX_AXES)
        return wc_error(WC_EINPUT, "more than %d ranges", WC_SWEEP_MAX_AXES);
    for (size_t a = 0; a < n; a++) {
        if ((status = wc_model_param_ref(model, axes[a].path, &ref[a])))
            return status;
        own[a] = *ref[a].value;
        at[a] = corner(model, &ref[a], &axes[a]);
        moved |= !isnan(at[a]);
    }
    if (!moved)
        return WC_OK;
    /* the corner where every such range is at that end must still be a
       model */
    for (size_t a = 0; a < n; a++)
        if (!isnan(at[a]))
            wc_model_param_put(model, &ref[a], at[a]);
    status = wc_model_check(model);
    for (size_t a = 0; a < n; a++)
        if (!isnan(at[a]))
            wc_model_param_put(model, &ref[a], own[a]);
    if (status) {
        size_t len = 0;
        where[0] = '\0';
        for (size_t a = 0; a < n && len < sizeof where - 60; a++)
            if (!isnan(at[a]))
                len += (size_t) snprintf(where + len, sizeof where - len,
                                         "%s%.100s = %g (the range's %s)", len ? ", " : "",
                                         axes[a].path, at[a],
                                         at[a] == axes[a].lo ? "start" : "end");
        return wc_error_prefix(status, where);
    }
    return WC_OK;
}

void wc_sweep_set_peak_grid(wc_sweep_t *sw, int grid_only)
{
    sw->peak_grid = grid_only != 0;
}

void wc_sweep_set_unbatched(wc_sweep_t *sw, int one_by_one)
{
    sw->unbatched = one_by_one != 0;
}

unsigned long wc_sweep_batched(const wc_sweep_t *sw)
{
    return sw->batched;
}

int wc_sweep_fast(const wc_sweep_t *sw)
{
    return sw->fast;
}

int wc_sweep_lowrank(const wc_sweep_t *sw, size_t *rank)
{
    if (rank)
        *rank = sw->nel;
    return sw->fast_ok;
}

void wc_sweep_free(wc_sweep_t *sw)
{
    if (!sw)
        return;
    for (size_t a = 0; a < sw->naxes; a++)
        free(sw->axis[a].path);
    free(sw->axis);
    free(sw->values);
    free(sw->series);
    free(sw->snum);
    free(sw->sden);
    wc_grid_clear(&sw->grid);
    free(sw->Y0);
    free(sw->U);
    free(sw->S);
    free(sw->W);
    free(sw->r1);
    wc_model_free(sw->model);
    free(sw);
}

size_t wc_sweep_npoints(const wc_sweep_t *sw)
{
    return sw->npoints;
}

double wc_sweep_value(const wc_sweep_t *sw, size_t p, size_t a)
{
    return sw->values[p * sw->naxes + a];
}

size_t wc_sweep_nvalues(const wc_sweep_t *sw)
{
    return 3 * sw->nseries + 1;
}

static double axis_value(const wc_sweep_axis_t *ax, double u)
{
    if (ax->logscale)
        return exp(log(ax->lo) + u * (log(ax->hi) - log(ax->lo)));
    return ax->lo + u * (ax->hi - ax->lo);
}

static int make_points(wc_sweep_t *sw, wc_sample_t sample, size_t nsamples,
                       unsigned long seed)
{
    size_t na = sw->naxes;
    if (sample == WC_SAMPLE_GRID) {
        double total = 1;
        for (size_t a = 0; a < na; a++)
            total *= (double) sw->axis[a].n;
        if (total > (double) WC_SWEEP_MAX_POINTS)
            return wc_error(WC_EINPUT, "sweep of %.6g points (limit %lu)", total,
                            WC_SWEEP_MAX_POINTS);
        sw->npoints = (size_t) total;
    } else if (sample == WC_SAMPLE_SOBOL || sample == WC_SAMPLE_MORRIS) {
        wc_sens_kind_t kind = sample == WC_SAMPLE_SOBOL ? WC_SENS_SOBOL : WC_SENS_MORRIS;
        size_t runs = wc_sens_runs(kind, na, nsamples);
        if (runs == 0 || runs > WC_SWEEP_MAX_POINTS)
            return wc_error(WC_EINPUT, "a design of %zu %s over %zu axes is over the limit of "
                            "%lu points", nsamples,
                            kind == WC_SENS_SOBOL ? "base samples" : "trajectories", na,
                            WC_SWEEP_MAX_POINTS);
        sw->npoints = runs;
        sw->values = wc_malloc_n(runs, na, sizeof *sw->values);
        if (!sw->values)
            return wc_error(WC_EFAIL, "out of memory for %zu points", runs);
        int status = wc_sens_design(kind, na, nsamples, seed, sw->values);
        if (status)
            return status;
        for (size_t p = 0; p < runs; p++)
            for (size_t a = 0; a < na; a++)
                sw->values[p * na + a] = axis_value(&sw->axis[a], sw->values[p * na + a]);
        return WC_OK;
    } else {
        if (nsamples < 1 || nsamples > WC_SWEEP_MAX_POINTS)
            return wc_error(WC_EINPUT, "sample size must be 1 to %lu",
                            WC_SWEEP_MAX_POINTS);
        sw->npoints = nsamples;
    }
    sw->values = wc_malloc_n(sw->npoints, (na ? na : 1), sizeof *sw->values);
    if (!sw->values)
        return wc_error(WC_EFAIL, "out of memory for %zu points", sw->npoints);
    if (sample == WC_SAMPLE_GRID) {
        for (size_t p = 0; p < sw->npoints; p++) {
            size_t rem = p;
            for (size_t a = na; a-- > 0;) { /* last axis fastest */
                const wc_sweep_axis_t *ax = &sw->axis[a];
                size_t i = rem % ax->n;
                rem /= ax->n;
                double u = ax->n > 1 ? (double) i / (double) (ax->n - 1) : 0.0;
                sw->values[p * na + a] = i == 0                         ? ax->lo
                                         : i + 1 == ax->n && ax->n > 1 ? ax->hi
                                                                       : axis_value(ax, u);
            }
        }
        return WC_OK;
    }
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    size_t *perm = wc_malloc_n(sw->npoints, 1, sizeof *perm);
    if (!rng || !perm) {
        if (rng)
            gsl_rng_free(rng);
        free(perm);
        return wc_error(WC_EFAIL, "out of memory");
    }
    gsl_rng_set(rng, seed);
    for (size_t a = 0; a < na; a++) { /* one axis after another: fixed order */
        for (size_t i = 0; i < sw->npoints; i++)
            perm[i] = i;
        if (sample == WC_SAMPLE_LHS)
            gsl_ran_shuffle(rng, perm, sw->npoints, sizeof *perm);
        for (size_t p = 0; p < sw->npoints; p++) {
            double u = sample == WC_SAMPLE_LHS
                           ? ((double) perm[p] + gsl_rng_uniform(rng)) /
                                 (double) sw->npoints
                           : gsl_rng_uniform(rng);
            sw->values[p * na + a] = axis_value(&sw->axis[a], u);
        }
    }
    gsl_rng_free(rng);
    free(perm);
    return WC_OK;
}

static int add_row(wc_sweep_t *sw, size_t mass)
{
    for (size_t r = 0; r < sw->nrows; r++)
        if (sw->row_mass[r] == mass)
            return (int) r;
    sw->row_mass[sw->nrows] = mass;
    return (int) sw->nrows++;
}

/* Adds mass (is_mass) or link index to the elements unless there; 0, or
 * -1 when there are already WC_SWEEP_MAX_ELEMENTS. */
static int add_element(wc_sweep_t *sw, int is_mass, size_t index)
{
    const wc_model_t *m = sw->model;
    for (size_t j = 0; j < sw->nel; j++)
        if (sw->el[j].mass == is_mass && sw->el[j].index == index)
            return 0;
    if (sw->nel == WC_SWEEP_MAX_ELEMENTS)
        return -1;
    element_t *e = &sw->el[sw->nel++];
    memset(e, 0, sizeof *e);
    e->mass = is_mass;
    e->index = index;
    if (is_mass) {
        e->a = index;
        e->b = WC_GROUND;
        e->m0 = m->mass[index].m;
    } else {
        const wc_link_t *l = &m->link[index];
        e->a = l->a;
        e->b = l->b;
        e->ground = l->b == WC_GROUND;
        e->k0 = l->k;
        e->c0 = l->c;
        e->pot = l->model == WC_LINK_FRACTIONAL;
        e->alpha0 = l->alpha;
    }
    return 0;
}

/* The masses and links whose values the axes move (their changes are read
 * from the point's model, so every kind is covered: a mass of a group
 * with a body mass moves the group's masses, whose ratio follows the
 * group's path mass; GROUP.body_mass moves the group's masses, and its
 * tissue links when it scales them; GROUP.scale_tissue those links).  The
 * low-rank update applies to up to WC_SWEEP_MAX_ELEMENTS of them, and is
 * taken where it costs less per frequency than the sparse direct solve
 * (in complex multiply-adds: r^3/3 + 2 r^2 + r (rows + 1) against the
 * factorisation and one solve along the elimination order). */
static int make_elements(wc_sweep_t *sw)
{
    const wc_model_t *m = sw->model;
    int over = 0;
    sw->nel = 0;
    for (size_t a = 0; a < sw->naxes; a++) {
        const wc_param_ref_t *r = &sw->axis[a].ref;
        sw->km_axis[a] = r->kind == WC_PARAM_MASS || r->kind == WC_PARAM_K ||
                         r->kind == WC_PARAM_BODY_MASS ||
                         r->kind == WC_PARAM_SCALE_TISSUE;
        int g = -1, masses = 0, links = 0;
        switch (r->kind) {
        case WC_PARAM_AMPLITUDE:
            break; /* Y/y0 does not depend on it */
        case WC_PARAM_CONTACT:
            break; /* nor on a stop or a wheel's radius (linearised about full contact) */
        case WC_PARAM_K:
        case WC_PARAM_C:
        case WC_PARAM_ALPHA: /* a springpot's change is rank one too */
            over |= add_element(sw, 0, r->index);
            break;
        case WC_PARAM_MASS:
            over |= add_element(sw, 1, r->index);
            g = m->mass[r->index].group;
            if (g >= 0 && m->groups[g].body_mass_set) {
                masses = 1; /* the path mass moves the ratio */
                links = m->groups[g].scale_tissue != 0;
            }
            break;
        case WC_PARAM_BODY_MASS:
            g = (int) r->index;
            masses = 1;
            links = m->groups[g].scale_tissue != 0;
            break;
        case WC_PARAM_SCALE_TISSUE:
            g = (int) r->index;
            links = 1;
            break;
        }
        for (size_t i = 0; masses && i < m->n_mass; i++)
            if (m->mass[i].group == g)
                over |= add_element(sw, 1, i);
        for (size_t j = 0; links && j < m->n_link_all; j++)
            if (m->link[j].group == g)
                over |= add_element(sw, 0, j);
    }
    sw->fast_ok = !over;
    sw->fast = 0;
    if (sw->fast_ok) {
        double r = (double) sw->nel, nr = (double) sw->nrows;
        double cost_fast = r * r * r / 3 + 2 * r * r + r * (nr + 1);
        wc_system_t *sys = NULL;
        int status = wc_system_alloc(m, &sys);
        if (status)
            return status;
        double n = (double) sys->n;
        double cost_direct = sys->elim ? sys->elim->flops + 2.0 * (double) sys->elim->colptr[sys->n] + 2 * n
                                       : n * n * n / 3 + n * n;
        wc_system_free(sys);
        sw->fast = cost_fast < cost_direct;
    }
    return WC_OK;
}

int wc_sweep_alloc(wc_model_t *model, wc_sweep_axis_t *axes, size_t naxes,
                   wc_sample_t sample, size_t nsamples, unsigned long seed,
                   const size_t *series, size_t nseries, const wc_grid_t *grid,
                   wc_sweep_t **out)
{
    wc_sweep_t *sw = calloc(1, sizeof *sw);
    int status;
    *out = NULL;
    if (!sw) {
        for (size_t a = 0; a < naxes; a++)
            free(axes[a].path);
        return wc_error(WC_EFAIL, "out of memory");
    }
    sw->axis = calloc(naxes ? naxes : 1, sizeof *sw->axis);
    if (sw->axis) {
        memcpy(sw->axis, axes, naxes * sizeof *axes);
        sw->naxes = naxes;
    } else {
        for (size_t a = 0; a < naxes; a++)
            free(axes[a].path);
    }
    if (!sw->axis || (status = wc_model_copy(model, &sw->model)))
        goto nomem;
    if (naxes == 0 || naxes > WC_SWEEP_MAX_AXES) {
        status = wc_error(WC_EINPUT, "a sweep needs 1 to %d axes, got %zu",
                          WC_SWEEP_MAX_AXES, naxes);
        goto fail;
    }
    if (nseries == 0 || nseries > WC_SWEEP_MAX_SERIES) {
        status = wc_error(WC_EINPUT, "a sweep needs 1 to %d observables",
                          WC_SWEEP_MAX_SERIES);
        goto fail;
    }
    if (sample != WC_SAMPLE_GRID && (status = wc_seed_check(seed)))
        goto fail;
    for (size_t a = 0; a < naxes; a++) {
        if ((status = wc_model_param_ref(sw->model, sw->axis[a].path,
                                         &sw->axis[a].ref)))
            goto fail;
        const wc_sweep_axis_t *ax = &sw->axis[a];
        if (ax->ref.kind == WC_PARAM_SCALE_TISSUE &&
            !(sample == WC_SAMPLE_GRID && ax->lo == 0 && ax->hi == 1 && ax->n <= 2 &&
              !ax->logscale)) {
            status = wc_error(WC_EINPUT, "%s is a switch (0 or 1): vary it from 0 to 1 "
                              "on 2 points of a grid", ax->path);
            goto fail;
        }
        for (size_t b = 0; b < a; b++)
            if (strcmp(sw->axis[a].path, sw->axis[b].path) == 0) {
                status = wc_error(WC_EINPUT, "%s is varied twice",
                                  sw->axis[a].path);
                goto fail;
            }
    }
    if ((status = wc_sweep_axes_check(sw->model, sw->axis, naxes)))
        goto fail;
    sw->series = wc_malloc_n(nseries, 1, sizeof *sw->series);
    sw->snum = wc_malloc_n(nseries, 1, sizeof *sw->snum);
    sw->sden = wc_malloc_n(nseries, 1, sizeof *sw->sden);
    if (!sw->series || !sw->snum || !sw->sden)
        goto nomem;
    memcpy(sw->series, series, nseries * sizeof *series);
    sw->nseries = nseries;
    for (size_t s = 0; s < nseries; s++) {
        size_t q = series[s];
        if (q < model->n_mass) {
            sw->snum[s] = (size_t) add_row(sw, q);
            sw->sden[s] = (size_t) -1;
        } else {
            const wc_observable_t *o = &model->obs[q - model->n_mass];
            sw->snum[s] = (size_t) add_row(sw, o->num);
            sw->sden[s] = o->den == WC_GROUND ? (size_t) -1
                                              : (size_t) add_row(sw, o->den);
        }
    }
    sw->grid.n = grid->n;
    sw->grid.f = wc_malloc_n(grid->n, 1, sizeof *sw->grid.f);
    if (!sw->grid.f)
        goto nomem;
    memcpy(sw->grid.f, grid->f, grid->n * sizeof *grid->f);
    if ((status = make_points(sw, sample, nsamples, seed)) ||
        (status = make_elements(sw)))
        goto fail;
    *out = sw;
    return WC_OK;
nomem:
    status = wc_error(WC_EFAIL, "out of memory");
fail:
    wc_sweep_free(sw);
    return status;
}
