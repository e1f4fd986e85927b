/* peaks.c: peak search.  A grid scan and the modes give the candidates
 * (grid maxima; resonances narrower than the grid resolves); each is
 * refined by a safeguarded Newton iteration on 1/|T|^2 with analytic
 * frequency derivatives of the response (Nocedal & Wright, Numerical
 * Optimization, 2nd ed., sec. 3.5: safeguarded one-dimensional Newton;
 * the Lorentzian shape of an isolated resonance makes 1/|T|^2 nearly
 * quadratic, so one step is nearly exact).  The seeds: peaks_seeds.c. */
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
#include "peaks_internal.h"
#include "simd_internal.h"
#include "model_internal.h"

static double complex cget(const gsl_vector_complex *v, size_t i)
{
    gsl_complex z = gsl_vector_complex_get(v, i);
    return GSL_REAL(z) + I * GSL_IMAG(z);
}

/* T of series q from the last solve into Td[0]; with deriv also T', T''
 * and T''' into Td[1..3], and g = |T|^2 and its first three derivatives
 * in g[0..3] (else g[0] only). */
static void series_at(const wc_peaks_workspace_t *w, wc_series_t q, int deriv,
                      double *g, double complex *Td)
{
    double complex a = cget(w->Y, q.num), T, T1 = 0, T2 = 0, T3 = 0;
    if (q.den == WC_GROUND) {
        T = a;
        if (deriv) {
            T1 = cget(w->dY, q.num);
            T2 = cget(w->d2Y, q.num);
            T3 = cget(w->d3Y, q.num);
        }
    } else {
        double complex b = cget(w->Y, q.den);
        if (b == 0) { /* the denominator's zero to rounding: a / 0, or 0 / 0
                         where the numerator's vanishes too (no value) */
            g[0] = a != 0 ? INFINITY : GSL_NAN;
            Td[0] = g[0];
            for (int k = 1; deriv && k < 4; k++)
                g[k] = 0, Td[k] = g[0];
            return;
        }
        T = a / b;
        if (deriv) { /* a = T b, differentiated three times */
            double complex b1 = cget(w->dY, q.den), b2 = cget(w->d2Y, q.den),
                           b3 = cget(w->d3Y, q.den);
            T1 = (cget(w->dY, q.num) - T * b1) / b;
            T2 = (cget(w->d2Y, q.num) - 2 * T1 * b1 - T * b2) / b;
            T3 = (cget(w->d3Y, q.num) - 3 * T2 * b1 - 3 * T1 * b2 - T * b3) / b;
        }
    }
    g[0] = creal(T) * creal(T) + cimag(T) * cimag(T);
    Td[0] = T;
    if (deriv) {
        g[1] = 2 * creal(T1 * conj(T));
        g[2] = 2 * creal(T2 * conj(T)) + 2 * (creal(T1) * creal(T1) + cimag(T1) * cimag(T1));
        g[3] = 2 * creal(T3 * conj(T)) + 6 * creal(T2 * conj(T1));
        Td[1] = T1;
        Td[2] = T2;
        Td[3] = T3;
    }
}

static int eval_g(wc_peaks_workspace_t *w, const wc_system_t *sys,
                  wc_series_t q, double omega, int deriv, double *g,
                  double complex *Td)
{
    int status = wci_peaks_solve_at(w, sys, omega, deriv);
    if (status)
        return status;
    series_at(w, q, deriv, g, Td);
    if (isinf(g[0])) /* a ratio's denominator exactly 0: unbounded, as
                        where Z is singular */
        return wc_error(WC_EFAIL, "a ratio's denominator vanishes at %g Hz",
                        omega / (2 * M_PI));
    return WC_OK;
}

