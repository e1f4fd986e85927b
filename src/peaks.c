/* peaks.c: peak search.  A grid scan and the modes give the candidates
 * (grid maxima; resonances narrower than the grid resolves); each is
 * refined by a safeguarded Newton iteration on 1/|T|^2 with analytic
 * frequency derivatives of the response (Nocedal & Wright, Numerical
 * Optimization, 2nd ed., sec. 3.5: safeguarded one-dimensional Newton;
 * the Lorentzian shape of an isolated resonance makes 1/|T|^2 nearly
 * quadratic, so one step is nearly exact). */
#include "peaks.h"

#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "modes.h"

size_t wc_peaks_count(const wc_model_t *model)
{
    return model->n_mass + model->n_obs;
}

double wc_series_value(const wc_model_t *model, size_t s,
                       const gsl_vector_complex *Y, double *phase_deg)
{
    gsl_complex z = s < model->n_mass
                        ? gsl_vector_complex_get(Y, s)
                        : wc_frf_observable(&model->obs[s - model->n_mass], Y);
    if (phase_deg)
        *phase_deg = wc_phase_deg(z);
    return gsl_complex_abs(z);
}

/* The series of index s (wc_peaks_count order). */
static wc_series_t series_of(const wc_model_t *model, size_t s)
{
    wc_series_t q = {s, WC_GROUND};
    if (s >= model->n_mass) {
        q.num = model->obs[s - model->n_mass].num;
        q.den = model->obs[s - model->n_mass].den;
    }
    return q;
}

static double complex cget(const gsl_vector_complex *v, size_t i)
{
    gsl_complex z = gsl_vector_complex_get(v, i);
    return GSL_REAL(z) + I * GSL_IMAG(z);
}

static void cset(gsl_vector_complex *v, size_t i, double complex z)
{
    gsl_vector_complex_set(v, i, gsl_complex_rect(creal(z), cimag(z)));
}

/* out = C v: over the elimination pattern (which holds every link) when
 * sys has one, else dense. */
static void c_apply(const wc_system_t *sys, const gsl_vector_complex *v,
                    gsl_vector_complex *out)
{
    size_t n = sys->n;
    const wc_elim_t *e = sys->elim;
    if (!e) {
        for (size_t i = 0; i < n; i++) {
            double complex a = 0;
            for (size_t j = 0; j < n; j++)
                a += gsl_matrix_get(sys->C, i, j) * cget(v, j);
            cset(out, i, a);
        }
        return;
    }
    for (size_t i = 0; i < n; i++)
        cset(out, i, gsl_matrix_get(sys->C, i, i) * cget(v, i));
    for (size_t k = 0; k < n; k++) {
        size_t pk = e->perm[k];
        for (size_t t = e->colptr[k]; t < e->colptr[k + 1]; t++) {
            size_t pr = e->perm[e->rowind[t]];
            double c = gsl_matrix_get(sys->C, pr, pk);
            if (c != 0) {
                cset(out, pr, cget(out, pr) + c * cget(v, pk));
                cset(out, pk, cget(out, pk) + c * cget(v, pr));
            }
        }
    }
}

/* Solves Z(omega) Y = F into w->Y, and with deriv also Y' and Y'' (d/d
 * omega) into w->dY, w->d2Y:
 *   Z Y' = F' - Z' Y,   Z Y'' = -2 Z' Y' - Z'' Y,
 *   Z' = -2 omega M + i C,  Z'' = -2 M,  F' = i cg. */
