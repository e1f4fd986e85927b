/* ride_runs.c: the ride quantities (ride.h) of many points of a sweep, on
 * threads: sensitivity's runs and sweep's ride columns.  Each thread works
 * on its own copy of the model; point p's axis values are the sweep's. */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "commands.h"
#include "error.h"
#include "progress.h"

#define RIDE_MAX_THREADS 64

typedef struct {
    const wc_ride_runs_t *job;
    size_t next;
    int status;                  /* the first failure, and its message (a
                                    worker's message is its own thread's) */
    char msg[1024];
    pthread_mutex_t lock;
} run_t;

static void *worker(void *arg)
{
    run_t *R = arg;
    const wc_ride_runs_t *J = R->job;
    wc_model_t *m = NULL;
    wc_system_t *sys = NULL;
    wc_ride_ws_t *ws = NULL;
    int status = wc_model_copy(J->model, &m);
    if (!status)
        status = wc_system_alloc(m, &sys);
    if (!status)
        status = wc_ride_ws_alloc(J->spec, J->w, J->wheelbase, J->speed, m->n_dof, &ws);
    /* axes that are one kelvin link's k and c (a cushion's): the rank-one
       path from the model's own values */
    wc_param_ref_t ref[WC_SWEEP_MAX_AXES];
    size_t nref = 0;
    for (size_t a = 0; a < J->naxes && !status && a < WC_SWEEP_MAX_AXES; a++)
        if (!wc_model_param_ref(m, J->axis[a], &ref[nref]))
            nref++;
    wc_error_clear();
    if (!status) {
        wc_system_fill(sys, m);
        size_t link = nref == J->naxes ? wc_ride_lowrank_link(m, sys, ref, nref) : WC_NONE;
        if (link != WC_NONE)
            status = wc_ride_ws_lowrank(ws, m, sys, link);
    }
    for (;;) {
        pthread_mutex_lock(&R->lock);
        size_t r = R->next++;
        int stop = R->status != WC_OK;
        pthread_mutex_unlock(&R->lock);
        if (status || stop || r >= J->nruns)
            break;
        wc_progress_set(r, 0); /* the runs taken so far */
        size_t p = J->first + r * J->stride;
        for (size_t a = 0; a < J->naxes && !status; a++)
            status = wc_model_set(m, J->axis[a], wc_sweep_value(J->sw, p, a));
        if (status)
            break;
        wc_ride_t ride;
        int used = 0;
        memset(&ride, 0, sizeof ride);
        if ((status = wc_ride_ws_compute_lowrank(ws, m, J->seat, J->frame, J->duration, &used,
                                                 &ride, NULL)))
            break;
        if (!used) {
            wc_system_fill(sys, m);
            if ((status = wc_ride_ws_compute(ws, m, sys, J->seat, J->frame, J->duration, &ride)))
                break;
        }
        double *row = J->out + r * J->row_stride;
        row[0] = ride.seat_percent;
        for (size_t i = 0; i < m->n_mass; i++)
            row[1 + i] = ride.wrms[i];
        wc_ride_clear(&ride);
    }
    if (status) {
        pthread_mutex_lock(&R->lock);
        if (!R->status) {
            R->status = status;
            snprintf(R->msg, sizeof R->msg, "%s", wc_error_message());
        }
        pthread_mutex_unlock(&R->lock);
    }
    wc_ride_ws_free(ws);
    wc_system_free(sys);
    wc_model_free(m);
    return NULL;
}

int wc_cli_ride_runs(const wc_ride_runs_t *job, size_t threads)
{
    run_t R;
    pthread_t tid[RIDE_MAX_THREADS];
    size_t nt = 0;
    memset(&R, 0, sizeof R);
    R.job = job;
    pthread_mutex_init(&R.lock, NULL);
    if (threads == 0) {
        long cores = sysconf(_SC_NPROCESSORS_ONLN);
        threads = cores > 0 ? (size_t) cores : 1;
    }
    threads = threads < RIDE_MAX_THREADS ? threads : RIDE_MAX_THREADS;
    for (size_t t = 1; t < threads; t++)
        if (pthread_create(&tid[nt], NULL, worker, &R) == 0)
            nt++;
    worker(&R);
    for (size_t t = 0; t < nt; t++)
        pthread_join(tid[t], NULL);
    pthread_mutex_destroy(&R.lock);
    if (R.status)
        return wc_error(R.status, "%s", R.msg);
    return WC_OK;
}
