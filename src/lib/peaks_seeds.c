/* peaks_seeds.c: where a resonance may be narrower than the grid
 * resolves: the seeds of wcfit's peak search (see peaks.h).  A lightly
 * damped undamped mode is seeded at its damped frequency, with its modal
 * damping u^T C u (the springpots as the dashpots equal to them there);
 * a ratio's denominator's lightly damped zeros likewise (zeros.h).  And
 * the undamped resonances in range, which no damping bounds: the series
 * they make infinite. */
#include "peaks.h"

#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_math.h>
#include <math.h>

#include "error.h"
#include "modes.h"
#include "simd_internal.h"
#include "zeros.h"

/* The grid step around f Hz (grid of at least 2 points, f inside it): the
 * interval that an equal spacing puts f in when it holds f (at once, on
 * an equally spaced grid), else by bisection. */
static double local_step(const wc_grid_t *g, double f)
{
    size_t lo = 0, hi = g->n - 1;
    double u = (f - g->f[0]) / (g->f[hi] - g->f[0]) * (double) hi;
    if (u >= 0 && u < hi) {
        size_t i = (size_t) u;
        if (g->f[i] <= f && f < g->f[i + 1])
            return g->f[i + 1] - g->f[i];
    }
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
    if (!(hz > fmin && hz < fmax) || !(zeta >= 1e-12) || w->nseed >= w->seedcap)
        return;
    if (!(2 * zeta * hz < WC_PEAKS_SEED_WIDTH * local_step(grid, hz)))
        return; /* the grid resolves it */
    w->seed[w->nseed].hz = hz;
    w->seed[w->nseed].width = zeta;
    w->nseed++;
}

/* d[j - j0] = u^T C u for the columns j0 <= j < j1 of U: over the links
 * when sys has its pattern (mode-innermost loops, contiguous in U). */
static void modal_damping(const wc_system_t *sys, const gsl_matrix *U, size_t j0,
                          size_t j1, double *d)
{
    size_t n = sys->n, ut = U->tda, ct = sys->C->tda, nj = j1 - j0;
    const double *C = sys->C->data, *u = U->data + j0;
    const wc_elim_t *e = sys->elim;
    for (size_t j = 0; j < nj; j++)
        d[j] = 0;
    for (size_t a = 0; a < n; a++) {
        const double *ua = u + a * ut;
        wci_add_products(d, C[a * ct + a], ua, ua, nj);
        if (!e) /* dense: every pair */
            for (size_t b = a + 1; b < n; b++) {
                double c2 = 2 * C[a * ct + b];
                if (c2 != 0)
                    wci_add_products(d, c2, ua, u + b * ut, nj);
            }
    }
    if (e)
        for (size_t k = 0; k < n; k++)
            for (size_t t = e->colptr[k]; t < e->colptr[k + 1]; t++) {
                size_t a = e->perm[k], b = e->perm[e->rowind[t]];
                wci_add_products(d, 2 * C[a * ct + b], u + a * ut, u + b * ut, nj);
            }
}

/* The springpots' part of mode j's modal damping at its frequency omega:
 * each as the dashpot that dissipates as much there, Im z / omega = c
 * omega^(alpha-1) sin(pi alpha / 2), times (u_a - u_b)^2. */
static double pot_damping(const wc_system_t *sys, const gsl_matrix *U, size_t j, double omega)
{
    double d = 0;
    for (size_t t = 0; t < sys->npot; t++) {
        const wc_springpot_t *p = &sys->pot[t];
        double du = gsl_matrix_get(U, p->a, j) - (p->b == WC_GROUND ? 0 : gsl_matrix_get(U, p->b, j));
        d += GSL_IMAG(wc_springpot_z(p->c, p->alpha, omega)) / omega * du * du;
    }
    return d;
}

/* The frequency, Hz, of relaxed mode j (f0, Hz; mass-normalised shape U's
 * column j) with the springpots' storage stiffness Re c (i w)^alpha at that
 * frequency added: the fixed point of w^2 = w0^2 + sum Re z(w) du^2 (exact
 * where the springpots move no other mode, as for one mass; first order in
 * their storage otherwise).  A springpot whose loss is below the damping
 * threshold acts as a spring of about c: its undamped resonance is here,
 * not at the relaxed model's. */
