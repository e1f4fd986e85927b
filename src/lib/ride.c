/* ride.c: ISO 2631-1:1997 Annex A frequency weightings (eqs. A.1-A.5),
 * ISO 8608:1995 road displacement spectra, and the spectral prediction of
 * seat and body vibration: for a stationary input of acceleration PSD G0,
 * a mass responds with G = |Y/y0|^2 G0, its weighted r.m.s. is
 * sqrt(int W^2 G df), SEAT = 100 sqrt(int W^2 G_seat / int W^2 G_frame)
 * (Griffin, Handbook of Human Vibration, 1990, sec. 10.3), and for a
 * Gaussian process E[a^4] = 3 sigma^4, so VDV = (3 sigma^4 T)^1/4. */
#include "ride.h"

#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_fft_halfcomplex.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_math.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "data.h"
#include "csv.h"
#include "error.h"
#include "file.h"
#include "frf.h"
#include "model_internal.h"

/* ISO 2631-1:1997 Table A.2 and, for Wb (ISO 2631-4:2001), ISO 8041:2005
 * Table 3 with its gain K (0: infinite). */
const wc_weighting_t wc_weightings[] = {
    {"Wk", 0.4, 100, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91, 1,
     "z-axis, seat surface (health, comfort, perception)"},
    {"Wd", 0.4, 100, 2.0, 2.0, 0.63, 0, 0, 0, 0, 1,
     "x- and y-axis, seat surface; backrest y, z"},
    {"Wf", 0.08, 0.63, 0, 0.25, 0.86, 0.0625, 0.80, 0.1, 0.80, 1,
     "z-axis, motion sickness"},
    {"Wc", 0.4, 100, 8.0, 8.0, 0.63, 0, 0, 0, 0, 1, "x-axis, backrest"},
    {"We", 0.4, 100, 1.0, 1.0, 0.63, 0, 0, 0, 0, 1, "rotational, seat surface"},
    {"Wj", 0.4, 100, 0, 0, 0, 3.75, 0.91, 5.32, 0.91, 1,
     "x-axis, head (recumbent)"},
    {"Wb", 0.4, 100, 16, 16, 0.55, 2.5, 0.9, 4, 0.95, 1.024,
     "z-axis, rail vehicles (ISO 2631-4); BS 6841 vertical"},
    {NULL, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, NULL},
};

const wc_weighting_t *wc_weighting_lookup(const char *name)
{
    for (size_t i = 0; wc_weightings[i].name; i++)
        if (strcmp(wc_weightings[i].name, name) == 0)
            return &wc_weightings[i];
    return NULL;
}

size_t wc_weighting_sections(const wc_weighting_t *w, wc_wsection_t *s)
{
    size_t n = 0;
    if (!w)
        return 0;
    double w1 = 2 * M_PI * w->f1, w2 = 2 * M_PI * w->f2;
    /* A.1, A.2: band limiting, second-order Butterworth high- and low-pass */
    s[n++] = (wc_wsection_t){{w->gain, 0, 0}, {M_SQRT2 * w1, w1 * w1}, w1}; /* K */
    s[n++] = (wc_wsection_t){{0, 0, w2 * w2}, {M_SQRT2 * w2, w2 * w2}, w2};
    if (w->f4 > 0) { /* A.3: (1 + s/w3) / (1 + s/(w4 q4) + s^2/w4^2), f3 0: no zero */
        double w4 = 2 * M_PI * w->f4, w3 = w->f3 > 0 ? 2 * M_PI * w->f3 : 0;
        s[n++] = (wc_wsection_t){{0, w3 > 0 ? w4 * w4 / w3 : 0, w4 * w4}, {w4 / w->q4, w4 * w4},
                                 w4};
    }
    if (w->f5 > 0) { /* A.4: (s^2 + s w5/q5 + w5^2) / (s^2 + s w6/q6 + w6^2), 1 at high f */
        double w5 = 2 * M_PI * w->f5, w6 = 2 * M_PI * w->f6;
        s[n++] = (wc_wsection_t){{1, w5 / w->q5, w5 * w5}, {w6 / w->q6, w6 * w6}, sqrt(w5 * w6)};
    }
    return n;
}

