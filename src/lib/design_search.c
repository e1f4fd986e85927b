/* design_search.c: a design's searches (design.h): the SQP with
 * derivatives (sqp_internal.h) and the Nelder-Mead simplex, selectable by
 * name, and the multi-start run that stops when its first starts agree. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_rng.h>

#include "design_internal.h"
#include "error.h"
#include "sqp_internal.h"

/* Ranks for the simplex, feasibility first whatever the objective's scale:
   a feasible point ranks at its objective divided by 2^e, e the binary
   exponent of the run's first feasible objective (exact, so the ranks keep
   every digit; clamped to +-2^RANK_MAX), an infeasible one at
   2^(RANK_MAX+1) (1 + violation), behind every feasible one and ordered by
   its violation; a failed one behind all. */
#define RANK_MAX 600
#define VIOLATION_CAP 1e100
#define FAILED 1e300
/* A summed relative violation this small is met: the SQP reaches an active
   constraint to rounding, from either side */
#define FEASIBLE_TOL 1e-12

/* Where value v of parameter j lies in its range, 0..1 (clipped). */
static double unit(const wc_design_t *d, size_t j, double v)
{
    v = d->logscale[j] ? log(v) : v;
    double t = (v - d->lo[j]) / (d->hi[j] - d->lo[j]);
    return GSL_MIN(GSL_MAX(t, 0.0), 1.0);
}

/* A constraint's scale: its bound's size (1 for a bound of 0). */
static double cons_scale(const wc_design_constraint_t *c)
{
    return fabs(c->bound) > 0 ? fabs(c->bound) : 1;
}

/* How far value v is past constraint c's bound (> 0: violated), unscaled. */
static double cons_excess(const wc_design_constraint_t *c, double v)
{
    return c->upper ? v - c->bound : c->bound - v;
}

/* Summed relative violation of the constraints at values cv. */
static double violation(const wc_design_t *d, const double *cv)
{
    double v = 0;
    for (size_t k = 0; k < d->ncons; k++) {
        double e = cons_excess(&d->cons[k], cv[k]);
        if (!(e <= 0)) /* NaN counts as violated */
            v += isnan(e) ? 1e6 : e / cons_scale(&d->cons[k]);
    }
    return v;
}

/* t in the unit box to parameter values x (rounding may step just
 * outside: the bounds are kept), and dx_j/dt_j (dxdt may be NULL). */
static void t_to_params(const wc_design_t *d, const double *t, double *x, double *dxdt)
{
    for (size_t j = 0; j < d->np; j++) {
        double w = d->hi[j] - d->lo[j], v = d->lo[j] + t[j] * w;
        x[j] = d->logscale[j] ? exp(v) : v;
        double lo = d->logscale[j] ? exp(d->lo[j]) : d->lo[j];
        double hi = d->logscale[j] ? exp(d->hi[j]) : d->hi[j];
        x[j] = GSL_MIN(GSL_MAX(x[j], lo), hi);
        if (dxdt)
            dxdt[j] = d->logscale[j] ? w * x[j] : w;
    }
}

/* u (the unconstrained plane, t = (1 + sin u) / 2) to parameter values x. */
static void to_params(const wc_design_t *d, const double *u, double *x)
{
    double t[WC_DESIGN_MAX_PARAMS];
    for (size_t j = 0; j < d->np; j++)
        t[j] = (1 + sin(u[j])) / 2;
    t_to_params(d, t, x, NULL);
}

static double rank(const gsl_vector *u, void *vd)
{
    wc_design_t *d = vd;
    double obj;
    to_params(d, u->data, d->x);
    if (wc_design_eval(d, d->x, &obj, d->cv)) {
        if (!d->failed)
            snprintf(d->fail_msg, sizeof d->fail_msg, "%s", wc_error_message());
        d->failed = 1;
        wc_error_clear();
        return FAILED;
    }
    double v = violation(d, d->cv);
    if (v > FEASIBLE_TOL)
        return ldexp(1 + GSL_MIN(v, VIOLATION_CAP), RANK_MAX + 1);
    if (!isfinite(obj)) {
        if (!d->failed) {
            int at = snprintf(d->fail_msg, sizeof d->fail_msg, "the objective is %g at", obj);
            for (size_t j = 0; j < d->np && at > 0 && (size_t) at < sizeof d->fail_msg; j++)
                at += snprintf(d->fail_msg + at, sizeof d->fail_msg - (size_t) at, "%s %s=%.10g",
                               j ? "," : "", d->path[j], d->x[j]);
        }
        d->failed = 1;
        return FAILED;
    }
    if (!d->have_scale && obj != 0) {
        frexp(obj, &d->scale_exp);
        d->have_scale = 1;
    }
    double r = ldexp(obj, -d->scale_exp), cap = ldexp(1, RANK_MAX);
    return GSL_MAX(GSL_MIN(r, cap), -cap);
}