/* Offers (|T|^2 = g, f, T) to pk. */
static void offer(wc_peak_t *pk, double g, double hz, double complex T, int edge)
{
    double v = sqrt(g);
    if (pk->undamped)
        return;
    if (v > pk->peak || !(pk->peak >= 0)) {
        pk->peak = v;
        pk->freq_hz = hz;
        pk->phase_deg = wc_phase_deg(gsl_complex_rect(creal(T), cimag(T)));
        pk->edge = edge;
    }
}

/* Marks pk unbounded at hz: an undamped resonance. */
static void unbounded(wc_peak_t *pk, double hz)
{
    if (pk->undamped)
        return;
    pk->peak = INFINITY;
    pk->freq_hz = hz;
    pk->phase_deg = GSL_NAN;
    pk->edge = 0;
    pk->undamped = 1;
}

/* The vertex of the parabola through (a, ha), (b, hb), (c, hc), a < b < c,
 * or b when it has none in (a, c). */
static double vertex(double a, double ha, double b, double hb, double c, double hc)
{
    double p = (b - a) * (hb - hc), q = (b - c) * (hb - ha);
    double den = 2 * (p - q), num = (b - a) * p - (b - c) * q;
    double t = den != 0 ? b - num / den : b;
    return t > a && t < c && isfinite(t) ? t : b;
}

/* The trial start for the grid maximum k of m = |T|^2 (0 < k < n - 1):
 * the minimum in (f[k-1], f[k+1]) of the polynomial through h = 1/m at
 * the grid points k-2 .. k+2 that exist (at least four), found by Newton's
 * method on its derivative from the parabola's vertex.  Its error is of
 * order step^3 where the parabola's is step^2, which is what lets most
 * refinements end after one solve.  The parabola's vertex where the
 * polynomial has no minimum there (an antiresonance in the stencil, say),
 * 0 where neither has one. */
static double grid_start(const double *f, const double *m, size_t n, size_t k)
{
    double t = vertex(f[k - 1], 1 / m[k - 1], f[k], 1 / m[k], f[k + 1], 1 / m[k + 1]);
    size_t a = k >= 2 ? k - 2 : k - 1, b = k + 2 < n ? k + 2 : k + 1, np = b - a + 1;
    if (t == f[k] || np < 4)
        return t == f[k] ? 0 : t;
    double x[5], c[5], hs = f[k + 1] - f[k - 1];
    for (size_t i = 0; i < np; i++) { /* Newton's divided differences */
        x[i] = (f[a + i] - f[k]) / hs;
        c[i] = m[k] / m[a + i];
    }
    for (size_t j = 1; j < np; j++)
        for (size_t i = np - 1; i >= j; i--)
            c[i] = (c[i] - c[i - 1]) / (x[i] - x[i - j]);
    double lo = x[k - 1 - a], hi = x[k + 1 - a], u = (t - f[k]) / hs;
    for (int it = 0; it < 20; it++) {
        double p = c[np - 1], p1 = 0, p2 = 0;
        for (size_t i = np - 1; i-- > 0;) {
            p2 = p2 * (u - x[i]) + 2 * p1;
            p1 = p1 * (u - x[i]) + p;
            p = p * (u - x[i]) + c[i];
        }
        if (!(p2 > 0))
            return t;
        double du = p1 / p2;
        u -= du;
        if (!(u > lo && u < hi))
            return t;
        if (fabs(du) <= 1e-15)
            return f[k] + u * hs;
    }
    return t;
}

/* refine's trial start (rad/s; see there) for the bracket (lo_hz, x_hz,
 * hi_hz) with |T|^2 = ml, mx, mh and t0_hz; its first solve is there, or
 * at x where it equals x. */
static double trial(double lo_hz, double ml, double x_hz, double mx, double hi_hz,
                    double mh, double t0_hz)
{
    double lo = 2 * M_PI * lo_hz, x = 2 * M_PI * x_hz, hi = 2 * M_PI * hi_hz;
    return t0_hz > lo_hz && t0_hz < hi_hz ? 2 * M_PI * t0_hz
                                           : vertex(lo, 1 / ml, x, 1 / mx, hi, 1 / mh);
}

