/* check_contact.c: contact that can be lost and wheels over surfaces
 * (contact.c, surface.c) against closed forms: a mass dropped onto a
 * unilateral kelvin link (fall, impact, contact, rebound), the flight
 * after a kerb descent, a wheel's envelope over a gap and a step, energy
 * kept in an undamped run with contacts and a stop, and the linear
 * response recovered when contact is never lost. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "suites.h"
#include "surface.h"
#include "testutil.h"
#include "transient.h"

#define G WC_GRAVITY

typedef struct {
    size_t n, nl, cap, nev;
    double *t, *y, *v, *a, *f; /* per sample: n each (f: nl) */
    wc_contact_event_t ev[64];
} rec_t;

static int rec_sample(void *vctx, const wc_contact_sample_t *s)
{
    rec_t *r = vctx;
    ck_assert_uint_lt(s->k, r->cap);
    r->t[s->k] = s->t;
    memcpy(r->y + s->k * r->n, s->disp, r->n * sizeof *s->disp);
    memcpy(r->v + s->k * r->n, s->vel, r->n * sizeof *s->vel);
    memcpy(r->a + s->k * r->n, s->acc, r->n * sizeof *s->acc);
    memcpy(r->f + s->k * r->nl, s->force, r->nl * sizeof *s->force);
    return WC_OK;
}

static int rec_event(void *vctx, const wc_contact_event_t *e)
{
    rec_t *r = vctx;
    if (r->nev < 64)
        r->ev[r->nev] = *e;
    r->nev++;
    return WC_OK;
}

static void rec_init(rec_t *r, size_t n, size_t nl, size_t cap)
{
    memset(r, 0, sizeof *r);
    r->n = n;
    r->nl = nl;
    r->cap = cap;
    r->t = calloc(cap, sizeof *r->t);
    r->y = calloc(cap * n, sizeof *r->y);
    r->v = calloc(cap * n, sizeof *r->v);
    r->a = calloc(cap * n, sizeof *r->a);
    r->f = calloc(cap * nl, sizeof *r->f);
}

static void rec_free(rec_t *r)
{
    free(r->t);
    free(r->y);
    free(r->v);
    free(r->a);
    free(r->f);
}

static int run_input(const wc_model_t *md, const wc_input_t *in, double T, double dt,
                     rec_t *r)
{
    wc_system_t *sys = tu_system(md);
    wc_contact_run_t run = {in, 0, NULL, 0, 0, 0, T, dt, G};
    rec_init(r, wc_model_n_masses(md), wc_model_n_links(md), wc_transient_points(T, dt));
    int status = wc_transient_contact(md, sys, &run, rec_sample, rec_event, r);
    wc_system_free(sys);
    return status;
}

/* The ground drops H under a mass m resting on k, c: it falls freely
 * (y = -g t^2 / 2) until its spring's end meets the ground at y = -H +
 * m g / k, is in contact as an oscillator about -H while its force
 * m g - k z - c z' (z = y + H) is > 0, then flies up again. */
