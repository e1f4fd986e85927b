/* peaks.c: peak search.  A grid scan finds the largest |T| of each series;
 * Brent's parabolic/golden-section minimiser (Brent, Algorithms for
 * Minimization without Derivatives, 1973, ch. 5; gsl_min) refines it in the
 * interval between the neighbouring grid points. */
#include "peaks.h"

#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_min.h>
#include <math.h>
#include <stdlib.h>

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

typedef struct {
    wc_frf_t *frf;
    const wc_model_t *model;
    size_t series;
    gsl_vector_complex *Y;
    int status;
} objective_t;

static double neg_mag(double f, void *params)
{
    objective_t *o = params;
    int status = wc_frf_eval(o->frf, f, o->Y);
    if (status) {
        o->status = status;
        return GSL_NAN;
    }
    return -wc_series_value(o->model, o->series, o->Y, NULL);
}

/* Refines the maximum of series s near grid index i (interior). */
static int refine(objective_t *o, gsl_min_fminimizer *mz, const wc_grid_t *g,
                  size_t i, const double *mag, wc_peak_t *pk)
{
    gsl_function F = {neg_mag, o};
    double a = g->f[i - 1], b = g->f[i + 1], x = g->f[i];
    int status;
    if (!(mag[i] > mag[i - 1] && mag[i] > mag[i + 1]))
        return WC_OK; /* flat top: keep the grid point */
    status = gsl_min_fminimizer_set_with_values(mz, &F, x, -mag[i], a,
                                                -mag[i - 1], b, -mag[i + 1]);
    if (status)
        return wc_error(WC_EFAIL, "peak refinement failed: %s",
                        gsl_strerror(status));
    for (int iter = 0; iter < 200; iter++) {
        status = gsl_min_fminimizer_iterate(mz);
        if (o->status)
            return o->status;
        if (status)
            return wc_error(WC_EFAIL, "peak refinement failed: %s",
                            gsl_strerror(status));
        a = gsl_min_fminimizer_x_lower(mz);
        b = gsl_min_fminimizer_x_upper(mz);
        if (gsl_min_test_interval(a, b, 0.0, 1e-10) == GSL_SUCCESS)
            break;
    }
    x = gsl_min_fminimizer_x_minimum(mz);
    double best = -gsl_min_fminimizer_f_minimum(mz);
    if (best > pk->peak) {
        pk->peak = best;
        pk->freq_hz = x;
    }
    return WC_OK;
}

/* Refines the maximum of |T| bracketed by a < x < b (magnitudes ma < mx >
 * mb) with Brent's method until both ends of the bracket are within rtol
 * of the best value found: |T| is smooth and unimodal there, so the true
 * maximum is then within about rtol of it, however narrow the peak (the
 * stopping test is on |T|, not on a frequency tolerance). */
static int refine_bracket(objective_t *o, gsl_min_fminimizer *mz, double a,
                          double ma, double x, double mx, double b, double mb,
                          wc_peak_t *pk)
{
    gsl_function F = {neg_mag, o};
    int status = gsl_min_fminimizer_set_with_values(mz, &F, x, -mx, a, -ma, b, -mb);
    if (status)
        return wc_error(WC_EFAIL, "peak refinement failed: %s", gsl_strerror(status));
    for (int iter = 0; iter < 500; iter++) {
        status = gsl_min_fminimizer_iterate(mz);
        if (o->status)
            return o->status;
        if (status)
            return wc_error(WC_EFAIL, "peak refinement failed: %s",
                            gsl_strerror(status));
        double best = -gsl_min_fminimizer_f_minimum(mz);
        double lo = GSL_MIN(-gsl_min_fminimizer_f_lower(mz), -gsl_min_fminimizer_f_upper(mz));
        a = gsl_min_fminimizer_x_lower(mz);
        b = gsl_min_fminimizer_x_upper(mz);
        if (best - lo <= WC_PEAKS_RTOL * best ||
            b - a <= 8 * GSL_DBL_EPSILON * gsl_min_fminimizer_x_minimum(mz))
            break;
    }
    double best = -gsl_min_fminimizer_f_minimum(mz);
    if (best > pk->peak) {
        pk->peak = best;
        pk->freq_hz = gsl_min_fminimizer_x_minimum(mz);
        pk->edge = 0;
    }
    return WC_OK;
}

/* Climbs |T| of o's series from f0 (a damped natural frequency) in steps
 * growing from step0 (relative) until a maximum is bracketed within
 * [fmin, fmax], then refines it into pk if it beats pk.  A climb that
 * reaches an end of the range offers that end. */
