/* contact.c: time responses with contact that can be lost (unilateral
 * links, stops) and wheels that follow a surface (see transient.h).
 *
 * In each contact state the model is linear: transient_build.c makes its
 * system with the open contacts' links left out (their static load taken
 * off as a constant force) and the closed stops' springs put in, and it is
 * stepped exactly for inputs polynomial over each step (the exponential of
 * the augmented matrix; Franklin, Powell & Workman, Digital Control of
 * Dynamic Systems, 3rd ed., sec. 6.3).  A change of state is found where
 * its switching function changes sign over a step, then located on the
 * exact response inside the step by the Illinois method (Dowell &
 * Jarratt, BIT 11, 1971), and the run goes on from there in the new state:
 * positions and velocities are continuous across it.  Each step holds its
 * inputs to second order (value, slope, and the curvature that meets the
 * next value; contact_input.c); steps end at every output time and at
 * every corner of a piecewise-linear input, which is so followed exactly,
 * and are WCI_WHEEL_TRAVEL of travel long where a wheel with a radius is
 * near a feature. */
#include "transient.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "model_internal.h"
#include "surface.h"
#include "contact_internal.h"

#define MAX_EVENTS 10000000UL
#define MAX_STEPS 100000000UL
#define ROOT_TOL 1e-12 /* s */

/* ---- contact states ---- */

static void state_free(state_t *st)
{
    gsl_matrix_free(st->A);
    gsl_matrix_free(st->B);
    gsl_matrix_free(st->ec);
    gsl_matrix_free(st->ef);
    free(st->Minv_cg);
    free(st->tc);
    memset(st, 0, sizeof *st);
}

/* The first N rows of a step's exponential eE, transposed, into T. */
static void transpose(const ctx_t *c, const gsl_matrix *eE, double *T)
{
    for (size_t i = 0; i < c->N; i++)
        for (size_t j = 0; j < c->E; j++)
            T[j * c->N + i] = gsl_matrix_get(eE, i, j);
}

/* The system of contact state mask, discretised (cached). */
static int get_state(ctx_t *c, uint64_t mask, state_t **out)
{
    for (size_t i = 0; i < WCI_CACHE; i++)
        if (c->cache[i].used && c->cache[i].mask == mask) {
            *out = &c->cache[i];
            return WC_OK;
        }
    state_t *st = &c->cache[c->next_slot];
    c->next_slot = (c->next_slot + 1) % WCI_CACHE;
    if (!st->used) {
        st->A = gsl_matrix_alloc(c->N, c->N);
        st->B = gsl_matrix_alloc(c->N, c->mb);
        st->ec = gsl_matrix_alloc(c->E, c->E);
        st->ef = gsl_matrix_alloc(c->E, c->E);
        st->Minv_cg = wc_calloc_n(c->m + 1, c->n, sizeof *st->Minv_cg);
        st->tc = wc_calloc_n(2 * c->E, c->N, sizeof *st->tc);
        st->tf = st->tc ? st->tc + c->E * c->N : NULL;
        if (!st->A || !st->B || !st->ec || !st->ef || !st->Minv_cg || !st->tc) {
            state_free(st);
            return wc_error(WC_EFAIL, "out of memory");
        }
    }
    st->used = 0;
    size_t nx = 0;
    memset(c->off, 0, c->model->n_link_all);
    memset(c->f0, 0, c->n * sizeof *c->f0);
    for (size_t e = 0; e < c->ne; e++) {
        const elem_t *x = &c->el[e];
        int on = wci_is_on(mask, e);
        if (!x->stop && !on) { /* an open contact: no force at all */
            c->off[x->link] = 1;
            c->f0[x->a] -= x->sigma * x->off;
            if (x->b != WC_GROUND)
                c->f0[x->b] += x->sigma * x->off;
        } else if (x->stop && on) { /* a closed stop */
            wci_tr_extra_t *q = &c->extra[nx++];
            q->a = x->a;
            q->b = x->b;
            q->input = x->input;
            q->k = x->k;
            q->c = x->c;
            c->f0[x->a] += x->sigma * x->off;
            if (x->b != WC_GROUND)
                c->f0[x->b] -= x->sigma * x->off;
        }
    }
    wci_tr_cfg_t cfg = {c->m, c->input_of, c->off, nx, c->extra, c->f0};
    int status;
    if ((status = wci_tr_build(c->model, c->sys, &cfg, &c->ts)) ||
        (status = gsl_matrix_memcpy(st->A, c->ts.A)) ||
        (status = gsl_matrix_memcpy(st->B, c->ts.B)))
        return status > 0 && status != WC_EFAIL ? wc_error(WC_EFAIL, "copy failed") : status;
    memcpy(st->Minv_cg, c->ts.Minv_cg, c->m * c->n * sizeof *st->Minv_cg);
    if ((status = wci_tr_discretise(st->A, st->B, c->hc, c->Ea, st->ec)))
        return status;
    transpose(c, st->ec, st->tc);
    st->have_fine = 0; /* made when first needed */
    st->mask = mask;
    st->used = 1;
    *out = st;
    return WC_OK;
}

