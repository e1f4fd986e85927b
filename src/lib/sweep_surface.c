/* sweep_surface.c: the surface columns of a sweep: at each point, the
 * model over a surface (wc_transient_contact) and the values a lab
 * reports of it (passage.h), by name, on threads (sweep_ride.c's runner). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "passage.h"
#include "sweep.h"
#include "sweep_internal.h"
#include "model_internal.h"

typedef struct {
    const wc_sweep_surface_t *in;
    double *out;
    size_t row_stride;
} surf_job_t;

typedef struct {
    wc_system_t *sys;
    double *loads;
    wc_passage_t pass;
} surf_tls_t;

static void surf_fini(void *vt)
{
    surf_tls_t *t = vt;
    if (!t)
        return;
    wc_system_free(t->sys);
    free(t->loads);
    free(t);
}

static int surf_init(void *vctx, wc_model_t *m, void **out)
{
    (void) vctx;
    surf_tls_t *t = calloc(1, sizeof *t);
    if (!t)
        return wc_error(WC_EFAIL, "out of memory");
    *out = t;
    t->loads = wc_calloc_n(2 * m->n_link + 2, 1, sizeof *t->loads); /* and orientations */
    if (!t->loads)
        return wc_error(WC_EFAIL, "out of memory");
    return wc_system_alloc(m, &t->sys);
}

static int sample(void *vctx, const wc_contact_sample_t *s)
{
    return wc_passage_add(vctx, s->k, s->disp, s->acc, s->force);
}

static int event(void *vctx, const wc_contact_event_t *e)
{
    wc_passage_event(vctx, e);
    return WC_OK;
}

int wc_sweep_surface_run(const wc_model_t *model, const wc_system_t *sys,
                         const wc_sweep_surface_t *in, size_t only, double *loads,
                         wc_passage_t *p)
{
    double start = in->start, duration = in->duration;
    wc_contact_span(model, in->surface, in->speed, in->wheelbase, &start, &duration);
    size_t nt = wc_transient_points(duration, in->dt);
    double *sigma = loads + model->n_link + 1;
    int status = wc_transient_static_loads(model, sys, WC_GRAVITY, loads, sigma);
    if (!status)
        status = wc_passage_init(p, model, nt, in->dt, in->weighting, loads, sigma);
    if (status)
        return status;
    wc_passage_only(p, only);
    wc_contact_run_t run = {NULL, 0, in->surface, in->speed, in->wheelbase, start, duration,
                            in->dt, WC_GRAVITY};
    status = wc_transient_contact(model, sys, &run, sample, event, p);
    return status ? status : wc_passage_finish(p);
}

static int surf_point(void *vctx, void *vt, wc_model_t *m, size_t r)
{
    const surf_job_t *S = vctx;
    const wc_sweep_surface_t *in = S->in;
    surf_tls_t *t = vt;
    wc_system_fill(t->sys, m);
    size_t seat = m->n_obs ? m->obs[0].num : WC_NONE; /* the columns' weighted mass */
    int status = wc_sweep_surface_run(m, t->sys, in, seat, t->loads, &t->pass);
    double *row = S->out + r * S->row_stride;
    for (size_t q = 0; !status && q < in->nnames; q++)
        if (!wc_passage_lookup(&t->pass, in->names[q], &row[q]))
            row[q] = NAN;
    wc_passage_clear(&t->pass);
    return status;
}

int wc_sweep_surface(const wc_sweep_t *sw, const wc_sweep_surface_t *in, size_t first,
                     size_t stride, size_t nruns, size_t threads,
                     void (*progress)(size_t done, size_t total), double *out,
                     size_t row_stride)
{
    if (row_stride < in->nnames || !(in->speed > 0) || !(in->dt > 0))
        return wc_error(WC_EFAIL, "sweep surface quantities: rows or run out of range");
    static const wci_sweep_ops_t ops = {surf_init, surf_point, surf_fini};
    surf_job_t S = {in, out, row_stride};
    return wci_sweep_each(sw, first, stride, nruns, threads, progress, &ops, &S);
}
