/* assemble.c: build M, C, K and the ground forcing vectors from a model
 * (standard lumped-parameter assembly: each link k between masses a, b adds
 * k to K[a][a], K[b][b] and -k to K[a][b], K[b][a]; a link to ground adds k
 * to K[a][a] and to kg[a]). */
#include "assemble.h"

#include <math.h>

#include <stdlib.h>

#include "error.h"

void wc_system_fill(wc_system_t *sys, const wc_model_t *model)
{
    gsl_matrix_set_zero(sys->M);
    gsl_matrix_set_zero(sys->C);
    gsl_matrix_set_zero(sys->K);
    gsl_vector_set_zero(sys->kg);
    gsl_vector_set_zero(sys->cg);
    for (size_t i = 0; i < model->n_mass; i++)
        gsl_matrix_set(sys->M, i, i, model->mass[i].m);
    for (size_t j = 0; j < model->n_link; j++) {
        const wc_link_t *l = &model->link[j];
        size_t a = l->a;
        *gsl_matrix_ptr(sys->K, a, a) += l->k;
        *gsl_matrix_ptr(sys->C, a, a) += l->c;
        if (l->b == WC_GROUND) {
            *gsl_vector_ptr(sys->kg, a) += l->k;
            *gsl_vector_ptr(sys->cg, a) += l->c;
        } else {
            size_t b = l->b;
            *gsl_matrix_ptr(sys->K, b, b) += l->k;
            *gsl_matrix_ptr(sys->C, b, b) += l->c;
            *gsl_matrix_ptr(sys->K, a, b) -= l->k;
            *gsl_matrix_ptr(sys->K, b, a) -= l->k;
            *gsl_matrix_ptr(sys->C, a, b) -= l->c;
            *gsl_matrix_ptr(sys->C, b, a) -= l->c;
        }
    }
}

int wc_system_alloc(const wc_model_t *model, wc_system_t **out)
{
    size_t n = model->n_mass;
    wc_system_t *s = calloc(1, sizeof *s);
    *out = NULL;
    if (!s || n == 0)
        goto fail;
    s->n = n;
    s->M = gsl_matrix_alloc(n, n);
    s->C = gsl_matrix_alloc(n, n);
    s->K = gsl_matrix_alloc(n, n);
    s->kg = gsl_vector_alloc(n);
    s->cg = gsl_vector_alloc(n);
    if (!s->M || !s->C || !s->K || !s->kg || !s->cg)
        goto fail;
    wc_system_fill(s, model);
    /* finite values can still add up to an infinity (two links of 1e308) */
    for (size_t i = 0; i < n; i++)
        if (!isfinite(gsl_matrix_get(s->K, i, i)) ||
            !isfinite(gsl_matrix_get(s->C, i, i))) {
            int kfin = isfinite(gsl_matrix_get(s->K, i, i));
            wc_system_free(s);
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
    free(sys);
}