/* s1 = Phi s + G1 u + G2 (v tau) + G3 (w tau^2) for the exponential of a
 * step tau, its first N rows transposed in T (second-order hold). */
static void step_with(const ctx_t *c, const double *T, const double *s, const hold_t *in,
                      double tau, double *s1)
{
    size_t N = c->N, mb = c->mb, E = c->E;
    double *z = c->z, t2 = tau * tau; /* [s; u; v tau; w tau^2] */
    memcpy(z, s, N * sizeof *z);
    for (size_t j = 0; j < mb; j++) {
        z[N + j] = in->u[j];
        z[N + mb + j] = in->v[j] * tau;
        z[N + 2 * mb + j] = in->w[j] * t2;
    }
    double *restrict out = s1;
    memset(out, 0, N * sizeof *out);
    for (size_t j = 0; j < E; j++) {
        const double *restrict col = T + j * N;
        double zj = z[j];
        if (zj != 0)
            for (size_t i = 0; i < N; i++)
                out[i] += col[i] * zj;
    }
}

/* The state a time tau into a step from s in state st. */
static int state_at(ctx_t *c, const state_t *st, const double *s, const hold_t *in,
                    double tau, double *out)
{
    int status = wci_tr_discretise(st->A, st->B, tau, c->Ea, c->eT);
    if (!status) {
        transpose(c, c->eT, c->tT);
        step_with(c, c->tT, s, in, tau, out);
    }
    return status;
}

/* Mass i's velocity y' = q + M^-1 cg u in state s of st. */
static double velocity(const ctx_t *c, const state_t *st, const double *s, const double *u,
                       size_t i)
{
    double q = s[c->n + i];
    for (size_t tr = 0; tr < c->m; tr++)
        q += st->Minv_cg[tr * c->n + i] * u[tr];
    return q;
}

/* Every mass's velocity into vel. */
static void velocities(const ctx_t *c, const state_t *st, const double *s, const double *u,
                       double *vel)
{
    for (size_t i = 0; i < c->n; i++)
        vel[i] = velocity(c, st, s, u, i);
}

/* Element e's spring force G = off + k delta and its force F (with its
 * damper), for displacements y, velocities vel and inputs u, slopes v. */
static void elem_forces(const ctx_t *c, size_t e, const double *y, const double *vel,
                        const double *u, const double *v, double *G, double *F)
{
    const elem_t *x = &c->el[e];
    double yb = x->b == WC_GROUND ? u[x->input] : y[x->b];
    double vb = x->b == WC_GROUND ? v[x->input] : vel[x->b];
    double delta = -x->sigma * (y[x->a] - yb), rate = -x->sigma * (vel[x->a] - vb);
    *G = x->off + x->k * delta;
    *F = *G + x->c * rate;
}

/* Element e's switching function min(G, F): > 0 where it is to be in
 * action (touching and pushing), in state st. */
static double switching(const ctx_t *c, const state_t *st, size_t e, const double *s,
                        const double *u, const double *v)
{
    const elem_t *x = &c->el[e];
    double yb = x->b == WC_GROUND ? u[x->input] : s[x->b];
    double vb = x->b == WC_GROUND ? v[x->input] : velocity(c, st, s, u, x->b);
    double delta = -x->sigma * (s[x->a] - yb);
    double rate = -x->sigma * (velocity(c, st, s, u, x->a) - vb);
    double G = x->off + x->k * delta;
    return fmin(G, G + x->c * rate);
}

