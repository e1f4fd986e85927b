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

#include "error.h"
#include "modes.h"

/* ---- impedance ------------------------------------------------------- */

int wc_impedance_alloc(size_t n, wc_impedance_t **out)
{
    wc_impedance_t *w = calloc(1, sizeof *w);
    *out = NULL;
    if (!w)
        return wc_error(WC_EFAIL, "out of memory");
    w->n = n;
    w->LU = gsl_matrix_complex_alloc(n, n);
    w->perm = gsl_permutation_alloc(n);
    w->F = gsl_vector_complex_alloc(n);
    if (!w->LU || !w->perm || !w->F) {
        wc_impedance_free(w);
        return wc_error(WC_EFAIL, "out of memory");
    }
    *out = w;
    return WC_OK;
}

void wc_impedance_free(wc_impedance_t *w)
{
    if (!w)
        return;
    gsl_matrix_complex_free(w->LU);
    gsl_permutation_free(w->perm);
    gsl_vector_complex_free(w->F);
    free(w);
}

int wc_impedance_factor(wc_impedance_t *w, const wc_system_t *sys,
                        double omega)
{
    size_t n = sys->n;
    int signum, status;
    double w2 = omega * omega, scale = 0;
    for (size_t i = 0; i < n; i++) {
        const double *K = gsl_matrix_const_ptr(sys->K, i, 0);
        const double *M = gsl_matrix_const_ptr(sys->M, i, 0);
        const double *C = gsl_matrix_const_ptr(sys->C, i, 0);
        double *z = (double *) gsl_matrix_complex_ptr(w->LU, i, 0), row = 0;
        for (size_t j = 0; j < n; j++) {
            z[2 * j] = K[j] - w2 * M[j];
            z[2 * j + 1] = omega * C[j];
            row += fabs(K[j]) + w2 * fabs(M[j]) + omega * fabs(C[j]);
        }
        scale = GSL_MAX(scale, row);
        gsl_vector_complex_set(
            w->F, i,
            gsl_complex_rect(gsl_vector_get(sys->kg, i),
                             omega * gsl_vector_get(sys->cg, i)));
    }
    w->omega = omega;
    status = gsl_linalg_complex_LU_decomp(w->LU, w->perm, &signum);
    if (status)
        return wc_error(WC_EFAIL, "LU factorisation failed at %g Hz: %s",
                        omega / (2 * M_PI), gsl_strerror(status));
    /* The smallest pivot against the scale of the terms that make Z: at an
     * undamped resonance K - w^2 M cancels and Z is singular. */
    double pmin = GSL_POSINF;
    for (size_t i = 0; i < n; i++)
        pmin = GSL_MIN(pmin, gsl_complex_abs(gsl_matrix_complex_get(w->LU, i, i)));
    if (!(pmin > WC_IMPEDANCE_RCOND * scale))
        return wc_error(WC_EFAIL,
                        "impedance matrix singular at %.10g Hz (condition "
                        "estimate %.2g): an undamped mode at that frequency?",
                        omega / (2 * M_PI), pmin > 0 ? scale / pmin : GSL_POSINF);
    return WC_OK;
}

int wc_impedance_solve(const wc_impedance_t *w, const gsl_vector_complex *b,
                       gsl_vector_complex *x)
{
    int status = gsl_linalg_complex_LU_solve(w->LU, w->perm, b, x);
    if (status)
        return wc_error(WC_EFAIL, "impedance matrix singular at %g Hz: %s",
                        w->omega / (2 * M_PI), gsl_strerror(status));
    return WC_OK;
}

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
} modal_state_t;

static int modal_alloc(void *vs, size_t n)
{
    modal_state_t *s = vs;
    int status = wc_modes_alloc(n, &s->modes);
    if (status)
        return status;
    s->pack = malloc(2 * n * PACK_STRIDE(n) * sizeof *s->pack);
    s->Ywork = gsl_vector_complex_alloc(n);
    return (s->pack && s->Ywork) ? WC_OK : wc_error(WC_EFAIL, "out of memory");
}

static void modal_free(void *vs)
{
    modal_state_t *s = vs;
    wc_modes_free(s->modes);
    free(s->pack);
    gsl_vector_complex_free(s->Ywork);
}

static int modal_eval(void *vs, const wc_system_t *sys, double omega,
                      gsl_vector_complex *Y);

/* A posteriori check of the expansion: at each |l_j| the modal Y must solve
 * Z Y = F with a backward error |Z Y - F| / (|Z| |Y| + |F|) (max norms)
 * below 1e-10.  Nearly repeated (defective) eigenvalues, for which the
 * expansion is ill-conditioned, fail here. */
