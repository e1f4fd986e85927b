/* sweep.c: parameter studies with a low-rank (Woodbury) fast path over a
 * factorised base impedance (see sweep.h; Hager, "Updating the inverse of
 * a matrix", SIAM Review 31(2):221-239, 1989), a direct path, threads over
 * points, Latin hypercube sampling (McKay, Beckman & Conover,
 * Technometrics 21(2), 1979). */
/* gsl_complex stays the struct of GSL's other modules (same layout as
 * double complex); this file computes in C99 complex arithmetic. */
#define GSL_COMPLEX_LEGACY 1
#include "sweep.h"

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
#include "error.h"
#include "frf.h"
#include "modes.h"
#include "peaks.h"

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
    double *r1;            /* nf x R1_STRIDE: rank 1, one series (see below) */
    int precomputed;
    int peak_grid;         /* 1: rows carry the raw grid maximum */
};

/* Rank 1, one series: per frequency omega, omega^2, s, w, Y0 and u of the
 * numerator and denominator rows, |Y0|^2 of both, packed for one pass. */
enum { R1_OM, R1_OM2, R1_SR, R1_SI, R1_WR, R1_WI, R1_NR, R1_NI, R1_UNR, R1_UNI,
       R1_DR, R1_DI, R1_UDR, R1_UDI, R1_N2, R1_D2, R1_STRIDE };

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
        return wc_error(WC_EINPUT, "%s: a log axis needs a start > 0, got %g", path, lo);
    /* the same domains as wc_model_set */
    if ((status = wc_model_check_domain(axis->ref.kind, NULL, path, lo)) ||
        (status = wc_model_check_domain(axis->ref.kind, NULL, path, hi)))
        return status;
    if (axis->ref.kind == WC_PARAM_AMPLITUDE && lo <= 0 && hi >= 0)
        return wc_error(WC_EINPUT, "%s: the amplitude must not be 0", path);
    if (!(axis->path = strdup(path)))
        return wc_error(WC_EFAIL, "out of memory");
    return WC_OK;
}

void wc_sweep_set_peak_grid(wc_sweep_t *sw, int grid_only)
{
    sw->peak_grid = grid_only != 0;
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
            return wc_error(WC_EINPUT, "sweep of %.0f points (limit %lu)", total,
                            WC_SWEEP_MAX_POINTS);
        sw->npoints = (size_t) total;
    } else {
        if (nsamples < 1 || nsamples > WC_SWEEP_MAX_POINTS)
            return wc_error(WC_EINPUT, "sample size must be 1 to %lu",
                            WC_SWEEP_MAX_POINTS);
        sw->npoints = nsamples;
    }
    sw->values = malloc(sw->npoints * (na ? na : 1) * sizeof *sw->values);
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
    size_t *perm = malloc(sw->npoints * sizeof *perm);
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
        case WC_PARAM_K:
        case WC_PARAM_C:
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
        for (size_t j = 0; links && j < m->n_link; j++)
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
    /* stiffness axes reaching 0 must keep a path to ground */
    for (size_t a = 0; a < naxes; a++)
        if (sw->axis[a].ref.kind == WC_PARAM_K && sw->axis[a].lo == 0)
            wc_model_param_put(sw->model, &sw->axis[a].ref, 0);
    status = wc_model_check(sw->model);
    for (size_t a = 0; a < naxes; a++)
        if (sw->axis[a].ref.kind == WC_PARAM_K && sw->axis[a].lo == 0) {
            double *v0;
            wc_model_param(model, sw->axis[a].path, &v0);
            wc_model_param_put(sw->model, &sw->axis[a].ref, *v0);
        }
    if (status) {
        status = wc_error_prefix(status, "a stiffness axis from 0");
        goto fail;
    }
    sw->series = malloc(nseries * sizeof *sw->series);
    sw->snum = malloc(nseries * sizeof *sw->snum);
    sw->sden = malloc(nseries * sizeof *sw->sden);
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
    sw->grid.f = malloc(grid->n * sizeof *sw->grid.f);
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

/* ---- per-frequency precomputation (fast path) --------------------------- */