/* Mass i's acceleration in state s of st for inputs u, slopes v. */
static double accel(const ctx_t *c, const state_t *st, const double *s, const double *u,
                    const double *v, size_t i)
{
    size_t n = c->n;
    const double *ra = gsl_matrix_const_ptr(st->A, n + i, 0);
    const double *rb = gsl_matrix_const_ptr(st->B, n + i, 0);
    double a = 0;
    for (size_t j = 0; j < c->N; j++)
        a += ra[j] * s[j];
    for (size_t tr = 0; tr < c->mb; tr++)
        a += rb[tr] * u[tr];
    for (size_t tr = 0; tr < c->m; tr++)
        a += st->Minv_cg[tr * n + i] * v[tr];
    return a;
}

/* The switching function and its rate of change in time (of the branch
 * of min(G, F) that holds), inputs u with slopes v and curvatures w. */
static double switching_d(const ctx_t *c, const state_t *st, size_t e, const double *s,
                          const double *u, const double *v, const double *w, double *dg)
{
    const elem_t *x = &c->el[e];
    int gr = x->b == WC_GROUND;
    double yb = gr ? u[x->input] : s[x->b];
    double vb = gr ? v[x->input] : velocity(c, st, s, u, x->b);
    double ab = gr ? w[x->input] : accel(c, st, s, u, v, x->b);
    double delta = -x->sigma * (s[x->a] - yb);
    double rate = -x->sigma * (velocity(c, st, s, u, x->a) - vb);
    double rate2 = -x->sigma * (accel(c, st, s, u, v, x->a) - ab);
    double G = x->off + x->k * delta, F = G + x->c * rate;
    *dg = G <= F ? x->k * rate : x->k * rate + x->c * rate2;
    return fmin(G, F);
}

/* ---- the run ---- */

static void ctx_free(ctx_t *c)
{
    for (size_t i = 0; i < WCI_CACHE; i++)
        state_free(&c->cache[i]);
    wci_tr_sys_free(&c->ts);
    gsl_matrix_free(c->Ea);
    gsl_matrix_free(c->eT);
    free(c->input_of);
    free(c->track_link);
    free(c->load);
    free(c->off);
    free(c->f0);
    free(c->z);
}

static int check_run(const wc_model_t *model, const wc_system_t *sys,
                     const wc_contact_run_t *r)
{
    if (sys->npot)
        return wc_error(WC_EINPUT, "transient: a fractional link (c (i w)^alpha) has a "
                        "memory of its whole past, not a finite state: time responses "
                        "take kelvin, zener and maxwell links only");
    if (model->driven)
        return wc_error(WC_EINPUT, "a model driven at '%s' has no wheels on the ground: "
                        "contact and surfaces are for models that stand on the ground",
                        model->driven);
    if (!!r->input == !!r->surface)
        return wc_error(WC_EINPUT, "a run is driven by an input in time or by a surface, "
                        "one of the two");
    if (wc_transient_points(r->duration, r->dt) == 0)
        return wc_error(WC_EINPUT, "need a duration > 0 s and a time step > 0 s "
                        "(at most 1e8 steps), got %g and %g", r->duration, r->dt);
    if (!(r->gravity > 0 && r->gravity < 1e3))
        return wc_error(WC_EINPUT, "gravity must be within (0, 1000) m/s^2, got %g",
                        r->gravity);
    if (r->surface && (!(r->speed > 0 && r->speed <= 100) || !(r->wheelbase >= 0 &&
                       r->wheelbase <= 100) || !isfinite(r->start) || fabs(r->start) > 1e6))
        return wc_error(WC_EINPUT, "a surface needs a speed within (0, 100] m/s, a "
                        "wheelbase within [0, 100] m and a finite start, got %g, %g and %g",
                        r->speed, r->wheelbase, r->start);
    if (r->input && !(r->delay >= 0 && isfinite(r->delay)))
        return wc_error(WC_EINPUT, "the rear delay must be >= 0 s, got %g", r->delay);
    return WC_OK;
}