static int climb(objective_t *o, gsl_min_fminimizer *mz, double f0, double step0,
                 double fmin, double fmax, wc_peak_t *pk)
{
    double f[3], m[3], step = step0;
    f[1] = f0;
    f[0] = GSL_MAX(f0 * (1 - step), fmin);
    f[2] = GSL_MIN(f0 * (1 + step), fmax);
    for (int k = 0; k < 3; k++) {
        m[k] = -neg_mag(f[k], o);
        if (o->status)
            return o->status;
    }
    for (int it = 0; it < 2000 && !(m[1] > m[0] && m[1] > m[2]); it++) {
        int up = m[2] > m[0];
        if ((up && f[2] >= fmax) || (!up && f[0] <= fmin))
            break;
        step = GSL_MIN(step * 1.5, 0.5);
        if (up) {
            f[0] = f[1], m[0] = m[1], f[1] = f[2], m[1] = m[2];
            f[2] = GSL_MIN(f[1] * (1 + step), fmax);
            m[2] = -neg_mag(f[2], o);
        } else {
            f[2] = f[1], m[2] = m[1], f[1] = f[0], m[1] = m[0];
            f[0] = GSL_MAX(f[1] * (1 - step), fmin);
            m[0] = -neg_mag(f[0], o);
        }
        if (o->status)
            return o->status;
    }
    if (m[1] > m[0] && m[1] > m[2])
        return refine_bracket(o, mz, f[0], m[0], f[1], m[1], f[2], m[2], pk);
    int e = m[0] > m[2] ? 0 : 2; /* an end of the range */
    if (m[e] > pk->peak) {
        pk->peak = m[e];
        pk->freq_hz = f[e];
        pk->edge = 1;
    }
    return WC_OK;
}

int wc_peaks_workspace_alloc(const wc_model_t *model, size_t ngrid,
                             wc_peaks_workspace_t **out)
{
    wc_peaks_workspace_t *w = calloc(1, sizeof *w);
    *out = NULL;
    if (!w)
        return wc_error(WC_EFAIL, "out of memory");
    w->nseries = wc_peaks_count(model);
    w->ngrid = ngrid;
    size_t cells = w->nseries * ngrid;
    w->mag = malloc((cells > 0 ? cells : 1) * sizeof *w->mag);
    w->Y = gsl_vector_complex_alloc(model->n_mass);
    w->mz = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
    if (!w->mag || !w->Y || !w->mz) {
        wc_peaks_workspace_free(w);
        return wc_error(WC_EFAIL, "out of memory");
    }
    *out = w;
    return WC_OK;
}

