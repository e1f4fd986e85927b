/* fit.c: nonlinear least-squares fit of model parameters to measured
 * transmissibility (see fit.h).  Solver: gsl_multifit_nlinear trust region
 * (More, "The Levenberg-Marquardt algorithm: implementation and theory",
 * Lecture Notes in Math. 630, 1978; GSL manual ch. "Nonlinear Least-Squares
 * Fitting").  Bounded parameters use the sine transform of MINUIT (James &
 * Roos, Comput. Phys. Commun. 10, 1975) applied to ln p.  Standard errors
 * come from (J^T J)^-1 in ln p (gsl_multifit_nlinear_covar) scaled by the
 * reduced chi-square, as lmfit reports them. */
#include "fit.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "assemble.h"
#include "error.h"
#include "frf.h"
#include "grid.h"
#include "peaks.h"

#define PEAK_MATCH 0.005  /* relative: the measured peak is reached */
#define PRIOR_WEIGHT 1e-4 /* peak data, np > 2: pull per unit of ln p */
#define FD_STEP 1e-5      /* forward-difference step in u (peak data) */

const wc_fit_method_t wc_fit_methods[] = {
    {"lm", &gsl_multifit_nlinear_trs_lm, "Levenberg-Marquardt"},
    {"lmaccel", &gsl_multifit_nlinear_trs_lmaccel,
     "Levenberg-Marquardt with geodesic acceleration"},
    {"dogleg", &gsl_multifit_nlinear_trs_dogleg, "Powell's dogleg"},
    {NULL, NULL, NULL},
};

const wc_fit_method_t *wc_fit_method_lookup(const char *name)
{
    for (size_t i = 0; wc_fit_methods[i].name; i++)
        if (strcmp(wc_fit_methods[i].name, name) == 0)
            return &wc_fit_methods[i];
    return NULL;
}

void wc_fit_options_default(wc_fit_options_t *opt)
{
    opt->method = &wc_fit_methods[0];
    opt->fmin = 0.5;
    opt->fmax = 15.0;
    opt->df = 0.0;
    opt->points = 200;
    opt->max_iter = 200;
    opt->xtol = 1e-10;
    opt->gtol = 1e-10;
    opt->ftol = 0.0;
    opt->peak_tol = 1e-7;
}

struct wc_fit {
    wc_model_t *model;
    wc_system_t *sys;
    const wc_data_t *data;
    size_t series;
    size_t np;
    wc_fit_param_t *param;
    wc_fit_options_t opt;
    int peak;          /* peak data */
    size_t ndata;      /* data residuals: data->n, or 2 for a peak */
    size_t n;          /* all residuals: ndata + priors */
    double *lnp0;      /* ln of the start values (priors) */
    /* curve workspace */
    wc_impedance_t *imp;
    gsl_vector_complex *Y, *rhs, *dY;
    /* peak workspace */
    wc_frf_t *frf;
    wc_grid_t grid;
    wc_peaks_workspace_t *pws;
    double *p, *dpdu, *r1, *r2, *Jp; /* scratch */
    int local;         /* peak data: search near last_peak_f only */
    double last_peak_f; /* Hz */
    int status;        /* error raised inside a GSL callback */
};

size_t wc_fit_nresiduals(const wc_fit_t *fit)
{
    return fit->n;
}

/* ---- parameter transforms ------------------------------------------- */

static void to_external(const wc_fit_t *fit, const double *u, double *p,
                        double *dpdu)
{
    for (size_t j = 0; j < fit->np; j++) {
        const wc_fit_param_t *q = &fit->param[j];
        if (q->bounded) {
            double a = log(q->lo), b = log(q->hi);
            p[j] = exp(a + (b - a) * (1 + sin(u[j])) / 2);
            if (dpdu)
                dpdu[j] = p[j] * (b - a) * cos(u[j]) / 2;
        } else {
            p[j] = exp(u[j]);
            if (dpdu)
                dpdu[j] = p[j];
        }
    }
}

static double to_internal(const wc_fit_param_t *q, double p)
{
    if (!q->bounded)
        return log(p);
    double a = log(q->lo), b = log(q->hi);
    double s = 2 * (log(p) - a) / (b - a) - 1;
    return asin(GSL_MAX(-1.0, GSL_MIN(1.0, s)));
}

static void set_params(wc_fit_t *fit, const double *p)
{
    for (size_t j = 0; j < fit->np; j++)
        wc_model_param_put(fit->model, &fit->param[j].ref, p[j]);
    wc_system_fill(fit->sys, fit->model);
}

/* ---- curve residuals and analytic Jacobian --------------------------- */