/* Sets up c: inputs (one per link to ground), elements, loads, steps. */
static int ctx_init(ctx_t *c, const wc_model_t *model, const wc_system_t *sys,
                    const wc_contact_run_t *r)
{
    memset(c, 0, sizeof *c);
    c->model = model;
    c->sys = sys;
    c->run = r;
    c->n = sys->nm;
    c->nz = sys->n - sys->nm;
    c->N = 2 * c->n + c->nz;
    for (size_t j = 0; j < model->n_link; j++)
        c->m += model->link[j].b == WC_GROUND;
    c->mb = c->m + 1;
    c->E = c->N + 3 * c->mb; /* second-order hold */
    c->input_of = wc_calloc_n(model->n_link_all + 1, 1, sizeof *c->input_of);
    c->track_link = wc_calloc_n(c->m + 1, 1, sizeof *c->track_link);
    c->load = wc_calloc_n(2 * model->n_link + 2, 1, sizeof *c->load);
    c->off = wc_calloc_n(model->n_link_all + 1, 1, 1);
    c->f0 = wc_calloc_n(c->n, 1, sizeof *c->f0);
    c->Ea = gsl_matrix_calloc(c->E, c->E);
    c->z = wc_calloc_n(c->E, c->N + 1, sizeof *c->z);
    c->tT = c->z ? c->z + c->E : NULL;
    c->eT = gsl_matrix_alloc(c->E, c->E);
    if (!c->input_of || !c->track_link || !c->load || !c->off || !c->f0 || !c->Ea || !c->eT ||
        !c->z)
        return wc_error(WC_EFAIL, "out of memory");
    c->sigma = c->load + model->n_link + 1;
    int status = wci_tr_sys_alloc(c->n, c->nz, c->m, &c->ts);
    if (status)
        return status;
    for (size_t j = 0, tr = 0; j < model->n_link; j++)
        if (model->link[j].b == WC_GROUND) {
            c->input_of[j] = tr;
            c->track_link[tr++] = j;
        }
    for (size_t j = model->n_link; j < model->n_link_all; j++) /* a branch's: its parent's */
        c->input_of[j] = c->input_of[model->link[j].parent];
    wci_tr_cfg_t full = {c->m, c->input_of, NULL, 0, NULL, NULL};
    if ((status = wci_tr_static_loads(model, sys, &full, &c->ts, r->gravity, c->load, c->sigma)))
        return status;
    /* the elements; the largest stiffness over mass bounds the frequencies */
    double wmax2 = 0;
    for (size_t i = 0; i < c->n; i++) {
        double ksum = 0;
        for (size_t j = 0; j < model->n_link_all; j++) {
            const wc_link_t *l = &model->link[j];
            if (l->a == i || l->b == i)
                ksum += l->k + (j < model->n_link ? l->stop_k : 0);
        }
        wmax2 = fmax(wmax2, 2 * ksum / gsl_matrix_get(sys->M, i, i));
    }
    for (size_t j = 0; j < model->n_link; j++) {
        const wc_link_t *l = &model->link[j];
        for (int stop = 0; stop < 2; stop++) {
            if (stop ? !(l->stop_k > 0) : !l->unilateral)
                continue;
            if (c->ne == WCI_MAX_ELEMS)
                return wc_error(WC_EINPUT, "more than %d unilateral links and stops",
                                WCI_MAX_ELEMS);
            if (!(c->load[j] > 1e-9 * r->gravity * gsl_matrix_get(sys->M, l->a, l->a)))
                return wc_error(WC_EINPUT, "link '%s' carries no load under gravity: a %s "
                                "must be pressed by the weight above it", l->name,
                                stop ? "stop" : "unilateral contact");
            elem_t *x = &c->el[c->ne++];
            x->link = j;
            x->a = l->a;
            x->b = l->b;
            x->input = l->b == WC_GROUND ? c->input_of[j] : 0;
            x->k = stop ? l->stop_k : l->k;
            x->c = stop ? l->stop_c : l->c;
            x->sigma = c->sigma[j];
            x->off = stop ? -l->stop_k * l->stop_gap : c->load[j];
            x->stop = stop;
        }
    }
    /* steps: the coarse one an 8th of the shortest period at most (a contact
       lasts half a period or more: four steps); the
       fine one WCI_WHEEL_TRAVEL of travel, or a half-sine's 400th */
    double hc = r->dt, tp = 2 * M_PI / sqrt(wmax2 > 0 ? wmax2 : 1);
    size_t nsub = (size_t) ceil(r->dt / fmin(hc, tp / 8) - 1e-9);
    c->hc = r->dt / (double) (nsub ? nsub : 1);
    double hf = c->hc;
    if (r->surface)
        hf = WCI_WHEEL_TRAVEL / r->speed;
    else if (r->input->kind == WC_INPUT_HALFSINE)
        hf = r->input->duration / 400;
    size_t rf = (size_t) ceil(c->hc / hf - 1e-9);
    c->hf = c->hc / (double) (rf ? rf : 1);
    double steps = r->duration / c->hf;
    if (steps > (double) MAX_STEPS)
        return wc_error(WC_EINPUT, "%.3g internal steps of %g s: too many (limit %lu); a "
                        "shorter duration or a longer time step", steps, c->hf, MAX_STEPS);
    return WC_OK;
}