/* Nelder-Mead: one start from u0: simplex runs, each restarted from the last one's
 * best with a smaller simplex, until a run no longer improves.  u0 gets
 * the best point, *best its rank. */
static int search_simplex(wc_design_t *d, double *u0, double *best, size_t budget)
{
    gsl_multimin_fminimizer *s = d->nm;
    gsl_multimin_function fn = {rank, d->np, d};
    gsl_vector_view uv = gsl_vector_view_array(u0, d->np);
    gsl_vector *step = gsl_vector_alloc(d->np);
    size_t start = d->evals;
    double fbest = GSL_POSINF, size0 = 0.4;
    int status = WC_OK;
    if (!step)
        return wc_error(WC_EFAIL, "out of memory");
    for (int pass = 0; pass < 8 && d->evals - start < budget; pass++) {
        gsl_vector_set_all(step, size0);
        if ((status = gsl_multimin_fminimizer_set(s, &fn, &uv.vector, step))) {
            status = wc_error(WC_EFAIL, "design: the simplex could not start: %s",
                              gsl_strerror(status));
            break;
        }
        /* stops when the simplex is small, or when its best value has not
           moved by 1e-13 of itself in 40 np iterations (a minimum at a
           bound, where the sine transform is flat, or a flat valley) */
        double flast = GSL_POSINF;
        size_t still = 0;
        while (d->evals - start < budget) {
            if (gsl_multimin_fminimizer_iterate(s))
                break; /* no progress possible */
            if (gsl_multimin_fminimizer_size(s) < d->opt.xtol)
                break;
            double fm = gsl_multimin_fminimizer_minimum(s);
            if (fm < flast - 1e-13 * fabs(flast)) {
                flast = fm;
                still = 0;
            } else if (++still >= 40 * d->np)
                break;
        }
        double f = gsl_multimin_fminimizer_minimum(s);
        int better = f < fbest - 1e-15 * fabs(fbest);
        if (f <= fbest) {
            fbest = f;
            gsl_vector_memcpy(&uv.vector, gsl_multimin_fminimizer_x(s));
        }
        if (!better && pass > 0)
            break;
        size0 = 0.05;
    }
    gsl_vector_free(step);
    *best = fbest;
    return status;
}

/* The constraints as c_k <= 0, each over its bound's size (violation's
 * terms, signed). */
static void cons_form(const wc_design_t *d, const double *cv, double *c)
{
    for (size_t k = 0; k < d->ncons; k++)
        c[k] = cons_excess(&d->cons[k], cv[k]) / cons_scale(&d->cons[k]);
}

/* sqp.c's function: the objective over d->fscale (set by a run's first
 * evaluation: a power of 2, so no digit is lost) and the constraints at t,
 * with their derivatives in closed form where d->analytic (and the
 * evaluation gave them), else by central differences (one-sided at the
 * box's faces) of 1e-6 in t. */
