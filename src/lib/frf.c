/* frf.c: frequency response of a lumped model, by direct solution or by
 * complex-mode superposition.
 *
 * Modal method: for symmetric M, C, K with 2n simple eigenpairs (l_j, x_j)
 * of Q(l) = l^2 M + l C + K, the right and left eigenvectors coincide and
 *   Z(w)^-1 = Q(iw)^-1 = sum_j x_j x_j^T / (a_j (iw - l_j)),
 *   a_j = x_j^T (2 l_j M + C) x_j
 * (Foss, J. Appl. Mech. 25, 1958; Tisseur & Meerbergen, SIAM Review 43(2),
 * 2001, eq. 3.13), so Y/y0 = sum_j x_j (p_j + iw q_j) / (iw - l_j) with
 * p_j = x_j^T kg / a_j, q_j = x_j^T cg / a_j: O(n) per mode and frequency.
 * This keeps the full (non-proportional) damping; truncating U^T C U to its
 * diagonal would halve this model's peaks. */
#include "frf.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_permutation.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"
#include "error.h"
#include "modes.h"

/* ---- direct ---------------------------------------------------------- */

typedef struct {
    wc_impedance_t *imp;
} direct_state_t;

static int direct_alloc(void *vs, size_t n)
{
    direct_state_t *s = vs;
    return wc_impedance_alloc(n, &s->imp);
}

static void direct_free(void *vs)
{
    direct_state_t *s = vs;
    wc_impedance_free(s->imp);
}

static int direct_init(void *vs, const wc_system_t *sys)
{
    (void) vs;
    (void) sys;
    return WC_OK;
}

static int direct_eval(void *vs, const wc_system_t *sys, double omega,
                       gsl_vector_complex *Y)
{
    direct_state_t *s = vs;
    int status = wc_impedance_factor(s->imp, sys, omega);
    if (!status)
        status = wc_impedance_solve(s->imp, s->imp->F, Y);
    return status;
}

static const wc_frf_type direct_type = {"direct", sizeof(direct_state_t),
                                        direct_alloc, direct_init,
                                        direct_eval, direct_free};

/* ---- modal (complex modes) ------------------------------------------- */

/* Per mode j, pack[j * (6 + 2n) + ...] holds Re, Im of l_j, p_j, q_j, then
 * of x_j (n entries): the evaluation loop reads one contiguous block. */
#define PACK_STRIDE(n) (6 + 2 * (n))

typedef struct {
    wc_modes_t *modes;
    double *pack;              /* 2n * PACK_STRIDE(n) */
    gsl_vector_complex *Ywork; /* n, for modal_verify */
    gsl_vector_complex *Yref;  /* n: the direct solution, for modal_verify */
    wc_impedance_t *imp;       /* the direct solver: verify, fall back */
    double *inva;              /* 2n complex 1/a_j, a_j = x^T (2 l M + C) x */
    double *res, *cor;         /* 2n doubles each: residual, correction */
    double *xabs;              /* 2n x n: |x_ij|, mode j's block */
    double *terms;             /* n: sum over modes of |term|, per mass */
    size_t fallbacks;          /* evaluations solved directly */
    int always_refine;         /* the plain expansion failed its check */
} modal_state_t;

static int modal_alloc(void *vs, size_t n)
{
    modal_state_t *s = vs;
    int status = wc_modes_alloc(n, &s->modes);
    if (status)
        return status;
    if ((status = wc_impedance_alloc(n, &s->imp)))
        return status;
    s->pack = wc_malloc_n(2 * n, PACK_STRIDE(n), sizeof *s->pack);
    s->Ywork = gsl_vector_complex_alloc(n);
    s->Yref = gsl_vector_complex_alloc(n);
    s->inva = wc_malloc_n(4, n, sizeof *s->inva);
    s->res = wc_malloc_n(2, n, sizeof *s->res);
    s->cor = wc_malloc_n(2, n, sizeof *s->cor);
    s->xabs = wc_malloc_n(2 * n, n, sizeof *s->xabs);
    s->terms = wc_malloc_n(n, 1, sizeof *s->terms);
    return (s->pack && s->Ywork && s->Yref && s->inva && s->res && s->cor &&
            s->xabs && s->terms)
               ? WC_OK
               : wc_error(WC_EFAIL, "out of memory");
}

