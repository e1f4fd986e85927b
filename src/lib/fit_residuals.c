/* fit_residuals.c: the fit's residuals and their Jacobian (see fit.h):
 * parameter transforms (log space; MINUIT's sine transform for bounds,
 * James & Roos, Comput. Phys. Commun. 10, 1975), curve residuals with the
 * analytic Jacobian dY/dp = Z^-1 (dF/dp - (dZ/dp) Y), peak residuals with
 * a forward-difference Jacobian, and the GSL callbacks. */
#include <gsl/gsl_blas.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "fit_internal.h"
#include "model_internal.h"

/* ---- parameter transforms ------------------------------------------- */

void wci_fit_to_external(const wc_fit_t *fit, const double *u, double *p,
                        double *dpdu)
{
    for (size_t j = 0; j < fit->np; j++) {
        const wc_fit_param_t *q = &fit->param[j];
        if (q->bounded) {
            double a = log(q->lo), b = log(q->hi);
            p[j] = exp(a + (b - a) * (1 + sin(u[j])) / 2);
            /* exp(log(hi)) may round past hi: a value on its bound is on it,
               so that a fit ending there starts an interval or band there */
            p[j] = GSL_MAX(q->lo, GSL_MIN(q->hi, p[j]));
            if (dpdu)
                dpdu[j] = p[j] * (b - a) * cos(u[j]) / 2;
        } else {
            p[j] = exp(u[j]);
            if (dpdu)
                dpdu[j] = p[j];
        }
    }
}

double wci_fit_to_internal(const wc_fit_param_t *q, double p)
{
    if (!q->bounded)
        return log(p);
    double a = log(q->lo), b = log(q->hi);
    double s = 2 * (log(p) - a) / (b - a) - 1;
    return asin(GSL_MAX(-1.0, GSL_MIN(1.0, s)));
}

void wci_fit_set_params(wc_fit_t *fit, const double *p)
{
    if (fit->npart) {
        for (size_t k = 0; k < fit->npart; k++)
            wci_fit_set_params(fit->part[k], p);
        return;
    }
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
            for (size_t j = 0; j < m->n_link_all; j++)
                if (m->link[j].group == m->mass[i].group)
                    add_link(&m->link[j],
                             gsl_complex_mul_real(wc_link_z(&m->link[j], omega), -1 / S), Y,
                             rhs);
    } else if (ref->kind == WC_PARAM_MASS) {
        size_t i = ref->index;
        gsl_vector_complex_set(
            rhs, i, gsl_complex_mul_real(gsl_vector_complex_get(Y, i),
                                         omega * omega));
    } else if (ref->kind == WC_PARAM_K || ref->kind == WC_PARAM_C) {
        const wc_link_t *l = &m->link[ref->index];
        /* d/dc of c (i w)^alpha is (i w)^alpha */
        add_link(l,
                 ref->kind == WC_PARAM_K                ? gsl_complex_rect(r, 0)
                 : l->model == WC_LINK_FRACTIONAL ? wc_springpot_z(r, l->alpha, omega)
                                                  : gsl_complex_rect(0, omega * r),
                 Y, rhs);
    } else if (ref->kind == WC_PARAM_ALPHA) {
        /* d/dalpha of c (i w)^alpha is c (i w)^alpha ln(i w) */
        const wc_link_t *l = &m->link[ref->index];
        add_link(l,
                 gsl_complex_mul(wc_springpot_z(l->c, l->alpha, omega),
                                 gsl_complex_rect(log(omega), M_PI / 2)),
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
            for (size_t j = 0; j < m->n_link_all; j++)
                if (m->link[j].group == (int) ref->index)
                    add_link(&m->link[j],
                             gsl_complex_mul_real(wc_link_z(&m->link[j], omega),
                                                  1 / g->body_mass),
                             Y, rhs);
    } /* the amplitude does not change Y / y0 */
}

/* sum_q (dm_q/dp) Y_q for parameter ref: the masses' own change, which
 * the apparent mass sum m_q Y_q has beside sum m_q dY_q (the mass cases
 * of dz_rhs). */