/* rhs += w (dF/dq - (dZ/dq) Y) for the k (or, with dc, the c) of link l. */
static void add_link(const wc_link_t *l, gsl_complex w, const gsl_vector_complex *Y,
                     gsl_vector_complex *rhs)
{
    gsl_complex ya = gsl_vector_complex_get(Y, l->a);
    gsl_complex *ra = gsl_vector_complex_ptr(rhs, l->a);
    if (l->b == WC_GROUND) {
        *ra = gsl_complex_add(*ra, gsl_complex_mul(w, gsl_complex_sub(GSL_COMPLEX_ONE, ya)));
    } else {
        gsl_complex d =
            gsl_complex_mul(w, gsl_complex_sub(ya, gsl_vector_complex_get(Y, l->b)));
        gsl_complex *rb = gsl_vector_complex_ptr(rhs, l->b);
        *ra = gsl_complex_sub(*ra, d);
        *rb = gsl_complex_add(*rb, d);
    }
}

/* rhs = dF/dp - (dZ/dp) Y for parameter ref at omega (y0 = 1). */
static void dz_rhs(const wc_fit_t *fit, const wc_param_ref_t *ref,
                   double omega, const gsl_vector_complex *Y,
                   gsl_vector_complex *rhs)
{
    const wc_model_t *m = fit->model;
    gsl_vector_complex_set_zero(rhs);
    int coupled;
    double r = wc_model_param_scale(m, ref, &coupled);
    if (ref->kind == WC_PARAM_MASS && coupled) {
        /* m_q = M s_q / S over the group, S the sum of its path masses s:
           dm_q/ds_i = r [q = i] - m_q / S; scaled links k = r k_path:
           dk/ds_i = -k / S */
        size_t i = ref->index;
        const wc_group_t *g = &m->groups[m->mass[i].group];
        double S = g->path_mass;
        for (size_t q = 0; q < m->n_mass; q++)
            if (m->mass[q].group == m->mass[i].group)
                gsl_vector_complex_set(
                    rhs, q,
                    gsl_complex_mul_real(gsl_vector_complex_get(Y, q),
                                         omega * omega *
                                             ((q == i ? r : 0) - m->mass[q].m / S)));
        if (g->scale_tissue != 0)
            for (size_t j = 0; j < m->n_link; j++)
                if (m->link[j].group == m->mass[i].group)
                    add_link(&m->link[j],
                             gsl_complex_rect(-m->link[j].k / S,
                                              -omega * m->link[j].c / S),
                             Y, rhs);
    } else if (ref->kind == WC_PARAM_MASS) {
        size_t i = ref->index;
        gsl_vector_complex_set(
            rhs, i, gsl_complex_mul_real(gsl_vector_complex_get(Y, i),
                                         omega * omega));
    } else if (ref->kind == WC_PARAM_K || ref->kind == WC_PARAM_C) {
        add_link(&m->link[ref->index],
                 ref->kind == WC_PARAM_K ? gsl_complex_rect(r, 0)
                                         : gsl_complex_rect(0, omega * r),
                 Y, rhs);
    } else if (ref->kind == WC_PARAM_BODY_MASS) {
        /* every group mass scales as m_i / M (and k, c of its links too) */
        const wc_group_t *g = &m->groups[ref->index];
        for (size_t i = 0; i < m->n_mass; i++)
            if (m->mass[i].group == (int) ref->index)
                gsl_vector_complex_set(
                    rhs, i,
                    gsl_complex_mul_real(gsl_vector_complex_get(Y, i),
                                         omega * omega * m->mass[i].m / g->body_mass));
        if (g->scale_tissue != 0)
            for (size_t j = 0; j < m->n_link; j++)
                if (m->link[j].group == (int) ref->index)
                    add_link(&m->link[j],
                             gsl_complex_rect(m->link[j].k / g->body_mass,
                                              omega * m->link[j].c / g->body_mass),
                             Y, rhs);
    } /* the amplitude does not change Y / y0 */
}

/* d|T|/dp of the fit's series from Y and dY. */
static double dmag(const wc_fit_t *fit, const gsl_vector_complex *Y,
                   const gsl_vector_complex *dY)
{
    const wc_model_t *m = fit->model;
    gsl_complex T, dT;
    if (fit->series < m->n_mass) {
        T = gsl_vector_complex_get(Y, fit->series);
        dT = gsl_vector_complex_get(dY, fit->series);
    } else {
        const wc_observable_t *o = &m->obs[fit->series - m->n_mass];
        gsl_complex yn = gsl_vector_complex_get(Y, o->num);
        gsl_complex dyn = gsl_vector_complex_get(dY, o->num);
        if (o->den == WC_GROUND) {
            T = yn;
            dT = dyn;
        } else {
            gsl_complex yd = gsl_vector_complex_get(Y, o->den);
            gsl_complex dyd = gsl_vector_complex_get(dY, o->den);
            T = gsl_complex_div(yn, yd);
            dT = gsl_complex_div(
                gsl_complex_sub(gsl_complex_mul(dyn, yd), gsl_complex_mul(yn, dyd)),
                gsl_complex_mul(yd, yd));
        }
    }
    double a = gsl_complex_abs(T);
    return a > 0 ? GSL_REAL(gsl_complex_mul(gsl_complex_conjugate(T), dT)) / a
                 : 0.0;
}