START_TEST(test_drop)
{
    const double m = 10, k = 1e5, c = 100, H = 0.05;
    wc_model_t *md = tu_model("masses: [{name: a, m: 10}]\n"
                              "links: [{name: s, between: [a, ground], k: 1e5, c: 100,"
                              " contact: unilateral}]\n");
    wc_input_t in;
    ck_assert_int_eq(wc_input_step(-H, &in), WC_OK);
    rec_t r;
    double T = 0.5, dt = 1e-3;
    ck_assert_int_eq(run_input(md, &in, T, dt, &r), WC_OK);
    /* closed form */
    double d = H - m * G / k, ti = sqrt(2 * d / G), vi = -G * ti;
    double w = sqrt(k / m), zeta = c / (2 * sqrt(k * m)), wd = w * sqrt(1 - zeta * zeta);
    double z0 = m * G / k, A = z0, B = (vi + zeta * w * z0) / wd;
#define ZC(tt) (exp(-zeta * w * (tt)) * (A * cos(wd * (tt)) + B * sin(wd * (tt))))
#define VC(tt) (exp(-zeta * w * (tt)) * ((B * wd - zeta * w * A) * cos(wd * (tt)) - \
                                         (A * wd + zeta * w * B) * sin(wd * (tt))))
    /* the lift-off: the force's first zero after it rises (bisection) */
    double lo = 1e-4, hi = M_PI / wd * 1.5;
    for (int it = 0; it < 200; it++) {
        double mid = (lo + hi) / 2;
        double F = m * G - k * ZC(mid) - c * VC(mid);
        if (F > 0)
            lo = mid;
        else
            hi = mid;
    }
    double tl = lo, zl = ZC(tl), vl = VC(tl), yl = zl - H;
    ck_assert_uint_ge(r.nev, 3);
    ck_assert_int_eq(r.ev[0].kind, WC_CONTACT_LIFT);
    ck_assert_double_eq(r.ev[0].t, 0);
    ck_assert_int_eq(r.ev[1].kind, WC_CONTACT_TOUCH);
    ck_assert_msg(fabs(r.ev[1].t - ti) < 1e-9, "impact at %.15g s, closed form %.15g s",
                  r.ev[1].t, ti);
    ck_assert_int_eq(r.ev[2].kind, WC_CONTACT_LIFT);
    ck_assert_msg(fabs(r.ev[2].t - (ti + tl)) < 1e-9, "lift-off at %.15g s, closed form %.15g",
                  r.ev[2].t, ti + tl);
    double tnext = r.nev > 3 ? r.ev[3].t : T, worst = 0;
    for (size_t i = 0; i < r.cap; i++) {
        double t = r.t[i], y, v, f;
        if (t < ti) {
            y = -G * t * t / 2, v = -G * t, f = 0;
        } else if (t < ti + tl) {
            y = ZC(t - ti) - H, v = VC(t - ti);
            f = m * G - k * ZC(t - ti) - c * VC(t - ti);
        } else if (t < tnext) { /* the rebound's flight */
            double s = t - ti - tl;
            y = yl + vl * s - G * s * s / 2, v = vl - G * s, f = 0;
        } else {
            break;
        }
        worst = fmax(worst, fabs(r.y[i] - y));
        ck_assert_msg(fabs(r.y[i] - y) < 1e-10, "y at %g s: %.12g, closed form %.12g", t,
                      r.y[i], y);
        ck_assert_msg(fabs(r.v[i] - v) < 1e-8, "v at %g s: %.12g, closed form %.12g", t,
                      r.v[i], v);
        ck_assert_msg(fabs(r.f[i] - f) < 1e-5 * m * G, "force at %g s: %.12g, closed form %.12g",
                      t, r.f[i], f);
    }
    fprintf(stderr, "contact: drop: impact %.6f s at %.4f m/s, contact %.6f s, rebound "
            "%.4f m/s; worst |y| error %.2g m\n", ti, vi, tl, vl, worst);
#undef ZC
#undef VC
    rec_free(&r);
    wc_input_clear(&in);
    wc_model_free(md);
}
END_TEST

/* A stiff tyre off a kerb of h: the flight from the edge (lift-off at once
 * for a point follower) lasts sqrt(2 (h - m g / k) / g), -> sqrt(2 h / g). */