void wc_peaks_workspace_free(wc_peaks_workspace_t *w)
{
    if (!w)
        return;
    free(w->mag);
    gsl_vector_complex_free(w->Y);
    if (w->mz)
        gsl_min_fminimizer_free(w->mz);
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

/* Index of the largest of m[0..n-1] (the first of equals). */
static size_t grid_best(const double *m, size_t n)
{
    size_t best = 0;
    for (size_t k = 1; k < n; k++)
        if (m[k] > m[best])
            best = k;
    return best;
}

int wc_peaks_find_ws(wc_frf_t *frf, const wc_model_t *model,
                     const wc_grid_t *grid, wc_peaks_workspace_t *w,
                     size_t first, size_t count, wc_peak_t *out)
{
    size_t n = grid->n;
    gsl_vector_complex *Y = w->Y;
    objective_t o = {frf, model, 0, Y, WC_OK};
    int status;
    if (n > w->ngrid || first + count > w->nseries)
        return wc_error(WC_EFAIL, "peak workspace too small");
    if ((status = scan(frf, model, grid, w, first, count)))
        return status;
    for (size_t s = 0; s < count; s++) {
        const double *m = w->mag + s * n;
        size_t best = grid_best(m, n);
        out[s].peak = m[best];
        out[s].freq_hz = grid->f[best];
        out[s].edge = (best == 0 || best == n - 1);
        o.series = first + s;
        if (!out[s].edge &&
            (status = refine(&o, w->mz, grid, best, m, &out[s])))
            return status;
        if ((status = wc_frf_eval(frf, out[s].freq_hz, Y)))
            return status;
        out[s].peak = wc_series_value(model, first + s, Y, &out[s].phase_deg);
    }
    return WC_OK;
}

int wc_peaks_find(wc_frf_t *frf, const wc_model_t *model,
                  const wc_grid_t *grid, wc_peak_t *out)
{
    wc_peaks_workspace_t *w = NULL;
    wc_modes_t *md = NULL;
    wc_damped_mode_t *dm = NULL;
    size_t ndm = 0, n = grid->n;
    int status = wc_peaks_workspace_alloc(model, n, &w);
    if (status)
        goto cleanup;
    /* the resonances: under-damped complex modes (undamped ones are
       infinite: wc_peaks_undamped); a model whose complex modes cannot be
       computed is searched from its grid maxima */
    const wc_system_t *sys = frf->sys;
    if (wc_modes_alloc(sys->n, &md) == WC_OK &&
        (dm = malloc(2 * sys->n * sizeof *dm)) != NULL &&
        wc_modes_damped(md, sys) == WC_OK)
        wc_modes_damped_summary(md, dm, &ndm);
    wc_error_clear();
    objective_t o = {frf, model, 0, w->Y, WC_OK};
    if ((status = scan(frf, model, grid, w, 0, w->nseries)))
        goto cleanup;
    double fmin = grid->f[0], fmax = grid->f[n - 1];
    for (size_t s = 0; s < w->nseries; s++) {
        const double *m = w->mag + s * n;
        size_t best = grid_best(m, n);
        out[s].peak = m[best];
        out[s].freq_hz = grid->f[best];
        out[s].edge = best == 0 || best == n - 1;
        out[s].undamped = 0;
        o.series = s;
        /* every interior grid maximum ... */
        for (size_t k = 1; k + 1 < n; k++)
            if (m[k] > m[k - 1] && m[k] > m[k + 1] &&
                (status = refine_bracket(&o, w->mz, grid->f[k - 1], m[k - 1],
                                         grid->f[k], m[k], grid->f[k + 1],
                                         m[k + 1], &out[s])))
                goto cleanup;
        /* ... and every resonance, however narrow against the grid */
        for (size_t j = 0; j < ndm; j++) {
            double fd = dm[j].damped_hz;
            if (!dm[j].underdamped || !(dm[j].zeta >= 1e-12) || !(fd > fmin) ||
                !(fd < fmax))
                continue;
            if ((status = climb(&o, w->mz, fd, GSL_MAX(0.1 * dm[j].zeta, 1e-13),
                                fmin, fmax, &out[s])))
                goto cleanup;
        }
        if ((status = wc_frf_eval(frf, out[s].freq_hz, w->Y)))
            goto cleanup;
        out[s].peak = wc_series_value(model, s, w->Y, &out[s].phase_deg);
    }
cleanup:
    free(dm);
    wc_modes_free(md);
    wc_peaks_workspace_free(w);
    return status;
}

int wc_peaks_local(wc_frf_t *frf, const wc_model_t *model,
                   wc_peaks_workspace_t *w, size_t s, double f0, double fmin,
                   double fmax, wc_peak_t *out)
{
    objective_t o = {frf, model, s, w->Y, WC_OK};
    double f[3], m[3], step = 0.01;
    int status;
    wc_grid_t g = {3, f};
    f[1] = GSL_MIN(GSL_MAX(f0, fmin), fmax);
    for (int k = 0; k < 3; k++) {
        if (k != 1)
            f[k] = GSL_MIN(GSL_MAX(f[1] * (k ? 1 + step : 1 - step), fmin), fmax);
        if ((status = wc_frf_eval(frf, f[k], w->Y)))
            return status;
        m[k] = wc_series_value(model, s, w->Y, NULL);
    }
    /* walk uphill, doubling the step, until the middle point is highest */
    for (int it = 0; it < 200 && !(m[1] >= m[0] && m[1] >= m[2]); it++) {
        int up = m[2] > m[0];
        if ((up && f[2] >= fmax) || (!up && f[0] <= fmin))
            break;
        step *= 1.5;
        if (up) {
            f[0] = f[1], m[0] = m[1], f[1] = f[2], m[1] = m[2];
            f[2] = GSL_MIN(f[1] * (1 + step), fmax);
            if ((status = wc_frf_eval(frf, f[2], w->Y)))
                return status;
            m[2] = wc_series_value(model, s, w->Y, NULL);
        } else {
            f[2] = f[1], m[2] = m[1], f[1] = f[0], m[1] = m[0];
            f[0] = GSL_MAX(f[1] * (1 - step), fmin);
            if ((status = wc_frf_eval(frf, f[0], w->Y)))
                return status;
            m[0] = wc_series_value(model, s, w->Y, NULL);
        }
    }
    int best = m[0] > m[1] ? (m[0] > m[2] ? 0 : 2) : (m[1] >= m[2] ? 1 : 2);
    out->peak = m[best];
    out->freq_hz = f[best];
    out->edge = best != 1;
    if (!out->edge && (status = refine(&o, w->mz, &g, 1, m, out)))
        return status;
    if ((status = wc_frf_eval(frf, out->freq_hz, w->Y)))
        return status;
    out->peak = wc_series_value(model, s, w->Y, &out->phase_deg);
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