/* Model |T| at every data frequency into out[n] (curve data). */
static int curve_values(wc_fit_t *fit, double *out)
{
    int status;
    for (size_t i = 0; i < fit->data->n; i++) {
        double omega = 2 * M_PI * fit->data->freq_hz[i];
        if ((status = wc_impedance_factor(fit->imp, fit->sys, omega)) ||
            (status = wc_impedance_solve(fit->imp, fit->imp->F, fit->Y)))
            return status;
        out[i] = wc_series_value(fit->model, fit->series, fit->Y, NULL);
    }
    return WC_OK;
}

static int curve_eval(wc_fit_t *fit, double *r, double *J)
{
    const wc_data_t *d = fit->data;
    int status;
    for (size_t i = 0; i < d->n; i++) {
        double omega = 2 * M_PI * d->freq_hz[i];
        double w = d->sd ? d->sd[i] : 1.0;
        if ((status = wc_impedance_factor(fit->imp, fit->sys, omega)) ||
            (status = wc_impedance_solve(fit->imp, fit->imp->F, fit->Y)))
            return status;
        r[i] = (wc_series_value(fit->model, fit->series, fit->Y, NULL) -
                d->value[i]) / w;
        for (size_t j = 0; J && j < fit->np; j++) {
            dz_rhs(fit, &fit->param[j].ref, omega, fit->Y, fit->rhs);
            if ((status = wc_impedance_solve(fit->imp, fit->rhs, fit->dY)))
                return status;
            J[i * fit->np + j] = dmag(fit, fit->Y, fit->dY) / w;
        }
    }
    return WC_OK;
}

/* ---- peak residuals --------------------------------------------------- */

/* The model's peak: a grid scan, or with fit->local set (finite-difference
 * perturbations) a local search from the last peak found. */
static int model_peak(wc_fit_t *fit, double *f, double *T)
{
    wc_peak_t pk;
    int status =
        fit->local && fit->last_peak_f > 0
            ? wc_peaks_local(fit->frf, fit->model, fit->pws, fit->series,
                             fit->last_peak_f, fit->grid.f[0],
                             fit->grid.f[fit->grid.n - 1], &pk)
            : wc_peaks_find_ws(fit->frf, fit->model, &fit->grid, fit->pws,
                               fit->series, 1, &pk);
    if (status)
        return status;
    if (!fit->local)
        fit->last_peak_f = pk.freq_hz;
    *f = pk.freq_hz;
    *T = pk.peak;
    return WC_OK;
}

static int peak_eval(wc_fit_t *fit, const double *p, double *r)
{
    double f, T;
    int status = model_peak(fit, &f, &T);
    if (status)
        return status;
    r[0] = (f - fit->data->freq_hz[0]) / fit->data->freq_hz[0];
    r[1] = (T - fit->data->value[0]) / fit->data->value[0];
    for (size_t j = 0; j < fit->n - 2; j++)
        r[2 + j] = PRIOR_WEIGHT * (log(p[j]) - fit->lnp0[j]);
    return WC_OK;
}

/* ---- GSL callbacks ---------------------------------------------------- */

static int eval_u(wc_fit_t *fit, const double *u, double *r)
{
    to_external(fit, u, fit->p, NULL);
    set_params(fit, fit->p);
    return fit->peak ? peak_eval(fit, fit->p, r) : curve_eval(fit, r, NULL);
}

static int cb_f(const gsl_vector *x, void *params, gsl_vector *f)
{
    wc_fit_t *fit = params;
    int status = eval_u(fit, x->data, fit->r1);
    if (status) {
        fit->status = status;
        return GSL_EDOM;
    }
    for (size_t i = 0; i < fit->n; i++)
        gsl_vector_set(f, i, fit->r1[i]);
    return GSL_SUCCESS;
}

/* J[n x np] with respect to u: analytic for curves, forward differences
 * for peak data. */
static int jacobian_u(wc_fit_t *fit, const double *u, double *J)
{
    size_t n = fit->n, np = fit->np;
    int status;
    if (!fit->peak) {
        to_external(fit, u, fit->p, fit->dpdu);
        set_params(fit, fit->p);
        if ((status = curve_eval(fit, fit->r1, J)))
            return status;
        for (size_t i = 0; i < n; i++)
            for (size_t j = 0; j < np; j++)
                J[i * np + j] *= fit->dpdu[j];
        return WC_OK;
    }
    double *uu = malloc(np * sizeof *uu);
    if (!uu)
        return wc_error(WC_EFAIL, "out of memory");
    memcpy(uu, u, np * sizeof *uu);
    if ((status = eval_u(fit, u, fit->r2)))
        goto done;
    fit->local = 1;
    for (size_t j = 0; j < np; j++) {
        double h = FD_STEP * GSL_MAX(1.0, fabs(u[j]));
        uu[j] = u[j] + h;
        if ((status = eval_u(fit, uu, fit->r1)))
            break;
        uu[j] = u[j];
        for (size_t i = 0; i < n; i++)
            J[i * np + j] = (fit->r1[i] - fit->r2[i]) / h;
    }
done:
    fit->local = 0;
    free(uu);
    return status;
}

