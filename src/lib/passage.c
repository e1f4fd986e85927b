/* passage.c: the values a wheelchair lab reports of a time response (see
 * passage.h): peaks as they come, then ISO 2631-1 weighted values
 * (exposure.c) and the ISO 2631-5:2018 dose (shock.c) of each mass's
 * acceleration, and the 10-90 % rise time of each link's largest force. */
#include "passage.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "exposure.h"
#include "shock.h"

void wc_passage_clear(wc_passage_t *p)
{
    if (!p)
        return;
    free(p->acc);
    free(p->peak_acc);
    free(p->force);
    free(p->force_static);
    free(p->open);
    memset(p, 0, sizeof *p);
}

int wc_passage_init(wc_passage_t *p, const wc_model_t *model, size_t nt, double dt,
                    const wc_weighting_t *w, const double *static_force, const double *sigma)
{
    memset(p, 0, sizeof *p);
    p->model = model;
    p->n = wc_model_n_masses(model);
    p->nl = wc_model_n_links(model);
    p->nt = nt;
    p->dt = dt;
    p->w = w;
    p->open_since = -1;
    wc_wfilter_t f;
    if (w && wc_wfilter_init(&f, w, 1 / dt))
        return wc_error(WC_EINPUT, "a time step of %g s (%g Hz) is too long for weighting "
                        "%s: its band needs a step under %g s", dt, 1 / dt, w->name,
                        1 / (2 * w->f2));
    size_t n = p->n, nl = p->nl + 1; /* and the seat's force */
    p->acc = wc_malloc_n(nt, n, sizeof *p->acc);
    p->peak_acc = wc_calloc_n(8, n, sizeof *p->peak_acc);
    p->force = wc_malloc_n(nt, nl, sizeof *p->force);
    p->force_static = wc_calloc_n(7, nl, sizeof *p->force_static);
    p->open = wc_calloc_n(p->nl + 1, 1, 1);
    if (!p->acc || !p->peak_acc || !p->force || !p->force_static || !p->open) {
        wc_passage_clear(p);
        return wc_error(WC_EFAIL, "out of memory (a passage of %zu times)", nt);
    }
    p->peak_acc_t = p->peak_acc + n;
    p->peak_disp = p->peak_acc_t + n;
    p->peak_disp_t = p->peak_disp + n;
    p->wrms = p->peak_disp_t + n;
    p->vdv = p->wrms + n;
    p->mtvv = p->vdv + n;
    p->dz = p->mtvv + n;
    p->force_max = p->force_static + nl;
    p->force_max_t = p->force_max + nl;
    p->force_min = p->force_max_t + nl;
    p->rise = p->force_min + nl;
    p->squeeze = p->rise + nl;
    if (sigma) {
        p->sigma = p->squeeze + nl;
        memcpy(p->sigma, sigma, p->nl * sizeof *sigma);
    }
    p->seat = p->frame = p->only = WC_NONE;
    if (wc_model_n_observables(model)) {
        p->seat = wc_model_observable(model, 0)->num;
        p->frame = wc_model_observable(model, 0)->den;
    }
    for (size_t j = 0; j < p->nl; j++) {
        const wc_link_t *l = wc_model_link(model, j);
        p->nground += l->unilateral && l->b == WC_GROUND;
        p->force_static[j] = static_force ? static_force[j] : NAN;
    }
    return WC_OK;
}

/* 1 if link j joins the seat and the frame (the cushion). */
static int is_seat_link(const wc_passage_t *p, size_t j)
{
    const wc_link_t *l = wc_model_link(p->model, j);
    return p->seat != WC_NONE && ((l->a == p->seat && l->b == p->frame) ||
                                  (l->b == p->seat && l->a == p->frame));
}