static int solve_at(wc_peaks_workspace_t *w, const wc_system_t *sys,
                    double omega, int deriv)
{
    size_t n = sys->n;
    int status = wc_impedance_factor(w->imp, sys, omega);
    if (status || (status = wc_impedance_solve(w->imp, w->imp->F, w->Y)))
        return status;
    if (!deriv)
        return WC_OK;
    /* rhs = i cg - (-2 omega M Y + i C Y) */
    c_apply(sys, w->Y, w->rhs);
    for (size_t i = 0; i < n; i++) {
        double m = gsl_matrix_get(sys->M, i, i);
        double complex r = I * gsl_vector_get(sys->cg, i) + 2 * omega * m * cget(w->Y, i) -
                           I * cget(w->rhs, i);
        cset(w->rhs, i, r);
    }
    if ((status = wc_impedance_solve(w->imp, w->rhs, w->dY)))
        return status;
    /* rhs = -2 (-2 omega M Y' + i C Y') + 2 M Y */
    c_apply(sys, w->dY, w->rhs);
    for (size_t i = 0; i < n; i++) {
        double m = gsl_matrix_get(sys->M, i, i);
        double complex r = 4 * omega * m * cget(w->dY, i) - 2 * I * cget(w->rhs, i) +
                           2 * m * cget(w->Y, i);
        cset(w->rhs, i, r);
    }
    return wc_impedance_solve(w->imp, w->rhs, w->d2Y);
}

/* T of series q from the last solve; with deriv, g = |T|^2 and its first
 * two derivatives in g[0..2] (else g[0] only). */
static double complex series_at(const wc_peaks_workspace_t *w, wc_series_t q,
                                int deriv, double *g)
{
    double complex a = cget(w->Y, q.num), T, T1 = 0, T2 = 0;
    if (q.den == WC_GROUND) {
        T = a;
        if (deriv) {
            T1 = cget(w->dY, q.num);
            T2 = cget(w->d2Y, q.num);
        }
    } else {
        double complex b = cget(w->Y, q.den);
        T = a / b;
        if (deriv) { /* a = T b, differentiated twice */
            double complex b1 = cget(w->dY, q.den), b2 = cget(w->d2Y, q.den);
            T1 = (cget(w->dY, q.num) - T * b1) / b;
            T2 = (cget(w->d2Y, q.num) - 2 * T1 * b1 - T * b2) / b;
        }
    }
    g[0] = creal(T) * creal(T) + cimag(T) * cimag(T);
    if (deriv) {
        g[1] = 2 * creal(T1 * conj(T));
        g[2] = 2 * creal(T2 * conj(T)) + 2 * (creal(T1) * creal(T1) + cimag(T1) * cimag(T1));
    }
    return T;
}

static int eval_g(wc_peaks_workspace_t *w, const wc_system_t *sys,
                  wc_series_t q, double omega, int deriv, double *g,
                  double complex *T)
{
    int status = solve_at(w, sys, omega, deriv);
    if (status)
        return status;
    double complex t = series_at(w, q, deriv, g);
    if (T)
        *T = t;
    return WC_OK;
}

/* Offers (|T|, f, T) to pk. */
static void offer(wc_peak_t *pk, double g, double hz, double complex T, int edge)
{
    double v = sqrt(g);
    if (v > pk->peak || !(pk->peak >= 0)) {
        pk->peak = v;
        pk->freq_hz = hz;
        pk->phase_deg = wc_phase_deg(gsl_complex_rect(creal(T), cimag(T)));
        pk->edge = edge;
    }
}

/* Refines the local maximum of |T| of series q in (lo, hi) Hz from x, where
 * |T(x)| is above |T| at both ends (or its slope points inwards).  Newton's
 * method on h = 1/|T|^2 (step g' g / (2 g'^2 - g g''), exact for a
 * Lorentzian g), kept inside the bracket, which shrinks to the side that g'
 * at the best point points to; a step that leaves it, or where h is not
 * convex, bisects instead.  Stops when the Newton step is below
 * WC_PEAKS_FTOL of the frequency or the bracket is at rounding. */