static int sqp_fn(void *vd, const double *t, double *f, double *c, double *g, double *J)
{
    wc_design_t *d = vd;
    size_t np = d->np, m = d->ncons;
    double x[WC_DESIGN_MAX_PARAMS], dxdt[WC_DESIGN_MAX_PARAMS], obj;
    double cv[WC_DESIGN_MAX_CONSTRAINTS], gobj[WC_DESIGN_MAX_PARAMS];
    double gcv[WC_DESIGN_MAX_CONSTRAINTS * WC_DESIGN_MAX_PARAMS];
    if (d->evals - d->run_start > d->opt.max_evals)
        return -1; /* the start's budget is spent */
    t_to_params(d, t, x, dxdt);
    int grad = g != NULL, closed = grad && d->analytic;
    if (wci_design_eval_at(d, x, &obj, cv, closed ? gobj : NULL, gcv)) {
        if (!d->failed)
            snprintf(d->fail_msg, sizeof d->fail_msg, "%s", wc_error_message());
        d->failed = 1;
        wc_error_clear();
        return -1;
    }
    if (!isfinite(obj))
        return -1;
    if (!(d->fscale > 0)) {
        int e = 0;
        frexp(obj, &e);
        d->fscale = obj != 0 ? ldexp(1, e) : 1;
    }
    *f = obj / d->fscale;
    cons_form(d, cv, c);
    if (!grad)
        return 0;
    if (closed && d->grad_done) {
        for (size_t j = 0; j < np; j++) {
            g[j] = gobj[j] * dxdt[j] / d->fscale;
            for (size_t k = 0; k < m; k++)
                J[k * np + j] = (d->cons[k].upper ? 1 : -1) * gcv[k * np + j] * dxdt[j] /
                                cons_scale(&d->cons[k]);
        }
        return 0;
    }
    double tp[WC_DESIGN_MAX_PARAMS], fp, fm, cp[WC_DESIGN_MAX_CONSTRAINTS];
    double cm[WC_DESIGN_MAX_CONSTRAINTS];
    memcpy(tp, t, np * sizeof *tp);
    for (size_t j = 0; j < np; j++) {
        double hi = GSL_MIN(t[j] + 1e-6, 1), lo = GSL_MAX(t[j] - 1e-6, 0);
        tp[j] = hi;
        if (sqp_fn(d, tp, &fp, cp, NULL, NULL))
            return -1;
        tp[j] = lo;
        if (sqp_fn(d, tp, &fm, cm, NULL, NULL))
            return -1;
        tp[j] = t[j];
        g[j] = (fp - fm) / (hi - lo);
        for (size_t k = 0; k < m; k++)
            J[k * np + j] = (cp[k] - cm[k]) / (hi - lo);
    }
    return 0;
}

/* SQP from u0 (sqp_internal.h): u0 gets the point reached, *best its rank. */
static int search_sqp(wc_design_t *d, double *u0, double *best, size_t budget)
{
    double t[WC_DESIGN_MAX_PARAMS];
    size_t calls = 0;
    (void) budget; /* checked by sqp_fn through d->run_start */
    for (size_t j = 0; j < d->np; j++)
        t[j] = (1 + sin(u0[j])) / 2;
    wci_sqp_opts_t o = {d->np, d->ncons, d->opt.xtol, 500, d->analytic};
    d->fscale = 0;
    if (wci_sqp_minimize(sqp_fn, d, &o, t, &calls) == 0)
        for (size_t j = 0; j < d->np; j++)
            u0[j] = asin(GSL_MAX(-1.0, GSL_MIN(1.0, 2 * t[j] - 1)));
    gsl_vector_view uv = gsl_vector_view_array(u0, d->np);
    *best = rank(&uv.vector, d);
    return WC_OK;
}

const wc_design_method_t wc_design_methods[] = {
    {"sqp", "SQP (S-l1-QP, damped BFGS) in the bounds' unit box", search_sqp},
    {"simplex", "Nelder-Mead on the sine-transformed bounds", search_simplex},
    {NULL, NULL, NULL}};

const wc_design_method_t *wc_design_method_lookup(const char *name)
{
    for (const wc_design_method_t *m = wc_design_methods; name && m->name; m++)
        if (strcmp(m->name, name) == 0)
            return m;
    return NULL;
}

const wc_design_method_t *wc_design_method(const wc_design_t *d)
{
    return d->method;
}

int wc_design_closed_form(const wc_design_t *d)
{
    return d->analytic;
}

/* Whether two starts that ended at ranks fu and fv reached one optimum:
 * ranks within 1e-9 (relative), wherever the points are (a flat valley
 * leaves them apart; optima of one value are one for what more starts
 * could find). */
static int same_optimum(double fu, double fv)
{
    return fabs(fu - fv) <= 1e-9 * GSL_MAX(fabs(fu), fabs(fv));
}