static int cb_df(const gsl_vector *x, void *params, gsl_matrix *Jm)
{
    wc_fit_t *fit = params;
    int status = jacobian_u(fit, x->data, fit->Jp);
    if (status) {
        fit->status = status;
        return GSL_EDOM;
    }
    for (size_t i = 0; i < fit->n; i++)
        for (size_t j = 0; j < fit->np; j++)
            gsl_matrix_set(Jm, i, j, fit->Jp[i * fit->np + j]);
    return GSL_SUCCESS;
}

int wc_fit_eval(wc_fit_t *fit, const double *p, double *r, double *J)
{
    int status;
    double *u = malloc(fit->np * sizeof *u);
    if (!u)
        return wc_error(WC_EFAIL, "out of memory");
    for (size_t j = 0; j < fit->np; j++)
        u[j] = to_internal(&fit->param[j], p[j]);
    set_params(fit, p);
    status = fit->peak ? peak_eval(fit, p, r) : curve_eval(fit, r, NULL);
    if (!status && J) {
        status = jacobian_u(fit, u, J);
        to_external(fit, u, fit->p, fit->dpdu);
        for (size_t i = 0; !status && i < fit->n; i++)
            for (size_t j = 0; j < fit->np; j++)
                J[i * fit->np + j] /= fit->dpdu[j];
    }
    free(u);
    return status;
}

/* ---- set-up ----------------------------------------------------------- */

/* Takes spec's bounds into q (a parameter of the fit), checked. */
static int take_bounds(wc_fit_param_t *q, const wc_fit_spec_t *spec)
{
    if (!spec->bounded)
        return WC_OK;
    double lo = spec->lo, hi = spec->hi;
    if (!(lo > 0 && hi > lo && isfinite(hi)))
        return wc_error(WC_EINPUT, "%s: the bounds %g..%g need 0 < lo < hi "
                        "(parameters are fitted in log space)", q->path, lo, hi);
    int mass = q->ref.kind == WC_PARAM_MASS || q->ref.kind == WC_PARAM_BODY_MASS;
    if ((mass && (lo < WC_MODEL_MIN_MASS || hi > WC_MODEL_MAX_MASS)) ||
        ((q->ref.kind == WC_PARAM_K || q->ref.kind == WC_PARAM_C) && hi > WC_MODEL_MAX_KC))
        return wc_error(WC_EINPUT, "%s: the bounds %g..%g are beyond its domain (%s)",
                        q->path, lo, hi, mass ? "1e-9..1e12 kg" : "at most 1e20");
    q->bounded = 1;
    q->lo = lo;
    q->hi = hi;
    return WC_OK;
}

void wc_fit_free(wc_fit_t *fit)
{
    if (!fit)
        return;
    for (size_t j = 0; fit->param && j < fit->np; j++)
        free(fit->param[j].path);
    free(fit->param);
    free(fit->lnp0);
    wc_system_free(fit->sys);
    wc_impedance_free(fit->imp);
    gsl_vector_complex_free(fit->Y);
    gsl_vector_complex_free(fit->rhs);
    gsl_vector_complex_free(fit->dY);
    wc_frf_free(fit->frf);
    wc_grid_clear(&fit->grid);
    wc_peaks_workspace_free(fit->pws);
    free(fit->p);
    free(fit->dpdu);
    free(fit->r1);
    free(fit->r2);
    free(fit->Jp);
    free(fit);
}