/* e^T v for an element's e = e_a - e_b (e_a for ground or a mass). */
static cplx e_dot(const element_t *el, const gsl_vector_complex *v)
{
    gsl_complex va = gsl_vector_complex_get(v, el->a);
    cplx s = GSL_REAL(va) + I * GSL_IMAG(va);
    if (el->b != WC_GROUND) {
        gsl_complex vb = gsl_vector_complex_get(v, el->b);
        s -= GSL_REAL(vb) + I * GSL_IMAG(vb);
    }
    return s;
}

static int precompute(wc_sweep_t *sw)
{
    size_t n = sw->model->n_mass, nf = sw->grid.n, r = sw->nel, nr = sw->nrows;
    wc_system_t *sys = NULL;
    wc_impedance_t *imp = NULL;
    gsl_vector_complex *Y = gsl_vector_complex_alloc(n);
    gsl_vector_complex *e = gsl_vector_complex_alloc(n);
    gsl_vector_complex *u = gsl_vector_complex_alloc(n);
    int status;
    sw->Y0 = malloc(nf * nr * sizeof *sw->Y0);
    sw->U = malloc(nf * nr * (r ? r : 1) * sizeof *sw->U);
    sw->S = malloc(nf * (r ? r * r : 1) * sizeof *sw->S);
    sw->W = malloc(nf * (r ? r : 1) * sizeof *sw->W);
    if (!Y || !e || !u || !sw->Y0 || !sw->U || !sw->S || !sw->W) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    if ((status = wc_system_alloc(sw->model, &sys)) ||
        (status = wc_impedance_alloc(n, &imp)))
        goto cleanup;
    for (size_t k = 0; k < nf; k++) {
        double omega = 2 * M_PI * sw->grid.f[k];
        if ((status = wc_impedance_factor(imp, sys, omega)) ||
            (status = wc_impedance_solve(imp, imp->F, Y)))
            goto cleanup;
        for (size_t q = 0; q < nr; q++) {
            gsl_complex y = gsl_vector_complex_get(Y, sw->row_mass[q]);
            sw->Y0[k * nr + q] = GSL_REAL(y) + I * GSL_IMAG(y);
        }
        for (size_t j = 0; j < r; j++) {
            const element_t *el = &sw->el[j];
            sw->W[k * r + j] = e_dot(el, Y);
            gsl_vector_complex_set_zero(e);
            gsl_vector_complex_set(e, el->a, GSL_COMPLEX_ONE);
            if (el->b != WC_GROUND)
                gsl_vector_complex_set(e, el->b, gsl_complex_rect(-1, 0));
            if ((status = wc_impedance_solve(imp, e, u)))
                goto cleanup;
            for (size_t q = 0; q < nr; q++) {
                gsl_complex x = gsl_vector_complex_get(u, sw->row_mass[q]);
                sw->U[(k * nr + q) * r + j] = GSL_REAL(x) + I * GSL_IMAG(x);
            }
            for (size_t i = 0; i < r; i++) /* S[i][j] = e_i^T u_j */
                sw->S[(k * r + i) * r + j] = e_dot(&sw->el[i], u);
        }
    }
    if (r == 1 && sw->nseries == 1) {
        sw->r1 = malloc(nf * R1_STRIDE * sizeof *sw->r1);
        if (!sw->r1) {
            status = wc_error(WC_EFAIL, "out of memory");
            goto cleanup;
        }
        size_t qn = sw->snum[0], qd = sw->sden[0];
        for (size_t k = 0; k < nf; k++) {
            double *p = sw->r1 + k * R1_STRIDE;
            cplx yn = sw->Y0[k * nr + qn], un = sw->U[k * nr + qn];
            cplx yd = qd == (size_t) -1 ? 1 : sw->Y0[k * nr + qd];
            cplx ud = qd == (size_t) -1 ? 0 : sw->U[k * nr + qd];
            p[R1_OM] = 2 * M_PI * sw->grid.f[k];
            p[R1_OM2] = p[R1_OM] * p[R1_OM];
            p[R1_SR] = creal(sw->S[k]);
            p[R1_SI] = cimag(sw->S[k]);
            p[R1_WR] = creal(sw->W[k]);
            p[R1_WI] = cimag(sw->W[k]);
            p[R1_NR] = creal(yn);
            p[R1_NI] = cimag(yn);
            p[R1_UNR] = creal(un);
            p[R1_UNI] = cimag(un);
            p[R1_DR] = creal(yd);
            p[R1_DI] = cimag(yd);
            p[R1_UDR] = creal(ud);
            p[R1_UDI] = cimag(ud);
            p[R1_N2] = creal(yn) * creal(yn) + cimag(yn) * cimag(yn);
            p[R1_D2] = creal(yd) * creal(yd) + cimag(yd) * cimag(yd);
        }
    }
    sw->precomputed = 1;
cleanup:
    gsl_vector_complex_free(Y);
    gsl_vector_complex_free(e);
    gsl_vector_complex_free(u);
    wc_system_free(sys);
    wc_impedance_free(imp);
    return status;
}