double wc_weighting_eval(const wc_weighting_t *w, double f)
{
    wc_wsection_t s[WC_WEIGHTING_MAX_SECTIONS];
    size_t n = wc_weighting_sections(w, s);
    double om = 2 * M_PI * f;
    gsl_complex p = gsl_complex_rect(0, om), p2 = gsl_complex_rect(-om * om, 0);
    gsl_complex h = GSL_COMPLEX_ONE;
    for (size_t k = 0; k < n; k++) {
        const wc_wsection_t *q = &s[k];
        gsl_complex num = gsl_complex_add(
            gsl_complex_add(gsl_complex_mul_real(p2, q->b[0]), gsl_complex_mul_real(p, q->b[1])),
            gsl_complex_rect(q->b[2], 0));
        gsl_complex den = gsl_complex_add(gsl_complex_add(p2, gsl_complex_mul_real(p, q->a[0])),
                                          gsl_complex_rect(q->a[1], 0));
        h = gsl_complex_mul(h, gsl_complex_div(num, den));
    }
    return gsl_complex_abs(h);
}

int wc_road_class(char c, double *gd_n0)
{
    if (c >= 'a' && c <= 'h')
        c = (char) (c - 'a' + 'A');
    if (c < 'A' || c > 'H')
        return -1;
    *gd_n0 = 16e-6 * pow(4.0, c - 'A');
    return 0;
}

double wc_road_psd(double gd_n0, double speed, double f)
{
    const double n0 = 0.1;
    double n = f / speed;
    return gd_n0 * (n0 / n) * (n0 / n) / speed;
}

static int alloc_spectrum(wc_spectrum_t *s, size_t n)
{
    s->n = 0;
    s->f = wc_malloc_n(n, 1, sizeof *s->f);
    s->psd = wc_malloc_n(n, 1, sizeof *s->psd);
    if (!s->f || !s->psd) {
        wc_spectrum_clear(s);
        return wc_error(WC_EFAIL, "out of memory");
    }
    s->n = n;
    return WC_OK;
}

void wc_spectrum_clear(wc_spectrum_t *s)
{
    if (!s)
        return;
    free(s->f);
    free(s->psd);
    free(s->channel);
    free(s->at);
    s->f = s->psd = NULL;
    s->channel = s->at = NULL;
    s->n = 0;
    s->road_gd = s->road_speed = 0;
}

static int log_grid(wc_spectrum_t *s, double fmin, double fmax, size_t n)
{
    if (!(fmin > 0) || !(fmax > fmin))
        return wc_error(WC_EINPUT, "need 0 < fmin < fmax, got %g and %g Hz",
                        fmin, fmax);
    if (n < 2)
        return wc_error(WC_EINPUT, "need at least 2 integration points");
    int status = alloc_spectrum(s, n);
    if (status)
        return status;
    for (size_t i = 0; i < n; i++)
        s->f[i] = exp(log(fmin) + (log(fmax) - log(fmin)) * (double) i / (double) (n - 1));
    s->f[0] = fmin;
    s->f[n - 1] = fmax;
    return WC_OK;
}

size_t wc_fft_length(size_t n)
{
    for (size_t N = n > 1 ? n : 1;; N++) {
        size_t m = N;
        for (size_t p = 2; p <= 5; p++)
            while (m % p == 0)
                m /= p;
        if (m == 1)
            return N;
    }
}

