/* contact_input.c: what each wheel of a contact run sees (see
 * contact_internal.h): its input in time or its path over the surface,
 * their slopes and corners, and the second-order hold of a step. */
#include <math.h>

#include "contact_internal.h"
#include "model_internal.h"
#include "surface.h"

/* Track tr's input at t (right-continuous) and, slope not NULL, its slope
 * there (its right derivative), of one evaluation of a wheel's path. */
static double track_at(const ctx_t *c, size_t tr, double t, double *slope)
{
    const wc_contact_run_t *r = c->run;
    const wc_link_t *l = &c->model->link[c->track_link[tr]];
    if (r->surface) {
        double x = r->start + r->speed * t - (l->rear ? r->wheelbase : 0), v;
        if (!slope)
            return wc_surface_wheel(r->surface, l->radius, x);
        *slope = r->speed * wc_surface_wheel_slope(r->surface, l->radius, x, &v);
        return v;
    }
    double tt = t - (l->rear ? r->delay : 0);
    if (slope)
        *slope = wc_input_slope(r->input, tt);
    return wc_input_value(r->input, tt);
}

/* 1 if track tr's input is piecewise linear between its corners (the
 * left limit at a step's end then follows from the middle). */
static int track_linear(const ctx_t *c, size_t tr)
{
    const wc_contact_run_t *r = c->run;
    if (r->surface)
        return !(c->model->link[c->track_link[tr]].radius > 0);
    return r->input->kind != WC_INPUT_HALFSINE;
}

/* The first i with x[i] + shift > v (or_equal: >= v) of ascending x[n],
 * or n: by bisection. */
static size_t first_above(const double *x, size_t n, double shift, double v, int or_equal)
{
    size_t lo = 0, hi = n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        double xm = x[mid] + shift;
        if (or_equal ? xm < v : xm <= v)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

double wci_track_corner(const ctx_t *c, size_t tr, double t, double tol)
{
    const wc_contact_run_t *r = c->run;
    const wc_link_t *l = &c->model->link[c->track_link[tr]];
    if (r->surface) {
        if (l->radius > 0)
            return INFINITY;
        const double *x, *h;
        size_t n = wc_surface_points(r->surface, &x, &h);
        double shift = r->start - (l->rear ? r->wheelbase : 0);
        size_t i = first_above(x, n, 0, shift + r->speed * (t + tol), 0);
        return i < n ? (x[i] - shift) / r->speed : INFINITY;
    }
    const wc_input_t *in = r->input;
    double d = l->rear ? r->delay : 0;
    if (in->kind == WC_INPUT_STEP)
        return t + tol < d ? d : INFINITY;
    if (in->kind == WC_INPUT_HALFSINE) {
        if (t + tol < d)
            return d;
        return t + tol < d + in->duration ? d + in->duration : INFINITY;
    }
    size_t i = first_above(in->t, in->n, d, t + tol, 0);
    return i < in->n ? in->t[i] + d : INFINITY;
}

int wci_track_fine(const ctx_t *c, size_t tr, double t)
{
    const wc_contact_run_t *r = c->run;
    const wc_link_t *l = &c->model->link[c->track_link[tr]];
    if (r->surface) {
        if (!(l->radius > 0))
            return 0;
        const double *x, *h;
        size_t n = wc_surface_points(r->surface, &x, &h);
        double xa = r->start + r->speed * t - (l->rear ? r->wheelbase : 0) - l->radius;
        double xb = xa + 2 * l->radius + r->speed * c->hc;
        size_t i = first_above(x, n, 0, xa, 1);
        if (!(i < n && x[i] <= xb))
            return 0;
        /* near a feature, but rolling on a line (a level approach, the level
           after): the coarse step follows it exactly.  A feature under a
           rim of radius R is at least sqrt(8 R h) wide for a height h, far
           wider than a step unless h is below a micrometre */
        double da, db, a = track_at(c, tr, t, &da), b = track_at(c, tr, t + c->hc, &db);
        double m = track_at(c, tr, t + c->hc / 2, NULL);
        return !(da == db && fabs(a + da * c->hc - b) <= 1e-15 * (1 + fabs(b)) &&
                 fabs(a + da * c->hc / 2 - m) <= 1e-15 * (1 + fabs(m)));
    }
    if (r->input->kind != WC_INPUT_HALFSINE)
        return 0;
    double d = l->rear ? r->delay : 0;
    return t + c->hc > d && t < d + r->input->duration;
}


/* The hold over [t0, t1]: the value and slope at t0 (right limits), and
 * the curvature that meets the value at t1 (its left limit).  A piecewise-
 * linear track, split at its corners, has none: its line is read in the
 * middle of the step, where no rounding of t0 onto a corner (or a face)
 * can put it on the piece before. */
void wci_inputs(const ctx_t *c, double t0, double t1, const hold_t *in)
{
    double tau = t1 - t0;
    for (size_t tr = 0; tr < c->m; tr++) {
        if (track_linear(c, tr)) {
            double d, mid = track_at(c, tr, t0 + tau / 2, &d);
            in->u[tr] = mid - d * tau / 2;
            in->v[tr] = d;
            in->w[tr] = 0;
            continue;
        }
        double d, a = track_at(c, tr, t0, &d);
        in->u[tr] = a;
        in->v[tr] = d;
        in->w[tr] = 2 * (track_at(c, tr, t1, NULL) - a - d * tau) / (tau * tau);
    }
    in->u[c->m] = 1;
    in->v[c->m] = in->w[c->m] = 0;
}

void wci_hold_at(const ctx_t *c, const hold_t *in, double x, double *ut, double *vt)
{
    for (size_t tr = 0; tr < c->mb; tr++) {
        ut[tr] = in->u[tr] + x * (in->v[tr] + x * in->w[tr] / 2);
        vt[tr] = in->v[tr] + x * in->w[tr];
    }
}