/* Each model link's compressive force (see wc_contact_sample_t). */
static void link_forces(const ctx_t *c, uint64_t mask, const double *s, const double *vel,
                        const double *u, const double *v, double *force)
{
    const wc_model_t *model = c->model;
    size_t n = c->n;
    for (size_t j = 0, t = 0; j < model->n_link; j++) {
        const wc_link_t *l = &model->link[j];
        double yb = l->b == WC_GROUND ? u[c->input_of[j]] : s[l->b];
        double vb = l->b == WC_GROUND ? v[c->input_of[j]] : vel[l->b];
        double d = s[l->a] - yb, dd = vel[l->a] - vb;
        double f = c->load[j] + c->sigma[j] * (-l->k * d - l->c * dd);
        if (l->branch != WC_NONE)
            f += c->sigma[j] * -model->link[l->branch].k * (d - s[2 * n + t++]);
        force[j] = f;
    }
    for (size_t e = 0; e < c->ne; e++) {
        const elem_t *x = &c->el[e];
        double G, F;
        elem_forces(c, e, s, vel, u, v, &G, &F);
        if (!x->stop && !wci_is_on(mask, e))
            force[x->link] = 0;
        else if (x->stop && wci_is_on(mask, e))
            force[x->link] += F;
    }
}

/* The outputs at t in state st, handed to sample. */
static int emit_sample(const ctx_t *c, const state_t *st, size_t k, double t, const double *s,
                       const double *u, const double *v, double *buf,
                       wc_contact_sample_fn sample, void *ctx)
{
    size_t n = c->n, N = c->N;
    double *vel = buf, *acc = buf + n, *force = buf + 2 * n;
    velocities(c, st, s, u, vel);
    for (size_t i = 0; i < n; i++) {
        const double *ra = gsl_matrix_const_ptr(st->A, n + i, 0);
        const double *rb = gsl_matrix_const_ptr(st->B, n + i, 0);
        double a = 0;
        for (size_t j = 0; j < N; j++)
            a += ra[j] * s[j];
        for (size_t tr = 0; tr < c->mb; tr++)
            a += rb[tr] * u[tr];
        for (size_t tr = 0; tr < c->m; tr++)
            a += st->Minv_cg[tr * n + i] * v[tr];
        acc[i] = a;
    }
    link_forces(c, st->mask, s, vel, u, v, force);
    wc_contact_sample_t smp = {k, t, s, vel, acc, force};
    return sample ? sample(ctx, &smp) : WC_OK;
}

/* Locates element e's change inside a step of tau from s (inputs u,
 * slopes v) in state st, whose end s1 has it: the first time theta with
 * the function on the far side, to ROOT_TOL, into *theta and the state
 * there into out.  The root of the cubic through the function's values
 * and rates at the ends is a first guess, a Newton step on the exact
 * response at it a second; the Illinois method on the exact response
 * finishes what those leave. */