/* ---- per-thread work ---------------------------------------------------- */

typedef struct {
    wc_model_t *model;      /* private copy */
    wc_system_t *sys;
    wc_impedance_t *imp;
    wc_modes_t *modes;
    gsl_vector_complex *Y;
    double *km_prev;        /* K/M axis values of the last f1 computed */
    int km_valid;
    double f1_prev;
    int sys_point;          /* sys holds this point's values */
    unsigned long fallbacks;
    wc_peaks_workspace_t *pw; /* refined peaks */
    wc_series_t *ser;       /* nseries: the series as masses */
    double *mag;            /* nseries x nf: |T|^2 on the grid */
    wc_param_ref_t *ref;    /* naxes: the axes in the private model */
    size_t model_point;     /* 1 + the point the model holds, 0: none */
} worker_t;

static void worker_free(worker_t *w)
{
    wc_model_free(w->model);
    wc_system_free(w->sys);
    wc_impedance_free(w->imp);
    wc_modes_free(w->modes);
    gsl_vector_complex_free(w->Y);
    free(w->km_prev);
    wc_peaks_workspace_free(w->pw);
    free(w->ser);
    free(w->mag);
    free(w->ref);
}

static int worker_init(worker_t *w, const wc_sweep_t *sw)
{
    memset(w, 0, sizeof *w);
    size_t n = sw->model->n_mass;
    int status;
    if ((status = wc_model_copy(sw->model, &w->model)) ||
        (status = wc_system_alloc(w->model, &w->sys)) ||
        (status = wc_impedance_alloc(n, &w->imp)) ||
        (status = wc_modes_alloc(n, &w->modes)))
        return status;
    w->Y = gsl_vector_complex_alloc(n);
    w->km_prev = calloc(sw->naxes, sizeof *w->km_prev);
    w->ser = malloc(sw->nseries * sizeof *w->ser);
    w->mag = malloc(sw->nseries * sw->grid.n * sizeof *w->mag);
    w->ref = malloc(sw->naxes * sizeof *w->ref);
    if (!w->Y || !w->km_prev || !w->ser || !w->mag || !w->ref)
        return wc_error(WC_EFAIL, "out of memory");
    for (size_t a = 0; a < sw->naxes; a++)
        if ((status = wc_model_param_ref(w->model, sw->axis[a].path, &w->ref[a])))
            return status;
    if (!sw->peak_grid &&
        (status = wc_peaks_workspace_alloc(w->model, sw->grid.n, &w->pw)))
        return status;
    for (size_t s = 0; s < sw->nseries; s++)
        w->ser[s] = wc_peaks_series(sw->model, sw->series[s]);
    return WC_OK;
}

/* Puts point p's values into the worker's model (once per point). */
static void set_point(worker_t *w, const wc_sweep_t *sw, size_t p)
{
    if (w->model_point == p + 1)
        return;
    for (size_t a = 0; a < sw->naxes; a++)
        wc_model_param_put(w->model, &w->ref[a], sw->values[p * sw->naxes + a]);
    w->model_point = p + 1;
}

/* ... and into its system. */
static void load_point(worker_t *w, const wc_sweep_t *sw, size_t p)
{
    set_point(w, sw, p);
    wc_system_fill(w->sys, w->model);
    w->sys_point = 1;
}