static int modal_verify(modal_state_t *s, const wc_system_t *sys)
{
    size_t n = sys->n;
    gsl_vector_complex *Y = s->Ywork;
    for (size_t j = 0; j < 2 * n; j++) {
        double omega = gsl_complex_abs(gsl_vector_complex_get(s->modes->lambda, j));
        double znorm = 0, ynorm = 0, fnorm = 0, rnorm = 0;
        if (!(omega > 0))
            continue;
        modal_eval(s, sys, omega, Y);
        for (size_t i = 0; i < n; i++) {
            gsl_complex r = gsl_complex_rect(-gsl_vector_get(sys->kg, i),
                                             -omega * gsl_vector_get(sys->cg, i));
            double zrow = 0;
            fnorm = GSL_MAX(fnorm, gsl_complex_abs(r));
            ynorm = GSL_MAX(ynorm, gsl_complex_abs(gsl_vector_complex_get(Y, i)));
            for (size_t k = 0; k < n; k++) {
                gsl_complex z = gsl_complex_rect(
                    gsl_matrix_get(sys->K, i, k) -
                        omega * omega * gsl_matrix_get(sys->M, i, k),
                    omega * gsl_matrix_get(sys->C, i, k));
                zrow += gsl_complex_abs(z);
                r = gsl_complex_add(
                    r, gsl_complex_mul(z, gsl_vector_complex_get(Y, k)));
            }
            znorm = GSL_MAX(znorm, zrow);
            rnorm = GSL_MAX(rnorm, gsl_complex_abs(r));
        }
        double eta = rnorm / (znorm * ynorm + fnorm);
        if (!(eta < 1e-10))
            return wc_error(WC_EFAIL,
                            "modal superposition is inaccurate (backward "
                            "error %.2g at %g Hz): nearly repeated complex "
                            "modes; use --method direct",
                            eta, omega / (2 * M_PI));
    }
    return WC_OK;
}

static int modal_init(void *vs, const wc_system_t *sys)
{
    modal_state_t *s = vs;
    size_t n = sys->n;
    double mmax = 0, cmax = 0;
    int status = wc_modes_damped(s->modes, sys);
    if (status)
        return status;
    for (size_t i = 0; i < n; i++)
        for (size_t k = 0; k < n; k++) {
            mmax = GSL_MAX(mmax, fabs(gsl_matrix_get(sys->M, i, k)));
            cmax = GSL_MAX(cmax, fabs(gsl_matrix_get(sys->C, i, k)));
        }
    for (size_t j = 0; j < 2 * n; j++) {
        gsl_complex l = gsl_vector_complex_get(s->modes->lambda, j);
        gsl_complex a = GSL_COMPLEX_ZERO, b1 = GSL_COMPLEX_ZERO,
                    b2 = GSL_COMPLEX_ZERO;
        double xx = 0;
        for (size_t i = 0; i < n; i++) {
            gsl_complex xi = gsl_matrix_complex_get(s->modes->V, i, j);
            gsl_complex row = GSL_COMPLEX_ZERO; /* ((2 l M + C) x)_i */
            for (size_t k = 0; k < n; k++)
                row = gsl_complex_add(
                    row,
                    gsl_complex_mul(
                        gsl_complex_add_real(
                            gsl_complex_mul_real(l, 2 * gsl_matrix_get(sys->M, i, k)),
                            gsl_matrix_get(sys->C, i, k)),
                        gsl_matrix_complex_get(s->modes->V, k, j)));
            a = gsl_complex_add(a, gsl_complex_mul(xi, row));
            b1 = gsl_complex_add(b1, gsl_complex_mul_real(xi, gsl_vector_get(sys->kg, i)));
            b2 = gsl_complex_add(b2, gsl_complex_mul_real(xi, gsl_vector_get(sys->cg, i)));
            xx += gsl_complex_abs2(xi);
        }
        /* a_j = x^T Q'(l) x vanishes for a defective (repeated) eigenvalue */
        if (!(gsl_complex_abs(a) > 1e-10 * xx * (2 * gsl_complex_abs(l) * mmax + cmax)))
            return wc_error(WC_EFAIL,
                            "complex mode %zu is defective (repeated "
                            "eigenvalue %g%+gi): use --method direct",
                            j + 1, GSL_REAL(l), GSL_IMAG(l));
        double *pk = s->pack + j * PACK_STRIDE(n);
        gsl_complex p = gsl_complex_div(b1, a), q = gsl_complex_div(b2, a);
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
        }
    }
    return modal_verify(s, sys);
}

static int modal_eval(void *vs, const wc_system_t *sys, double omega,
                      gsl_vector_complex *Y)
{
    modal_state_t *s = vs;
    size_t n = sys->n, m = 2 * n, ys = 2 * Y->stride;
    double *y = Y->data;
    for (size_t i = 0; i < n; i++)
        y[i * ys] = y[i * ys + 1] = 0.0;
    for (size_t j = 0; j < m; j++) {
        const double *pk = s->pack + j * PACK_STRIDE(n), *x = pk + 6;
        /* coef = (p + i w q) / (i w - l), in real arithmetic */
        double nr = pk[2] - omega * pk[5], ni = pk[3] + omega * pk[4];
        double dr = -pk[0], di = omega - pk[1], d2 = dr * dr + di * di;
        double cr = (nr * dr + ni * di) / d2, ci = (ni * dr - nr * di) / d2;
        for (size_t i = 0; i < n; i++) {
            y[i * ys] += x[2 * i] * cr - x[2 * i + 1] * ci;
            y[i * ys + 1] += x[2 * i] * ci + x[2 * i + 1] * cr;
        }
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
        return wc_error(WC_EINPUT, "frequency must be > 0, got %g", freq_hz);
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
    return deg <= -180.0 ? deg + 360.0 : deg;
}