int wc_road_profile(double gd_n0, double speed, double fmin, double fmax, double dt,
                    size_t n, unsigned long seed, int acceleration, double *y)
{
    if (!(speed > 0) || !isfinite(speed) || !(dt > 0) || !isfinite(dt) || n < 16 ||
        !(fmin > 0) || !(fmax > fmin) || !(fmax < 0.5 / dt) || !(gd_n0 > 0))
        return wc_error(WC_EINPUT, "a road profile needs a speed > 0, a step dt > 0, at "
                        "least 16 samples and 0 < fmin < fmax below the Nyquist frequency "
                        "%g Hz", 0.5 / dt);
    size_t N = wc_fft_length(n); /* a prime length would cost N^2 */
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_fft_halfcomplex_wavetable *wt = gsl_fft_halfcomplex_wavetable_alloc(N);
    gsl_fft_real_workspace *ws = gsl_fft_real_workspace_alloc(N);
    double *z = wc_malloc_n(N, 1, sizeof *z);
    int status = WC_OK;
    if (!r || !wt || !ws || !z) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    gsl_rng_set(r, seed);
    double T = (double) N * dt;
    /* halfcomplex: z[0] the mean, z[2k-1], z[2k] Re and Im of bin k, z[N-1]
       bin N/2's Re for N even; the backward transform sums z_k e^{+i th} +
       conj: with z_k = A_k e^{i phi_k} / 2 it gives A_k cos(th + phi_k) */
    memset(z, 0, N * sizeof *z);
    for (size_t k = 1; 2 * k < N; k++) {
        double f = (double) k / T, w2 = gsl_pow_2(2 * M_PI * f);
        double A = sqrt(2 * wc_road_psd(gd_n0, speed, f) / T) * (acceleration ? -w2 : 1);
        double phi = 2 * M_PI * gsl_rng_uniform(r); /* drawn for every bin */
        if (f < fmin || f > fmax)
            continue;
        z[2 * k - 1] = 0.5 * A * cos(phi);
        z[2 * k] = 0.5 * A * sin(phi);
    }
    int gs = gsl_fft_halfcomplex_backward(z, 1, N, wt, ws);
    if (gs)
        status = wc_error(WC_EFAIL, "inverse FFT failed: %s", gsl_strerror(gs));
    else
        memcpy(y, z, n * sizeof *y);
cleanup:
    free(z);
    gsl_rng_free(r);
    gsl_fft_halfcomplex_wavetable_free(wt);
    gsl_fft_real_workspace_free(ws);
    return status;
}

int wc_spectrum_road(wc_spectrum_t *s, double gd_n0, double speed, double fmin,
                     double fmax, size_t n)
{
    s->channel = s->at = NULL;
    if (!(speed > 0))
        return wc_error(WC_EINPUT, "the speed must be > 0 m/s, got %s", WC_G(speed));
    int status = log_grid(s, fmin, fmax, n);
    if (status)
        return status;
    for (size_t i = 0; i < n; i++) {
        double w = 2 * M_PI * s->f[i];
        s->psd[i] = w * w * w * w * wc_road_psd(gd_n0, speed, s->f[i]);
    }
    s->road_gd = gd_n0;
    s->road_speed = speed;
    return WC_OK;
}

int wc_spectrum_load(wc_spectrum_t *s, const char *path, double fmin,
                     double fmax, size_t n)
{
    wc_data_t *d = NULL;
    int status;
    memset(s, 0, sizeof *s);
    if ((status = wc_data_load_as(path, WC_DATA_PSD, &d)))
        return status;
    int displacement = d->displacement; /* ascending, at least two points */
    /* the PSD must cover the whole band: outside it nothing is known, and
       integrating over less would silently understate every result */
    double lo = fmin, hi = fmax, tol = 1e-9;
    if (d->freq_hz[0] > fmin * (1 + tol) || d->freq_hz[d->n - 1] < fmax * (1 - tol)) {
        wc_pos_t pos = {path, 0, 0};
        status = wc_error_at(WC_EINPUT, &pos,
                             "the PSD covers %g..%g Hz, not the whole band "
                             "%g..%g Hz (narrow the band, fmin..fmax, to within it)",
                             d->freq_hz[0], d->freq_hz[d->n - 1], fmin, fmax);
        wc_data_free(d);
        return status;
    }
    if ((status = log_grid(s, lo, hi, n))) {
        wc_data_free(d);
        return status;
    }
    size_t j = 0;
    for (size_t i = 0; i < n; i++) {
        double f = s->f[i];
        while (j + 2 < d->n && d->freq_hz[j + 1] < f)
            j++;
        double f0 = d->freq_hz[j], f1 = d->freq_hz[j + 1];
        double p0 = d->value[j], p1 = d->value[j + 1], v;
        if (p0 > 0 && p1 > 0) /* log-log interpolation */
            v = exp(log(p0) + (log(p1) - log(p0)) * log(f / f0) / log(f1 / f0));
        else
            v = p0 + (p1 - p0) * (f - f0) / (f1 - f0);
        double w = 2 * M_PI * f;
        s->psd[i] = displacement ? v * w * w * w * w : v;
    }
    s->channel = d->channel;
    s->at = d->at;
    d->channel = d->at = NULL;
    wc_data_free(d);
    return WC_OK;
}