static void modal_free(void *vs)
{
    modal_state_t *s = vs;
    wc_modes_free(s->modes);
    free(s->pack);
    gsl_vector_complex_free(s->Ywork);
    gsl_vector_complex_free(s->Yref);
    wc_impedance_free(s->imp);
    free(s->inva);
    free(s->res);
    free(s->cor);
    free(s->xabs);
    free(s->terms);
}

static int modal_eval(void *vs, const wc_system_t *sys, double omega,
                      gsl_vector_complex *Y);

/* The smallest relative gap |l_j - l_k| / |l_j| between the complex
 * eigenvalues (k != j, not its conjugate pair). */
static double min_gap(const wc_modes_t *m, size_t n)
{
    double gap = GSL_POSINF;
    for (size_t j = 0; j < 2 * n; j++) {
        gsl_complex a = gsl_vector_complex_get(m->lambda, j);
        for (size_t k = j + 1; k < 2 * n; k++) {
            gsl_complex b = gsl_vector_complex_get(m->lambda, k);
            double d = gsl_complex_abs(gsl_complex_sub(a, b)),
                   r = GSL_MAX(gsl_complex_abs(a), gsl_complex_abs(b));
            if (r > 0)
                gap = GSL_MIN(gap, d / r);
        }
    }
    return gap;
}

/* What makes the expansion fail: nearly repeated modes when their gap is
 * small, else cancellation among the modal terms. */
static const char *modal_cause(const modal_state_t *s, size_t n, char *buf,
                               size_t len)
{
    double gap = min_gap(s->modes, n);
    if (gap < 1e-6)
        snprintf(buf, len, "nearly repeated complex modes (relative gap %.2g)",
                 gap);
    else
        snprintf(buf, len, "its modal terms cancel (the modes are %.2g apart, "
                 "not repeated)", gap);
    return buf;
}

/* A posteriori check of the expansion at each resonance |l_j|, component by
 * component: the refined modal Y must agree with the direct solution of
 * Z Y = F to 1e-9 relative in every mass (an absolute floor of 1e-13 of
 * the largest), so a small component that lost its digits to
 * cancellation is noticed, not just a small backward error overall. */
static int modal_verify(modal_state_t *s, const wc_system_t *sys)
{
    size_t n = sys->n;
    gsl_vector_complex *Y = s->Ywork, *R = s->Yref;
    char cause[160];
    int status;
    for (size_t j = 0; j < 2 * n; j++) {
        gsl_complex l = gsl_vector_complex_get(s->modes->lambda, j);
        double omega = gsl_complex_abs(l);
        if (!(omega > 0) || GSL_IMAG(l) == 0)
            continue; /* the resonances: complex pairs */
        if ((status = modal_eval(s, sys, omega, Y)))
            return status;
        status = wc_impedance_factor(s->imp, sys, omega);
        if (status == WC_OK)
            status = wc_impedance_solve(s->imp, s->imp->F, R);
        if (status)
            return status;
        double ymax = 0, worst = 0;
        size_t at = 0;
        for (size_t i = 0; i < n; i++)
            ymax = GSL_MAX(ymax, gsl_complex_abs(gsl_vector_complex_get(R, i)));
        for (size_t i = 0; i < n; i++) {
            gsl_complex y = gsl_vector_complex_get(Y, i), r = gsl_vector_complex_get(R, i);
            double e = gsl_complex_abs(gsl_complex_sub(y, r)) /
                       GSL_MAX(gsl_complex_abs(r), 1e-13 * ymax);
            if (!isfinite(gsl_complex_abs(y)))
                e = GSL_POSINF;
            if (!(e <= worst)) {
                worst = e;
                at = i;
            }
        }
        if (!(worst < 1e-9)) {
            char err[32];
            if (isfinite(worst))
                snprintf(err, sizeof err, "%.2g", worst);
            else
                snprintf(err, sizeof err, "infinitely");
            return wc_error(WC_EFAIL,
                            "modal superposition is inaccurate at %.6g Hz: mass "
                            "%zu is off the direct solution by %s relative, "
                            "because %s: use the direct method",
                            omega / (2 * M_PI), at + 1, err,
                            modal_cause(s, n, cause, sizeof cause));
        }
    }
    return WC_OK;
}

