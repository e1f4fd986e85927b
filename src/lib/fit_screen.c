/* fit_screen.c: the reachability screen of peak data (see fit.h): which
 * other parameter, added to the fitted ones, lets the fit reach the
 * measured peak; candidates fitted on private model copies by a pool of
 * threads. */
#include "fit.h"

#include <gsl/gsl_math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "error.h"
#include "model_internal.h"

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