/* Refines the local maximum of |T| of series q in (lo, hi) Hz from x, with
 * |T|^2 = ml, mx, mh there (mx above both ends).  The first trial is t0
 * Hz, or where t0 is 0, the vertex of the parabola through 1/|T|^2 at the
 * three points.  Then steps on h = 1/|T|^2 to the root of the quadratic
 * Taylor model of h' (Newton's step on h' corrected by h''': cubic
 * convergence; Newton's alone is exact for a Lorentzian |T|^2), kept
 * inside the bracket, which shrinks to the side that h' at the best point
 * points to; a step that leaves it, or where h is not convex, bisects
 * instead.  Stops when the error after the step, estimated as
 * step^3 (a^2 + 1 / width^2) with a = h''' / 2 h'' and width = sqrt(2 h /
 * h''), is below WC_PEAKS_FTOL of the frequency and of the width (so
 * that the phase there, which turns by a radian over a width, is good to
 * that too), and the step is under
 * 1e-3 of the width (T at its end from T's Taylor expansion to third
 * order is then good to rounding); or when the step is below the
 * frequency's rounding; or when a short step does not climb
 * (the derivatives are at their rounding: |T| is flat to rounding there),
 * or at rounding of the bracket.  Offers the maximum's frequency and |T|
 * to pk. */
static int refine(wc_peaks_workspace_t *w, const wc_system_t *sys,
                  wc_series_t q, double lo_hz, double ml, double x_hz, double mx,
                  double hi_hz, double mh, double t0_hz, wc_peak_t *pk)
{
    double lo = 2 * M_PI * lo_hz, x = 2 * M_PI * x_hz, hi = 2 * M_PI * hi_hz;
    double g[4], gt[4], at;
    double complex T[4], Tt[4];
    double t = trial(lo_hz, ml, x_hz, mx, hi_hz, mh, t0_hz);
    int have = 0;
    if (t != x) { /* the trial start first */
        if (eval_g(w, sys, q, t, 1, gt, Tt)) {
            wc_error_clear(); /* singular: see below */
            unbounded(pk, t / (2 * M_PI));
            return WC_OK;
        }
        if (gt[0] >= mx) {
            x = t;
            memcpy(T, Tt, sizeof T);
            memcpy(g, gt, sizeof g);
            have = 1;
        } else if (t > x) {
            hi = t;
        } else {
            lo = t;
        }
    }
    if (!have && eval_g(w, sys, q, x, 1, g, T)) {
        wc_error_clear(); /* singular: see below */
        unbounded(pk, x / (2 * M_PI));
        return WC_OK;
    }
    at = x;
    for (int it = 0; it < 300; it++) {
        at = x;
        if (g[1] > 0)
            lo = x;
        else if (g[1] < 0)
            hi = x;
        else
            break;
        /* g^3 times h', h'', h''' */
        double h1 = -g[0] * g[1], h2 = 2 * g[1] * g[1] - g[0] * g[2];
        double h3 = -(6 * g[1] * g[1] * g[1] - 6 * g[0] * g[1] * g[2] + g[0] * g[0] * g[3]) / g[0];
        double step = h2 > 0 ? -h1 / h2 : GSL_NAN, disc = h2 * h2 - 2 * h1 * h3;
        if (h2 > 0 && disc >= 0 && isfinite(h3)) /* the root of h' + h'' s + h''' s^2 / 2 near 0 */
            step = -2 * h1 / (h2 + sqrt(disc));
        t = x + step;
        int newton = isfinite(t) && t > lo && t < hi;
        double width = g[0] * sqrt(2 / h2), a = h3 / (2 * h2);
        double err = fabs(step) * step * step * (a * a + 1 / (width * width));
        if (fabs(step) <= 4 * GSL_DBL_EPSILON * x)
            break; /* at the rounding of the frequency */
        if (newton && err <= WC_PEAKS_FTOL * GSL_MIN(x, width) && fabs(step) <= 1e-3 * width) {
            at = t;
            break;
        }
        if (!newton)
            t = 0.5 * (lo + hi);
        if (!(t > lo && t < hi) || hi - lo <= 4 * GSL_DBL_EPSILON * x)
            break;
        if (eval_g(w, sys, q, t, 1, gt, Tt)) {
            /* Z singular at t to working precision: the peak is beyond
               what a double resolves, an undamped resonance */
            wc_error_clear();
            unbounded(pk, t / (2 * M_PI));
            return WC_OK;
        }
        if (gt[0] >= g[0]) {
            x = t;
            memcpy(T, Tt, sizeof T);
            memcpy(g, gt, sizeof g);
            continue;
        }
        if (t > x)
            hi = t;
        else
            lo = t;
        /* a short step that does not climb: the derivatives are at their
           rounding (|T| is flat there to rounding) */
        if (newton && fabs(step) <= 1e-6 * x)
            break;
    }
    /* T at the last step's end from its Taylor expansion at x (an error
       of order step^4: rounding), instead of another solve */
    double d = at - x;
    double complex Ta = T[0] + d * (T[1] + 0.5 * d * (T[2] + d / 3 * T[3]));
    offer(pk, creal(Ta) * creal(Ta) + cimag(Ta) * cimag(Ta), at / (2 * M_PI), Ta, 0);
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
            unbounded(pk, f[k]);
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
            unbounded(pk, f[k]);
            return WC_OK;
        }
    }
    if (m[1] > m[0] && m[1] > m[2])
        return refine(w, sys, q, f[0], m[0], f[1], m[1], f[2], m[2], 0, pk);
    int e = m[0] > m[2] ? 0 : 2; /* an end of the range */
    offer(pk, m[e], f[e], T[e], 1);
    return WC_OK;
}

