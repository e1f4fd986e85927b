/* fit_run.c: running a fit (see fit.h): gsl_multifit_nlinear's trust
 * region (More, "The Levenberg-Marquardt algorithm: implementation and
 * theory", Lecture Notes in Math. 630, 1978; GSL manual ch. "Nonlinear
 * Least-Squares Fitting") in the transformed parameters, its stopping
 * reasons, and the standard errors from (J^T J)^-1 in ln p
 * (gsl_multifit_nlinear_covar) scaled by the reduced chi-square, as lmfit
 * reports them. */
#include "fit_internal.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"

/* Standard errors and correlations from the Jacobian in ln p at p. */
static int covariance(wc_fit_t *fit, wc_fit_result_t *res, double chi2)
{
    size_t nd = fit->ndata, np = fit->np;
    int status = WC_OK;
    if (nd <= np)
        return WC_OK; /* no degrees of freedom: no standard errors */
    gsl_matrix *J = gsl_matrix_alloc(nd, np);
    gsl_matrix *cov = gsl_matrix_alloc(np, np);
    double *Jp = wc_malloc_n(fit->n, np, sizeof *Jp);
    double *r = wc_malloc_n(fit->n, 1, sizeof *r);
    if (!J || !cov || !Jp || !r) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    double *pv = wc_malloc_n(np, 1, sizeof *pv);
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
    double scale = fit->opt.absolute_sigma ? 1 : chi2 / (double) (nd - np);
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
    free(res->phase_before);
    free(res->phase_after);
    free(res->set_before);
    free(res->set_after);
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

/* Within BOUND_NUDGE (radians of the sine transform) of a bound the
   transform's slope is below a tenth of its largest: a start there, or an
   end there after a stall, is moved to that distance inside. */
#define BOUND_NUDGE 0.1

/* Moves x's bounded parameters that are within BOUND_NUDGE (on_bound:
   within a hundredth of it, the transform's flat top) of a bound to
   BOUND_NUDGE inside; returns how many moved. */
static size_t nudge_inside(const wc_fit_t *fit, gsl_vector *x, int on_bound)
{
    size_t moved = 0;
    double edge = M_PI_2 - BOUND_NUDGE, near = M_PI_2 - (on_bound ? BOUND_NUDGE / 100 : BOUND_NUDGE);
    for (size_t j = 0; j < fit->np; j++) {
        if (!fit->param[j].bounded)
            continue;
        /* the transform is periodic: u's place on its sine */
        double u = gsl_vector_get(x, j), s = sin(u);
        if (fabs(s) >= sin(near)) {
            gsl_vector_set(x, j, s > 0 ? edge : -edge);
            moved++;
        }
    }
    return moved;
}

/* Starts w at x (residuals and Jacobian evaluated).  Returns the GSL
 * status; fit->status a failed evaluation. */
static int start(wc_fit_t *fit, gsl_multifit_nlinear_workspace *w,
                 gsl_multifit_nlinear_fdf *fdf, const gsl_vector *x)
{
    fit->status = WC_OK;
    fdf->nevalf = fdf->nevaldf = 0;
    return gsl_multifit_nlinear_init(x, fdf, w);
}

/* gsl_multifit_nlinear_driver's loop from where w was started (gs: the
 * start's status), plus: peak data stop as soon as the measured peak is
 * matched (the remaining freedom is the weak pull toward the start values,
 * which is not worth iterating on).  Returns the GSL status; *info the
 * test's reason; fit->status a failed evaluation. */
static int iterate(wc_fit_t *fit, gsl_multifit_nlinear_workspace *w, int gs, int *info)
{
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
                                      fit->opt.ftol, info,
                                      w) == GSL_SUCCESS)
            break;
        if (fit->peak) {
            const gsl_vector *f = gsl_multifit_nlinear_residual(w);
            if (fabs(gsl_vector_get(f, 0)) < fit->opt.peak_tol &&
                fabs(gsl_vector_get(f, 1)) < fit->opt.peak_tol) {
                *info = 3;
                break;
            }
        }
    }
    return gs;
}

/* Whether the fit's residuals include the phase's. */
static int fit_phase(const wc_fit_t *fit)
{
    return !fit->peak && fit->opt.what && fit->opt.what->kind != WC_FIT_MAGNITUDE;
}

/* Puts w back at x (an earlier end), without iterating. */
static void solve_at(wc_fit_t *fit, gsl_multifit_nlinear_workspace *w,
                     gsl_multifit_nlinear_fdf *fdf, const gsl_vector *x)
{
    size_t nf = fdf->nevalf, nj = fdf->nevaldf;
    gsl_multifit_nlinear_init(x, fdf, w);
    fit->status = WC_OK; /* it was evaluated before */
    fdf->nevalf = nf;
    fdf->nevaldf = nj;
}