static int modal_init(void *vs, const wc_system_t *sys)
{
    modal_state_t *s = vs;
    size_t n = sys->n;
    if (sys->nm < n || sys->npot)
        return wc_error(WC_EINPUT, "the modal method takes springs and dampers "
                        "only, not zener, maxwell or fractional links (their internal "
                        "state, or none finite): use the direct method");
    int status = wc_modes_damped(s->modes, sys);
    if (status)
        return status;
    /* nearly repeated eigenvalues: the expansion's terms grow as 1/gap and
     * cancel; refuse rather than lean on the fallback at every frequency */
    double gap = min_gap(s->modes, n);
    if (gap < 1e-6)
        return wc_error(WC_EFAIL,
                        "modal superposition needs distinct complex modes; "
                        "these are nearly repeated (relative gap %.2g, e.g. "
                        "critical damping): use the direct method",
                        gap);
    for (size_t j = 0; j < 2 * n; j++) {
        gsl_complex l = gsl_vector_complex_get(s->modes->lambda, j);
        gsl_complex a = GSL_COMPLEX_ZERO, b1 = GSL_COMPLEX_ZERO,
                    b2 = GSL_COMPLEX_ZERO;
        double xx = 0; /* sum |x_i| |((2 l M + C) x)_i|-scale: the size of a */
        for (size_t i = 0; i < n; i++) {
            gsl_complex xi = gsl_matrix_complex_get(s->modes->V, i, j);
            gsl_complex row = GSL_COMPLEX_ZERO; /* ((2 l M + C) x)_i */
            double rowabs = 0;
            for (size_t k = 0; k < n; k++) {
                gsl_complex q = gsl_complex_add_real(
                    gsl_complex_mul_real(l, 2 * gsl_matrix_get(sys->M, i, k)),
                    gsl_matrix_get(sys->C, i, k));
                gsl_complex xk = gsl_matrix_complex_get(s->modes->V, k, j);
                row = gsl_complex_add(row, gsl_complex_mul(q, xk));
                rowabs += gsl_complex_abs(q) * gsl_complex_abs(xk);
            }
            a = gsl_complex_add(a, gsl_complex_mul(xi, row));
            xx += gsl_complex_abs(xi) * rowabs;
            b1 = gsl_complex_add(b1, gsl_complex_mul_real(xi, gsl_vector_get(sys->kg, i)));
            b2 = gsl_complex_add(b2, gsl_complex_mul_real(xi, gsl_vector_get(sys->cg, i)));
        }
        /* a_j = x^T Q'(l) x vanishes for a defective (repeated) eigenvalue;
         * measured against the sum of the sizes of its terms, which does not
         * depend on how the masses and stiffnesses are scaled */
        if (!(gsl_complex_abs(a) > 1e-10 * xx)) { /* the gap was checked */
            char cause[160];
            return wc_error(WC_EFAIL,
                            "complex mode %zu (eigenvalue %g%+gi) cannot be "
                            "normalised (x^T (2 l M + C) x is %.2g of its "
                            "terms): %s; use the direct method",
                            j + 1, GSL_REAL(l), GSL_IMAG(l),
                            xx > 0 ? gsl_complex_abs(a) / xx : 0.0,
                            modal_cause(s, n, cause, sizeof cause));
        }
        double *pk = s->pack + j * PACK_STRIDE(n);
        gsl_complex p = gsl_complex_div(b1, a), q = gsl_complex_div(b2, a);
        gsl_complex ia = gsl_complex_inverse(a);
        s->inva[2 * j] = GSL_REAL(ia);
        s->inva[2 * j + 1] = GSL_IMAG(ia);
        pk[0] = GSL_REAL(l);
        pk[1] = GSL_IMAG(l);
        pk[2] = GSL_REAL(p);
        pk[3] = GSL_IMAG(p);
        pk[4] = GSL_REAL(q);
        pk[5] = GSL_IMAG(q);
        for (size_t i = 0; i < n; i++) {
            gsl_complex xi = gsl_matrix_complex_get(s->modes->V, i, j);
            pk[6 + 2 * i] = GSL_REAL(xi);
            pk[7 + 2 * i] = GSL_IMAG(xi);
            s->xabs[j * n + i] = gsl_complex_abs(xi);
        }
    }
    /* a well-conditioned model keeps the plain expansion where its terms do
       not cancel; one whose plain expansion misses at a resonance (badly
       scaled modes) is refined at every frequency, and checked again */
    s->always_refine = 0;
    if (modal_verify(s, sys) == WC_OK)
        return WC_OK;
    s->always_refine = 1;
    return modal_verify(s, sys);
}

/* Y = sum_j x_j (p_j + i w q_j) / (i w - l_j): the expansion for the ground
 * forcing F = kg + i w cg; terms[i] gets the sum of the terms' sizes,
 * which bounds the rounding error of Y_i (a few eps times it). */