START_TEST(test_kerb_flight)
{
    const double h = 0.05, m = 20, k = 1e8;
    wc_model_t *md = tu_model("masses: [{name: a, m: 20}]\n"
                              "links: [{name: tyre, between: [a, ground], k: 1e8, c: 2000,"
                              " contact: unilateral}]\n");
    wc_system_t *sys = tu_system(md);
    wc_surface_t *kerb;
    ck_assert_int_eq(wc_surface_parse("kerb:-0.05", &kerb), WC_OK);
    wc_contact_run_t run = {NULL, 0, kerb, 1.0, 0, -0.2, 0.5, 1e-3, G};
    rec_t r;
    rec_init(&r, 1, 1, wc_transient_points(0.5, 1e-3));
    ck_assert_int_eq(wc_transient_contact(md, sys, &run, rec_sample, rec_event, &r), WC_OK);
    ck_assert_uint_ge(r.nev, 2);
    ck_assert_int_eq(r.ev[0].kind, WC_CONTACT_LIFT);
    ck_assert_msg(fabs(r.ev[0].t - 0.2) < 1e-12, "off the edge at %.15g s", r.ev[0].t);
    ck_assert_int_eq(r.ev[1].kind, WC_CONTACT_TOUCH);
    double flight = r.ev[1].t - r.ev[0].t, exact = sqrt(2 * (h - m * G / k) / G);
    ck_assert_msg(fabs(flight - exact) < 1e-9, "flight %.15g s, closed form %.15g s", flight,
                  exact);
    ck_assert_msg(fabs(flight - sqrt(2 * h / G)) < 1e-4 * flight, "flight %.9g s vs "
                  "sqrt(2h/g) %.9g s", flight, sqrt(2 * h / G));
    fprintf(stderr, "contact: kerb %.0f mm: flight %.9f s (sqrt(2h/g) %.9f s)\n", h * 1e3,
            flight, sqrt(2 * h / G));
    rec_free(&r);
    wc_surface_free(kerb);
    wc_system_free(sys);
    wc_model_free(md);
}
END_TEST

/* The envelope of a wheel of radius R: over a gap of w < 2R (deep enough)
 * it dips R - sqrt(R^2 - w^2 / 4) at the middle; before a step up of H < R
 * its centre is at max(R, H + sqrt(R^2 - x^2)); after a step down of H, at
 * max(sqrt(R^2 - x^2), R - H). */
START_TEST(test_envelope)
{
    const double R = 0.03175, w = 0.0508; /* a 2.5 in caster, a 2 in gap */
    wc_surface_t *s;
    ck_assert_int_eq(wc_surface_parse("slats:0.0508:0.2032:1:0.05", &s), WC_OK);
    double mid = 0.2032 - w / 2;
    ck_assert_msg(fabs(wc_surface_wheel(s, R, mid) + 0.0127) < 1e-15,
                  "dip %.17g, expected -0.0127", wc_surface_wheel(s, R, mid));
    for (double dx = -0.05; dx <= 0.05; dx += 0.001) {
        double x = mid + dx, a = fabs(dx);
        /* over a slat: on its level top; over the gap: on the nearer edge */
        double e = a >= w / 2 ? 0 : sqrt(R * R - (w / 2 - a) * (w / 2 - a)) - R;
        ck_assert_msg(fabs(wc_surface_wheel(s, R, x) - e) < 1e-15, "gap at %g: %.17g vs %.17g",
                      dx, wc_surface_wheel(s, R, x), e);
    }
    wc_surface_free(s);
    const double H = 0.02;
    ck_assert_int_eq(wc_surface_parse("kerb:0.02", &s), WC_OK);
    for (double x = -0.05; x <= 0.05; x += 0.00125) {
        double e = x >= 0 ? H : x > -R ? fmax(R, H + sqrt(R * R - x * x)) - R : 0;
        ck_assert_msg(fabs(wc_surface_wheel(s, R, x) - e) < 1e-15, "step up at %g: %.17g vs "
                      "%.17g", x, wc_surface_wheel(s, R, x), e);
    }
    wc_surface_free(s);
    ck_assert_int_eq(wc_surface_parse("kerb:-0.02", &s), WC_OK);
    for (double x = -0.05; x <= 0.05; x += 0.00125) {
        double e = x <= 0 ? 0 : x < R ? fmax(sqrt(R * R - x * x), R - H) - R : -H;
        ck_assert_msg(fabs(wc_surface_wheel(s, R, x) - e) < 1e-15, "step down at %g: %.17g vs "
                      "%.17g", x, wc_surface_wheel(s, R, x), e);
    }
    /* a point follower sees the step itself */
    ck_assert_double_eq(wc_surface_wheel(s, 0, -1e-12), 0);
    ck_assert_double_eq(wc_surface_wheel(s, 0, 0), -0.02);
    wc_surface_free(s);
    /* a slope: the circle touches the line at a distance R / sqrt(1 + s^2) */
    double x[] = {0, 1}, hh[] = {0, 0.1};
    ck_assert_int_eq(wc_surface_alloc(x, hh, 2, &s), WC_OK);
    ck_assert_msg(fabs(wc_surface_wheel(s, R, 0.5) - (0.05 + R * sqrt(1 + 0.01) - R)) < 1e-15,
                  "slope: %.17g", wc_surface_wheel(s, R, 0.5));
    wc_surface_free(s);
}
END_TEST