int wc_fit_alloc(wc_model_t *model, const wc_data_t *data, size_t series,
                 const wc_fit_spec_t *spec, size_t np, const wc_fit_options_t *opt,
                 wc_fit_t **out)
{
    wc_fit_t *fit = calloc(1, sizeof *fit);
    wc_pos_t dpos = {data->file, 0, 0};
    int status = WC_OK;
    *out = NULL;
    if (!fit)
        return wc_error(WC_EFAIL, "out of memory");
    fit->model = model;
    fit->data = data;
    fit->series = series;
    fit->np = np;
    fit->opt = *opt;
    fit->peak = data->kind == WC_DATA_PEAK;
    if (np == 0) {
        status = wc_error(WC_EINPUT, "no parameters to fit");
        goto fail;
    }
    fit->param = calloc(np, sizeof *fit->param);
    fit->lnp0 = calloc(np, sizeof *fit->lnp0);
    if (!fit->param || !fit->lnp0)
        goto nomem;
    for (size_t j = 0; j < np; j++) {
        wc_fit_param_t *q = &fit->param[j];
        const char *path = spec[j].path;
        if ((status = wc_model_param_ref(model, path, &q->ref)))
            goto fail;
        for (size_t i = 0; i < j; i++)
            if (strcmp(fit->param[i].path, path) == 0) {
                status = wc_error(WC_EINPUT, "%.100s is fitted twice", path);
                goto fail;
            }
        if (!(q->path = strdup(path)))
            goto nomem;
        if (q->ref.kind == WC_PARAM_SCALE_TISSUE) {
            status = wc_error(WC_EINPUT, "%s is a switch (0 or 1), not a "
                              "parameter to fit", q->path);
            goto fail;
        }
        q->start = *q->ref.value;
        if (!(q->start > 0)) {
            status = wc_error(WC_EINPUT,
                              "%s is %g: a fitted parameter must start > 0 "
                              "(it is fitted in log space)",
                              q->path, q->start);
            goto fail;
        }
        if ((status = take_bounds(q, &spec[j])))
            goto fail;
        fit->lnp0[j] = log(q->start);
    }
    for (size_t j = 0; j < np; j++) /* a body mass and what it scales */
        for (size_t i = 0; i < np; i++) {
            const wc_param_ref_t *bj = &fit->param[j].ref, *qi = &fit->param[i].ref;
            if (bj->kind != WC_PARAM_BODY_MASS)
                continue;
            int g = (int) bj->index;
            int scaled = (qi->kind == WC_PARAM_MASS && model->mass[qi->index].group == g) ||
                         ((qi->kind == WC_PARAM_K || qi->kind == WC_PARAM_C) &&
                          model->link[qi->index].group == g &&
                          model->groups[g].scale_tissue != 0);
            if (scaled) {
                status = wc_error(WC_EINPUT, "%s and %s cannot both be fitted "
                                  "(the body mass scales the other)",
                                  fit->param[j].path, fit->param[i].path);
                goto fail;
            }
        }
    for (size_t j = 0; j < np; j++) {
        wc_fit_param_t *q = &fit->param[j];
        if (q->bounded && (q->start < q->lo || q->start > q->hi)) {
            status = wc_error(WC_EINPUT,
                              "%s starts at %g, outside its bounds %g..%g",
                              q->path, q->start, q->lo, q->hi);
            goto fail;
        }
    }
    if (fit->peak) {
        if (data->n != 1) {
            status = wc_error_at(WC_EINPUT, &dpos,
                                 "peak data need exactly one row "
                                 "(freq_hz,transmissibility), got %zu",
                                 data->n);
            goto fail;
        }
        fit->ndata = 2;
        fit->n = 2 + (np > 2 ? np : 0);
    } else {
        if (data->n < np + 1) {
            status = wc_error_at(WC_EINPUT, &dpos,
                                 "%zu data points cannot fit %zu parameters "
                                 "(need at least %zu)",
                                 data->n, np, np + 1);
            goto fail;
        }
        if (data->n <= 2) {
            status = wc_error_at(WC_EINPUT, &dpos,
                                 "%zu data points: the goodness of fit "
                                 "(eq. 36) needs N > 2",
                                 data->n);
            goto fail;
        }
        fit->ndata = fit->n = data->n;
    }
    if ((status = wc_system_alloc(model, &fit->sys)))
        goto fail;
    fit->p = malloc(np * sizeof *fit->p);
    fit->dpdu = malloc(np * sizeof *fit->dpdu);
    fit->r1 = malloc(fit->n * sizeof *fit->r1);
    fit->r2 = malloc(fit->n * sizeof *fit->r2);
    fit->Jp = malloc(fit->n * np * sizeof *fit->Jp);
    if (!fit->p || !fit->dpdu || !fit->r1 || !fit->r2 || !fit->Jp)
        goto nomem;
    if (fit->peak) {
        if ((status = opt->df > 0
                          ? wc_grid_step(&fit->grid, opt->fmin, opt->fmax, opt->df)
                          : wc_grid_points(&fit->grid, opt->fmin, opt->fmax,
                                           opt->points, 1)) ||
            (status = wc_frf_alloc(wc_frf_direct, fit->sys, &fit->frf)) ||
            (status = wc_peaks_workspace_alloc(model, fit->grid.n, &fit->pws)))
            goto fail;
        if (fit->grid.n < 3) {
            status = wc_error(WC_EINPUT, "peak search needs at least 3 "
                              "frequencies; widen the range fmin..fmax");
            goto fail;
        }
    } else {
        if ((status = wc_impedance_alloc(model->n_mass, &fit->imp)))
            goto fail;
        fit->Y = gsl_vector_complex_alloc(model->n_mass);
        fit->rhs = gsl_vector_complex_alloc(model->n_mass);
        fit->dY = gsl_vector_complex_alloc(model->n_mass);
        if (!fit->Y || !fit->rhs || !fit->dY)
            goto nomem;
    }
    *out = fit;
    return WC_OK;
nomem:
    status = wc_error(WC_EFAIL, "out of memory");
fail:
    wc_fit_free(fit);
    return status;
}