int wc_passage_add(wc_passage_t *p, size_t k, const double *disp, const double *acc,
                   const double *force)
{
    if (k != p->k || k >= p->nt)
        return wc_error(WC_EINPUT, "passage: output %zu out of order (expected %zu of %zu)",
                        k, p->k, p->nt);
    double t = (double) k * p->dt;
    for (size_t i = 0; i < p->n; i++) {
        if (!isfinite(disp[i]) || !isfinite(acc[i]))
            return wc_error(WC_EFAIL, "non-finite result: %s at t = %g s (overflow: are the "
                            "inputs within reason?)", wc_model_mass(p->model, i)->name, t);
        if (k == 0 || fabs(acc[i]) > fabs(p->peak_acc[i]))
            p->peak_acc[i] = acc[i], p->peak_acc_t[i] = t;
        if (k == 0 || fabs(disp[i]) > fabs(p->peak_disp[i]))
            p->peak_disp[i] = disp[i], p->peak_disp_t[i] = t;
        p->acc[k * p->n + i] = acc[i];
    }
    size_t nl = p->nl + 1;
    if (force) {
        p->have_force = 1;
        double seat = 0;
        for (size_t j = 0; j < p->nl; j++) {
            if (!isfinite(force[j]))
                return wc_error(WC_EFAIL, "non-finite force in link %s at t = %g s",
                                wc_model_link(p->model, j)->name, t);
            p->force[k * nl + j] = force[j];
            if (is_seat_link(p, j))
                seat += force[j];
        }
        p->force[k * nl + p->nl] = seat;
        for (size_t j = 0; j < nl; j++) {
            double f = p->force[k * nl + j];
            if (k == 0 || f > p->force_max[j])
                p->force_max[j] = f, p->force_max_t[j] = t;
            if (k == 0 || f < p->force_min[j])
                p->force_min[j] = f;
        }
    }
    for (size_t j = 0; p->sigma && j < p->nl; j++) {
        const wc_link_t *l = wc_model_link(p->model, j);
        if (l->b == WC_GROUND)
            continue;
        double q = -p->sigma[j] * (disp[l->a] - disp[l->b]);
        if (k == 0 || q > p->squeeze[j])
            p->squeeze[j] = q;
    }
    p->k++;
    return WC_OK;
}

void wc_passage_event(wc_passage_t *p, const wc_contact_event_t *e)
{
    const wc_link_t *l = wc_model_link(p->model, e->link);
    if (!l)
        return;
    switch (e->kind) {
    case WC_CONTACT_LIFT:
        p->lifts++;
        if (l->b == WC_GROUND && !p->open[e->link]) {
            p->open[e->link] = 1;
            if (++p->nopen == p->nground)
                p->open_since = e->t;
        }
        break;
    case WC_CONTACT_TOUCH:
        p->touches++;
        if (l->b == WC_GROUND && p->open[e->link]) {
            if (p->nopen == p->nground && p->open_since >= 0)
                p->airborne_s += e->t - p->open_since;
            p->open[e->link] = 0;
            p->nopen--;
            p->open_since = -1;
        }
        break;
    case WC_STOP_CLOSE:
        p->stop_closes++;
        break;
    default:
        break;
    }
}

void wc_passage_only(wc_passage_t *p, size_t mass)
{
    p->only = mass;
}

/* The time the series f (stride nl) crosses level going up, scanning
 * back from index top: the last crossing before it (interpolated), or NaN. */
static double rise_at(const double *f, size_t nl, size_t top, double level, double dt)
{
    for (size_t i = top; i > 0; i--) {
        double a = f[(i - 1) * nl], b = f[i * nl];
        if (a < level && b >= level)
            return ((double) (i - 1) + (level - a) / (b - a)) * dt;
    }
    return NAN;
}

int wc_passage_finish(wc_passage_t *p)
{
    size_t n = p->n, nt = p->k, nl = p->nl + 1;
    double fs = 1 / p->dt;
    if (p->open_since >= 0 && p->nground)
        p->airborne_s += (double) (nt ? nt - 1 : 0) * p->dt - p->open_since;
    p->open_since = -1;
    double *x = wc_malloc_n(nt ? nt : 1, 2, sizeof *x), *y = x ? x + (nt ? nt : 1) : NULL;
    if (!x)
        return wc_error(WC_EFAIL, "out of memory");
    wc_wfilter_t f;
    wc_wfilter_init(&f, p->w, fs); /* checked in wc_passage_init */
    int status = WC_OK;
    for (size_t i = 0; i < n; i++) {
        p->wrms[i] = p->vdv[i] = p->mtvv[i] = p->dz[i] = NAN;
        if (p->only != WC_NONE && i != p->only)
            continue;
        for (size_t k = 0; k < nt; k++)
            x[k] = p->acc[k * n + i];
        wc_exposure_t ex;
        /* the response is about the static state: no mean to take off */
        wc_wfilter_run(&f, x, nt, y);
        wc_exposure_compute(y, nt, fs, 1.0, &ex);
        p->wrms[i] = ex.rms;
        p->vdv[i] = ex.vdv;
        p->mtvv[i] = ex.mtvv;
        p->dz[i] = NAN;
        if (nt >= 2) {
            if ((status = wc_shock_response(x, nt, fs, y)))
                break;
            p->dz[i] = wc_shock_dose(y, nt, NULL, NULL);
        }
    }
    free(x);
    for (size_t j = 0; j < nl; j++) {
        p->rise[j] = NAN;
        if (!p->have_force)
            continue;
        double st = j < p->nl ? p->force_static[j] : p->force[p->nl]; /* the seat's: at 0 */
        if (j == p->nl)
            p->force_static[j] = st;
        size_t top = (size_t) llround(p->force_max_t[j] / p->dt);
        double span = p->force_max[j] - st;
        if (!(span > 0) || !isfinite(st))
            continue;
        double t10 = rise_at(p->force + j, nl, top, st + 0.1 * span, p->dt);
        double t90 = rise_at(p->force + j, nl, top, st + 0.9 * span, p->dt);
        if (isfinite(t10) && isfinite(t90) && t90 >= t10)
            p->rise[j] = t90 - t10;
    }
    p->finished = !status;
    return status;
}