int wc_design_run(wc_design_t *d, wc_design_result_t *res)
{
    size_t np = d->np;
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    double u[WC_DESIGN_MAX_PARAMS], ubest[WC_DESIGN_MAX_PARAMS], fbest = GSL_POSINF;
    double opt_f[WC_DESIGN_AGREE];
    int status = WC_OK;
    memset(res, 0, sizeof *res);
    res->np = np;
    res->ncons = d->ncons;
    res->p = wc_malloc_n(np, 1, sizeof *res->p);
    res->cv = wc_malloc_n(d->ncons, 1, sizeof *res->cv);
    res->active = calloc(d->ncons ? d->ncons : 1, sizeof *res->active);
    if (!rng || !res->p || !res->cv || !res->active) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    gsl_rng_set(rng, d->opt.seed);
    d->evals = 0;
    d->failed = 0;
    d->have_scale = 0;
    d->scale_exp = 0;
    /* the model's own values (as set when the design was made: every
       evaluation overwrites them), then the added starts, then random */
    double own[WC_DESIGN_MAX_PARAMS];
    for (size_t j = 0; j < np; j++)
        own[j] = d->own[j];
    size_t nstarts = d->opt.starts + d->nextra;
    if (d->opt.progress)
        d->opt.progress(0, nstarts);
    for (size_t k = 0; k < nstarts; k++) {
        for (size_t j = 0; j < np; j++) {
            double t = k == 0              ? unit(d, j, own[j])
                       : k <= d->nextra    ? unit(d, j, d->extra[k - 1][j])
                                           : gsl_rng_uniform(rng);
            u[j] = asin(2 * t - 1);
        }
        double f = GSL_POSINF;
        d->run_start = d->evals;
        if ((status = d->method->search(d, u, &f, d->opt.max_evals)))
            goto cleanup;
        res->starts_run = k + 1;
        if (f < fbest) {
            fbest = f;
            memcpy(ubest, u, np * sizeof *u);
            res->best_start = k;
        }
        /* the distinct optima reached (the first WC_DESIGN_AGREE kept to
           compare with) */
        int seen = !(f < FAILED);
        for (size_t i = 0; i < res->optima && i < WC_DESIGN_AGREE && !seen; i++)
            seen = same_optimum(f, opt_f[i]);
        if (!seen) {
            if (res->optima < WC_DESIGN_AGREE)
                opt_f[res->optima] = f;
            res->optima++;
        }
        if (d->opt.progress)
            d->opt.progress(d->opt.adaptive && res->optima == 1 && k + 1 >= WC_DESIGN_AGREE
                                ? nstarts : k + 1, nstarts);
        /* multi-start where it pays: the first starts all reached one
           optimum, so the others would too (said in the result) */
        if (d->opt.adaptive && res->optima == 1 && k + 1 >= WC_DESIGN_AGREE)
            break;
    }
    if (!(fbest < FAILED)) {
        status = wc_error(WC_EFAIL, "design: no evaluation succeeded (%s)", d->fail_msg);
        goto cleanup;
    }
    to_params(d, ubest, res->p);
    size_t evals = d->evals;
    if ((status = wc_design_result_at(d, res->p, res)))
        goto cleanup;
    res->evals = evals;
cleanup:
    gsl_rng_free(rng);
    if (status)
        wc_design_result_clear(res);
    return status;
}

int wc_design_result_at(wc_design_t *d, const double *p, wc_design_result_t *res)
{
    if (p != res->p)
        memcpy(res->p, p, d->np * sizeof *p);
    int status = wc_design_eval(d, res->p, &res->objective, res->cv);
    if (status)
        return status;
    res->violation = violation(d, res->cv);
    res->feasible = !(res->violation > 1e-9);
    for (size_t k = 0; k < d->ncons; k++)
        res->active[k] = fabs(res->cv[k] - d->cons[k].bound) <= 1e-6 * cons_scale(&d->cons[k]) ||
                         cons_excess(&d->cons[k], res->cv[k]) > 0;
    return WC_OK;
}

void wc_design_result_clear(wc_design_result_t *res)
{
    if (!res)
        return;
    free(res->p);
    free(res->cv);
    free(res->active);
    memset(res, 0, sizeof *res);
}