static int locate(ctx_t *c, const state_t *st, size_t e, const double *s, const double *s1,
                  const hold_t *in, double tau, double *ut, double *vt,
                  double *sm, double *out, double *theta)
{
    int on = wci_is_on(st->mask, e), side_lo = 0, status;
    double lo = 0, hi = tau, d0, d1, dm;
    double flo = switching_d(c, st, e, s, in->u, in->v, in->w, &d0);
    wci_hold_at(c, in, tau, ut, vt);
    double fhi = switching_d(c, st, e, s1, ut, vt, in->w, &d1);
    memcpy(out, s1, c->N * sizeof *out);
    if ((flo > 0) != on) { /* already at its start (an input's jump) */
        memcpy(out, s, c->N * sizeof *out);
        *theta = 0;
        return WC_OK;
    }
    /* the cubic Hermite through (0, flo, d0) and (tau, fhi, d1): its sign
       change, by bisection */
    double a = 0, b = 1, pa = flo;
    for (int it = 0; it < 60; it++) {
        double x = (a + b) / 2, h00 = (1 + 2 * x) * (1 - x) * (1 - x), h10 = x * (1 - x) * (1 - x);
        double h01 = x * x * (3 - 2 * x), h11 = x * x * (x - 1);
        double p = h00 * flo + h10 * tau * d0 + h01 * fhi + h11 * tau * d1;
        if ((p > 0) == (pa > 0))
            a = x, pa = p;
        else
            b = x;
    }
    /* then Newton from it, then a point just past the root it gives (so
       that the bracket closes), then the Illinois method */
    double next = tau * (a + b) / 2;
    for (int it = 0; it < 200 && hi - lo > ROOT_TOL; it++) {
        double th = it < 3 ? next : (lo * fhi - hi * flo) / (fhi - flo);
        /* keep the secant off the ends: bisect when it crawls */
        if (!(th > lo && th < hi) || (it >= 3 && it % 8 == 7))
            th = (lo + hi) / 2;
        if ((status = state_at(c, st, s, in, th, sm)))
            return status;
        wci_hold_at(c, in, th, ut, vt);
        double f = switching_d(c, st, e, sm, ut, vt, in->w, &dm);
        int near = (f > 0) == on; /* still on this side */
        if (it == 0)
            next = dm != 0 ? th - f / dm : (lo + hi) / 2;
        else if (it == 1)
            next = th + (near ? 1 : -1) * ROOT_TOL / 4;
        if (near) {
            lo = th;
            flo = f;
            if (side_lo == 1)
                fhi /= 2;
            side_lo = 1;
        } else {
            hi = th;
            fhi = f;
            memcpy(out, sm, c->N * sizeof *out);
            if (side_lo == -1)
                flo /= 2;
            side_lo = -1;
        }
    }
    *theta = hi;
    return WC_OK;
}

/* Into contact state mask at t: s keeps y and r, its q is made from the
 * velocities vel for inputs u; each element that changed is reported. */
static int switch_state(ctx_t *c, state_t **st, uint64_t mask, double *s, const double *vel,
                        const double *u, double t, double *just, unsigned long *nev,
                        wc_contact_event_fn event, void *ctx)
{
    uint64_t flip = (*st)->mask ^ mask;
    int status = get_state(c, mask, st);
    if (status)
        return status;
    size_t n = c->n;
    for (size_t i = 0; i < n; i++) {
        double q = vel[i];
        for (size_t tr = 0; tr < c->m; tr++)
            q -= (*st)->Minv_cg[tr * n + i] * u[tr];
        s[n + i] = q;
    }
    for (size_t e = 0; e < c->ne; e++) {
        if (!((flip >> e) & 1u))
            continue;
        just[e] = t;
        if (++*nev > MAX_EVENTS)
            return wc_error(WC_EFAIL, "more than %lu contact changes by t = %g s: the "
                            "contact chatters (a stiffer damper or a longer time step)",
                            MAX_EVENTS, t);
        const elem_t *x = &c->el[e];
        int on = wci_is_on(mask, e);
        wc_contact_event_t ev = {t, x->link,
                                 x->stop ? (on ? WC_STOP_CLOSE : WC_STOP_OPEN)
                                         : (on ? WC_CONTACT_TOUCH : WC_CONTACT_LIFT)};
        if (event && (status = event(ctx, &ev)))
            return status;
    }
    return WC_OK;
}