static gsl_complex dmass_Y(const wc_fit_t *fit, const wc_param_ref_t *ref,
                           const gsl_vector_complex *Y)
{
    const wc_model_t *m = fit->model;
    double re = 0, im = 0;
    int coupled;
    double r = wc_model_param_scale(m, ref, &coupled);
    for (size_t q = 0; q < m->n_mass; q++) {
        double dm = 0;
        if (ref->kind == WC_PARAM_MASS && coupled) {
            const wc_mass_t *mi = &m->mass[ref->index];
            if (m->mass[q].group == mi->group)
                dm = (q == ref->index ? r : 0) - m->mass[q].m / m->groups[mi->group].path_mass;
        } else if (ref->kind == WC_PARAM_MASS) {
            dm = q == ref->index;
        } else if (ref->kind == WC_PARAM_BODY_MASS && m->mass[q].group == (int) ref->index) {
            dm = m->mass[q].m / m->groups[ref->index].body_mass;
        }
        gsl_complex y = gsl_vector_complex_get(Y, q);
        re += dm * GSL_REAL(y);
        im += dm * GSL_IMAG(y);
    }
    return gsl_complex_rect(re, im);
}

/* T of the fit's series and dT/dp (parameter j) from Y and dY. */
static void series_dT(const wc_fit_t *fit, size_t j, const gsl_vector_complex *Y,
                      const gsl_vector_complex *dY, gsl_complex *T, gsl_complex *dT)
{
    const wc_model_t *m = fit->model;
    if (fit->series == WC_SERIES_APPARENT_MASS) { /* sum m_q Y_q */
        *T = wc_series_complex(m, fit->series, Y);
        *dT = gsl_complex_add(wc_series_complex(m, fit->series, dY),
                              dmass_Y(fit, &fit->param[j].ref, Y));
        return;
    }
    if (fit->series < m->n_mass) {
        *T = gsl_vector_complex_get(Y, fit->series);
        *dT = gsl_vector_complex_get(dY, fit->series);
        return;
    }
    const wc_observable_t *o = &m->obs[fit->series - m->n_mass];
    gsl_complex yn = gsl_vector_complex_get(Y, o->num);
    gsl_complex dyn = gsl_vector_complex_get(dY, o->num);
    if (o->den == WC_GROUND) {
        *T = yn;
        *dT = dyn;
        return;
    }
    gsl_complex yd = gsl_vector_complex_get(Y, o->den);
    gsl_complex dyd = gsl_vector_complex_get(dY, o->den);
    *T = gsl_complex_div(yn, yd);
    *dT = gsl_complex_div(gsl_complex_sub(gsl_complex_mul(dyn, yd), gsl_complex_mul(yn, dyd)),
                          gsl_complex_mul(yd, yd));
}

/* The fit's kind of residuals (magnitude for peak data). */
static wc_fit_what_kind_t what_kind(const wc_fit_t *fit)
{
    return fit->opt.what ? fit->opt.what->kind : WC_FIT_MAGNITUDE;
}

/* a - b in degrees, wrapped into (-180, 180]. */
static double wrap_deg(double d)
{
    d = fmod(d, 360.0);
    if (d > 180)
        d -= 360;
    else if (d <= -180)
        d += 360;
    return d;
}

/* Model |T| at every data frequency into out[n], and its phase (deg) into
 * phase[n] unless NULL (curve data). */
int wci_fit_curve_values(wc_fit_t *fit, double *out, double *phase)
{
    int status;
    if (fit->npart) {
        for (size_t k = 0, off = 0; k < fit->npart; off += fit->part[k++]->data->n)
            if ((status = wci_fit_curve_values(fit->part[k], out + off,
                                               phase ? phase + off : NULL)))
                return status;
        return WC_OK;
    }
    for (size_t i = 0; i < fit->data->n; i++) {
        double omega = 2 * M_PI * fit->data->freq_hz[i];
        if ((status = wc_impedance_factor(fit->imp, fit->sys, omega)) ||
            (status = wc_impedance_solve(fit->imp, fit->imp->F, fit->Y)))
            return status;
        out[i] = wc_series_value(fit->model, fit->series, fit->Y, phase ? &phase[i] : NULL);
    }
    return WC_OK;
}

