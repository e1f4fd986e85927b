/* assemble.c: build M, C, K and the ground forcing vectors from a model
 * (standard lumped-parameter assembly: each link k between masses a, b adds
 * k to K[a][a], K[b][b] and -k to K[a][b], K[b][a]; a link to ground adds k
 * to K[a][a] and to kg[a]). */
#include "assemble.h"

#include <gsl/gsl_complex_math.h>
#include <math.h>

#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "model_internal.h"

gsl_complex wc_springpot_z(double c, double alpha, double omega)
{
    return gsl_complex_polar(c * pow(omega, alpha), alpha * M_PI / 2);
}

gsl_complex wc_link_z(const wc_link_t *l, double omega)
{
    if (l->model == WC_LINK_FRACTIONAL)
        return gsl_complex_add_real(wc_springpot_z(l->c, l->alpha, omega), l->k);
    return gsl_complex_rect(l->k, omega * l->c);
}

void wc_system_add_link(wc_system_t *sys, size_t a, size_t b, double k, double c)
{
    *gsl_matrix_ptr(sys->K, a, a) += k;
    *gsl_matrix_ptr(sys->C, a, a) += c;
    if (b == WC_GROUND) {
        *gsl_vector_ptr(sys->kg, a) += k;
        *gsl_vector_ptr(sys->cg, a) += c;
    } else {
        *gsl_matrix_ptr(sys->K, b, b) += k;
        *gsl_matrix_ptr(sys->C, b, b) += c;
        *gsl_matrix_ptr(sys->K, a, b) -= k;
        *gsl_matrix_ptr(sys->K, b, a) -= k;
        *gsl_matrix_ptr(sys->C, a, b) -= c;
        *gsl_matrix_ptr(sys->C, b, a) -= c;
    }
    if (sys->rowabs) { /* k, c >= 0: the sums of |entries| per row */
        double *ra = sys->rowabs;
        int twice = b != WC_GROUND && b != a;
        ra[3 * a] += (1 + twice) * k;
        ra[3 * a + 2] += (1 + twice) * c;
        if (twice) {
            ra[3 * b] += 2 * k;
            ra[3 * b + 2] += 2 * c;
        }
    }
}

void wc_system_add_mass(wc_system_t *sys, size_t i, double m)
{
    *gsl_matrix_ptr(sys->M, i, i) += m;
    if (sys->rowabs)
        sys->rowabs[3 * i + 1] += m;
}

void wc_system_fill(wc_system_t *sys, const wc_model_t *model)
{
    gsl_matrix_set_zero(sys->M);
    gsl_matrix_set_zero(sys->C);
    gsl_matrix_set_zero(sys->K);
    gsl_vector_set_zero(sys->kg);
    gsl_vector_set_zero(sys->cg);
    if (sys->rowabs)
        for (size_t i = 0; i < 3 * model->n_dof; i++)
            sys->rowabs[i] = 0;
    for (size_t i = 0; i < model->n_mass; i++)
        wc_system_add_mass(sys, i, model->mass[i].m);
    size_t t = 0;
    for (size_t j = 0; j < model->n_link_all; j++) {
        const wc_link_t *l = &model->link[j];
        /* a fractional link's c is its springpot's, not a dashpot's */
        if (l->model == WC_LINK_FRACTIONAL && t < sys->npot)
            sys->pot[t++] = (wc_springpot_t){l->a, l->b, l->c, l->alpha, l->rear};
        wc_system_add_link(sys, l->a, l->b, l->k, l->model == WC_LINK_FRACTIONAL ? 0 : l->c);
    }
}

void wc_elim_free(wc_elim_t *e)
{
    if (!e)
        return;
    free(e->perm);
    free(e->iperm);
    free(e->colptr);
    free(e->rowind);
    free(e);
}

static int cmp_size(const void *a, const void *b)
{
    size_t x = *(const size_t *) a, y = *(const size_t *) b;
    return (x > y) - (x < y);
}

/* The elimination game on the link graph with minimum degree (ties: the
 * lowest index), on an n x n adjacency matrix: O(n^2 + fill). */