/* A parameter the fitted curve does not depend on (its column of the
   started solver's Jacobian J, d r / d u, is 0 at every data frequency,
   as a tyre's stiffness for a seat/frame ratio) has no value to find: the
   solver's scaling divides by that column and steps to infinity.  Refused,
   named, before the first step.  (d u / d ln p is bounded away from 0 at
   a start moved inside its bounds, so a 0 column is one of d r / d ln p.) */
static int check_visible(const wc_fit_t *fit, const gsl_matrix *J)
{
    double big = 0;
    for (size_t j = 0; j < fit->np; j++) {
        gsl_vector_const_view c = gsl_matrix_const_column(J, j);
        big = GSL_MAX(big, gsl_blas_dnrm2(&c.vector));
    }
    for (size_t j = 0; j < fit->np; j++) {
        gsl_vector_const_view c = gsl_matrix_const_column(J, j);
        double norm = gsl_blas_dnrm2(&c.vector);
        if (!(norm > 1e-12 * big) && isfinite(norm))
            return wc_error(WC_EINPUT, "%s does not change the fitted curve at any data "
                            "frequency (at its start value %g): the data cannot determine "
                            "it; drop it from the fitted parameters", fit->param[j].path,
                            fit->param[j].start);
    }
    return WC_OK;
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
    res->corr = wc_malloc_n(np, np, sizeof *res->corr);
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
        gsl_vector_set(x, j, wci_fit_to_internal(&fit->param[j], fit->param[j].start));
    }
    /* before */
    wci_fit_set_params(fit, fit->p);
    if (fit->peak) {
        if ((status = wci_fit_model_peak(fit, &res->peak_f_before, &res->peak_before)))
            goto cleanup;
    } else {
        res->before = wc_malloc_n(fit->data->n, 1, sizeof *res->before);
        res->after = wc_malloc_n(fit->data->n, 1, sizeof *res->after);
        if (!res->before || !res->after)
            goto nomem;
        if (fit_phase(fit)) {
            res->phase_before = wc_malloc_n(fit->data->n, 1, sizeof *res->phase_before);
            res->phase_after = wc_malloc_n(fit->data->n, 1, sizeof *res->phase_after);
            if (!res->phase_before || !res->phase_after)
                goto nomem;
        }
        if ((status = wci_fit_curve_values(fit, res->before, res->phase_before)))
            goto cleanup;
        /* like for like: the same model with the same np parameters, at
           their start values */
        wc_gof_compute(fit->data->value, res->before, fit->data->sd,
                       fit->data->n, fit->np, &res->gof_before);
    }
    /* fit */
    fdf.f = wci_fit_cb_f;
    fdf.df = wci_fit_cb_df;
    fdf.fvv = NULL;
    fdf.n = n;
    fdf.p = np;
    fdf.params = fit;
    fp.trs = *fit->opt.method->trs;
    w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, n, np);
    if (!w)
        goto nomem;
    fit->status = WC_OK;
    /* a start on a bound is where the sine transform is flat (no gradient
       moves it): from just inside, as from any other start */
    nudge_inside(fit, x, 0);
    gs = start(fit, w, &fdf, x);
    if (!gs && !fit->status && !fit->peak &&
        (status = check_visible(fit, gsl_multifit_nlinear_jac(w))))
        goto cleanup;
    gs = iterate(fit, w, gs, &info);
    size_t iters = gsl_multifit_nlinear_niter(w), nfev = fdf.nevalf, njev = fdf.nevaldf;
    if (!fit->status && (gs == GSL_SUCCESS || gs == GSL_EMAXITER || gs == GSL_ENOPROG)) {
        /* ended on a bound: the transform may have stalled it there (a step
           onto the bound stops every gradient); once more from just inside,
           the better kept */
        gsl_vector_memcpy(x, gsl_multifit_nlinear_position(w));
        if (nudge_inside(fit, x, 1)) {
            double chi0 = gsl_blas_dnrm2(gsl_multifit_nlinear_residual(w));
            gsl_vector *x0 = gsl_vector_alloc(np);
            if (!x0)
                goto nomem;
            gsl_vector_memcpy(x0, gsl_multifit_nlinear_position(w));
            int info2 = 0, gs2 = iterate(fit, w, start(fit, w, &fdf, x), &info2);
            iters += gsl_multifit_nlinear_niter(w);
            nfev += fdf.nevalf;
            njev += fdf.nevaldf;
            double chi1 = fit->status ? GSL_POSINF
                                      : gsl_blas_dnrm2(gsl_multifit_nlinear_residual(w));
            if ((gs2 == GSL_SUCCESS || gs2 == GSL_EMAXITER || gs2 == GSL_ENOPROG) &&
                chi1 < chi0) {
                gs = gs2;
                info = info2;
            } else { /* back to the first run's end */
                fit->status = WC_OK;
                wc_error_clear();
                solve_at(fit, w, &fdf, x0);
            }
            gsl_vector_free(x0);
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
    res->iterations = iters;
    res->nfev = nfev;
    res->njev = njev;
    /* after */
    wci_fit_to_external(fit, gsl_multifit_nlinear_position(w)->data, fit->p, NULL);
    for (size_t j = 0; j < np; j++) {
        wc_fit_param_t *q = &res->param[j];
        q->value = fit->p[j];
        if (q->bounded) {
            q->at_bound = q->value < q->lo * (1 + 1e-3) ||
                          q->value > q->hi * (1 - 1e-3);
        }
    }
    wci_fit_set_params(fit, fit->p);
    /* the values found must be a model the numbers can be trusted on (a
       zener cushion fitted to dashpot-like data runs k1 up without bound) */
    if ((status = wc_model_check(fit->model))) {
        char msg[600];
        snprintf(msg, sizeof msg, "%s", wc_error_message());
        status = wc_error(WC_EFAIL, "the fit ran to values beyond what wcfit computes "
                          "reliably: %s", msg);
        goto cleanup;
    }
    if (fit->peak) {
        if ((status = wci_fit_model_peak(fit, &res->peak_f_after, &res->peak_after)))
            goto cleanup;
        res->peak_matched =
            fabs(res->peak_f_after / fit->data->freq_hz[0] - 1) <= PEAK_MATCH &&
            fabs(res->peak_after / fit->data->value[0] - 1) <= PEAK_MATCH;
    } else {
        if ((status = wci_fit_curve_values(fit, res->after, res->phase_after)))
            goto cleanup;
        wc_gof_compute(fit->data->value, res->after, fit->data->sd,
                       fit->data->n, np, &res->gof_after);
        res->nres = fit->ndata;
        res->chi2 = res->gof_after.chi2;
        if (fit_phase(fit)) { /* the phase's residuals count too */
            double c = gsl_blas_dnrm2(gsl_multifit_nlinear_residual(w));
            res->chi2 = c * c;
        }
        if (!fit->npart &&
            (status = wc_gof_lack_of_fit(fit->data->freq_hz, fit->data->value, res->after,
                                         fit->data->sd, fit->data->n, np, &res->gof_after,
                                         &res->lack)))
            goto cleanup;
        if (fit->npart) { /* each data set's own, before and after */
            res->nsets = fit->npart;
            res->set_before = calloc(fit->npart, sizeof *res->set_before);
            res->set_after = calloc(fit->npart, sizeof *res->set_after);
            if (!res->set_before || !res->set_after)
                goto nomem;
            memset(&res->lack, 0, sizeof res->lack);
            res->lack.r2 = res->gof_after.r2;
            res->lack.p_chi2 = res->lack.p_runs = res->lack.runs_expected = NAN;
            size_t len = 0;
            for (size_t k = 0, off = 0; k < fit->npart; off += fit->part[k++]->data->n) {
                const wc_data_t *d = fit->part[k]->data;
                wc_gof_lack_t lk;
                wc_gof_compute(d->value, res->before + off, d->sd, d->n, np, &res->set_before[k]);
                wc_gof_compute(d->value, res->after + off, d->sd, d->n, np, &res->set_after[k]);
                if ((status = wc_gof_lack_of_fit(d->freq_hz, d->value, res->after + off, d->sd,
                                                 d->n, np, &res->set_after[k], &lk)))
                    goto cleanup;
                /* the smallest p-values of the sets, and every set's reasons */
                if (!isnan(lk.p_chi2) && (isnan(res->lack.p_chi2) || lk.p_chi2 < res->lack.p_chi2))
                    res->lack.p_chi2 = lk.p_chi2;
                if (!isnan(lk.p_runs) && (isnan(res->lack.p_runs) || lk.p_runs < res->lack.p_runs)) {
                    res->lack.p_runs = lk.p_runs;
                    res->lack.runs = lk.runs;
                    res->lack.runs_expected = lk.runs_expected;
                }
                if (lk.flagged) {
                    res->lack.flagged = 1;
                    int wr = snprintf(res->lack.reason + len, sizeof res->lack.reason - len,
                                      "%s%s: %s", len ? "; " : "", d->file, lk.reason);
                    len += wr > 0 && (size_t) wr < sizeof res->lack.reason - len
                               ? (size_t) wr : sizeof res->lack.reason - len - 1;
                }
            }
        }
        if ((status = covariance(fit, res, res->chi2)))
            goto cleanup;
        wci_fit_set_params(fit, fit->p); /* covariance() evaluated at the same p */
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