/* ---- run -------------------------------------------------------------- */

/* Standard errors and correlations from the Jacobian in ln p at p. */
static int covariance(wc_fit_t *fit, wc_fit_result_t *res, double chi2)
{
    size_t nd = fit->ndata, np = fit->np;
    int status = WC_OK;
    if (nd <= np)
        return WC_OK; /* no degrees of freedom: no standard errors */
    gsl_matrix *J = gsl_matrix_alloc(nd, np);
    gsl_matrix *cov = gsl_matrix_alloc(np, np);
    double *Jp = malloc(fit->n * np * sizeof *Jp);
    double *r = malloc(fit->n * sizeof *r);
    if (!J || !cov || !Jp || !r) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    double *pv = malloc(np * sizeof *pv);
    if (!pv) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    for (size_t j = 0; j < np; j++)
        pv[j] = res->param[j].value;
    status = wc_fit_eval(fit, pv, r, Jp);
    if (!status) /* columns d r / d ln p */
        for (size_t i = 0; i < nd; i++)
            for (size_t j = 0; j < np; j++)
                gsl_matrix_set(J, i, j, Jp[i * np + j] * pv[j]);
    free(pv);
    if (status)
        goto cleanup;
    if ((status = gsl_multifit_nlinear_covar(J, 1e-10, cov))) {
        status = wc_error(WC_EFAIL, "covariance failed: %s",
                          gsl_strerror(status));
        goto cleanup;
    }
    double scale = chi2 / (double) (nd - np);
    res->have_covar = 1;
    for (size_t j = 0; j < np; j++) {
        double c = gsl_matrix_get(cov, j, j);
        res->param[j].identifiable = c > 0;
        if (!(c > 0))
            res->covar_singular = 1;
        res->param[j].stderr_ =
            c > 0 ? res->param[j].value * sqrt(c * scale) : NAN;
    }
    for (size_t i = 0; i < np; i++)
        for (size_t j = 0; j < np; j++) {
            double ci = gsl_matrix_get(cov, i, i), cj = gsl_matrix_get(cov, j, j);
            res->corr[i * np + j] = (ci > 0 && cj > 0)
                                        ? gsl_matrix_get(cov, i, j) / sqrt(ci * cj)
                                        : NAN;
        }
cleanup:
    gsl_matrix_free(J);
    gsl_matrix_free(cov);
    free(Jp);
    free(r);
    return status;
}

void wc_fit_result_clear(wc_fit_result_t *res)
{
    if (!res)
        return;
    for (size_t j = 0; res->param && j < res->np; j++)
        free(res->param[j].path);
    free(res->param);
    free(res->corr);
    free(res->before);
    free(res->after);
    memset(res, 0, sizeof *res);
}

static const char *stop_reason(int status, int info)
{
    if (status == GSL_SUCCESS)
        return info == 1   ? "small step (xtol)"
               : info == 2 ? "small gradient (gtol)"
                           : "measured peak matched";
    if (status == GSL_EMAXITER)
        return "iteration limit reached";
    if (status == GSL_ENOPROG)
        return "no further progress possible";
    return "solver error";
}

