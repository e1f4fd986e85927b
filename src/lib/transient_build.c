/* transient_build.c: the state-space system of a time response in one
 * contact state, its static equilibrium and its exact discretisation (see
 * transient_internal.h; the discretisation: Franklin, Powell & Workman,
 * Digital Control of Dynamic Systems, 3rd ed., sec. 6.3). */
#include "transient_internal.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "model_internal.h"

int wci_tr_sys_alloc(size_t n, size_t nz, size_t m, wci_tr_sys_t *ts)
{
    memset(ts, 0, sizeof *ts);
    ts->n = n;
    ts->nz = nz;
    ts->m = m;
    ts->N = 2 * n + nz;
    ts->A = gsl_matrix_calloc(ts->N, ts->N);
    ts->B = gsl_matrix_calloc(ts->N, m + 1);
    ts->K0 = gsl_matrix_calloc(n, n);
    ts->kg = wc_calloc_n(3 * m + 2 * n, n, sizeof *ts->kg); /* kg, Minv_cg, work */
    if (!ts->A || !ts->B || !ts->K0 || !ts->kg) {
        wci_tr_sys_free(ts);
        return wc_error(WC_EFAIL, "out of memory");
    }
    ts->Minv_cg = ts->kg + m * n;
    ts->work = ts->Minv_cg + m * n;
    return WC_OK;
}

void wci_tr_sys_free(wci_tr_sys_t *ts)
{
    if (!ts)
        return;
    gsl_matrix_free(ts->A);
    gsl_matrix_free(ts->B);
    gsl_matrix_free(ts->K0);
    free(ts->kg);
    memset(ts, 0, sizeof *ts);
}

/* k between a and b (b a mass) into the n x n matrix K, times sign. */
static void put_pair(double *K, size_t n, size_t a, size_t b, double k)
{
    K[a * n + a] += k;
    if (b != WC_GROUND) {
        K[b * n + b] += k;
        K[a * n + b] -= k;
        K[b * n + a] -= k;
    }
}