/* The low-rank update serves method: WC_SWEEP_FAST where it is cheaper,
 * WC_SWEEP_LOWRANK wherever it applies. */
static int uses_lowrank(const wc_sweep_t *sw, wc_sweep_method_t method)
{
    return (method == WC_SWEEP_FAST && sw->fast) ||
           (method == WC_SWEEP_LOWRANK && sw->fast_ok);
}

/* |T|^2 of each series from the worker's full solution Y, and T itself
 * (re, im: only its phase is used). */
static void series_from_full(const wc_sweep_t *sw, const worker_t *w,
                             double *mag2, double *re, double *im)
{
    const wc_model_t *m = w->model;
    for (size_t s = 0; s < sw->nseries; s++) {
        size_t q = sw->series[s];
        gsl_complex t = q < m->n_mass ? gsl_vector_complex_get(w->Y, q)
                                      : wc_frf_observable(&m->obs[q - m->n_mass], w->Y);
        re[s] = GSL_REAL(t);
        im[s] = GSL_IMAG(t);
        mag2[s] = re[s] * re[s] + im[s] * im[s];
    }
}

static int direct_at(worker_t *w, const wc_sweep_t *sw, size_t p, double omega,
                     double *mag2, double *re, double *im)
{
    int status;
    if (!w->sys_point)
        load_point(w, sw, p);
    if ((status = wc_impedance_factor(w->imp, w->sys, omega)) ||
        (status = wc_impedance_solve(w->imp, w->imp->F, w->Y)))
        return status;
    series_from_full(sw, w, mag2, re, im);
    return WC_OK;
}

/* Solves the r x r system A x = b in place (partial pivoting); returns 0, or
 * -1 when a pivot is below COND_TOL of the largest entry. */
static int small_solve(size_t r, cplx *A, cplx *b)
{
    double big = 0;
    for (size_t i = 0; i < r * r; i++)
        big = fmax(big, cabs(A[i]));
    for (size_t c = 0; c < r; c++) {
        size_t piv = c;
        for (size_t i = c + 1; i < r; i++)
            if (cabs(A[i * r + c]) > cabs(A[piv * r + c]))
                piv = i;
        if (!(cabs(A[piv * r + c]) > COND_TOL * big))
            return -1;
        if (piv != c) {
            for (size_t j = 0; j < r; j++) {
                cplx t = A[c * r + j];
                A[c * r + j] = A[piv * r + j];
                A[piv * r + j] = t;
            }
            cplx t = b[c];
            b[c] = b[piv];
            b[piv] = t;
        }
        cplx inv = 1.0 / A[c * r + c];
        for (size_t i = c + 1; i < r; i++) {
            cplx f = A[i * r + c] * inv;
            for (size_t j = c; j < r; j++)
                A[i * r + j] -= f * A[c * r + j];
            b[i] -= f * b[c];
        }
    }
    for (size_t c = r; c-- > 0;) {
        cplx s = b[c];
        for (size_t j = c + 1; j < r; j++)
            s -= A[c * r + j] * b[j];
        b[c] = s / A[c * r + c];
    }
    return 0;
}

/* Complex products in plain real arithmetic: C99's operator* guards
 * against NaN/Inf operands (a libgcc call on that path), which this hot
 * loop does not need. */
#define MUL(zr, zi, ar, ai, br, bi)                                           \
    do {                                                                       \
        double ar_ = (ar), ai_ = (ai), br_ = (br), bi_ = (bi);                 \
        (zr) = ar_ * br_ - ai_ * bi_;                                          \
        (zi) = ar_ * bi_ + ai_ * br_;                                          \
    } while (0)

/* Fast path at frequency k for one point (element changes dk, dc, dm):
 * |T|^2 per series into mag2.  Returns 1 when the update is unreliable
 * (the caller then solves directly). */