/* Energy of an undamped chair-like pair (body on a seat spring with a
 * stop, wheel on a unilateral tyre) dropped 3 cm: kinetic + gravity +
 * elastic (F^2 / 2k per spring in action, the stop's k (delta - gap)^2 /
 * 2) stays as it was just after the drop. */
START_TEST(test_energy)
{
    const double m1 = 60, m2 = 5, k1 = 3e4, k2 = 2e5, ks = 5e5, gap = 0.01;
    wc_model_t *md = tu_model("masses: [{name: body, m: 60}, {name: wheel, m: 5}]\n"
                              "links:\n"
                              "  - {name: seat, between: [body, wheel], k: 3e4,"
                              " stop: {gap: 0.01, k: 5e5}}\n"
                              "  - {name: tyre, between: [wheel, ground], k: 2e5,"
                              " contact: unilateral}\n");
    wc_input_t in;
    ck_assert_int_eq(wc_input_step(-0.03, &in), WC_OK);
    rec_t r;
    ck_assert_int_eq(run_input(md, &in, 2.0, 1e-3, &r), WC_OK);
    double P1 = m1 * G, e0 = 0, worst = 0;
    size_t closes = 0, lifts = 0;
    for (size_t i = 0; i < r.nev && i < 64; i++) {
        closes += r.ev[i].kind == WC_STOP_CLOSE;
        lifts += r.ev[i].kind == WC_CONTACT_LIFT;
    }
    ck_assert_uint_ge(closes, 1);
    ck_assert_uint_ge(lifts, 2);
    for (size_t i = 0; i < r.cap; i++) {
        const double *y = r.y + 2 * i, *v = r.v + 2 * i;
        double delta = y[1] - y[0]; /* the seat's compression beyond static */
        double fs = P1 + k1 * delta, ft = r.f[2 * i + 1];
        double stop = delta > gap ? ks * (delta - gap) * (delta - gap) / 2 : 0;
        double E = 0.5 * (m1 * v[0] * v[0] + m2 * v[1] * v[1]) + G * (m1 * y[0] + m2 * y[1]) +
                   fs * fs / (2 * k1) + stop + ft * ft / (2 * k2);
        if (i == 0)
            e0 = E;
        worst = fmax(worst, fabs(E - e0));
        ck_assert_msg(fabs(E - e0) < 1e-9 * (m1 + m2) * G * 0.03, "energy at %g s: %.15g, "
                      "at 0: %.15g", r.t[i], E, e0);
    }
    fprintf(stderr, "contact: undamped drop, %zu changes: energy kept to %.2g J\n", r.nev,
            worst);
    rec_free(&r);
    wc_input_clear(&in);
    wc_model_free(md);
}
END_TEST

/* Contact never lost: the linear response (wc_transient_stream) of the
 * same model, for a bump in time and for a point follower over a kerb
 * up (the step, delayed to the kerb and, at the rear, a wheelbase on). */
typedef struct {
    size_t n;
    double *y, *a;
} lin_t;