int wci_tr_build(const wc_model_t *model, const wc_system_t *sys, const wci_tr_cfg_t *cfg,
                 wci_tr_sys_t *ts)
{
    size_t n = ts->n, N = ts->N, m = ts->m;
    double *K0 = ts->work, *C0 = K0 + n * n, *cg = C0 + n * n;
    double *kg = ts->kg;
    memset(kg, 0, m * n * sizeof *kg);
    memset(cg, 0, m * n * sizeof *cg);
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++) {
            K0[i * n + j] = gsl_matrix_get(sys->K, i, j);
            C0[i * n + j] = gsl_matrix_get(sys->C, i, j);
        }
    /* the masses' block without the branches (their spring k1 on its
       first end, their damper c1 on its second) and without the links
       left out; the model's own links to ground feed their inputs */
    for (size_t j = 0; j < model->n_link; j++) {
        const wc_link_t *l = &model->link[j];
        if (l->branch != WC_NONE) {
            K0[l->a * n + l->a] -= model->link[l->branch].k;
            if (l->b != WC_GROUND)
                C0[l->b * n + l->b] -= model->link[l->branch + 1].c;
        }
        if (cfg->off && cfg->off[j]) {
            put_pair(K0, n, l->a, l->b, -l->k);
            put_pair(C0, n, l->a, l->b, -l->c);
            continue;
        }
        if (l->b == WC_GROUND) {
            kg[cfg->input_of[j] * n + l->a] += l->k;
            cg[cfg->input_of[j] * n + l->a] += l->c;
        }
    }
    for (size_t e = 0; e < cfg->nextra; e++) {
        const wci_tr_extra_t *x = &cfg->extra[e];
        put_pair(K0, n, x->a, x->b, x->k);
        put_pair(C0, n, x->a, x->b, x->c);
        if (x->b == WC_GROUND) {
            kg[x->input * n + x->a] += x->k;
            cg[x->input * n + x->a] += x->c;
        }
    }
    for (size_t tr = 0; tr < m; tr++)
        for (size_t i = 0; i < n; i++)
            ts->Minv_cg[tr * n + i] = cg[tr * n + i] / gsl_matrix_get(sys->M, i, i);
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++)
            gsl_matrix_set(ts->K0, i, j, K0[i * n + j]);
    gsl_matrix *A = ts->A, *B = ts->B;
    gsl_matrix_set_zero(A);
    gsl_matrix_set_zero(B);
    for (size_t i = 0; i < n; i++) {
        double mi = gsl_matrix_get(sys->M, i, i);
        gsl_matrix_set(A, i, n + i, 1.0); /* y' = q + M^-1 cg u */
        for (size_t j = 0; j < n; j++) {
            gsl_matrix_set(A, n + i, j, -K0[i * n + j] / mi);
            gsl_matrix_set(A, n + i, n + j, -C0[i * n + j] / mi);
        }
        for (size_t tr = 0; tr < m; tr++) {
            double cm = 0; /* (C0 M^-1 cg)_i */
            for (size_t j = 0; j < n; j++)
                cm += C0[i * n + j] * ts->Minv_cg[tr * n + j];
            gsl_matrix_set(B, i, tr, ts->Minv_cg[tr * n + i]);
            gsl_matrix_set(B, n + i, tr, (kg[tr * n + i] - cm) / mi);
        }
        if (cfg->f0)
            gsl_matrix_set(B, n + i, m, cfg->f0[i] / mi);
    }
    /* each branch's force F = k1 (y_a - y_node) enters through its state
       r = y_node - y_b (or - u, b ground): r' = (k1 / c1) (y_a - r - y_b) */
    for (size_t j = 0, t = 0; j < model->n_link; j++) {
        const wc_link_t *l = &model->link[j];
        if (l->branch == WC_NONE)
            continue;
        double k1 = model->link[l->branch].k, c1 = model->link[l->branch + 1].c;
        size_t a = l->a, r = 2 * n + t++;
        double ma = gsl_matrix_get(sys->M, a, a);
        /* F = k1 (y_a - r - y_b): on a as -F, on b as +F */
        *gsl_matrix_ptr(A, n + a, a) -= k1 / ma;
        *gsl_matrix_ptr(A, n + a, r) += k1 / ma;
        gsl_matrix_set(A, r, a, k1 / c1);
        gsl_matrix_set(A, r, r, -k1 / c1);
        if (l->b != WC_GROUND) {
            size_t b = l->b;
            double mb = gsl_matrix_get(sys->M, b, b);
            *gsl_matrix_ptr(A, n + a, b) += k1 / ma;
            *gsl_matrix_ptr(A, n + b, a) += k1 / mb;
            *gsl_matrix_ptr(A, n + b, r) -= k1 / mb;
            *gsl_matrix_ptr(A, n + b, b) -= k1 / mb;
            gsl_matrix_set(A, r, b, -k1 / c1);
        } else {
            size_t tr = cfg->input_of[j];
            *gsl_matrix_ptr(B, n + a, tr) += k1 / ma;
            gsl_matrix_set(B, r, tr, -k1 / c1);
        }
    }
    (void) N;
    return WC_OK;
}