static int fast_at(const wc_sweep_t *sw, size_t k, const double *dk,
                   const double *dc, const double *dm, double *mag2, double *re,
                   double *im)
{
    size_t r = sw->nel, nr = sw->nrows;
    double omega = 2 * M_PI * sw->grid.f[k];
    double cr[WC_SWEEP_MAX_ELEMENTS], ci[WC_SWEEP_MAX_ELEMENTS];
    double yr[2 * WC_SWEEP_MAX_SERIES], yi[2 * WC_SWEEP_MAX_SERIES];
    const cplx *Y0 = sw->Y0 + k * nr, *U = sw->U + k * nr * r;
    const cplx *S = sw->S + k * r * r, *W = sw->W + k * r;
    if (r == 1) { /* Sherman-Morrison */
        double dr = dk[0] - omega * omega * dm[0], di = omega * dc[0];
        double sr = creal(S[0]), si = cimag(S[0]), dsr, dsi;
        MUL(dsr, dsi, dr, di, sr, si);
        double er = 1 + dsr, ei = dsi, a2 = er * er + ei * ei;
        double scale = 1 + dsr * dsr + dsi * dsi; /* >= (1 + |ds|)^2 / 2 */
        if (a2 < 2 * COND_TOL * COND_TOL * scale)
            return 1;
        double gr = sw->el[0].ground ? dr : 0, gi = sw->el[0].ground ? di : 0;
        double tr, ti, nr_, ni_;
        MUL(tr, ti, sr, si, gr, gi);
        tr += creal(W[0]);
        ti += cimag(W[0]);
        MUL(nr_, ni_, dr, di, tr, ti); /* d (w + s d g) */
        double xr = (nr_ * er + ni_ * ei) / a2, xi = (ni_ * er - nr_ * ei) / a2;
        cr[0] = gr - xr;
        ci[0] = gi - xi;
    } else if (r > 1) { /* Woodbury: an r x r solve */
        cplx d[WC_SWEEP_MAX_ELEMENTS], dg[WC_SWEEP_MAX_ELEMENTS];
        cplx A[WC_SWEEP_MAX_ELEMENTS * WC_SWEEP_MAX_ELEMENTS];
        cplx b[WC_SWEEP_MAX_ELEMENTS];
        for (size_t j = 0; j < r; j++) {
            d[j] = dk[j] - omega * omega * dm[j] + I * omega * dc[j];
            dg[j] = sw->el[j].ground ? d[j] : 0;
        }
        for (size_t i = 0; i < r; i++) {
            cplx sdg = 0;
            for (size_t j = 0; j < r; j++) {
                A[i * r + j] = (i == j) + d[i] * S[i * r + j];
                sdg += S[i * r + j] * dg[j];
            }
            b[i] = d[i] * (W[i] + sdg);
        }
        if (small_solve(r, A, b))
            return 1;
        for (size_t j = 0; j < r; j++) {
            cr[j] = creal(dg[j] - b[j]);
            ci[j] = cimag(dg[j] - b[j]);
        }
    }
    for (size_t q = 0; q < nr; q++) {
        double ur = 0, ui = 0;
        for (size_t j = 0; j < r; j++) {
            double pr, pi;
            MUL(pr, pi, creal(U[q * r + j]), cimag(U[q * r + j]), cr[j], ci[j]);
            ur += pr;
            ui += pi;
        }
        double y0r = creal(Y0[q]), y0i = cimag(Y0[q]);
        yr[q] = y0r + ur;
        yi[q] = y0i + ui;
        /* cancellation: |Y| tiny against its two terms */
        double big2 = 2 * (y0r * y0r + y0i * y0i + ur * ur + ui * ui);
        if (yr[q] * yr[q] + yi[q] * yi[q] < CANCEL_TOL * CANCEL_TOL * big2)
            return 1;
    }
    for (size_t s = 0; s < sw->nseries; s++) {
        size_t a = sw->snum[s], b = sw->sden[s];
        double n2 = yr[a] * yr[a] + yi[a] * yi[a];
        if (b == (size_t) -1) {
            mag2[s] = n2;
            re[s] = yr[a];
            im[s] = yi[a];
        } else { /* T = y_a / y_b has the phase of y_a conj(y_b) */
            mag2[s] = n2 / (yr[b] * yr[b] + yi[b] * yi[b]);
            re[s] = yr[a] * yr[b] + yi[a] * yi[b];
            im[s] = yi[a] * yr[b] - yr[a] * yi[b];
        }
    }
    return 0;
}

/* Lowest undamped natural frequency at point p, reusing the last one when
 * no axis that changes K or M moved. */