/* Entry i of the full list (defined or not): its name and value. */
static int entry(const wc_passage_t *p, size_t i, char *buf, size_t bn, double *v)
{
    static const char *const seat_names[] = {
        "seat_peak_acc_ms2", "seat_wrms_ms2", "seat_vdv_ms175", "seat_mtvv_ms2",
        "seat_dz_ms2", "seat_force_peak_n", "seat_force_static_n", "seat_force_rise_s"};
    static const char *const run_names[] = {"duration_s", "lift_offs", "touch_downs",
                                            "stop_closes", "airborne_s"};
    static const char *const mass_names[] = {"peak_acc_ms2", "peak_acc_at_s", "peak_disp_m",
                                             "wrms_ms2", "vdv_ms175", "mtvv_ms2", "dz_ms2"};
    static const char *const link_names[] = {"force_peak_n", "force_peak_at_s",
                                             "force_min_n", "force_static_n", "rise_s",
                                             "compression_peak_mm"};
    size_t n = p->n, nl = p->nl;
    if (i < 8) {
        size_t s = p->seat;
        int have = s != WC_NONE && (i < 5 || (p->have_force && p->frame != WC_GROUND));
        double vals[8] = {0};
        if (have) {
            double pk = p->peak_acc[s];
            double mv[8] = {fabs(pk), p->wrms[s], p->vdv[s], p->mtvv[s], p->dz[s],
                            p->force_max[nl], p->force_static[nl], p->rise[nl]};
            memcpy(vals, mv, sizeof vals);
        }
        snprintf(buf, bn, "%s", seat_names[i]);
        *v = have ? vals[i] : NAN;
        return 1;
    }
    i -= 8;
    if (i < 5) {
        double tot = (double) (p->k ? p->k - 1 : 0) * p->dt;
        double vals[5] = {tot, (double) p->lifts, (double) p->touches,
                          (double) p->stop_closes, p->nground ? p->airborne_s : NAN};
        snprintf(buf, bn, "%s", run_names[i]);
        *v = vals[i];
        return 1;
    }
    i -= 5;
    if (i < 7 * n) {
        size_t m = i / 7, q = i % 7;
        double vals[7] = {fabs(p->peak_acc[m]), p->peak_acc_t[m], p->peak_disp[m], p->wrms[m],
                          p->vdv[m], p->mtvv[m], p->dz[m]};
        snprintf(buf, bn, "%s_%s", wc_model_mass(p->model, m)->name, mass_names[q]);
        *v = vals[q];
        return 1;
    }
    i -= 7 * n;
    if (i < 6 * nl) {
        size_t j = i / 6, q = i % 6;
        int between = wc_model_link(p->model, j)->b != WC_GROUND;
        double vals[6] = {p->force_max[j], p->force_max_t[j], p->force_min[j],
                          p->force_static[j], p->rise[j],
                          p->sigma && between && p->k ? 1e3 * p->squeeze[j] : NAN};
        snprintf(buf, bn, "%s_%s", wc_model_link(p->model, j)->name, link_names[q]);
        *v = p->have_force || q >= 3 ? vals[q] : NAN;
        return 1;
    }
    return 0;
}

int wc_passage_value(const wc_passage_t *p, size_t i, char *buf, size_t n, double *value)
{
    char other[160];
    double v;
    for (size_t e = 0, seen = 0; entry(p, e, buf, n, &v); e++) {
        if (!isfinite(v))
            continue;
        /* a mass or link named so that its value has a seat name: once */
        int dup = 0;
        if (e >= 8)
            for (size_t s = 0; s < 8 && !dup; s++) {
                double w;
                entry(p, s, other, sizeof other, &w);
                dup = isfinite(w) && strcmp(other, buf) == 0;
            }
        if (dup)
            continue;
        if (seen++ == i) {
            *value = v;
            return 1;
        }
    }
    return 0;
}

int wc_passage_lookup(const wc_passage_t *p, const char *name, double *value)
{
    /* the first defined entry of that name: the seat's come first, so a
       mass's value under a seat name is one only where the seat's is not
       defined, as wc_passage_value leaves it */
    char buf[160];
    double v;
    for (size_t e = 0; entry(p, e, buf, sizeof buf, &v); e++)
        if (isfinite(v) && strcmp(buf, name) == 0) {
            *value = v;
            return 1;
        }
    return 0;
}