static void modal_expand(modal_state_t *s, size_t n, double omega,
                         gsl_vector_complex *Y)
{
    size_t m = 2 * n, ys = 2 * Y->stride;
    double *y = Y->data, *terms = s->terms;
    for (size_t i = 0; i < n; i++) {
        y[i * ys] = y[i * ys + 1] = 0.0;
        terms[i] = 0.0;
    }
    for (size_t j = 0; j < m; j++) {
        const double *pk = s->pack + j * PACK_STRIDE(n), *x = pk + 6;
        /* coef = (p + i w q) / (i w - l), in real arithmetic */
        double nr = pk[2] - omega * pk[5], ni = pk[3] + omega * pk[4];
        double dr = -pk[0], di = omega - pk[1], d2 = dr * dr + di * di;
        double cr = (nr * dr + ni * di) / d2, ci = (ni * dr - nr * di) / d2;
        double ca = fabs(cr) + fabs(ci);
        const double *xa = s->xabs + j * n;
        for (size_t i = 0; i < n; i++) {
            y[i * ys] += x[2 * i] * cr - x[2 * i + 1] * ci;
            y[i * ys + 1] += x[2 * i] * ci + x[2 * i + 1] * cr;
            terms[i] += xa[i] * ca;
        }
    }
}

/* The expansion applied to any forcing r (n complex, interleaved): out =
 * sum_j x_j (x_j^T r) / (a_j (i w - l_j)). */
static void modal_apply(const modal_state_t *s, size_t n, double omega,
                        const double *r, double *out)
{
    for (size_t i = 0; i < 2 * n; i++)
        out[i] = 0.0;
    for (size_t j = 0; j < 2 * n; j++) {
        const double *pk = s->pack + j * PACK_STRIDE(n), *x = pk + 6;
        double tr = 0, ti = 0; /* x^T r */
        for (size_t i = 0; i < n; i++) {
            tr += x[2 * i] * r[2 * i] - x[2 * i + 1] * r[2 * i + 1];
            ti += x[2 * i] * r[2 * i + 1] + x[2 * i + 1] * r[2 * i];
        }
        double ar = s->inva[2 * j], ai = s->inva[2 * j + 1];
        double nr = tr * ar - ti * ai, ni = tr * ai + ti * ar;
        double dr = -pk[0], di = omega - pk[1], d2 = dr * dr + di * di;
        double cr = (nr * dr + ni * di) / d2, ci = (ni * dr - nr * di) / d2;
        for (size_t i = 0; i < n; i++) {
            out[2 * i] += x[2 * i] * cr - x[2 * i + 1] * ci;
            out[2 * i + 1] += x[2 * i] * ci + x[2 * i + 1] * cr;
        }
    }
}

/* The expansion; where its terms cancel (their sizes sum to over 1e3 times
 * a component: the component may have lost more than about 1e-10 of its
 * value to the rounding of the terms and of the modes), one step of iterative
 * refinement with the expansion as the approximate inverse (Wilkinson;
 * Higham, Accuracy and Stability of Numerical Algorithms, 2nd ed., ch. 12):
 * r = F - Z Y, Y += H r.  The correction measures each component's error:
 * a small component that lost its digits gets them back, and where the
 * correction is over 1e-3 of a component the frequency is solved directly
 * instead (counted in fallbacks). */