int wc_peaks_workspace_alloc(const wc_model_t *model, size_t ngrid,
                             wc_peaks_workspace_t **out)
{
    wc_peaks_workspace_t *w = calloc(1, sizeof *w);
    size_t n = model->n_dof;
    *out = NULL;
    if (!w)
        return wc_error(WC_EFAIL, "out of memory");
    w->n = n;
    w->nseries = wc_series_count(model);
    w->ngrid = ngrid;
    w->mag = wc_malloc_n(w->nseries, ngrid, sizeof *w->mag);
    w->series = wc_malloc_n(w->nseries, 1, sizeof *w->series);
    w->Y = gsl_vector_complex_alloc(n);
    w->dY = gsl_vector_complex_alloc(n);
    w->d2Y = gsl_vector_complex_alloc(n);
    w->d3Y = gsl_vector_complex_alloc(n);
    w->rhs = gsl_vector_complex_alloc(n);
    w->dm = wc_malloc_n(2, n, sizeof *w->dm);
    w->den = wc_malloc_n(w->nseries, 1, sizeof *w->den);
    for (size_t s = 0; w->den && s < w->nseries; s++) { /* distinct denominators */
        size_t d = wc_series_of(model, s).den, k = 0;
        while (k < w->nden && w->den[k] != d)
            k++;
        if (d != WC_GROUND && k == w->nden)
            w->den[w->nden++] = d;
    }
    w->seedcap = 2 * n * (w->nden + 2); /* n <= 2^32 (no size_t overflow):
                                           its matrices hold n^2 entries */
    w->seed = wc_malloc_n(w->seedcap, 1, sizeof *w->seed);
    w->cu = wc_malloc_n(2, n, sizeof *w->cu);
    w->mdamp = wc_malloc_n(n, 1, sizeof *w->mdamp);
    w->sval = wc_malloc_n(w->nseries, 1, sizeof *w->sval);
    if (!w->mag || !w->series || !w->Y || !w->dY || !w->d2Y || !w->d3Y || !w->rhs ||
        !w->dm || !w->seed || !w->cu || !w->mdamp || !w->sval || wc_impedance_alloc(n, &w->imp) ||
        wc_modes_alloc(n, &w->modes) || !(w->zeros = wc_calloc_n(w->nden, 1, sizeof *w->zeros))) {
        wc_peaks_workspace_free(w);
        return wc_error(WC_EFAIL, "out of memory");
    }
    for (size_t k = 0; k < w->nden; k++)
        if (wc_zeros_alloc(n, &w->zeros[k])) {
            wc_peaks_workspace_free(w);
            return wc_error(WC_EFAIL, "out of memory");
        }
    for (size_t s = 0; s < w->nseries; s++)
        w->series[s] = wc_series_of(model, s);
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
    gsl_vector_complex_free(w->d3Y);
    gsl_vector_complex_free(w->rhs);
    wc_impedance_free(w->imp);
    wc_modes_free(w->modes);
    free(w->dm);
    free(w->seed);
    free(w->cu);
    free(w->mdamp);
    free(w->sval);
    for (size_t k = 0; w->zeros && k < w->nden; k++)
        wc_zeros_free(w->zeros[k]);
    free(w->zeros);
    free(w->den);
    free(w);
}