int wc_elim_alloc(const wc_model_t *model, wc_elim_t **out)
{
    size_t n = model->n_dof, nnz = 0, cap = 4 * n + 16;
    unsigned char *adj = wc_calloc_n(n, n, 1), *done = calloc(n, 1);
    size_t *deg = calloc(n, sizeof *deg), *nb = wc_malloc_n(n, 1, sizeof *nb);
    size_t *iperm = wc_malloc_n(n, 1, sizeof *iperm), *orig = wc_malloc_n(cap, 1, sizeof *orig);
    wc_elim_t *e = calloc(1, sizeof *e);
    int status = WC_OK;
    *out = NULL;
    if (e) {
        e->n = n;
        e->perm = wc_malloc_n(n, 1, sizeof *e->perm);
        e->colptr = wc_malloc_n((n + 1), 1, sizeof *e->colptr);
    }
    if (!adj || !done || !deg || !nb || !iperm || !orig || !e || !e->perm ||
        !e->colptr) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    for (size_t j = 0; j < model->n_link_all; j++) {
        size_t a = model->link[j].a, b = model->link[j].b;
        if (b == WC_GROUND || a == b || adj[a * n + b])
            continue;
        adj[a * n + b] = adj[b * n + a] = 1;
        deg[a]++;
        deg[b]++;
    }
    e->flops = 0;
    for (size_t k = 0; k < n; k++) {
        size_t v = n, m = 0;
        for (size_t i = 0; i < n; i++)
            if (!done[i] && (v == n || deg[i] < deg[v]))
                v = i;
        done[v] = 1;
        e->perm[k] = v;
        iperm[v] = k;
        for (size_t u = 0; u < n; u++)
            if (!done[u] && adj[v * n + u])
                nb[m++] = u;
        for (size_t a = 0; a < m; a++) {
            deg[nb[a]]--; /* loses v */
            for (size_t b = a + 1; b < m; b++)
                if (!adj[nb[a] * n + nb[b]]) {
                    adj[nb[a] * n + nb[b]] = adj[nb[b] * n + nb[a]] = 1;
                    deg[nb[a]]++;
                    deg[nb[b]]++;
                }
        }
        if (nnz + m > cap) {
            size_t *t = wc_realloc_n(orig, (cap = 2 * (nnz + m)), 1, sizeof *t);
            if (!t) {
                status = wc_error(WC_EFAIL, "out of memory");
                goto cleanup;
            }
            orig = t;
        }
        e->colptr[k] = nnz;
        memcpy(orig + nnz, nb, m * sizeof *nb);
        nnz += m;
        e->flops += (double) m * (m + 3) / 2 + 1;
    }
    e->colptr[n] = nnz;
    e->rowind = wc_malloc_n(nnz, 1, sizeof *e->rowind);
    e->iperm = wc_malloc_n(n, 1, sizeof *e->iperm);
    if (!e->rowind || !e->iperm) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    for (size_t t = 0; t < nnz; t++)
        e->rowind[t] = iperm[orig[t]];
    memcpy(e->iperm, iperm, n * sizeof *iperm);
    for (size_t k = 0; k < n; k++)
        qsort(e->rowind + e->colptr[k], e->colptr[k + 1] - e->colptr[k],
              sizeof *e->rowind, cmp_size);
    *out = e;
    e = NULL;
cleanup:
    wc_elim_free(e);
    free(adj);
    free(done);
    free(deg);
    free(nb);
    free(iperm);
    free(orig);
    return status;
}

int wc_system_alloc(const wc_model_t *model, wc_system_t **out)
{
    size_t n = model->n_dof;
    wc_system_t *s = calloc(1, sizeof *s);
    *out = NULL;
    if (!s || n == 0)
        goto fail;
    s->n = n;
    s->nm = model->n_mass;
    s->M = gsl_matrix_alloc(n, n);
    s->C = gsl_matrix_alloc(n, n);
    s->K = gsl_matrix_alloc(n, n);
    s->kg = gsl_vector_alloc(n);
    s->cg = gsl_vector_alloc(n);
    s->rowabs = wc_malloc_n(3, n, sizeof *s->rowabs);
    for (size_t j = 0; j < model->n_link; j++)
        s->npot += model->link[j].model == WC_LINK_FRACTIONAL;
    s->pot = wc_malloc_n(s->npot, 1, sizeof *s->pot);
    if (!s->M || !s->C || !s->K || !s->kg || !s->cg || !s->rowabs || !s->pot)
        goto fail;
    wc_system_fill(s, model);
    wc_elim_t *e = NULL;
    if (wc_elim_alloc(model, &e))
        goto fail;
    /* sparse where it saves work over a dense LU (about n^3 / 3) */
    if (e->flops < (double) n * n * n / 12)
        s->elim = e;
    else
        wc_elim_free(e);
    /* finite values can still add up to an infinity (two links of 1e308) */
    for (size_t i = 0; i < n; i++)
        if (!isfinite(gsl_matrix_get(s->K, i, i)) ||
            !isfinite(gsl_matrix_get(s->C, i, i))) {
            int kfin = isfinite(gsl_matrix_get(s->K, i, i));
            wc_system_free(s);
            if (i >= model->n_mass) /* a branch node: k1, c1 are bounded */
                return wc_error(WC_EINPUT, "a Maxwell branch's node: its k1 or c1 "
                                "is more than a double holds");
            return wc_error_at(WC_EINPUT, &model->mass[i].pos,
                               "mass '%s': the %s of its links add up to more "
                               "than a double holds",
                               model->mass[i].name, kfin ? "dampings" : "stiffnesses");
        }
    *out = s;
    return WC_OK;
fail:
    wc_system_free(s);
    return wc_error(WC_EFAIL, n ? "out of memory" : "model has no masses");
}

void wc_system_free(wc_system_t *sys)
{
    if (!sys)
        return;
    gsl_matrix_free(sys->M);
    gsl_matrix_free(sys->C);
    gsl_matrix_free(sys->K);
    gsl_vector_free(sys->kg);
    gsl_vector_free(sys->cg);
    wc_elim_free(sys->elim);
    free(sys->rowabs);
    free(sys->pot);
    free(sys);
}