static int modal_eval(void *vs, const wc_system_t *sys, double omega,
                      gsl_vector_complex *Y)
{
    modal_state_t *s = vs;
    size_t n = sys->n, ys = 2 * Y->stride;
    double *y = Y->data, w2 = omega * omega, ymax = 0, est = 0;
    int cancel = 0;
    modal_expand(s, n, omega, Y);
    for (size_t i = 0; i < n; i++)
        ymax = GSL_MAX(ymax, fabs(y[i * ys]) + fabs(y[i * ys + 1]));
    for (size_t i = 0; i < n && !cancel; i++)
        cancel = !(s->terms[i] <= 1e3 * GSL_MAX(fabs(y[i * ys]) + fabs(y[i * ys + 1]),
                                                1e-13 * ymax));
    if (!cancel && !s->always_refine)
        return WC_OK;
    for (size_t i = 0; i < n; i++) {
        const double *K = gsl_matrix_const_ptr(sys->K, i, 0);
        const double *M = gsl_matrix_const_ptr(sys->M, i, 0);
        const double *C = gsl_matrix_const_ptr(sys->C, i, 0);
        double rr = gsl_vector_get(sys->kg, i), ri = omega * gsl_vector_get(sys->cg, i);
        for (size_t k = 0; k < n; k++) {
            double zr = K[k] - w2 * M[k], zi = omega * C[k];
            double yr = y[k * ys], yi = y[k * ys + 1];
            rr -= zr * yr - zi * yi;
            ri -= zr * yi + zi * yr;
        }
        s->res[2 * i] = rr;
        s->res[2 * i + 1] = ri;
    }
    ymax = 0;
    for (size_t i = 0; i < n; i++)
        ymax = GSL_MAX(ymax, hypot(y[i * ys], y[i * ys + 1]));
    modal_apply(s, n, omega, s->res, s->cor);
    for (size_t i = 0; i < n; i++) {
        double d = hypot(s->cor[2 * i], s->cor[2 * i + 1]);
        est = GSL_MAX(est, d / GSL_MAX(hypot(y[i * ys], y[i * ys + 1]), 1e-13 * ymax));
        y[i * ys] += s->cor[2 * i];
        y[i * ys + 1] += s->cor[2 * i + 1];
    }
    if (!(est <= 1e-3)) {
        int status = wc_impedance_factor(s->imp, sys, omega);
        if (!status)
            status = wc_impedance_solve(s->imp, s->imp->F, Y);
        s->fallbacks++;
        return status;
    }
    return WC_OK;
}

static const wc_frf_type modal_type = {"modal", sizeof(modal_state_t),
                                       modal_alloc, modal_init, modal_eval,
                                       modal_free};

/* ---- common ---------------------------------------------------------- */

const wc_frf_type *wc_frf_direct = &direct_type;
const wc_frf_type *wc_frf_modal = &modal_type;
const wc_frf_type *const wc_frf_types[] = {&direct_type, &modal_type, NULL};

const wc_frf_type *wc_frf_lookup(const char *name)
{
    for (size_t i = 0; wc_frf_types[i]; i++)
        if (strcmp(wc_frf_types[i]->name, name) == 0)
            return wc_frf_types[i];
    return NULL;
}

int wc_frf_alloc(const wc_frf_type *type, const wc_system_t *sys,
                 wc_frf_t **out)
{
    wc_frf_t *f = calloc(1, sizeof *f);
    int status;
    *out = NULL;
    if (!f || !(f->state = calloc(1, type->size))) {
        free(f);
        return wc_error(WC_EFAIL, "out of memory");
    }
    f->type = type;
    f->sys = sys;
    status = type->alloc(f->state, sys->n);
    if (!status)
        status = type->init(f->state, sys);
    if (status) {
        wc_frf_free(f);
        return status;
    }
    *out = f;
    return WC_OK;
}

int wc_frf_update(wc_frf_t *frf)
{
    return frf->type->init(frf->state, frf->sys);
}

int wc_frf_eval(wc_frf_t *frf, double freq_hz, gsl_vector_complex *Y)
{
    if (!(freq_hz > 0) || !gsl_finite(freq_hz))
        return wc_error(WC_EINPUT, "frequency must be > 0, got %s", WC_G(freq_hz));
    if (Y->size != frf->sys->n) /* with branch nodes, n_dof, not n_mass */
        return wc_error(WC_EFAIL, "response vector of %zu entries for a system of %zu "
                        "degrees of freedom", Y->size, frf->sys->n);
    return frf->type->eval(frf->state, frf->sys, 2 * M_PI * freq_hz, Y);
}

void wc_frf_free(wc_frf_t *frf)
{
    if (!frf)
        return;
    if (frf->state)
        frf->type->free(frf->state);
    free(frf->state);
    free(frf);
}

gsl_complex wc_frf_observable(const wc_observable_t *obs,
                              const gsl_vector_complex *Y)
{
    gsl_complex num = gsl_vector_complex_get(Y, obs->num);
    if (obs->den == WC_GROUND)
        return num;
    return gsl_complex_div(num, gsl_vector_complex_get(Y, obs->den));
}

double wc_phase_deg(gsl_complex z)
{
    double deg = gsl_complex_arg(z) * (180.0 / M_PI);
    /* (-180, 180]: a phase within 1e-9 degree of -180 would print as -180 */
    return deg <= -180.0 + 1e-9 ? 180.0 : deg;
}