static int lin_keep(void *vctx, size_t k, const double *disp, const double *acc)
{
    lin_t *l = vctx;
    memcpy(l->y + k * l->n, disp, l->n * sizeof *disp);
    memcpy(l->a + k * l->n, acc, l->n * sizeof *acc);
    return WC_OK;
}

START_TEST(test_linear_recovered)
{
    static const char *const text =
        "masses: [{name: body, m: 60}, {name: seat, m: 2}, {name: frame, m: 15},\n"
        "         {name: front, m: 1}, {name: rear, m: 1.6}]\n"
        "links:\n"
        "  - {name: cushion, between: [body, seat], k: 4e4, c: 400}\n"
        "  - {name: foam, between: [seat, frame], model: zener, k: 1e5, k1: 5e4, c1: 800,"
        " stop: {gap: 0.05, k: 1e6}}\n"
        "  - {name: ff, between: [frame, front], k: 13400, c: 700}\n"
        "  - {name: fr, between: [frame, rear], k: 74600, c: 700}\n"
        "  - {name: tf, between: [front, ground], k: 6e4, c: 500, contact: unilateral}\n"
        "  - {name: tr, between: [rear, ground], k: 6e4, c: 500, contact: unilateral,"
        " input: rear}\n";
    wc_model_t *md = tu_model(text);
    wc_system_t *sys = tu_system(md);
    size_t n = 5;
    double T = 1.0, dt = 1e-3, V = 1.0, L = 0.4, x0 = -0.1;
    size_t nt = wc_transient_points(T, dt);
    lin_t lin = {n, calloc(nt * n, sizeof(double)), calloc(nt * n, sizeof(double))};
    rec_t r;
    /* a 2 mm bump of 0.1 s sampled at 2 kHz (followed exactly by both:
       linear between samples), the rear 0.4 s later.  On the bump every
       output time is a corner, where the slope (and so the dampers' force)
       jumps and the two may take either side: accelerations are compared
       off it */
    wc_input_t bump;
    double prof[400];
    for (size_t i = 0; i < 400; i++) {
        double t = (double) i / 2000;
        prof[i] = t > 0.05 && t < 0.15 ? 0.002 * sin(M_PI * (t - 0.05) / 0.1) : 0;
    }
    ck_assert_int_eq(wc_input_samples(prof, 400, 2000, &bump), WC_OK);
    ck_assert_int_eq(wc_transient_stream(md, sys, &bump, L / V, T, dt, WC_TRANSIENT_SETTLED,
                                         lin_keep, &lin), WC_OK);
    wc_contact_run_t run = {&bump, L / V, NULL, 0, 0, 0, T, dt, G};
    rec_init(&r, n, wc_model_n_links(md), nt);
    ck_assert_int_eq(wc_transient_contact(md, sys, &run, rec_sample, rec_event, &r), WC_OK);
    ck_assert_uint_eq(r.nev, 0);
    double worst = 0;
    for (size_t i = 0; i < nt * n; i++) {
        worst = fmax(worst, fabs(r.y[i] - lin.y[i]));
        ck_assert_msg(fabs(r.y[i] - lin.y[i]) < 1e-9 * 0.002 /* of the bump */, "bump y[%zu]: %.15g vs linear %.15g", i,
                      r.y[i], lin.y[i]);
        /* y'' = K y / m cancels terms of ~100 m/s^2: 1e-10 of them */
        double t = (double) (i / n) * dt;
        if ((t > 0.049 && t < 0.151) || (t > 0.449 && t < 0.551))
            continue;
        ck_assert_msg(fabs(r.a[i] - lin.a[i]) < 1e-8, "bump a[%zu]: %.15g vs linear %.15g", i,
                      r.a[i], lin.a[i]);
    }
    rec_free(&r);
    /* a 1 mm kerb up (point followers) = a 1 mm step, 0.1 s later (at 1 cm
       the dampers' impulse would throw the wheels off) */
    wc_input_t step;
    ck_assert_int_eq(wc_input_step(0.001, &step), WC_OK);
    ck_assert_int_eq(wc_transient_stream(md, sys, &step, L / V, T, dt, 0, lin_keep, &lin),
                     WC_OK);
    wc_surface_t *kerb;
    ck_assert_int_eq(wc_surface_parse("kerb:0.001", &kerb), WC_OK);
    wc_contact_run_t run2 = {NULL, 0, kerb, V, L, x0, T + 0.1, dt, G};
    size_t nt2 = wc_transient_points(T + 0.1, dt);
    rec_init(&r, n, wc_model_n_links(md), nt2);
    ck_assert_int_eq(wc_transient_contact(md, sys, &run2, rec_sample, rec_event, &r), WC_OK);
    ck_assert_uint_eq(r.nev, 0);
    for (size_t k = 0; k + 100 < nt2 && k < nt; k++)
        for (size_t i = 0; i < n; i++) {
            double a = r.y[(k + 100) * n + i], b = lin.y[k * n + i];
            worst = fmax(worst, fabs(a - b));
            ck_assert_msg(fabs(a - b) < 1e-12, "kerb y at %zu, mass %zu: %.15g vs %.15g", k, i,
                          a, b);
        }
    fprintf(stderr, "contact: contact kept = linear to %.2g m\n", worst);
    /* the static loads: every tyre carries its share of 78.6 kg */
    double load[6];
    ck_assert_int_eq(wc_transient_static_loads(md, sys, G, load, NULL), WC_OK);
    ck_assert_msg(fabs(load[4] + load[5] - 79.6 * G) < 1e-9, "tyres carry %.12g N", load[4] +
                  load[5]);
    ck_assert_msg(fabs(load[0] - 60 * G) < 1e-9 && fabs(load[1] - 62 * G) < 1e-9,
                  "cushion %.12g N, foam %.12g N", load[0], load[1]);
    rec_free(&r);
    wc_surface_free(kerb);
    wc_input_clear(&step);
    wc_input_clear(&bump);
    free(lin.y);
    free(lin.a);
    wc_system_free(sys);
    wc_model_free(md);
}
END_TEST