/* |T|^2 of series first .. first + count - 1 at every grid frequency, into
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
        {
            double v = wc_series_value(model, first + s, w->Y, NULL);
            w->mag[s * n + k] = v * v;
        }
    }
    return WC_OK;
}

/* The first index of the largest of m[0 .. n - 1] (NaNs skipped; 0 when
 * m[0] is NaN): its value first, by eight running maxima, then its place. */
__attribute__((target_clones("avx2", "default")))
static size_t grid_argmax(const double *m, size_t n)
{
    v4d a = {m[0], m[0], m[0], m[0]}, b = a;
    size_t k = 1;
    for (; k + 8 <= n; k += 8) { /* a[j] = m > a[j] ? m : a[j]: two chains */
        v4d x = V4_LOAD(m + k), y = V4_LOAD(m + k + 4);
        a = V4_SELECT(x > a, x, a);
        b = V4_SELECT(y > b, y, b);
    }
    for (; k + 4 <= n; k += 4) {
        v4d x = V4_LOAD(m + k);
        a = V4_SELECT(x > a, x, a);
    }
    a = V4_SELECT(b > a, b, a);
    double best = a[0];
    for (; k < n; k++)
        best = m[k] > best ? m[k] : best;
    for (int j = 1; j < 4; j++)
        best = a[j] > best ? a[j] : best;
    const v4d vb = {best, best, best, best};
    for (k = 0; k + 4 <= n && !V4L_ANY(V4_LOAD(m + k) == vb); k += 4)
        ;
    for (; k < n; k++)
        if (m[k] == best)
            return k;
    return 0;
}

/* The first k in [k0, n - 1) with m[k] >= floor, m[k] > m[k - 1] and m[k] >
 * m[k + 1] (a local maximum at or above the floor; k0 >= 1), or n - 1.
 * Four at a time, since most are not. */
__attribute__((target_clones("avx2", "default")))
static size_t next_candidate(const double *m, size_t k, size_t n, double floor)
{
    const v4d vf = {floor, floor, floor, floor};
    for (;;) {
        for (; k + 5 <= n; k += 4) {
            v4d a = V4_LOAD(m + k);
            if (V4L_ANY((a >= vf) & (a > V4_LOAD(m + k - 1)) & (a > V4_LOAD(m + k + 1))))
                break;
        }
        size_t end = k + 4 < n - 1 ? k + 4 : n - 1;
        for (; k < end; k++)
            if (m[k] >= floor && m[k] > m[k - 1] && m[k] > m[k + 1])
                return k;
        if (k + 1 >= n)
            return n - 1;
    }
}