static double pot_shifted_hz(const wc_system_t *sys, const gsl_matrix *U, size_t j, double f0)
{
    double w0 = 2 * M_PI * f0, w = w0;
    for (int it = 0; it < 100; it++) {
        double w2 = w0 * w0;
        for (size_t t = 0; t < sys->npot; t++) {
            const wc_springpot_t *p = &sys->pot[t];
            double du = gsl_matrix_get(U, p->a, j) - (p->b == WC_GROUND ? 0 : gsl_matrix_get(U, p->b, j));
            w2 += GSL_REAL(wc_springpot_z(p->c, p->alpha, w)) * du * du;
        }
        double wn = sqrt(GSL_MAX(w2, 0.0));
        int done = fabs(wn - w) <= 1e-15 * wn;
        w = wn;
        if (done)
            break;
    }
    return w / (2 * M_PI);
}

/* The zeros of each denominator's response in the grid's range as
 * seeds: a ratio series peaks there (its poles; the system's cancel).  An
 * undamped zero (zeta below 1e-12) is seeded at 1e-12, where the climb
 * from it finds |T| beyond WC_PEAKS_UNBOUNDED, or the finite value where
 * the numerator vanishes too.  Springpots enter at the range's geometric
 * middle (estimates, which the climb corrects). */
static int zero_seeds(wc_peaks_workspace_t *w, const wc_system_t *sys, const wc_grid_t *grid,
                      int exact)
{
    w->have_zeros = 0;
    if (!w->nden || sys->n > WC_PEAKS_COMPLEX_MAX || grid->n < 3)
        return WC_OK;
    double fmin = grid->f[0], fmax = grid->f[grid->n - 1];
    double wref = 2 * M_PI * sqrt(GSL_MAX(fmin, 1e-3 * fmax) * fmax);
    for (size_t k = 0; k < w->nden; k++) {
        wc_zeros_t *z = w->zeros[k];
        int status = exact ? wc_zeros_compute(z, sys, w->den[k], wref)
                           : wc_zeros_undamped(z, sys, w->den[k], 2 * M_PI * fmin,
                                               2 * M_PI * fmax);
        if (status)
            return status;
        for (size_t j = 0; j < z->nz; j++) {
            gsl_complex s = gsl_vector_complex_get(z->s, j);
            double mag = gsl_complex_abs(s), hz = GSL_IMAG(s) / (2 * M_PI);
            double zeta = mag > 0 ? fabs(GSL_REAL(s)) / mag : 1;
            add_seed(w, grid, hz, GSL_MAX(zeta, 1e-12));
        }
    }
    w->have_zeros = 1;
    return WC_OK;
}

int wc_peaks_seeds(wc_peaks_workspace_t *w, const wc_system_t *sys,
                   const wc_grid_t *grid, int use_complex,
                   const wc_modes_t *undamped)
{
    size_t n = sys->n;
    w->nseed = 0;
    w->seed_modes = NULL;
    int status = zero_seeds(w, sys, grid, use_complex);
    if (status)
        return status;
    for (size_t j = 0; j < n; j++)
        w->mdamp[j] = GSL_NAN;
    if (use_complex && n <= WC_PEAKS_COMPLEX_MAX && grid->n >= 3) {
        size_t ndm = 0;
        if (wc_modes_damped(w->modes, sys) == WC_OK) {
            wc_modes_damped_summary(w->modes, w->dm, &ndm);
            for (size_t j = 0; j < ndm; j++)
                if (w->dm[j].underdamped)
                    add_seed(w, grid, w->dm[j].damped_hz, w->dm[j].zeta);
        }
        wc_error_clear();
    }
    const wc_modes_t *md = undamped ? undamped : w->modes;
    if (!undamped && wc_modes_undamped(w->modes, sys)) {
        wc_error_clear(); /* no undamped modes (K singular): grid only */
        return WC_OK;
    }
    /* the relaxed model's modes (nm of them: branch nodes are condensed,
       their rows recovered, so u^T C u has the branches' dampers); a mode
       that no branch or springpot moves is exactly one of this model */
    size_t nmode = md->nm, j0 = 0, j1 = nmode;
    w->seed_modes = md;
    if (grid->n < 3)
        return WC_OK;
    /* the modes inside the grid's range only (ascending frequencies; the
       others' mdamp stays NaN, which wc_peaks_mark_undamped computes) */
    while (j0 < nmode && !(gsl_vector_get(md->freq_hz, j0) > grid->f[0]))
        j0++;
    while (j1 > j0 && !(gsl_vector_get(md->freq_hz, j1 - 1) < grid->f[grid->n - 1]))
        j1--;
    modal_damping(sys, md->U, j0, j1, w->mdamp + j0);
    /* springpots (no damped modes to seed from): their damping at each
       mode's frequency, so that a lightly damped mode elsewhere is seeded */
    for (size_t j = j0; j < j1 && sys->npot; j++)
        w->mdamp[j] += pot_damping(sys, md->U, j, 2 * M_PI * gsl_vector_get(md->freq_hz, j));
    for (size_t j = j0; j < j1; j++) {
        double f = gsl_vector_get(md->freq_hz, j), omega = 2 * M_PI * f;
        if (!(f > grid->f[0] && f < grid->f[grid->n - 1]))
            continue;
        double zeta = w->mdamp[j] / (2 * omega);
        add_seed(w, grid, f * sqrt(GSL_MAX(1 - zeta * zeta, 0.0)), zeta);
    }
    return WC_OK;
}