/* Refusals: a unilateral link carrying no load, a driven model, both
 * inputs, bad surfaces. */
START_TEST(test_refusals)
{
    static const char *const models[][2] = {
        {"links: [{name: t, between: [b, a], c: 5, contact: unilateral}]",
         "needs k > 0"},
        {"links: [{name: t, between: [b, a], k: 5, contact: sometimes}]",
         "unilateral or bilateral"},
        {"links: [{name: t, between: [b, a], model: zener, k: 5, k1: 1, c1: 1,"
         " contact: unilateral}]", "must be a kelvin link"},
        {"links: [{name: t, between: [b, a], k: 5, stop: {gap: 0.01}}]", "needs gap (m) and k"},
        {"links: [{name: t, between: [b, a], k: 5, stop: {gap: -1, k: 1}}]", "gap must be"},
        {"links: [{name: t, between: [b, a], k: 5, stop: {gap: 0, k: 1, d: 2}}]", "d"},
        {"links: [{name: t, between: [b, a], k: 5, radius: 0.1}]", "radius is for a wheel"},
        {"links: [{name: t, between: [b, ground], k: 5, radius: 0}]", "radius must be"},
    };
    for (size_t i = 0; i < sizeof models / sizeof *models; i++) {
        char msg[512];
        char full[600];
        snprintf(full, sizeof full, "masses: [{name: a, m: 1}, {name: b, m: 1}]\n%.*s"
                 "{name: s, between: [a, ground], k: 1e4}, %s\n", 8, models[i][0],
                 models[i][0] + 8);
        ck_assert_int_eq(tu_model_error(full, msg, sizeof msg), WC_EINPUT);
        ck_assert_msg(strstr(msg, models[i][1]) != NULL, "%s: %s", models[i][0], msg);
    }
    wc_surface_t *s = NULL;
    static const char *const bad[] = {"kerb", "kerb:", "kerb:0", "kerb:2", "kerb:x",
                                      "slats:0.1:0.05", "slats:0.01:0.1:1:0:3",
                                      "threshold:0.01", "threshold:0.01:-1", "drum:1",
                                      "drum:1:0.6", "drum:1:0.05:1.5", "moon:1", "file:",
                                      "file:/nonexistent.csv"};
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        ck_assert_msg(wc_surface_parse(bad[i], &s) == WC_EINPUT, "%s accepted", bad[i]);
        ck_assert_ptr_null(s);
    }
    double x[] = {0, 1, 0.5}, h[] = {0, 0, 0};
    ck_assert_int_eq(wc_surface_alloc(x, h, 3, &s), WC_EINPUT);
    double x3[] = {0, 0, 0}, h3[] = {0, 0.01, 0.02};
    ck_assert_int_eq(wc_surface_alloc(x3, h3, 3, &s), WC_EINPUT);
    /* slats: 16 ft, a gap every 8 in */
    ck_assert_int_eq(wc_surface_parse("slats:0.0508:0.2032", &s), WC_OK);
    const double *px, *ph;
    size_t np = wc_surface_points(s, &px, &ph);
    ck_assert_uint_eq(np, 1 + 4 * 24); /* the 24th gap ends the runway */
    ck_assert_double_eq_tol(wc_surface_height(s, 0.2032 - 0.01), -WC_SLATS_DEPTH, 1e-15);
    ck_assert_double_eq(wc_surface_height(s, 0.1), 0);
    wc_surface_free(s);
}
END_TEST

