/* sweep_ride.c: quantities of many points of a sweep on threads (the ride
 * columns and a sensitivity study's runs; the surface columns of
 * sweep_surface.c through the same runner).  Each thread works on its own
 * copy of the sweep's model with point p's axis values set; for the ride
 * quantities, where the axes are one kelvin link's k and c (a cushion's),
 * by the rank-one path from the model's own values. */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "error.h"
#include "sweep.h"
#include "sweep_internal.h"
#include "model_internal.h"

typedef struct {
    const wc_sweep_t *sw;
    const wci_sweep_ops_t *ops;
    void *ctx;
    size_t first, stride, nruns;
    void (*progress)(size_t done, size_t total);
    size_t next;
    int status;    /* the first failure, and its message (a worker's message
                      is its own thread's) */
    char msg[1024];
    pthread_mutex_t lock;
} job_t;

static void *worker(void *arg)
{
    job_t *J = arg;
    const wc_sweep_t *sw = J->sw;
    wc_model_t *m = NULL;
    void *tls = NULL;
    int status = wc_model_copy(sw->model, &m);
    if (!status)
        status = J->ops->init(J->ctx, m, &tls);
    for (;;) {
        pthread_mutex_lock(&J->lock);
        size_t r = J->next++;
        int stop = J->status != WC_OK;
        pthread_mutex_unlock(&J->lock);
        if (status || stop || r >= J->nruns)
            break;
        if (J->progress)
            J->progress(r, 0);
        size_t p = J->first + r * J->stride;
        for (size_t a = 0; a < sw->naxes && !status; a++)
            status = wc_model_set(m, sw->axis[a].path, wc_sweep_value(sw, p, a));
        if (!status)
            status = J->ops->point(J->ctx, tls, m, r);
        if (status)
            break;
    }
    if (status) {
        pthread_mutex_lock(&J->lock);
        if (!J->status) {
            J->status = status;
            snprintf(J->msg, sizeof J->msg, "%s", wc_error_message());
        }
        pthread_mutex_unlock(&J->lock);
    }
    if (J->ops->fini)
        J->ops->fini(tls);
    wc_model_free(m);
    return NULL;
}

int wci_sweep_each(const wc_sweep_t *sw, size_t first, size_t stride, size_t nruns,
                   size_t threads, void (*progress)(size_t done, size_t total),
                   const wci_sweep_ops_t *ops, void *ctx)
{
    if (stride == 0 || (nruns && first + (nruns - 1) * stride >= sw->npoints))
        return wc_error(WC_EFAIL, "sweep quantities: points out of range");
    job_t J = {sw, ops, ctx, first, stride, nruns, progress, 0, WC_OK, "",
               PTHREAD_MUTEX_INITIALIZER};
    pthread_t tid[WC_SWEEP_MAX_THREADS];
    size_t nt = 0;
    if (threads == 0) {
        long cores = sysconf(_SC_NPROCESSORS_ONLN);
        threads = cores > 0 ? (size_t) cores : 1;
    }
    threads = threads < WC_SWEEP_MAX_THREADS ? threads : WC_SWEEP_MAX_THREADS;
    for (size_t t = 1; t < threads && t < nruns; t++)
        if (pthread_create(&tid[nt], NULL, worker, &J) == 0)
            nt++;
    worker(&J);
    for (size_t t = 0; t < nt; t++)
        pthread_join(tid[t], NULL);
    pthread_mutex_destroy(&J.lock);
    if (J.status)
        return wc_error(J.status, "%s", J.msg);
    return WC_OK;
}

/* ---- the ride quantities ---- */

typedef struct {
    const wc_sweep_t *sw;
    const wc_ride_input_t *in;
    double *out;
    size_t row_stride;
} ride_job_t;

typedef struct {
    wc_system_t *sys;
    wc_ride_ws_t *ws;
} ride_tls_t;

static void ride_fini(void *vt)
{
    ride_tls_t *t = vt;
    if (!t)
        return;
    wc_ride_ws_free(t->ws);
    wc_system_free(t->sys);
    free(t);
}

static int ride_init(void *vctx, wc_model_t *m, void **out)
{
    const ride_job_t *R = vctx;
    const wc_sweep_t *sw = R->sw;
    const wc_ride_input_t *in = R->in;
    ride_tls_t *t = calloc(1, sizeof *t);
    if (!t)
        return wc_error(WC_EFAIL, "out of memory");
    *out = t;
    int status = wc_system_alloc(m, &t->sys);
    if (!status)
        status = wc_ride_ws_alloc(&in->spec, in->weighting, in->wheelbase, in->speed, m->n_dof,
                                  &t->ws);
    wc_param_ref_t ref[WC_SWEEP_MAX_AXES];
    size_t nref = 0;
    for (size_t a = 0; a < sw->naxes && !status; a++)
        if (!wc_model_param_ref(m, sw->axis[a].path, &ref[nref]))
            nref++;
    if (!status) {
        wc_error_clear(); /* an axis that is no parameter path: no rank-one path */
        wc_system_fill(t->sys, m);
        size_t link = nref == sw->naxes ? wc_ride_lowrank_link(m, t->sys, ref, nref) : WC_NONE;
        if (link != WC_NONE)
            status = wc_ride_ws_lowrank(t->ws, m, t->sys, link);
    }
    return status;
}

static int ride_point(void *vctx, void *vt, wc_model_t *m, size_t r)
{
    const ride_job_t *R = vctx;
    const wc_ride_input_t *in = R->in;
    ride_tls_t *t = vt;
    wc_ride_t ride;
    int used = 0, status;
    memset(&ride, 0, sizeof ride);
    if ((status = wc_ride_ws_compute_lowrank(t->ws, m, in->seat, in->frame, in->duration,
                                             &used, &ride, NULL)))
        return status;
    if (!used) {
        wc_system_fill(t->sys, m);
        if ((status = wc_ride_ws_compute(t->ws, m, t->sys, in->seat, in->frame, in->duration,
                                         &ride)))
            return status;
    }
    double *row = R->out + r * R->row_stride;
    row[0] = ride.seat_percent;
    for (size_t i = 0; i < m->n_mass; i++)
        row[1 + i] = ride.wrms[i];
    wc_ride_clear(&ride);
    return WC_OK;
}

int wc_sweep_ride(const wc_sweep_t *sw, const wc_ride_input_t *in, size_t first,
                  size_t stride, size_t nruns, size_t threads,
                  void (*progress)(size_t done, size_t total), double *out,
                  size_t row_stride)
{
    if (row_stride < 1 + sw->model->n_mass)
        return wc_error(WC_EFAIL, "sweep ride quantities: rows out of range");
    static const wci_sweep_ops_t ops = {ride_init, ride_point, ride_fini};
    ride_job_t R = {sw, in, out, row_stride};
    return wci_sweep_each(sw, first, stride, nruns, threads, progress, &ops, &R);
}