void wc_ride_clear(wc_ride_t *r)
{
    if (!r)
        return;
    free(r->wrms);
    free(r->rms);
    free(r->vdv);
    free(r->evdv);
    memset(r, 0, sizeof *r);
}

/* |Y_k|^2 of every degree of freedom at f into y2[n]: the ground input at
 * the links to ground, the rear ones delayed by tau. */
static int response2(const wc_model_t *model, const wc_system_t *sys, wc_impedance_t *imp,
                     gsl_vector_complex *F, gsl_vector_complex *Y, double f, double tau,
                     double *y2)
{
    double omega = 2 * M_PI * f;
    int status;
    if ((status = wc_impedance_factor(imp, sys, omega)))
        return status;
    /* F = sum over links to ground of (k + i w c) e_a, the rear ones
     * delayed: times exp(-i w tau) */
    gsl_vector_complex_set_zero(F);
    for (size_t j = 0; j < model->n_link_all; j++) {
        const wc_link_t *l = &model->link[j];
        if (l->b != WC_GROUND)
            continue;
        gsl_complex z = wc_link_z(l, omega);
        if (l->rear && tau > 0)
            z = gsl_complex_mul(z, gsl_complex_polar(1.0, -omega * tau));
        gsl_complex *fa = gsl_vector_complex_ptr(F, l->a);
        *fa = gsl_complex_add(*fa, z);
    }
    if ((status = wc_impedance_solve(imp, F, Y)))
        return status;
    for (size_t k = 0; k < Y->size; k++)
        y2[k] = gsl_complex_abs2(gsl_vector_complex_get(Y, k));
    return WC_OK;
}

#define GL_ORDER 16
#define PANEL_DLNF 0.4   /* a panel's width in ln f at most */
#define PANEL_FRINGE 1.0 /* and, with a delay tau, in f: this / tau */

/* The end of the panel that starts at a, Hz: PANEL_DLNF on in ln f, at
 * most PANEL_FRINGE / tau wide, fmax for the last. */
static double panel_end(double a, double fmax, double tau)
{
    double b = a * exp(PANEL_DLNF);
    if (tau > 0 && b - a > PANEL_FRINGE / tau)
        b = a + PANEL_FRINGE / tau;
    return b > fmax * (1 - 1e-12) ? fmax : b;
}

struct wc_ride_ws {
    size_t n;            /* degrees of freedom */
    size_t nodes;
    double *f;           /* Hz */
    double *wu, *ww;     /* each node's weight times the PSD, and times W^2 too */
    double tau;          /* s: the rear input's delay */
    wc_impedance_t *imp;
    gsl_vector_complex *F, *Y;
    double *y2, *ws, *us;
    /* the rank-one path (wc_ride_ws_lowrank): one kelvin link's k and c
       change; at each node the base response Y0, g = Z^-1 e and s = e^T g */
    size_t lr_link;      /* the link, or WC_NONE */
    double lr_k0, lr_c0; /* its k, c at the base: N/m, N s/m */
    double *Y0, *g, *sg; /* nodes x n complex, nodes x n complex, nodes complex */
};

void wc_ride_ws_free(wc_ride_ws_t *r)
{
    if (!r)
        return;
    free(r->f);
    free(r->wu);
    free(r->ww);
    wc_impedance_free(r->imp);
    gsl_vector_complex_free(r->F);
    gsl_vector_complex_free(r->Y);
    free(r->y2);
    free(r->ws);
    free(r->us);
    free(r->Y0);
    free(r->g);
    free(r->sg);
    free(r);
}