static int refine(wc_peaks_workspace_t *w, const wc_system_t *sys,
                  wc_series_t q, double lo_hz, double x_hz, double hi_hz,
                  wc_peak_t *pk)
{
    double lo = 2 * M_PI * lo_hz, x = 2 * M_PI * x_hz, hi = 2 * M_PI * hi_hz;
    double g[3], gt[3];
    double complex T, Tt;
    int status;
    if (eval_g(w, sys, q, x, 1, g, &T)) {
        wc_error_clear(); /* singular: see below */
        return WC_OK;
    }
    for (int it = 0; it < 300; it++) {
        if (g[1] > 0)
            lo = x;
        else if (g[1] < 0)
            hi = x;
        else
            break;
        double den = 2 * g[1] * g[1] - g[0] * g[2];
        double step = den > 0 ? g[1] * g[0] / den : GSL_NAN;
        double t = x + step;
        int newton = isfinite(t) && t > lo && t < hi;
        if (newton && fabs(step) <= WC_PEAKS_FTOL * x)
            break;
        if (!newton)
            t = 0.5 * (lo + hi);
        if (!(t > lo && t < hi) || hi - lo <= 4 * GSL_DBL_EPSILON * x)
            break;
        if ((status = eval_g(w, sys, q, t, 1, gt, &Tt))) {
            /* Z singular at t: an undamped resonance, which
               wc_peaks_undamped reports; keep the best point found */
            wc_error_clear();
            break;
        }
        if (gt[0] >= g[0]) {
            x = t;
            T = Tt;
            memcpy(g, gt, sizeof g);
        } else if (t > x) {
            hi = t;
        } else {
            lo = t;
        }
    }
    offer(pk, g[0], x / (2 * M_PI), T, 0);
    return WC_OK;
}

/* Climbs |T| of series q from f0 Hz in relative steps growing from step0
 * until a maximum is bracketed within [fmin, fmax], then refines it into pk
 * if it beats pk.  A climb that reaches an end of the range offers that
 * end. */
static int climb(wc_peaks_workspace_t *w, const wc_system_t *sys, wc_series_t q,
                 double f0, double step0, double fmin, double fmax, wc_peak_t *pk)
{
    double f[3], m[3], step = step0;
    double complex T[3];
    f[1] = GSL_MIN(GSL_MAX(f0, fmin), fmax);
    f[0] = GSL_MAX(f[1] * (1 - step), fmin);
    f[2] = GSL_MIN(f[1] * (1 + step), fmax);
    for (int k = 0; k < 3; k++)
        if (eval_g(w, sys, q, 2 * M_PI * f[k], 0, &m[k], &T[k])) {
            wc_error_clear(); /* singular: see refine */
            return WC_OK;
        }
    for (int it = 0; it < 2000 && !(m[1] > m[0] && m[1] > m[2]); it++) {
        int up = m[2] > m[0];
        if ((up && f[2] >= fmax) || (!up && f[0] <= fmin))
            break;
        step = GSL_MIN(step * 1.5, 0.5);
        int k = up ? 2 : 0;
        if (up) {
            f[0] = f[1], m[0] = m[1], T[0] = T[1], f[1] = f[2], m[1] = m[2], T[1] = T[2];
            f[2] = GSL_MIN(f[1] * (1 + step), fmax);
        } else {
            f[2] = f[1], m[2] = m[1], T[2] = T[1], f[1] = f[0], m[1] = m[0], T[1] = T[0];
            f[0] = GSL_MAX(f[1] * (1 - step), fmin);
        }
        if (eval_g(w, sys, q, 2 * M_PI * f[k], 0, &m[k], &T[k])) {
            wc_error_clear(); /* singular: see refine */
            return WC_OK;
        }
    }
    if (m[1] > m[0] && m[1] > m[2])
        return refine(w, sys, q, f[0], f[1], f[2], pk);
    int e = m[0] > m[2] ? 0 : 2; /* an end of the range */
    offer(pk, m[e], f[e], T[e], 1);
    return WC_OK;
}

