/* cmd_transient.c: "wcfit transient": a model's time response to a ground
 * input in time or to a surface driven over, with contact that can be
 * lost (transient.h, surface.h), as rows every --dt or as the values a
 * wheelchair lab reports (passage.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "assemble.h"
#include "cli.h"
#include "commands.h"
#include "csv.h"
#include "error.h"
#include "file.h"
#include "model.h"
#include "passage.h"
#include "progress.h"
#include "ride.h"
#include "shock.h"
#include "spec.h"
#include "surface.h"
#include "transient.h"

typedef struct {
    FILE *fp, *ev;         /* rows (unless summary), events (or NULL) */
    const wc_model_t *model;
    double dt;
    int forces;            /* rows carry each link's force */
    wc_passage_t *pass;    /* summary: the values to report, or NULL */
} tr_out_t;

static int tr_row(tr_out_t *o, size_t k, const double *disp, const double *acc,
                  const double *force)
{
    size_t n = wc_model_n_masses(o->model);
    double t = (double) k * o->dt;
    wc_progress_set(k + 1, 0);
    if (o->pass)
        return wc_passage_add(o->pass, k, disp, acc, force);
    for (size_t i = 0; i < n; i++) /* every number is checked before it is written */
        if (!isfinite(disp[i]) || !isfinite(acc[i]))
            return wc_error(WC_EFAIL, "non-finite result: %s_%s at t = %g s (overflow: are "
                            "the inputs within reason?)", wc_model_mass(o->model, i)->name,
                            isfinite(disp[i]) ? "acc_ms2" : "disp_m", t);
    fprintf(o->fp, "%.12g", t); /* (+ 0.0: no "-0") */
    for (size_t i = 0; i < n; i++)
        fprintf(o->fp, ",%.12g,%.12g", disp[i] + 0.0, acc[i] + 0.0);
    for (size_t j = 0; o->forces && j < wc_model_n_links(o->model); j++)
        fprintf(o->fp, ",%.12g", force[j] + 0.0);
    fputc('\n', o->fp);
    return ferror(o->fp) ? wc_error(WC_EFAIL, "write error") : WC_OK;
}

static int tr_emit(void *vctx, size_t k, const double *disp, const double *acc)
{
    return tr_row(vctx, k, disp, acc, NULL);
}

static int tr_sample(void *vctx, const wc_contact_sample_t *s)
{
    return tr_row(vctx, s->k, s->disp, s->acc, s->force);
}

static int tr_event(void *vctx, const wc_contact_event_t *e)
{
    static const char *const kinds[] = {"lift-off", "touch-down", "stop-closes",
                                        "stop-opens"};
    tr_out_t *o = vctx;
    if (o->pass)
        wc_passage_event(o->pass, e);
    if (o->ev) {
        fprintf(o->ev, "%.12g,%s,%s\n", e->t, wc_model_link(o->model, e->link)->name,
                kinds[e->kind]);
        if (ferror(o->ev))
            return wc_error(WC_EFAIL, "write error");
    }
    return WC_OK;
}

static int print_summary(const wc_cli_t *cli, FILE *fp, const wc_passage_t *p)
{
    static const char *const hdr[] = {"quantity", "value"};
    wc_csv_t t;
    wc_csv_begin(&t, fp, cli->format, 2, hdr);
    char name[160];
    double v;
    for (size_t i = 0; wc_passage_value(p, i, name, sizeof name, &v); i++) {
        wc_csv_str(&t, name);
        wc_csv_num(&t, v);
        wc_csv_end_row(&t);
    }
    return wc_csv_status(&t);
}