int wc_ride_ws_alloc(const wc_spectrum_t *s, const wc_weighting_t *w, double wheelbase,
                     double speed, size_t n, wc_ride_ws_t **out)
{
    *out = NULL;
    if (s->n < 2)
        return wc_error(WC_EINPUT, "need at least 2 integration points");
    wc_ride_ws_t *r = calloc(1, sizeof *r);
    gsl_integration_glfixed_table *gl = NULL;
    int status = WC_OK;
    if (!r)
        return wc_error(WC_EFAIL, "out of memory");
    r->n = n;
    r->lr_link = WC_NONE;
    r->tau = wheelbase > 0 ? wheelbase / speed : 0;
    double tau = r->tau, fmax = s->f[s->n - 1];
    /* the nodes: a road's Gauss-Legendre panels in u = ln f (df = f du),
       a table's points with the trapezoid's weights */
    size_t cap = s->road_speed > 0 ? 0 : s->n;
    if (s->road_speed > 0)
        for (double a = s->f[0]; a < fmax * (1 - 1e-15); a = panel_end(a, fmax, tau))
            cap += GL_ORDER;
    r->f = wc_malloc_n(cap, 1, sizeof *r->f);
    r->wu = wc_malloc_n(cap, 1, sizeof *r->wu);
    r->ww = wc_malloc_n(cap, 1, sizeof *r->ww);
    r->F = gsl_vector_complex_alloc(n);
    r->Y = gsl_vector_complex_alloc(n);
    r->y2 = calloc(n, sizeof *r->y2);
    r->ws = calloc(n, sizeof *r->ws);
    r->us = calloc(n, sizeof *r->us);
    if (!r->f || !r->wu || !r->ww || !r->F || !r->Y || !r->y2 || !r->ws || !r->us ||
        (s->road_speed > 0 && !(gl = gsl_integration_glfixed_table_alloc(GL_ORDER)))) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    if ((status = wc_impedance_alloc(n, &r->imp)))
        goto cleanup;
    if (s->road_speed > 0) {
        for (double a = s->f[0]; a < fmax * (1 - 1e-15);) {
            double b = panel_end(a, fmax, tau);
            for (size_t q = 0; q < GL_ORDER; q++) {
                double u, wq;
                gsl_integration_glfixed_point(log(a), log(b), q, &u, &wq, gl);
                double f = exp(u), om = 2 * M_PI * f, W = wc_weighting_eval(w, f);
                double psd = om * om * om * om * wc_road_psd(s->road_gd, s->road_speed, f);
                r->f[r->nodes] = f;
                r->wu[r->nodes] = wq * f * psd;
                r->ww[r->nodes++] = wq * f * psd * W * W;
            }
            a = b;
        }
    } else {
        for (size_t i = 0; i < s->n; i++) { /* the trapezoid: half of each side */
            double lo = i > 0 ? (s->f[i] - s->f[i - 1]) / 2 : 0;
            double hi = i + 1 < s->n ? (s->f[i + 1] - s->f[i]) / 2 : 0;
            double W = wc_weighting_eval(w, s->f[i]);
            r->f[r->nodes] = s->f[i];
            r->wu[r->nodes] = (lo + hi) * s->psd[i];
            r->ww[r->nodes++] = (lo + hi) * s->psd[i] * W * W;
        }
    }
    *out = r;
    r = NULL;
cleanup:
    if (gl)
        gsl_integration_glfixed_table_free(gl);
    wc_ride_ws_free(r);
    return status;
}

/* res from the mean squares ws[n] (weighted), us[n] and the input's: the
 * r.m.s. values, VDV over duration and SEAT of seat over frame. */
static int ride_result(const wc_model_t *model, size_t n, const double *ws, const double *us,
                       double in_w, double in_u, size_t seat, size_t frame, double duration,
                       wc_ride_t *res)
{
    res->n_mass = model->n_mass;
    res->seat = seat;
    res->frame = frame;
    res->wrms = calloc(n, sizeof *res->wrms);
    res->rms = calloc(n, sizeof *res->rms);
    res->vdv = calloc(n, sizeof *res->vdv);
    res->evdv = calloc(n, sizeof *res->evdv);
    if (!res->wrms || !res->rms || !res->vdv || !res->evdv) {
        wc_ride_clear(res);
        return wc_error(WC_EFAIL, "out of memory");
    }
    for (size_t k = 0; k < n; k++) {
        res->wrms[k] = sqrt(ws[k]);
        res->rms[k] = sqrt(us[k]);
        res->vdv[k] = pow(3 * ws[k] * ws[k] * duration, 0.25);
        res->evdv[k] = 1.4 * res->wrms[k] * pow(duration, 0.25);
    }
    res->input_wrms = sqrt(in_w);
    res->input_rms = sqrt(in_u);
    res->seat_percent =
        frame == WC_GROUND ? 100 * sqrt(ws[seat] / in_w) : 100 * sqrt(ws[seat] / ws[frame]);
    return WC_OK;
}