int wc_peaks_workspace_alloc(const wc_model_t *model, size_t ngrid,
                             wc_peaks_workspace_t **out)
{
    wc_peaks_workspace_t *w = calloc(1, sizeof *w);
    size_t n = model->n_mass;
    *out = NULL;
    if (!w)
        return wc_error(WC_EFAIL, "out of memory");
    w->n = n;
    w->nseries = wc_peaks_count(model);
    w->ngrid = ngrid;
    size_t cells = w->nseries * ngrid;
    w->mag = malloc((cells > 0 ? cells : 1) * sizeof *w->mag);
    w->series = malloc(w->nseries * sizeof *w->series);
    w->Y = gsl_vector_complex_alloc(n);
    w->dY = gsl_vector_complex_alloc(n);
    w->d2Y = gsl_vector_complex_alloc(n);
    w->rhs = gsl_vector_complex_alloc(n);
    w->dm = malloc(2 * n * sizeof *w->dm);
    w->seed = malloc(4 * n * sizeof *w->seed);
    w->cu = malloc(n * sizeof *w->cu);
    if (!w->mag || !w->series || !w->Y || !w->dY || !w->d2Y || !w->rhs ||
        !w->dm || !w->seed || !w->cu || wc_impedance_alloc(n, &w->imp) ||
        wc_modes_alloc(n, &w->modes)) {
        wc_peaks_workspace_free(w);
        return wc_error(WC_EFAIL, "out of memory");
    }
    for (size_t s = 0; s < w->nseries; s++)
        w->series[s] = series_of(model, s);
    *out = w;
    return WC_OK;
}

void wc_peaks_workspace_free(wc_peaks_workspace_t *w)
{
    if (!w)
        return;
    free(w->mag);
    free(w->series);
    gsl_vector_complex_free(w->Y);
    gsl_vector_complex_free(w->dY);
    gsl_vector_complex_free(w->d2Y);
    gsl_vector_complex_free(w->rhs);
    wc_impedance_free(w->imp);
    wc_modes_free(w->modes);
    free(w->dm);
    free(w->seed);
    free(w->cu);
    free(w);
}

/* |T| of series first .. first + count - 1 at every grid frequency, into
 * w->mag (series s at w->mag + s * grid->n), one solve per frequency. */
static int scan(wc_frf_t *frf, const wc_model_t *model, const wc_grid_t *grid,
                wc_peaks_workspace_t *w, size_t first, size_t count)
{
    size_t n = grid->n;
    for (size_t k = 0; k < n; k++) {
        int status = wc_frf_eval(frf, grid->f[k], w->Y);
        if (status)
            return status;
        for (size_t s = 0; s < count; s++)
            w->mag[s * n + k] = wc_series_value(model, first + s, w->Y, NULL);
    }
    return WC_OK;
}

/* The grid step around f Hz (grid of at least 2 points). */
static double local_step(const wc_grid_t *g, double f)
{
    size_t lo = 0, hi = g->n - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (g->f[mid] <= f)
            lo = mid;
        else
            hi = mid;
    }
    return g->f[hi] - g->f[lo];
}

static void add_seed(wc_peaks_workspace_t *w, const wc_grid_t *grid, double hz,
                     double zeta)
{
    double fmin = grid->f[0], fmax = grid->f[grid->n - 1];
    if (!(hz > fmin && hz < fmax) || !(zeta >= 1e-12) || w->nseed >= 4 * w->n)
        return;
    if (!(2 * zeta * hz < WC_PEAKS_SEED_WIDTH * local_step(grid, hz)))
        return; /* the grid resolves it */
    w->seed[w->nseed].hz = hz;
    w->seed[w->nseed].width = zeta;
    w->nseed++;
}