int wc_transient_contact(const wc_model_t *model, const wc_system_t *sys,
                         const wc_contact_run_t *run, wc_contact_sample_fn sample,
                         wc_contact_event_fn event, void *ctx)
{
    int status = check_run(model, sys, run);
    if (status)
        return status;
    ctx_t c;
    double *buf = NULL;
    if ((status = ctx_init(&c, model, sys, run)))
        goto cleanup;
    size_t N = c.N, n = c.n, mb = c.mb, nt = wc_transient_points(run->duration, run->dt);
    /* s, s1, sr, sl, sm; u, v, w, ut, vt, ulast; vel; out (vel, acc, force); just */
    size_t nbuf = 5 * N + 6 * mb + n + 3 * n + model->n_link + c.ne + 4;
    buf = wc_calloc_n(nbuf, 1, sizeof *buf);
    if (!buf) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    double *s = buf, *s1 = s + N, *sr = s1 + N, *sl = sr + N, *sm = sl + N;
    double *u = sm + N, *v = u + mb, *w = v + mb, *ut = w + mb, *vt = ut + mb;
    double *ulast = vt + mb, *vel = ulast + mb, *out = vel + n, *just = out + 3 * n + model->n_link;
    hold_t in = {u, v, w};
    uint64_t mask = 0;
    for (size_t e = 0; e < c.ne; e++)
        if (!c.el[e].stop)
            mask |= (uint64_t) 1 << e;
    state_t *st;
    if ((status = get_state(&c, mask, &st)))
        goto cleanup;
    if (run->surface || run->input->kind == WC_INPUT_FILE) {
        wci_inputs(&c, 0, c.hf, &in);
        wci_tr_cfg_t cfg = {c.m, c.input_of, NULL, 0, NULL, NULL};
        gsl_vector_view sv = gsl_vector_view_array(s, N);
        if ((status = wci_tr_build(model, sys, &cfg, &c.ts)) ||
            (status = wci_tr_settle(model, &cfg, &c.ts, u, &sv.vector)))
            goto cleanup;
    }
    for (size_t e = 0; e < c.ne; e++)
        just[e] = -1;
    /* the inputs just before t = 0: a settled start's, or rest */
    if (run->surface || run->input->kind == WC_INPUT_FILE)
        memcpy(ulast, u, mb * sizeof *ulast);
    ulast[c.m] = 1;
    double t = 0, tol = 1e-9 * c.hf;
    size_t k = 0;
    unsigned long nev = 0;
    for (;;) {
        double tout = (double) k * run->dt;
        int at_out = t >= tout - tol;
        if (at_out)
            t = tout;
        int fine = 0;
        for (size_t tr = 0; tr < c.m && !fine; tr++)
            fine = wci_track_fine(&c, tr, t);
        double h = fine ? c.hf : c.hc;
        double t1 = (floor(t / h + 1e-6) + 1) * h;
        double tnext = (double) (k + (at_out ? 1 : 0)) * run->dt;
        if (t1 > tnext)
            t1 = tnext;
        for (size_t tr = 0; tr < c.m; tr++) {
            double tc = wci_track_corner(&c, tr, t, tol);
            if (tc < t1)
                t1 = tc;
        }
        if (t1 - t < tol) /* a corner within rounding of the grid */
            t1 = t + h;
        wci_inputs(&c, t, t1, &in);
        /* a change at the step's start (an input's jump, a start out of
           contact): the velocities of the inputs just before it */
        uint64_t now = 0;
        for (size_t e = 0; e < c.ne; e++)
            if ((switching(&c, st, e, s, u, v) > 0) != wci_is_on(st->mask, e) && just[e] != t)
                now |= (uint64_t) 1 << e;
        if (now) {
            velocities(&c, st, s, ulast, vel);
            if ((status = switch_state(&c, &st, st->mask ^ now, s, vel, u, t, just, &nev,
                                       event, ctx)))
                goto cleanup;
        }
        if (at_out) {
            if ((status = emit_sample(&c, st, k, t, s, u, v, out, sample, ctx)))
                goto cleanup;
            if (++k == nt)
                break;
        }
        /* a step between grid points is the step (its difference of two
           multiples of h is h to the rounding of t) */
        double tau = t1 - t;
        if (fabs(tau - c.hc) < 1e-9 * c.hc) {
            step_with(&c, st->tc, s, &in, tau = c.hc, s1);
        } else if (fabs(tau - c.hf) < 1e-9 * c.hf) {
            if (!st->have_fine) { /* made when first needed */
                if ((status = wci_tr_discretise(st->A, st->B, c.hf, c.Ea, st->ef)))
                    goto cleanup;
                transpose(&c, st->ef, st->tf);
                st->have_fine = 1;
            }
            step_with(&c, st->tf, s, &in, tau = c.hf, s1);
        } else if ((status = state_at(&c, st, s, &in, tau, s1))) {
            goto cleanup;
        }
        wci_hold_at(&c, &in, tau, ut, vt);
        /* the earliest change of contact in the step */
        double first = INFINITY;
        uint64_t flip = 0;
        for (size_t e = 0; e < c.ne; e++) {
            int on = wci_is_on(st->mask, e);
            if ((switching(&c, st, e, s1, ut, vt) > 0) == on)
                continue;
            double th;
            if ((status = locate(&c, st, e, s, s1, &in, tau, ut, vt, sm, sl, &th)))
                goto cleanup;
            if (th == 0 && just[e] == t)
                continue; /* grazing: it stays as it was just put */
            if (th < first - ROOT_TOL) {
                first = th;
                flip = (uint64_t) 1 << e;
                memcpy(sr, sl, N * sizeof *sr);
            } else if (th <= first + ROOT_TOL) {
                flip |= (uint64_t) 1 << e;
            }
            wci_hold_at(&c, &in, tau, ut, vt); /* locate used them */
        }
        if (!flip) {
            memcpy(s, s1, N * sizeof *s);
            memcpy(ulast, ut, mb * sizeof *ulast);
            t = t1;
            continue;
        }
        /* into the new state at t + first: y, y' and r carry over */
        wci_hold_at(&c, &in, first, ut, vt);
        velocities(&c, st, sr, ut, vel);
        memcpy(s, sr, N * sizeof *s);
        memcpy(ulast, ut, mb * sizeof *ulast);
        t += first;
        if ((status = switch_state(&c, &st, st->mask ^ flip, s, vel, ut, t, just, &nev, event,
                                   ctx)))
            goto cleanup;
    }
cleanup:
    free(buf);
    ctx_free(&c);
    return status;
}