int wc_ride_ws_compute(wc_ride_ws_t *r, const wc_model_t *model, const wc_system_t *sys,
                       size_t seat, size_t frame, double duration, wc_ride_t *res)
{
    size_t n = model->n_dof; /* results for the masses, the first n_mass */
    int status = WC_OK;
    memset(res, 0, sizeof *res);
    if (n != r->n)
        return wc_error(WC_EFAIL, "a ride workspace of %zu degrees of freedom for a model "
                        "of %zu", r->n, n);
    double in_w = 0, in_u = 0, *ws = r->ws, *us = r->us;
    memset(ws, 0, n * sizeof *ws);
    memset(us, 0, n * sizeof *us);
    for (size_t q = 0; q < r->nodes; q++) {
        if ((status = response2(model, sys, r->imp, r->F, r->Y, r->f[q], r->tau, r->y2)))
            return status;
        double wu = r->wu[q], ww = r->ww[q];
        for (size_t k = 0; k < n; k++) {
            ws[k] += ww * r->y2[k];
            us[k] += wu * r->y2[k];
        }
        in_w += ww;
        in_u += wu;
    }
    return ride_result(model, n, ws, us, in_w, in_u, seat, frame, duration, res);
}

int wc_ride_ws_lowrank(wc_ride_ws_t *r, const wc_model_t *model, const wc_system_t *sys,
                       size_t link)
{
    size_t n = r->n, N = r->nodes;
    r->lr_link = WC_NONE;
    if (link >= model->n_link || model->link[link].model != WC_LINK_KELVIN ||
        model->n_dof != n || sys->npot)
        return wc_error(WC_EINPUT, "the rank-one ride path takes a kelvin link of a model "
                        "without fractional links");
    const wc_link_t *l = &model->link[link];
    free(r->Y0);
    free(r->g);
    free(r->sg);
    r->Y0 = wc_malloc_n(N, 2 * n, sizeof *r->Y0);
    r->g = wc_malloc_n(N, 2 * n, sizeof *r->g);
    r->sg = wc_malloc_n(N, 2, sizeof *r->sg);
    gsl_vector_complex *e = gsl_vector_complex_calloc(n), *G = gsl_vector_complex_alloc(n);
    int status = WC_OK;
    if (!r->Y0 || !r->g || !r->sg || !e || !G) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    gsl_vector_complex_set(e, l->a, GSL_COMPLEX_ONE);
    if (l->b != WC_GROUND)
        gsl_vector_complex_set(e, l->b, gsl_complex_rect(-1, 0));
    for (size_t q = 0; q < N && !status; q++) {
        if ((status = response2(model, sys, r->imp, r->F, r->Y, r->f[q], r->tau, r->y2)) ||
            (status = wc_impedance_solve(r->imp, e, G)))
            break;
        double *y0 = r->Y0 + 2 * n * q, *g = r->g + 2 * n * q;
        memcpy(y0, r->Y->data, 2 * n * sizeof *y0);
        memcpy(g, G->data, 2 * n * sizeof *g);
        gsl_complex sq = gsl_vector_complex_get(G, l->a);
        if (l->b != WC_GROUND)
            sq = gsl_complex_sub(sq, gsl_vector_complex_get(G, l->b));
        r->sg[2 * q] = GSL_REAL(sq);
        r->sg[2 * q + 1] = GSL_IMAG(sq);
    }
    if (!status) {
        r->lr_link = link;
        r->lr_k0 = l->k;
        r->lr_c0 = l->c;
    }
cleanup:
    gsl_vector_complex_free(e);
    gsl_vector_complex_free(G);
    return status;
}

size_t wc_ride_lowrank_link(const wc_model_t *model, const wc_system_t *sys,
                            const wc_param_ref_t *refs, size_t n)
{
    size_t link = WC_NONE;
    for (size_t j = 0; j < n; j++) {
        const wc_param_ref_t *r = &refs[j];
        if ((r->kind != WC_PARAM_K && r->kind != WC_PARAM_C) || r->index >= model->n_link ||
            (link != WC_NONE && link != r->index))
            return WC_NONE;
        link = r->index;
    }
    if (link == WC_NONE || model->link[link].model != WC_LINK_KELVIN || sys->npot)
        return WC_NONE;
    return link;
}