static int curve_eval(wc_fit_t *fit, double *r, double *J)
{
    const wc_data_t *d = fit->data;
    int status;
    if (fit->npart) { /* the parts' rows in turn */
        for (size_t k = 0, off = 0; k < fit->npart; off += fit->part[k++]->n)
            if ((status = curve_eval(fit->part[k], r + off, J ? J + off * fit->np : NULL)))
                return status;
        return WC_OK;
    }
    /* rows: |T|'s (magnitude, both), then the phase's (phase, both) */
    wc_fit_what_kind_t what = what_kind(fit);
    size_t pm = what == WC_FIT_PHASE ? WC_NONE : 0;
    size_t pp = what == WC_FIT_MAGNITUDE ? WC_NONE : what == WC_FIT_PHASE ? 0 : d->n;
    const double deg = 180 / M_PI;
    for (size_t i = 0; i < d->n; i++) {
        double omega = 2 * M_PI * d->freq_hz[i];
        double w = d->sd ? d->sd[i] : 1.0;
        double wp = d->phase_sd_deg ? d->phase_sd_deg[i] : 1.0;
        if ((status = wc_impedance_factor(fit->imp, fit->sys, omega)) ||
            (status = wc_impedance_solve(fit->imp, fit->imp->F, fit->Y)))
            return status;
        double ph, mag = wc_series_value(fit->model, fit->series, fit->Y, &ph);
        if (pm != WC_NONE)
            r[pm + i] = (mag - d->value[i]) / w;
        if (pp != WC_NONE)
            r[pp + i] = wrap_deg(ph - d->phase_deg[i]) / wp;
        for (size_t j = 0; J && j < fit->np; j++) {
            dz_rhs(fit, &fit->param[j].ref, omega, fit->Y, fit->rhs);
            if ((status = wc_impedance_solve(fit->imp, fit->rhs, fit->dY)))
                return status;
            gsl_complex T, dT;
            series_dT(fit, j, fit->Y, fit->dY, &T, &dT);
            double a = gsl_complex_abs(T);
            gsl_complex cd = gsl_complex_mul(gsl_complex_conjugate(T), dT);
            /* d|T| = Re(conj T dT) / |T|, d arg T = Im(conj T dT) / |T|^2 */
            if (pm != WC_NONE)
                J[(pm + i) * fit->np + j] = (a > 0 ? GSL_REAL(cd) / a : 0.0) / w;
            if (pp != WC_NONE)
                J[(pp + i) * fit->np + j] = (a > 0 ? deg * GSL_IMAG(cd) / (a * a) : 0.0) / wp;
        }
    }
    return WC_OK;
}

/* ---- peak residuals --------------------------------------------------- */

/* The model's peak: a grid scan, or with fit->local set (finite-difference
 * perturbations) a local search from the last peak found. */
int wci_fit_model_peak(wc_fit_t *fit, double *f, double *T)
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
    int status = wci_fit_model_peak(fit, &f, &T);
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
    wci_fit_to_external(fit, u, fit->p, NULL);
    wci_fit_set_params(fit, fit->p);
    return fit->peak ? peak_eval(fit, fit->p, r) : curve_eval(fit, r, NULL);
}

int wci_fit_cb_f(const gsl_vector *x, void *params, gsl_vector *f)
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
        wci_fit_to_external(fit, u, fit->p, fit->dpdu);
        wci_fit_set_params(fit, fit->p);
        if ((status = curve_eval(fit, fit->r1, J)))
            return status;
        for (size_t i = 0; i < n; i++)
            for (size_t j = 0; j < np; j++)
                J[i * np + j] *= fit->dpdu[j];
        return WC_OK;
    }
    double *uu = wc_malloc_n(np, 1, sizeof *uu);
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

int wci_fit_cb_df(const gsl_vector *x, void *params, gsl_matrix *Jm)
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
    double *u = wc_malloc_n(fit->np, 1, sizeof *u);
    if (!u)
        return wc_error(WC_EFAIL, "out of memory");
    for (size_t j = 0; j < fit->np; j++)
        u[j] = wci_fit_to_internal(&fit->param[j], p[j]);
    wci_fit_set_params(fit, p);
    status = fit->peak ? peak_eval(fit, p, r) : curve_eval(fit, r, NULL);
    if (!status && J) {
        status = jacobian_u(fit, u, J);
        wci_fit_to_external(fit, u, fit->p, fit->dpdu);
        for (size_t i = 0; !status && i < fit->n; i++)
            for (size_t j = 0; j < fit->np; j++)
                J[i * fit->np + j] /= fit->dpdu[j];
    }
    free(u);
    return status;
}