int wc_fit_run(wc_fit_t *fit, wc_fit_result_t *res)
{
    size_t np = fit->np, n = fit->n;
    gsl_multifit_nlinear_fdf fdf;
    gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
    gsl_multifit_nlinear_workspace *w = NULL;
    gsl_vector *x = gsl_vector_alloc(np);
    int status = WC_OK, gs, info = 0;
    memset(res, 0, sizeof *res);
    res->np = np;
    res->n = fit->peak ? 0 : fit->data->n;
    res->param = calloc(np, sizeof *res->param);
    res->corr = malloc(np * np * sizeof *res->corr);
    if (!x || !res->param || !res->corr)
        goto nomem;
    for (size_t j = 0; j < np * np; j++)
        res->corr[j] = NAN;
    for (size_t j = 0; j < np; j++) {
        res->param[j] = fit->param[j];
        res->param[j].path = strdup(fit->param[j].path);
        res->param[j].stderr_ = NAN;
        res->param[j].identifiable = 1;
        if (!res->param[j].path)
            goto nomem;
        fit->p[j] = fit->param[j].start;
        gsl_vector_set(x, j, to_internal(&fit->param[j], fit->param[j].start));
    }
    /* before */
    set_params(fit, fit->p);
    if (fit->peak) {
        if ((status = model_peak(fit, &res->peak_f_before, &res->peak_before)))
            goto cleanup;
    } else {
        res->before = malloc(fit->data->n * sizeof *res->before);
        res->after = malloc(fit->data->n * sizeof *res->after);
        if (!res->before || !res->after)
            goto nomem;
        if ((status = curve_values(fit, res->before)))
            goto cleanup;
        /* like for like: the same model with the same np parameters, at
           their start values */
        wc_gof_compute(fit->data->value, res->before, fit->data->sd,
                       fit->data->n, fit->np, &res->gof_before);
    }
    /* fit */
    fdf.f = cb_f;
    fdf.df = cb_df;
    fdf.fvv = NULL;
    fdf.n = n;
    fdf.p = np;
    fdf.params = fit;
    fp.trs = *fit->opt.method->trs;
    w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, n, np);
    if (!w)
        goto nomem;
    fit->status = WC_OK;
    gs = gsl_multifit_nlinear_init(x, &fdf, w);
    /* gsl_multifit_nlinear_driver's loop, plus: peak data stop as soon as
     * the measured peak is matched (the remaining freedom is the weak pull
     * toward the start values, which is not worth iterating on). */
    for (size_t iter = 0; !gs;) {
        if (iter == fit->opt.max_iter) {
            gs = GSL_EMAXITER;
            break;
        }
        int it = gsl_multifit_nlinear_iterate(w);
        iter++;
        if (it == GSL_ENOPROG && iter == 1) {
            gs = GSL_ENOPROG;
            break;
        }
        if (it && it != GSL_ENOPROG) { /* later ENOPROG: test anyway */
            gs = it;
            break;
        }
        if (gsl_multifit_nlinear_test(fit->opt.xtol, fit->opt.gtol,
                                      fit->opt.ftol, &info,
                                      w) == GSL_SUCCESS)
            break;
        if (fit->peak) {
            const gsl_vector *f = gsl_multifit_nlinear_residual(w);
            if (fabs(gsl_vector_get(f, 0)) < fit->opt.peak_tol &&
                fabs(gsl_vector_get(f, 1)) < fit->opt.peak_tol) {
                info = 3;
                break;
            }
        }
    }
    if (fit->status) {
        status = fit->status;
        goto cleanup;
    }
    if (gs != GSL_SUCCESS && gs != GSL_EMAXITER && gs != GSL_ENOPROG) {
        status = wc_error(WC_EFAIL, "fit failed: %s", gsl_strerror(gs));
        goto cleanup;
    }
    res->converged = gs == GSL_SUCCESS;
    res->stop = stop_reason(gs, info);
    res->iterations = gsl_multifit_nlinear_niter(w);
    res->nfev = fdf.nevalf;
    res->njev = fdf.nevaldf;
    /* after */
    to_external(fit, gsl_multifit_nlinear_position(w)->data, fit->p, NULL);
    for (size_t j = 0; j < np; j++) {
        wc_fit_param_t *q = &res->param[j];
        q->value = fit->p[j];
        if (q->bounded) {
            q->at_bound = q->value < q->lo * (1 + 1e-3) ||
                          q->value > q->hi * (1 - 1e-3);
        }
    }
    set_params(fit, fit->p);
    if (fit->peak) {
        if ((status = model_peak(fit, &res->peak_f_after, &res->peak_after)))
            goto cleanup;
        res->peak_matched =
            fabs(res->peak_f_after / fit->data->freq_hz[0] - 1) <= PEAK_MATCH &&
            fabs(res->peak_after / fit->data->value[0] - 1) <= PEAK_MATCH;
    } else {
        if ((status = curve_values(fit, res->after)))
            goto cleanup;
        wc_gof_compute(fit->data->value, res->after, fit->data->sd,
                       fit->data->n, np, &res->gof_after);
        if ((status = covariance(fit, res, res->gof_after.chi2)))
            goto cleanup;
        set_params(fit, fit->p); /* covariance() evaluated at the same p */
    }
    goto cleanup;
nomem:
    status = wc_error(WC_EFAIL, "out of memory");
cleanup:
    gsl_vector_free(x);
    if (w)
        gsl_multifit_nlinear_free(w);
    if (status)
        wc_fit_result_clear(res);
    return status;
}

/* ---- reachability screen (peak data) ---------------------------------- */

typedef struct {
    const wc_model_t *model;  /* the model as given (read only) */
    const wc_data_t *data;
    size_t series, np;
    const wc_fit_spec_t *spec;
    wc_fit_options_t opt;
    wc_fit_reach_t *reach;    /* one per candidate */
    int *ok;                  /* 1: the candidate's fit ran */
    size_t ncand;
    size_t next;              /* next candidate to take (under lock) */
    pthread_mutex_t lock;
    int status;               /* first out-of-memory failure */
} screen_t;

/* Fits the model's paths plus one candidate at a time, on a private copy of
 * the model, until no candidate is left. */