int wc_transient_static_loads(const wc_model_t *model, const wc_system_t *sys,
                              double gravity, double *force, double *sigma)
{
    wc_input_t in;
    wc_input_step(0, &in);
    wc_contact_run_t r = {&in, 0, NULL, 0, 0, 0, 1, 1, gravity};
    int status = check_run(model, sys, &r);
    if (status)
        return status;
    ctx_t c;
    if (!(status = ctx_init(&c, model, sys, &r))) {
        memcpy(force, c.load, model->n_link * sizeof *force);
        if (sigma)
            memcpy(sigma, c.sigma, model->n_link * sizeof *sigma);
    }
    ctx_free(&c);
    return status;
}

void wc_contact_span(const wc_model_t *model, const wc_surface_t *s, double speed,
                     double wheelbase, double *start, double *duration)
{
    double x0, x1, rmax = 0;
    wc_surface_extent(s, &x0, &x1);
    for (size_t j = 0; j < model->n_link; j++)
        rmax = fmax(rmax, model->link[j].radius);
    if (!isfinite(*start))
        *start = x0 - rmax - 0.1;
    if (!(*duration > 0))
        *duration = fmax((x1 + rmax + wheelbase - *start) / speed, 0) + 2;
}

int wc_model_has_contact(const wc_model_t *model)
{
    for (size_t j = 0; j < model->n_link; j++)
        if (model->link[j].unilateral || model->link[j].stop_k > 0)
            return 1;
    return 0;
}