int wc_peaks_mark_undamped(const wc_modes_t *md, const wc_system_t *sys,
                           const double *modal_d, const wc_series_t *ser,
                           size_t count, double fmin, double fmax, wc_peak_t *out,
                           size_t *modes_hit, double *first_hz)
{
    size_t n = sys->n;
    *modes_hit = 0;
    *first_hz = 0;
    for (size_t j = 0; j < md->nm; j++) { /* see wc_peaks_seeds */
        double f = gsl_vector_get(md->freq_hz, j), w = 2 * M_PI * f;
        if (!(w > 0) || (!sys->npot && !(f >= fmin && f <= fmax)))
            continue;
        double utcu;
        if (modal_d && !isnan(modal_d[j]))
            utcu = modal_d[j];
        else {
            modal_damping(sys, md->U, j, j + 1, &utcu);
            utcu += pot_damping(sys, md->U, j, w);
        }
        double force = 0, fscale = 0, umax = 0;
        if (!(utcu / (2 * w) <= 1e-12))
            continue; /* damped */
        for (size_t a = 0; a < n; a++) {
            double ua = gsl_matrix_get(md->U, a, j);
            force += gsl_vector_get(sys->kg, a) * ua;
            fscale += fabs(gsl_vector_get(sys->kg, a) * ua);
            umax = GSL_MAX(umax, fabs(ua));
        }
        if (!(utcu / (2 * w) <= 1e-12) || !(fabs(force) > 1e-9 * fscale))
            continue; /* damped, or not excited from the ground */
        if (sys->npot) { /* the springpots' storage stiffens the mode */
            f = pot_shifted_hz(sys, md->U, j, f);
            if (!(f >= fmin && f <= fmax))
                continue;
        }
        if ((*modes_hit)++ == 0 || f < *first_hz)
            *first_hz = f;
        for (size_t s = 0; s < count; s++) {
            size_t num = ser[s].num, den = ser[s].den;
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
    return WC_OK;
}

int wc_peaks_undamped(const wc_model_t *model, const wc_system_t *sys,
                      double fmin, double fmax, wc_peak_t *out,
                      size_t *modes_hit, double *first_hz)
{
    size_t ns = wc_series_count(model);
    wc_modes_t *md = NULL;
    wc_series_t *ser = wc_malloc_n(ns, 1, sizeof *ser);
    int status = ser ? wc_modes_alloc(sys->n, &md) : wc_error(WC_EFAIL, "out of memory");
    *modes_hit = 0;
    *first_hz = 0;
    if (status || (status = wc_modes_undamped(md, sys)))
        goto cleanup;
    for (size_t s = 0; s < ns; s++)
        ser[s] = wc_series_of(model, s);
    status = wc_peaks_mark_undamped(md, sys, NULL, ser, ns, fmin, fmax, out, modes_hit,
                                    first_hz);
cleanup:
    free(ser);
    wc_modes_free(md);
    return status;
}