int wci_tr_settle(const wc_model_t *model, const wci_tr_cfg_t *cfg, const wci_tr_sys_t *ts,
                  const double *u, gsl_vector *s)
{
    size_t n = ts->n, m = ts->m;
    gsl_matrix *K0 = gsl_matrix_alloc(n, n);
    gsl_permutation *p = gsl_permutation_alloc(n);
    gsl_vector *rhs = gsl_vector_alloc(n);
    int sign, status = WC_OK;
    if (!K0 || !p || !rhs) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    gsl_matrix_memcpy(K0, ts->K0);
    for (size_t i = 0; i < n; i++) {
        double f = cfg->f0 ? cfg->f0[i] : 0;
        for (size_t tr = 0; tr < m; tr++)
            f += ts->kg[tr * n + i] * u[tr];
        gsl_vector_set(rhs, i, f);
    }
    gsl_vector_set_zero(s);
    gsl_vector_view y = gsl_vector_subvector(s, 0, n);
    int gs;
    if ((gs = gsl_linalg_LU_decomp(K0, p, &sign)) ||
        (gs = gsl_linalg_LU_solve(K0, p, rhs, &y.vector))) {
        status = wc_error(WC_EFAIL, "static equilibrium failed: %s", gsl_strerror(gs));
        goto cleanup;
    }
    for (size_t i = 0; i < n; i++) {
        double q = 0;
        for (size_t tr = 0; tr < m; tr++)
            q -= ts->Minv_cg[tr * n + i] * u[tr];
        gsl_vector_set(s, n + i, q);
    }
    for (size_t j = 0, t = 0; j < model->n_link; j++) {
        const wc_link_t *l = &model->link[j];
        if (l->branch == WC_NONE)
            continue;
        double yb = l->b != WC_GROUND ? gsl_vector_get(s, l->b) : u[cfg->input_of[j]];
        gsl_vector_set(s, 2 * n + t++, gsl_vector_get(s, l->a) - yb);
    }
cleanup:
    gsl_matrix_free(K0);
    gsl_permutation_free(p);
    gsl_vector_free(rhs);
    return status;
}

int wci_tr_discretise(const gsl_matrix *A, const gsl_matrix *B, double h, gsl_matrix *Ea,
                      gsl_matrix *eE)
{
    size_t N = A->size1, m = B->size2;
    gsl_matrix_set_zero(Ea);
    for (size_t i = 0; i < N; i++) {
        for (size_t j = 0; j < N; j++)
            gsl_matrix_set(Ea, i, j, gsl_matrix_get(A, i, j) * h);
        for (size_t tr = 0; tr < m; tr++)
            gsl_matrix_set(Ea, i, N + tr, gsl_matrix_get(B, i, tr) * h);
    }
    size_t levels = (Ea->size1 - N) / m; /* u, its change, (its second change) */
    for (size_t k = 0; k + 1 < levels; k++)
        for (size_t tr = 0; tr < m; tr++)
            gsl_matrix_set(Ea, N + k * m + tr, N + (k + 1) * m + tr, 1.0);
    int status = gsl_linalg_exponential_ss(Ea, eE, GSL_PREC_DOUBLE);
    if (status)
        return wc_error(WC_EFAIL, "matrix exponential failed: %s", gsl_strerror(status));
    return WC_OK;
}

int wci_tr_static_loads(const wc_model_t *model, const wc_system_t *sys,
                        const wci_tr_cfg_t *cfg, wci_tr_sys_t *ts, double g, double *load,
                        double *sigma)
{
    size_t n = ts->n;
    double *f = wc_calloc_n(n, 1, sizeof *f), *u = wc_calloc_n(ts->m + 1, 1, sizeof *u);
    gsl_vector *s = gsl_vector_calloc(ts->N);
    int status = WC_OK;
    if (!f || !u || !s) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    for (size_t i = 0; i < n; i++)
        f[i] = -g * gsl_matrix_get(sys->M, i, i);
    wci_tr_cfg_t gc = *cfg;
    gc.f0 = f;
    if ((status = wci_tr_build(model, sys, &gc, ts)) ||
        (status = wci_tr_settle(model, &gc, ts, u, s)))
        goto cleanup;
    for (size_t j = 0; j < model->n_link; j++) {
        const wc_link_t *l = &model->link[j];
        double e = gsl_vector_get(s, l->a) - (l->b == WC_GROUND ? 0 : gsl_vector_get(s, l->b));
        double on_a = -l->k * e; /* the branches carry no static force */
        sigma[j] = on_a >= 0 ? 1 : -1;
        load[j] = fabs(on_a);
    }
cleanup:
    free(f);
    free(u);
    gsl_vector_free(s);
    return status;
}