int wc_ride_ws_compute_lowrank(wc_ride_ws_t *r, const wc_model_t *model, size_t seat,
                               size_t frame, double duration, int *used, wc_ride_t *res,
                               double *dws)
{
    size_t n = r->n;
    *used = 0;
    memset(res, 0, sizeof *res);
    if (r->lr_link == WC_NONE || model->n_dof != n)
        return WC_OK;
    const wc_link_t *l = &model->link[r->lr_link];
    double dk = l->k - r->lr_k0, dc = l->c - r->lr_c0;
    double *ws = r->ws, *us = r->us, in_w = 0, in_u = 0;
    memset(ws, 0, n * sizeof *ws);
    memset(us, 0, n * sizeof *us);
    if (dws)
        memset(dws, 0, 2 * n * sizeof *dws);
    int ground = l->b == WC_GROUND;
    for (size_t q = 0; q < r->nodes; q++) {
        double om = 2 * M_PI * r->f[q];
        const double *y0 = r->Y0 + 2 * n * q, *g = r->g + 2 * n * q;
        /* t = dk + i w dc; with rho the link's input phasor (ground: 1, or
           e^-iwtau on the rear track; between masses: 0) and h = e^T Y0,
           Y = Y0 + t g (rho - h) / (1 + t s) (Sherman-Morrison, Z symmetric) */
        double tr = dk, ti = om * dc;
        double sr = r->sg[2 * q], si = r->sg[2 * q + 1];
        double hr = y0[2 * l->a], hi = y0[2 * l->a + 1];
        if (!ground) {
            hr -= y0[2 * l->b];
            hi -= y0[2 * l->b + 1];
        }
        double rr = 0, ri = 0;
        if (ground) {
            rr = 1;
            if (l->rear && r->tau > 0) {
                rr = cos(om * r->tau);
                ri = -sin(om * r->tau);
            }
        }
        double dr = 1 + tr * sr - ti * si, di = tr * si + ti * sr; /* 1 + t s */
        double d2 = dr * dr + di * di;
        if (!(d2 > 1e-12)) /* near the updated system's singularity: the full path */
            return WC_OK;
        double nr = rr - hr, ni = ri - hi;                         /* rho - h */
        double pr = tr * nr - ti * ni, pi = tr * ni + ti * nr;     /* t (rho - h) */
        double cr = (pr * dr + pi * di) / d2, ci = (pi * dr - pr * di) / d2;
        double wu = r->wu[q], ww = r->ww[q];
        /* dY/dt = g (rho - h) / (1 + t s)^2 = g E; dt/dk = 1, dt/dc = i w */
        double er = 0, ei = 0;
        if (dws) {
            double qr = dr * dr - di * di, qi = 2 * dr * di, q2 = d2 * d2; /* (1 + t s)^2 */
            er = (nr * qr + ni * qi) / q2;
            ei = (ni * qr - nr * qi) / q2;
        }
        for (size_t k = 0; k < n; k++) {
            double yr = y0[2 * k] + g[2 * k] * cr - g[2 * k + 1] * ci;
            double yi = y0[2 * k + 1] + g[2 * k] * ci + g[2 * k + 1] * cr;
            double y2 = yr * yr + yi * yi;
            ws[k] += ww * y2;
            us[k] += wu * y2;
            if (dws) { /* d|Y|^2 = 2 Re(conj(Y) dY) */
                double ar = g[2 * k] * er - g[2 * k + 1] * ei;
                double ai = g[2 * k] * ei + g[2 * k + 1] * er;
                dws[k] += ww * 2 * (yr * ar + yi * ai);
                dws[n + k] -= ww * 2 * om * (yr * ai - yi * ar);
            }
        }
        in_w += ww;
        in_u += wu;
    }
    int status = ride_result(model, n, ws, us, in_w, in_u, seat, frame, duration, res);
    if (status)
        return status;
    *used = 1;
    return WC_OK;
}

int wc_ride_compute(const wc_model_t *model, const wc_system_t *sys,
                    const wc_spectrum_t *s, const wc_weighting_t *w,
                    size_t seat, size_t frame, double wheelbase, double speed,
                    double duration, wc_ride_t *res)
{
    wc_ride_ws_t *ws = NULL;
    memset(res, 0, sizeof *res);
    int status = wc_ride_ws_alloc(s, w, wheelbase, speed, model->n_dof, &ws);
    if (!status)
        status = wc_ride_ws_compute(ws, model, sys, seat, frame, duration, res);
    wc_ride_ws_free(ws);
    return status;
}