static void *screen_worker(void *arg)
{
    screen_t *S = arg;
    wc_model_t *model = NULL;
    wc_fit_spec_t *s2 = calloc(S->np + 1, sizeof *s2);
    if (!s2 || wc_model_copy(S->model, &model)) {
        pthread_mutex_lock(&S->lock);
        S->status = WC_EFAIL;
        pthread_mutex_unlock(&S->lock);
        goto done;
    }
    memcpy(s2, S->spec, S->np * sizeof *s2);
    for (;;) {
        pthread_mutex_lock(&S->lock);
        size_t c = S->next++;
        pthread_mutex_unlock(&S->lock);
        if (c >= S->ncand)
            break;
        wc_fit_reach_t *r = &S->reach[c];
        s2[S->np].path = r->path;
        s2[S->np].bounded = 1;
        s2[S->np].lo = r->start / 10;
        s2[S->np].hi = r->start * 10;
        wc_fit_t *fit = NULL;
        wc_fit_result_t res;
        int st = wc_fit_alloc(model, S->data, S->series, s2, S->np + 1, &S->opt, &fit);
        if (!st)
            st = wc_fit_run(fit, &res);
        if (!st) {
            r->value = res.param[S->np].value;
            for (size_t j = 0; j < S->np && j < WC_FIT_REACH_WITH; j++)
                r->with[j] = res.param[j].value;
            r->peak_f = res.peak_f_after;
            r->peak = res.peak_after;
            r->matched = res.peak_matched;
            S->ok[c] = 1;
            wc_fit_result_clear(&res);
        }
        wc_fit_free(fit);
        for (size_t j = 0; j <= S->np; j++) { /* back to the model as given */
            wc_param_ref_t ref;
            double *v0;
            wc_model_param_ref(model, s2[j].path, &ref);
            wc_model_param((wc_model_t *) S->model, s2[j].path, &v0);
            wc_model_param_put(model, &ref, *v0);
        }
    }
done:
    wc_model_free(model);
    free(s2);
    return NULL;
}

int wc_fit_screen(wc_model_t *model, const wc_data_t *data, size_t series,
                  const wc_fit_spec_t *spec, size_t np, const wc_fit_options_t *opt,
                  size_t threads, wc_fit_reach_t **out, size_t *count)
{
    size_t nmax = 2 * model->n_link + model->n_mass, k = 0;
    screen_t S;
    pthread_t tid[WC_FIT_SCREEN_THREADS];
    size_t nthreads = 0;
    memset(&S, 0, sizeof S);
    *out = NULL;
    *count = 0;
    S.model = model;
    S.data = data;
    S.series = series;
    S.np = np;
    S.spec = spec;
    S.opt = *opt;
    S.opt.xtol = S.opt.gtol = 1e-6;
    S.opt.peak_tol = 1e-4;
    S.opt.max_iter = 60;
    S.reach = calloc(nmax ? nmax : 1, sizeof *S.reach);
    S.ok = calloc(nmax ? nmax : 1, sizeof *S.ok);
    if (!S.reach || !S.ok) {
        free(S.reach);
        free(S.ok);
        return wc_error(WC_EFAIL, "out of memory");
    }
    for (size_t c = 0; c < nmax; c++) { /* the candidates, in model order */
        wc_fit_reach_t *r = &S.reach[S.ncand];
        wc_param_ref_t ref;
        if (c < model->n_mass)
            snprintf(r->path, sizeof r->path, "%s.m", model->mass[c].name);
        else
            snprintf(r->path, sizeof r->path, "%s.%c",
                     model->link[(c - model->n_mass) / 2].name,
                     (c - model->n_mass) % 2 ? 'c' : 'k');
        int taken = 0;
        for (size_t j = 0; j < np; j++)
            taken |= strcmp(spec[j].path, r->path) == 0;
        if (taken || wc_model_param_ref(model, r->path, &ref) ||
            !(*ref.value > 0))
            continue;
        r->start = *ref.value;
        S.ncand++;
    }
    pthread_mutex_init(&S.lock, NULL);
    size_t want = threads;
    if (want == 0) {
        long cores = sysconf(_SC_NPROCESSORS_ONLN);
        want = cores > 1 ? (size_t) cores : 1;
    }
    want = GSL_MIN(want, WC_FIT_SCREEN_THREADS);
    for (size_t t = 1; t < want; t++)
        if (pthread_create(&tid[nthreads], NULL, screen_worker, &S) == 0)
            nthreads++;
    screen_worker(&S); /* this thread works too */
    for (size_t t = 0; t < nthreads; t++)
        pthread_join(tid[t], NULL);
    pthread_mutex_destroy(&S.lock);
    if (S.status) {
        free(S.reach);
        free(S.ok);
        return wc_error(WC_EFAIL, "out of memory");
    }
    for (size_t c = 0; c < S.ncand; c++) /* keep the candidates that ran */
        if (S.ok[c])
            S.reach[k++] = S.reach[c];
    free(S.ok);
    *out = S.reach;
    *count = k;
    return WC_OK;
}