int wc_peaks_seeds(wc_peaks_workspace_t *w, const wc_system_t *sys,
                   const wc_grid_t *grid, int use_complex, int have_undamped)
{
    size_t n = sys->n;
    w->nseed = 0;
    if (grid->n < 3)
        return WC_OK;
    if (use_complex && n <= WC_PEAKS_COMPLEX_MAX) {
        size_t ndm = 0;
        if (wc_modes_damped(w->modes, sys) == WC_OK) {
            wc_modes_damped_summary(w->modes, w->dm, &ndm);
            for (size_t j = 0; j < ndm; j++)
                if (w->dm[j].underdamped)
                    add_seed(w, grid, w->dm[j].damped_hz, w->dm[j].zeta);
        }
        wc_error_clear();
        have_undamped = 0; /* wc_modes_damped reuses the undamped storage */
    }
    if (!have_undamped && wc_modes_undamped(w->modes, sys)) {
        wc_error_clear(); /* no undamped modes (K singular): grid only */
        return WC_OK;
    }
    const wc_elim_t *e = sys->elim;
    for (size_t j = 0; j < n; j++) {
        double f = gsl_vector_get(w->modes->freq_hz, j), omega = 2 * M_PI * f, d = 0;
        if (!(f > grid->f[0] && f < grid->f[grid->n - 1]))
            continue;
        /* u^T C u: over the links when the pattern is known */
        for (size_t i = 0; i < n; i++) {
            double ui = gsl_matrix_get(w->modes->U, i, j);
            d += gsl_matrix_get(sys->C, i, i) * ui * ui;
        }
        if (e) {
            for (size_t k = 0; k < n; k++)
                for (size_t t = e->colptr[k]; t < e->colptr[k + 1]; t++) {
                    size_t a = e->perm[k], b = e->perm[e->rowind[t]];
                    d += 2 * gsl_matrix_get(sys->C, a, b) *
                         gsl_matrix_get(w->modes->U, a, j) * gsl_matrix_get(w->modes->U, b, j);
                }
        } else {
            for (size_t a = 0; a < n; a++)
                for (size_t b = 0; b < n; b++)
                    if (a != b)
                        d += gsl_matrix_get(sys->C, a, b) *
                             gsl_matrix_get(w->modes->U, a, j) *
                             gsl_matrix_get(w->modes->U, b, j);
        }
        double zeta = d / (2 * omega);
        add_seed(w, grid, f * sqrt(GSL_MAX(1 - zeta * zeta, 0.0)), zeta);
    }
    return WC_OK;
}

int wc_peaks_search(wc_peaks_workspace_t *w, const wc_system_t *sys,
                    const wc_series_t *ser, size_t count, const wc_grid_t *grid,
                    const double *mag, wc_peak_t *out)
{
    size_t n = grid->n;
    double fmin = grid->f[0], fmax = grid->f[n - 1], g;
    double complex T;
    int status;
    for (size_t s = 0; s < count; s++) {
        const double *m = mag + s * n;
        size_t best = 0;
        for (size_t k = 1; k < n; k++)
            if (m[k] > m[best])
                best = k;
        out[s].peak = m[best];
        out[s].freq_hz = grid->f[best];
        out[s].phase_deg = GSL_NAN;
        out[s].edge = best == 0 || best == n - 1;
        out[s].undamped = 0;
        double floor = WC_PEAKS_CANDIDATE * m[best];
        for (size_t k = 1; k + 1 < n; k++)
            if (m[k] > m[k - 1] && m[k] > m[k + 1] && m[k] >= floor &&
                (status = refine(w, sys, ser[s], grid->f[k - 1], grid->f[k],
                                 grid->f[k + 1], &out[s])))
                return status;
    }
    /* every resonance the grid may not resolve: one solve gives every
       series there; a series climbs where the resonance may beat its best */
    for (size_t j = 0; j < w->nseed; j++) {
        const wc_peak_seed_t *sd = &w->seed[j];
        if ((status = solve_at(w, sys, 2 * M_PI * sd->hz, 0)))
            return status;
        for (size_t s = 0; s < count; s++) {
            series_at(w, ser[s], 0, &g);
            if (sqrt(g) >= WC_PEAKS_CANDIDATE * out[s].peak &&
                (status = climb(w, sys, ser[s], sd->hz, GSL_MAX(0.1 * sd->width, 1e-13),
                                fmin, fmax, &out[s])))
                return status;
            if (s + 1 < count && (status = solve_at(w, sys, 2 * M_PI * sd->hz, 0)))
                return status; /* the climb moved the solution */
        }
    }
    /* every reported value from the same solver, with its phase */
    for (size_t s = 0; s < count; s++) {
        if ((status = eval_g(w, sys, ser[s], 2 * M_PI * out[s].freq_hz, 0, &g, &T)))
            return status;
        out[s].peak = sqrt(g);
        out[s].phase_deg = wc_phase_deg(gsl_complex_rect(creal(T), cimag(T)));
    }
    return WC_OK;
}