/* The grid maxima of |T|^2 at or above this are refined: best's
 * WC_PEAKS_CANDIDATE^2; for a ratio whose denominator's zeros are not
 * known, every one (its peaks are where the denominator nearly vanishes,
 * which the modes do not locate). */
static double candidate_floor(const wc_peaks_workspace_t *w, wc_series_t q, double best)
{
    return q.den != WC_GROUND && !w->have_zeros
               ? 0 : WC_PEAKS_CANDIDATE * WC_PEAKS_CANDIDATE * best;
}

void wci_peaks_plan(const wc_peaks_workspace_t *w, const wc_series_t *ser, size_t count,
                    const wc_grid_t *grid, const double *mag2, wci_peaks_plan_t *plan)
{
    size_t n = grid->n;
    const double *f = grid->f;
    plan->mag2 = mag2;
    plan->count = count;
    plan->have_zeros = w->have_zeros;
    plan->complete = count <= WCI_PEAKS_PLAN_CAP && n >= 1;
    plan->n = 0;
    plan->used = 0;
    for (size_t s = 0; s < count && plan->complete; s++) { /* wc_peaks_search's loop */
        const double *m = mag2 + s * n;
        size_t best = plan->best[s] = grid_argmax(m, n);
        double floor = candidate_floor(w, ser[s], m[best]);
        for (size_t k = next_candidate(m, 1, n, floor); k + 1 < n;
             k = next_candidate(m, k + 1, n, floor)) {
            if (plan->n == WCI_PEAKS_PLAN_CAP) { /* more: the search scans */
                plan->complete = 0;
                break;
            }
            size_t i = plan->n++;
            plan->s[i] = s;
            plan->k[i] = k;
            plan->t0_hz[i] = grid_start(f, m, n, k);
            plan->omega[i] = trial(f[k - 1], m[k - 1], f[k], m[k], f[k + 1], m[k + 1],
                                   plan->t0_hz[i]);
            plan->ok[i] = 0;
        }
    }
}

void wci_peaks_prepare(wc_peaks_workspace_t *w, wci_peaks_plan_t *plan)
{
    w->plan = plan;
}