/* A model's contact keys are written with it (the writer makes a sweep's
 * identity and fit --write-model's file): read back, the same run. */
START_TEST(test_written)
{
    wc_model_t *md = tu_model("masses: [{name: body, m: 60}, {name: wheel, m: 5}]\n"
                              "links:\n"
                              "  - {name: seat, between: [body, wheel], k: 3e4, c: 50,"
                              " stop: {gap: 0.01, k: 5e5, c: 20}}\n"
                              "  - {name: tyre, between: [wheel, ground], k: 2e5, c: 100,"
                              " contact: unilateral, radius: 0.05}\n");
    char *text = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&text, &len);
    ck_assert_int_eq(wc_model_write(md, fp, NULL), WC_OK);
    fclose(fp);
    ck_assert_msg(strstr(text, "stop: {gap: 0.01, k: 5e+05, c: 20}") &&
                  strstr(text, "contact: unilateral, radius: 0.05"), "written: %s", text);
    wc_model_t *back = NULL;
    ck_assert_int_eq(wc_model_load_string("written.yaml", text, len, &back), WC_OK);
    wc_input_t in;
    ck_assert_int_eq(wc_input_step(-0.03, &in), WC_OK);
    rec_t a, b;
    ck_assert_int_eq(run_input(md, &in, 0.5, 1e-3, &a), WC_OK);
    ck_assert_int_eq(run_input(back, &in, 0.5, 1e-3, &b), WC_OK);
    ck_assert_uint_gt(a.nev, 2);
    ck_assert_uint_eq(a.nev, b.nev);
    for (size_t i = 0; i < a.cap * a.n; i++)
        ck_assert_double_eq(a.y[i], b.y[i]);
    rec_free(&a);
    rec_free(&b);
    wc_input_clear(&in);
    free(text);
    wc_model_free(back);
    wc_model_free(md);
}
END_TEST

Suite *contact_suite(void)
{
    Suite *s = suite_create("contact");
    TCase *tc = tcase_create("closed forms");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_drop);
    tcase_add_test(tc, test_kerb_flight);
    tcase_add_test(tc, test_envelope);
    tcase_add_test(tc, test_energy);
    tcase_add_test(tc, test_linear_recovered);
    tcase_add_test(tc, test_refusals);
    tcase_add_test(tc, test_written);
    suite_add_tcase(s, tc);
    return s;
}