static int f1_at(worker_t *w, const wc_sweep_t *sw, size_t p, double *f1)
{
    int same = w->km_valid;
    for (size_t a = 0; a < sw->naxes && same; a++)
        if (sw->km_axis[a] && sw->values[p * sw->naxes + a] != w->km_prev[a])
            same = 0;
    if (!same) {
        int status;
        if (!w->sys_point)
            load_point(w, sw, p);
        if ((status = wc_modes_undamped(w->modes, w->sys)))
            return status;
        w->f1_prev = gsl_vector_get(w->modes->freq_hz, 0);
        for (size_t a = 0; a < sw->naxes; a++)
            w->km_prev[a] = sw->values[p * sw->naxes + a];
        w->km_valid = 1;
    }
    *f1 = w->f1_prev;
    return WC_OK;
}

static int point(worker_t *w, const wc_sweep_t *sw, wc_sweep_method_t method,
                 size_t p, double *out)
{
    size_t ns = sw->nseries, nf = sw->grid.n;
    double mag2[WC_SWEEP_MAX_SERIES], best[WC_SWEEP_MAX_SERIES], re[WC_SWEEP_MAX_SERIES],
        im[WC_SWEEP_MAX_SERIES], bre[WC_SWEEP_MAX_SERIES], bim[WC_SWEEP_MAX_SERIES],
        dk[WC_SWEEP_MAX_ELEMENTS] = {0},
                                   dc[WC_SWEEP_MAX_ELEMENTS] = {0},
                                   dm[WC_SWEEP_MAX_ELEMENTS] = {0};
    size_t at[WC_SWEEP_MAX_SERIES];
    int fast = uses_lowrank(sw, method) && sw->precomputed, status;
    w->sys_point = 0;
    if (fast) { /* the elements' changes, from the point's model */
        set_point(w, sw, p);
        for (size_t j = 0; j < sw->nel; j++) {
            const element_t *e = &sw->el[j];
            if (e->mass) {
                dm[j] = w->model->mass[e->index].m - e->m0;
            } else {
                dk[j] = w->model->link[e->index].k - e->k0;
                dc[j] = w->model->link[e->index].c - e->c0;
            }
        }
    }
    for (size_t s = 0; s < ns; s++) {
        best[s] = -1;
        at[s] = 0;
    }
    if (fast && sw->r1) { /* rank 1, one series: the reference case */
        const double tol2 = 2 * COND_TOL * COND_TOL;
        const double can2 = 2 * CANCEL_TOL * CANCEL_TOL;
        int ground = sw->el[0].ground;
        for (size_t k = 0; k < nf; k++) {
            const double *q = sw->r1 + k * R1_STRIDE;
            double dr = dk[0] - q[R1_OM2] * dm[0], di = q[R1_OM] * dc[0];
            double sr = q[R1_SR], si = q[R1_SI];
            double dsr = dr * sr - di * si, dsi = dr * si + di * sr;
            double er = 1 + dsr, ei = dsi, a2 = er * er + ei * ei;
            double gr = ground ? dr : 0, gi = ground ? di : 0;
            double tr = sr * gr - si * gi + q[R1_WR];
            double ti = sr * gi + si * gr + q[R1_WI];
            /* everything times a2 = |1 + d s|^2, which |T|^2 = |Yn / Yd|^2,
               its phase and the cancellation tests do not see: one
               division per frequency instead of two */
            double nr_ = dr * tr - di * ti, ni_ = dr * ti + di * tr;
            double cr = gr * a2 - (nr_ * er + ni_ * ei);
            double ci = gi * a2 - (ni_ * er - nr_ * ei);
            double upr = q[R1_UNR] * cr - q[R1_UNI] * ci;
            double upi = q[R1_UNR] * ci + q[R1_UNI] * cr;
            double ynr = q[R1_NR] * a2 + upr, yni = q[R1_NI] * a2 + upi;
            double vpr = q[R1_UDR] * cr - q[R1_UDI] * ci;
            double vpi = q[R1_UDR] * ci + q[R1_UDI] * cr;
            double ydr = q[R1_DR] * a2 + vpr, ydi = q[R1_DI] * a2 + vpi;
            double n2 = ynr * ynr + yni * yni, d2 = ydr * ydr + ydi * ydi, a4 = a2 * a2;
            if (a2 < tol2 * (1 + dsr * dsr + dsi * dsi) ||
                n2 < can2 * (q[R1_N2] * a4 + upr * upr + upi * upi) ||
                d2 < can2 * (q[R1_D2] * a4 + vpr * vpr + vpi * vpi)) {
                w->fallbacks++;
                if ((status = direct_at(w, sw, p, q[R1_OM], mag2, re, im)))
                    return status;
            } else {
                mag2[0] = n2 / d2;
                re[0] = ynr * ydr + yni * ydi;
                im[0] = yni * ydr - ynr * ydi;
            }
            w->mag[k] = mag2[0];
            if (mag2[0] > best[0]) {
                best[0] = mag2[0];
                bre[0] = re[0];
                bim[0] = im[0];
                at[0] = k;
            }
        }
        nf = 0; /* done */
    }
    for (size_t k = 0; k < nf; k++) {
        if (!fast || fast_at(sw, k, dk, dc, dm, mag2, re, im)) {
            if (fast)
                w->fallbacks++;
            if ((status = direct_at(w, sw, p, 2 * M_PI * sw->grid.f[k], mag2, re, im)))
                return status;
        }
        for (size_t s = 0; s < ns; s++) {
            w->mag[s * sw->grid.n + k] = mag2[s];
            if (mag2[s] > best[s]) {
                best[s] = mag2[s];
                bre[s] = re[s];
                bim[s] = im[s];
                at[s] = k;
            }
        }
    }
    for (size_t s = 0; s < ns; s++) {
        out[3 * s] = sqrt(best[s]);
        out[3 * s + 1] = sw->grid.f[at[s]];
        out[3 * s + 2] = wc_phase_deg(gsl_complex_rect(bre[s], bim[s]));
    }
    if ((status = f1_at(w, sw, p, &out[3 * ns])))
        return status;
    wc_peak_t pk[WC_SWEEP_MAX_SERIES];
    if (!w->sys_point)
        load_point(w, sw, p);
    if (!sw->peak_grid) {
        /* refined peaks: wc_peaks_find's search on this point's system,
           from its grid magnitudes and the seeds of its undamped modes */
        if ((status = wc_peaks_seeds(w->pw, w->sys, &sw->grid, 0, w->modes)) ||
            (status = wc_peaks_search(w->pw, w->sys, w->ser, ns, &sw->grid, w->mag, pk)))
            return status;
        for (size_t s = 0; s < ns; s++) {
            out[3 * s] = pk[s].peak;
            out[3 * s + 1] = pk[s].freq_hz;
            out[3 * s + 2] = pk[s].phase_deg;
        }
    } else {
        for (size_t s = 0; s < ns; s++)
            pk[s].undamped = 0;
    }
    /* an undamped resonance in range: no finite number is its peak */
    size_t hit;
    double first;
    wc_peaks_mark_undamped(w->modes, w->sys, sw->peak_grid ? NULL : w->pw->mdamp, w->ser,
                           ns, sw->grid.f[0], sw->grid.f[sw->grid.n - 1], pk, &hit,
                           &first);
    for (size_t s = 0; s < ns; s++)
        if (pk[s].undamped)
            return wc_error(WC_EFAIL,
                            "%s is unbounded at %.10g Hz (an undamped resonance: "
                            "no damping reaches it); give that mode some damping",
                            wc_model_series_name(sw->model, sw->series[s]),
                            pk[s].freq_hz);
    return WC_OK;
}