int wc_cmd_transient(wc_cli_t *cli)
{
    wc_model_t *model = NULL;
    wc_system_t *sys = NULL;
    wc_surface_t *surf = NULL;
    wc_input_t in;
    wc_output_t o = WC_OUTPUT_INIT, oe = WC_OUTPUT_INIT;
    wc_passage_t pass;
    tr_out_t out = {NULL, NULL, NULL, 0, 0, NULL};
    double *loads = NULL;
    int have_in = 0, have_pass = 0;
    memset(&in, 0, sizeof in);
    int status = WC_OK;
    if (cli->npos != 1 || !!cli->input == !!cli->surface ||
        (cli->input && !(cli->duration > 0))) {
        status = wc_error(WC_EINPUT, "transient: expected MODEL --input SPEC --duration T or "
                          "MODEL --surface SPEC --speed V (see wcfit transient --help)");
        goto cleanup;
    }
    if (cli->input && cli->have_start) {
        status = wc_error(WC_EINPUT, "transient: --start is for --surface");
        goto cleanup;
    }
    if (cli->input) {
        if ((status = wc_cli_input(cli->input, &in)))
            goto cleanup;
        have_in = 1;
    }
    if ((status = wc_cli_model(cli, &model)) || (status = wc_system_alloc(model, &sys)))
        goto cleanup;
    wc_sweep_surface_t sr = {NULL, 0, 0, NAN, 0, 0, NULL, NULL, 0}; /* --surface's */
    if (cli->surface && (status = wc_cli_surface(cli, model, "transient", &surf, &sr)))
        goto cleanup;
    size_t n = wc_model_n_masses(model), nl = wc_model_n_links(model);
    int contact = surf || wc_model_has_contact(model);
    if (cli->events && !contact) {
        status = wc_error(WC_EINPUT, "transient: --events is for --surface or a model with "
                          "unilateral links or stops: %s has none", cli->pos[0]);
        goto cleanup;
    }
    double dt = cli->dt > 0 ? cli->dt : 1e-3, start = sr.start, duration = cli->duration;
    if (surf) /* unless given, wc_contact_span's */
        wc_contact_span(model, surf, cli->speed, cli->wheelbase, &start, &duration);
    size_t nt = wc_transient_points(duration, dt);
    if (nt == 0) {
        status = wc_error(WC_EINPUT, "transient: --duration / --dt gives no or "
                          "too many (over 1e8) time steps");
        goto cleanup;
    }
    out.model = model;
    out.dt = dt;
    out.forces = contact;
    if (contact) {
        loads = wc_calloc_n(2 * nl + 2, 1, sizeof *loads); /* and the orientations */
        if (!loads) {
            status = wc_error(WC_EFAIL, "out of memory");
            goto cleanup;
        }
        if ((status = wc_transient_static_loads(model, sys, WC_GRAVITY, loads, loads + nl + 1)))
            goto cleanup;
    }
    if (cli->summary) {
        const wc_weighting_t *w = sr.weighting;
        if (!surf && (status = wc_weighting_pick(cli->weighting ? cli->weighting : "Wk", &w)))
            goto cleanup;
        if ((status = wc_passage_init(&pass, model, nt, dt, w, loads, loads ? loads + nl + 1 : NULL)))
            goto cleanup;
        have_pass = 1;
        out.pass = &pass;
    }
    double delay = cli->wheelbase > 0 ? cli->wheelbase / cli->speed : 0;
    if ((status = wc_output_open(&o, cli->output)) ||
        (cli->events && (status = wc_output_open(&oe, cli->events))))
        goto cleanup;
    out.fp = o.fp;
    out.ev = oe.fp;
    if (out.ev)
        fputs("time_s,link,event\n", out.ev);
    if (!cli->summary) {
        fputs("time_s", o.fp);
        for (size_t i = 0; i < n; i++)
            fprintf(o.fp, ",%s_disp_m,%s_acc_ms2", wc_model_mass(model, i)->name,
                    wc_model_mass(model, i)->name);
        for (size_t j = 0; contact && j < nl; j++)
            fprintf(o.fp, ",%s_force_n", wc_model_link(model, j)->name);
        fputc('\n', o.fp);
    }
    wc_progress_start(cli, "transient", nt);
    if (contact) {
        wc_contact_run_t run = {have_in ? &in : NULL, delay, surf, cli->speed, cli->wheelbase,
                                start, duration, dt, WC_GRAVITY};
        status = wc_transient_contact(model, sys, &run, tr_sample, tr_event, &out);
    } else {
        /* a profile starts settled at its first height: a chair standing on
           the road, not dropped onto it at t = 0 */
        unsigned flags = in.kind == WC_INPUT_FILE ? WC_TRANSIENT_SETTLED : 0;
        status = wc_transient_stream(model, sys, &in, delay, duration, dt, flags, tr_emit,
                                     &out);
    }
    wc_progress_stop();
    if (status)
        goto cleanup;
    if (cli->summary) {
        if ((status = wc_passage_finish(&pass)) || (status = print_summary(cli, o.fp, &pass)))
            goto cleanup;
        double pk;
        if (wc_passage_lookup(&pass, "seat_peak_acc_ms2", &pk) && pk > WC_SHOCK_SCOPE)
            fprintf(stderr, "wcfit: warning: the seat's peak of %.4g m/s^2 is beyond ISO "
                    "2631-5's scope (%g m/s^2, 14 g): seat_dz_ms2 is an extrapolation\n", pk,
                    WC_SHOCK_SCOPE);
    }
cleanup:
    status = wc_output_end(&oe, status, status == WC_OK);
    status = wc_output_end(&o, status, status == WC_OK);
    if (have_pass)
        wc_passage_clear(&pass);
    free(loads);
    if (have_in)
        wc_input_clear(&in);
    wc_surface_free(surf);
    wc_system_free(sys);
    wc_model_free(model);
    return status;
}