int wc_peaks_find_ws(wc_frf_t *frf, const wc_model_t *model,
                     const wc_grid_t *grid, wc_peaks_workspace_t *w,
                     size_t first, size_t count, wc_peak_t *out)
{
    int status;
    if (grid->n > w->ngrid || first + count > w->nseries || grid->n < 1)
        return wc_error(WC_EFAIL, "peak workspace too small");
    if ((status = scan(frf, model, grid, w, first, count)) ||
        (status = wc_peaks_seeds(w, frf->sys, grid, 0, 0)))
        return status;
    return wc_peaks_search(w, frf->sys, w->series + first, count, grid, w->mag, out);
}

int wc_peaks_find(wc_frf_t *frf, const wc_model_t *model,
                  const wc_grid_t *grid, wc_peak_t *out)
{
    wc_peaks_workspace_t *w = NULL;
    int status = wc_peaks_workspace_alloc(model, grid->n, &w);
    if (status)
        return status;
    if (!(status = scan(frf, model, grid, w, 0, w->nseries)) &&
        !(status = wc_peaks_seeds(w, frf->sys, grid, 1, 0)))
        status = wc_peaks_search(w, frf->sys, w->series, w->nseries, grid, w->mag, out);
    wc_peaks_workspace_free(w);
    return status;
}

int wc_peaks_local(wc_frf_t *frf, const wc_model_t *model,
                   wc_peaks_workspace_t *w, size_t s, double f0, double fmin,
                   double fmax, wc_peak_t *out)
{
    double g;
    double complex T;
    int status;
    (void) model;
    out->peak = -1;
    out->undamped = 0;
    if ((status = climb(w, frf->sys, w->series[s], f0, 0.01, fmin, fmax, out)) ||
        (status = eval_g(w, frf->sys, w->series[s], 2 * M_PI * out->freq_hz, 0, &g, &T)))
        return status;
    out->peak = sqrt(g);
    out->phase_deg = wc_phase_deg(gsl_complex_rect(creal(T), cimag(T)));
    return WC_OK;
}

int wc_peaks_undamped(const wc_model_t *model, const wc_system_t *sys,
                      double fmin, double fmax, wc_peak_t *out,
                      size_t *modes_hit, double *first_hz)
{
    size_t n = sys->n, ns = wc_peaks_count(model);
    wc_modes_t *md = NULL;
    int status = wc_modes_alloc(n, &md);
    *modes_hit = 0;
    *first_hz = 0;
    if (status || (status = wc_modes_undamped(md, sys)))
        goto cleanup;
    for (size_t j = 0; j < n; j++) {
        double f = gsl_vector_get(md->freq_hz, j), w = 2 * M_PI * f;
        if (!(f >= fmin && f <= fmax) || !(w > 0))
            continue;
        double utcu = 0, force = 0, fscale = 0, umax = 0;
        for (size_t a = 0; a < n; a++) {
            double ua = gsl_matrix_get(md->U, a, j);
            for (size_t b = 0; b < n; b++)
                utcu += ua * gsl_matrix_get(sys->C, a, b) * gsl_matrix_get(md->U, b, j);
            force += gsl_vector_get(sys->kg, a) * ua;
            fscale += fabs(gsl_vector_get(sys->kg, a) * ua);
            umax = GSL_MAX(umax, fabs(ua));
        }
        if (!(utcu / (2 * w) <= 1e-12) || !(fabs(force) > 1e-9 * fscale))
            continue; /* damped, or not excited from the ground */
        if ((*modes_hit)++ == 0)
            *first_hz = f;
        for (size_t s = 0; s < ns; s++) {
            size_t num = s, den = WC_GROUND;
            if (s >= model->n_mass) {
                num = model->obs[s - model->n_mass].num;
                den = model->obs[s - model->n_mass].den;
            }
            int seen = fabs(gsl_matrix_get(md->U, num, j)) > 1e-9 * umax &&
                       (den == WC_GROUND ||
                        !(fabs(gsl_matrix_get(md->U, den, j)) > 1e-9 * umax));
            if (seen && !out[s].undamped) {
                out[s].peak = INFINITY;
                out[s].freq_hz = f;
                out[s].phase_deg = NAN;
                out[s].edge = 0;
                out[s].undamped = 1;
            }
        }
    }
cleanup:
    wc_modes_free(md);
    return status;
}