/* ---- threads ------------------------------------------------------------ */

typedef struct {
    wc_sweep_t *sw;
    wc_sweep_method_t method;
    size_t shard_i, shard_n, ntodo;
    double *out;
    unsigned char *ok;      /* per shard point: computed */
    pthread_mutex_t lock;
    size_t next;            /* next shard point to hand out */
    size_t ndone;
    int stop;
    int status;
    char msg[1024];
    unsigned long fallbacks;
} run_t;

static void *run_worker(void *arg)
{
    run_t *R = arg;
    worker_t w;
    int status = worker_init(&w, R->sw);
    size_t nv = wc_sweep_nvalues(R->sw);
    while (!status) {
        pthread_mutex_lock(&R->lock);
        size_t k0 = R->stop ? R->ntodo : R->next;
        R->next = GSL_MIN(R->ntodo, k0 + BLOCK);
        pthread_mutex_unlock(&R->lock);
        if (k0 >= R->ntodo)
            break;
        size_t k1 = GSL_MIN(R->ntodo, k0 + BLOCK), k;
        for (k = k0; k < k1 && !status; k++) {
            size_t p = R->shard_i + k * R->shard_n;
            status = point(&w, R->sw, R->method, p, R->out + k * nv);
            if (status) {
                char where[64];
                snprintf(where, sizeof where, "sweep point %zu", p);
                wc_error_prefix(status, where);
            } else {
                R->ok[k] = 1;
            }
        }
        pthread_mutex_lock(&R->lock);
        R->ndone += k - k0;
        pthread_mutex_unlock(&R->lock);
    }
    pthread_mutex_lock(&R->lock);
    R->fallbacks += w.fallbacks;
    if (status && !R->status) {
        R->status = status;
        snprintf(R->msg, sizeof R->msg, "%s", wc_error_message());
    }
    if (status)
        R->stop = 1;
    pthread_mutex_unlock(&R->lock);
    worker_free(&w);
    return NULL;
}