int wc_peaks_search(wc_peaks_workspace_t *w, const wc_system_t *sys,
                    const wc_series_t *ser, size_t count, const wc_grid_t *grid,
                    const double *mag2, wc_peak_t *out)
{
    size_t n = grid->n;
    double fmin = grid->f[0], fmax = grid->f[n - 1], g;
    double complex T;
    int status;
    const wci_peaks_plan_t *pl = w->plan;
    if (pl && !(pl->complete && pl->mag2 == mag2 && pl->count == count &&
                pl->have_zeros == w->have_zeros))
        pl = NULL; /* planned for other magnitudes or another floor */
    for (size_t s = 0, i = 0; s < count; s++) {
        const double *m = mag2 + s * n;
        size_t best = pl ? pl->best[s] : grid_argmax(m, n);
        out[s].peak = sqrt(m[best]);
        out[s].freq_hz = grid->f[best];
        out[s].phase_deg = GSL_NAN;
        out[s].edge = best == 0 || best == n - 1;
        out[s].undamped = 0;
        if (pl) { /* its grid maxima as planned */
            for (; i < pl->n && pl->s[i] == s; i++) {
                size_t k = pl->k[i];
                if ((status = refine(w, sys, ser[s], grid->f[k - 1], m[k - 1], grid->f[k],
                                     m[k], grid->f[k + 1], m[k + 1], pl->t0_hz[i], &out[s])))
                    return status;
            }
            continue;
        }
        double floor = candidate_floor(w, ser[s], m[best]);
        for (size_t k = next_candidate(m, 1, n, floor); k + 1 < n;
             k = next_candidate(m, k + 1, n, floor))
            if ((status = refine(w, sys, ser[s], grid->f[k - 1], m[k - 1], grid->f[k],
                                 m[k], grid->f[k + 1], m[k + 1],
                                 grid_start(grid->f, m, n, k), &out[s])))
                return status;
    }
    /* every resonance the grid may not resolve: one solve gives every
       series there; a series climbs where the resonance may beat its best */
    for (size_t j = 0; j < w->nseed; j++) {
        const wc_peak_seed_t *sd = &w->seed[j];
        if (wci_peaks_solve_at(w, sys, 2 * M_PI * sd->hz, 0)) {
            /* Z singular: a zero at an undamped mode that the denominator
               does not see (wc_peaks_mark_undamped's) */
            wc_error_clear();
            continue;
        }
        for (size_t s = 0; s < count; s++) { /* before any climb moves Y */
            series_at(w, ser[s], 0, &g, &T);
            w->sval[s] = sqrt(g);
        }
        for (size_t s = 0; s < count; s++)
            if (!out[s].undamped && w->sval[s] >= WC_PEAKS_CANDIDATE * out[s].peak &&
                (status = climb(w, sys, ser[s], sd->hz, GSL_MAX(0.1 * sd->width, 1e-13),
                                fmin, fmax, &out[s])))
                return status;
    }
    /* the grid maxima kept as they are: their value and phase from the
       refinement solver (the scan's method may differ) */
    for (size_t s = 0; s < count; s++) {
        if (out[s].undamped)
            continue;
        if (out[s].peak > WC_PEAKS_UNBOUNDED) {
            unbounded(&out[s], out[s].freq_hz);
            continue;
        }
        if (!isnan(out[s].phase_deg))
            continue;
        if ((status = eval_g(w, sys, ser[s], 2 * M_PI * out[s].freq_hz, 0, &g, &T)))
            return status;
        out[s].peak = sqrt(g);
        out[s].phase_deg = wc_phase_deg(gsl_complex_rect(creal(T), cimag(T)));
    }
    return WC_OK;
}

/* After a search: the series an undamped resonance in the grid's range
   makes infinite (from the seeds' modes; none computed, nothing marked). */
static int mark_undamped(const wc_peaks_workspace_t *w, const wc_system_t *sys,
                         const wc_grid_t *grid, const wc_series_t *ser, size_t count,
                         wc_peak_t *out)
{
    size_t hit;
    double first;
    if (!w->seed_modes)
        return WC_OK;
    return wc_peaks_mark_undamped(w->seed_modes, sys, w->mdamp, ser, count, grid->f[0],
                                  grid->f[grid->n - 1], out, &hit, &first);
}

int wc_peaks_find_ws(wc_frf_t *frf, const wc_model_t *model,
                     const wc_grid_t *grid, wc_peaks_workspace_t *w,
                     size_t first, size_t count, wc_peak_t *out)
{
    int status;
    if (grid->n > w->ngrid || first + count > w->nseries || grid->n < 1)
        return wc_error(WC_EFAIL, "peak workspace too small");
    if ((status = scan(frf, model, grid, w, first, count)) ||
        (status = wc_peaks_seeds(w, frf->sys, grid, 0, NULL)) ||
        (status = wc_peaks_search(w, frf->sys, w->series + first, count, grid, w->mag, out)))
        return status;
    return mark_undamped(w, frf->sys, grid, w->series + first, count, out);
}

int wc_peaks_find(wc_frf_t *frf, const wc_model_t *model,
                  const wc_grid_t *grid, wc_peak_t *out)
{
    wc_peaks_workspace_t *w = NULL;
    int status = wc_peaks_workspace_alloc(model, grid->n, &w);
    if (status)
        return status;
    if (!(status = scan(frf, model, grid, w, 0, w->nseries)) &&
        !(status = wc_peaks_seeds(w, frf->sys, grid, 1, NULL)) &&
        !(status = wc_peaks_search(w, frf->sys, w->series, w->nseries, grid, w->mag, out)))
        status = mark_undamped(w, frf->sys, grid, w->series, w->nseries, out);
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