int wc_sweep_run(wc_sweep_t *sw, wc_sweep_method_t method, size_t threads,
                 size_t shard_i, size_t shard_n, double *out, size_t *done,
                 unsigned long *fallbacks,
                 void (*progress)(size_t done, size_t total))
{
    run_t R;
    pthread_t tid[256];
    size_t nt = 0;
    int status;
    if (done)
        *done = 0;
    if (fallbacks)
        *fallbacks = 0;
    if (shard_n == 0 || shard_i >= shard_n)
        return wc_error(WC_EINPUT, "shard %zu of %zu: need shard < shards", shard_i,
                        shard_n);
    memset(&R, 0, sizeof R);
    R.sw = sw;
    R.method = method;
    R.shard_i = shard_i;
    R.shard_n = shard_n;
    R.ntodo = sw->npoints > shard_i ? (sw->npoints - shard_i - 1) / shard_n + 1 : 0;
    R.out = out;
    if (R.ntodo == 0)
        return WC_OK;
    if (uses_lowrank(sw, method) && !sw->precomputed &&
        (status = precompute(sw)))
        return status;
    R.ok = calloc(R.ntodo, 1);
    if (!R.ok)
        return wc_error(WC_EFAIL, "out of memory");
    if (threads == 0) {
        long cores = sysconf(_SC_NPROCESSORS_ONLN);
        threads = cores > 0 ? (size_t) cores : 1;
    }
    threads = GSL_MIN(GSL_MIN(threads, 256), (R.ntodo + BLOCK - 1) / BLOCK);
    pthread_mutex_init(&R.lock, NULL);
    /* With progress, this thread only watches; otherwise it works too. */
    for (size_t t = progress ? 0 : 1; t < threads; t++)
        if (pthread_create(&tid[nt], NULL, run_worker, &R) == 0)
            nt++;
    if (!progress || nt == 0) {
        run_worker(&R);
    } else {
        for (;;) {
            pthread_mutex_lock(&R.lock);
            size_t d = R.ndone;
            int stop = R.stop;
            pthread_mutex_unlock(&R.lock);
            progress(d, R.ntodo);
            if (d >= R.ntodo || stop)
                break;
            struct timespec ts = {0, 100000000};
            nanosleep(&ts, NULL);
        }
    }
    for (size_t t = 0; t < nt; t++)
        pthread_join(tid[t], NULL);
    pthread_mutex_destroy(&R.lock);
    size_t lead = 0;
    while (lead < R.ntodo && R.ok[lead])
        lead++;
    free(R.ok);
    if (done)
        *done = lead;
    if (fallbacks)
        *fallbacks = R.fallbacks;
    if (R.status)
        return wc_error(R.status, "%s", R.msg);
    return WC_OK;
}
