/* sweep_lowrank.c: the sweep's low-rank (Woodbury) fast path over a
 * factorised base impedance (see sweep.h; Hager, "Updating the inverse of
 * a matrix", SIAM Review 31(2):221-239, 1989): the per-frequency
 * precomputation and the r x r update of one point. */
/* gsl_complex stays the struct of GSL's other modules (same layout as
 * double complex); this file computes in C99 complex arithmetic. */
#define GSL_COMPLEX_LEGACY 1
#include <complex.h>
#include <errno.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "assemble.h"
#include "error.h"
#include "frf.h"
#include "modes.h"
#include "peaks.h"
#include "sweep_internal.h"
#include "model_internal.h"

/* ---- per-frequency precomputation (fast path) --------------------------- */

/* e^T v for an element's e = e_a - e_b (e_a for ground or a mass). */
static cplx e_dot(const element_t *el, const gsl_vector_complex *v)
{
    gsl_complex va = gsl_vector_complex_get(v, el->a);
    cplx s = GSL_REAL(va) + I * GSL_IMAG(va);
    if (el->b != WC_GROUND) {
        gsl_complex vb = gsl_vector_complex_get(v, el->b);
        s -= GSL_REAL(vb) + I * GSL_IMAG(vb);
    }
    return s;
}

int wci_sweep_precompute(wc_sweep_t *sw)
{
    size_t n = sw->model->n_dof, nf = sw->grid.n, r = sw->nel, nr = sw->nrows;
    wc_system_t *sys = NULL;
    wc_impedance_t *imp = NULL;
    gsl_vector_complex *Y = gsl_vector_complex_alloc(n);
    gsl_vector_complex *e = gsl_vector_complex_alloc(n);
    gsl_vector_complex *u = gsl_vector_complex_alloc(n);
    int status;
    sw->Y0 = wc_malloc_n(nf, nr, sizeof *sw->Y0);
    sw->U = wc_malloc_n(nf, (nr * (r ? r : 1)), sizeof *sw->U);
    sw->S = wc_malloc_n(nf, (r ? r * r : 1), sizeof *sw->S);
    sw->W = wc_malloc_n(nf, (r ? r : 1), sizeof *sw->W);
    if (!Y || !e || !u || !sw->Y0 || !sw->U || !sw->S || !sw->W) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    if ((status = wc_system_alloc(sw->model, &sys)) ||
        (status = wc_impedance_alloc(n, &imp)))
        goto cleanup;
    for (size_t k = 0; k < nf; k++) {
        double omega = 2 * M_PI * sw->grid.f[k];
        if ((status = wc_impedance_factor(imp, sys, omega)) ||
            (status = wc_impedance_solve(imp, imp->F, Y)))
            goto cleanup;
        for (size_t q = 0; q < nr; q++) {
            gsl_complex y = gsl_vector_complex_get(Y, sw->row_mass[q]);
            sw->Y0[k * nr + q] = GSL_REAL(y) + I * GSL_IMAG(y);
        }
        for (size_t j = 0; j < r; j++) {
            const element_t *el = &sw->el[j];
            sw->W[k * r + j] = e_dot(el, Y);
            gsl_vector_complex_set_zero(e);
            gsl_vector_complex_set(e, el->a, GSL_COMPLEX_ONE);
            if (el->b != WC_GROUND)
                gsl_vector_complex_set(e, el->b, gsl_complex_rect(-1, 0));
            if ((status = wc_impedance_solve(imp, e, u)))
                goto cleanup;
            for (size_t q = 0; q < nr; q++) {
                gsl_complex x = gsl_vector_complex_get(u, sw->row_mass[q]);
                sw->U[(k * nr + q) * r + j] = GSL_REAL(x) + I * GSL_IMAG(x);
            }
            for (size_t i = 0; i < r; i++) /* S[i][j] = e_i^T u_j */
                sw->S[(k * r + i) * r + j] = e_dot(&sw->el[i], u);
        }
    }
    if (r == 1 && sw->nseries == 1 && !sw->el[0].pot) {
        sw->r1n = (nf + R1_LANES - 1) / R1_LANES * R1_LANES;
        sw->r1 = wc_malloc_n(sw->r1n, R1_STRIDE, sizeof *sw->r1);
        if (!sw->r1) {
            status = wc_error(WC_EFAIL, "out of memory");
            goto cleanup;
        }
        size_t qn = sw->snum[0], qd = sw->sden[0];
        int ground = sw->el[0].ground;
        for (size_t k = 0; k < nf; k++) {
            double p[R1_STRIDE];
            cplx s = sw->S[k], wk = sw->W[k];
            cplx yn = sw->Y0[k * nr + qn], un = sw->U[k * nr + qn];
            cplx A = yn, B = yn * s - un * wk + (ground ? un : 0), C = 1, D = s;
            if (qd != (size_t) -1) {
                cplx yd = sw->Y0[k * nr + qd], ud = sw->U[k * nr + qd];
                C = yd;
                D = yd * s - ud * wk + (ground ? ud : 0);
            }
            p[R1_OM] = 2 * M_PI * sw->grid.f[k];
            p[R1_OM2] = p[R1_OM] * p[R1_OM];
            p[R1_AR] = creal(A);
            p[R1_AI] = cimag(A);
            p[R1_BR] = creal(B);
            p[R1_BI] = cimag(B);
            p[R1_CR] = creal(C);
            p[R1_CI] = cimag(C);
            p[R1_DR] = creal(D);
            p[R1_DI] = cimag(D);
            p[R1_A2] = creal(A) * creal(A) + cimag(A) * cimag(A);
            p[R1_B2] = creal(B) * creal(B) + cimag(B) * cimag(B);
            p[R1_C2] = creal(C) * creal(C) + cimag(C) * cimag(C);
            p[R1_D2] = creal(D) * creal(D) + cimag(D) * cimag(D);
            for (size_t f = 0; f < R1_STRIDE; f++)
                for (size_t j = k; j < (k + 1 < nf ? k + 1 : sw->r1n); j++)
                    sw->r1[f * sw->r1n + j] = p[f];
        }
    }
    sw->precomputed = 1;
cleanup:
    gsl_vector_complex_free(Y);
    gsl_vector_complex_free(e);
    gsl_vector_complex_free(u);
    wc_system_free(sys);
    wc_impedance_free(imp);
    return status;
}

/* Solves the r x r system A x = b in place (partial pivoting); returns 0, or
 * -1 when a pivot is below COND_TOL of the largest entry. */
static int small_solve(size_t r, cplx *A, cplx *b)
{
    double big = 0;
    for (size_t i = 0; i < r * r; i++)
        big = fmax(big, cabs(A[i]));
    for (size_t c = 0; c < r; c++) {
        size_t piv = c;
        for (size_t i = c + 1; i < r; i++)
            if (cabs(A[i * r + c]) > cabs(A[piv * r + c]))
                piv = i;
        if (!(cabs(A[piv * r + c]) > COND_TOL * big))
            return -1;
        if (piv != c) {
            for (size_t j = 0; j < r; j++) {
                cplx t = A[c * r + j];
                A[c * r + j] = A[piv * r + j];
                A[piv * r + j] = t;
            }
            cplx t = b[c];
            b[c] = b[piv];
            b[piv] = t;
        }
        cplx inv = 1.0 / A[c * r + c];
        for (size_t i = c + 1; i < r; i++) {
            cplx f = A[i * r + c] * inv;
            for (size_t j = c; j < r; j++)
                A[i * r + j] -= f * A[c * r + j];
            b[i] -= f * b[c];
        }
    }
    for (size_t c = r; c-- > 0;) {
        cplx s = b[c];
        for (size_t j = c + 1; j < r; j++)
            s -= A[c * r + j] * b[j];
        b[c] = s / A[c * r + c];
    }
    return 0;
}

/* Complex products in plain real arithmetic: C99's operator* guards
 * against NaN/Inf operands (a libgcc call on that path), which this hot
 * loop does not need. */
#define MUL(zr, zi, ar, ai, br, bi)                                           \
    do {                                                                       \
        double ar_ = (ar), ai_ = (ai), br_ = (br), bi_ = (bi);                 \
        (zr) = ar_ * br_ - ai_ * bi_;                                          \
        (zi) = ar_ * bi_ + ai_ * br_;                                          \
    } while (0)

/* Fast path at frequency k for one point (element changes dk, dc, dm):
 * |T|^2 per series into mag2.  Returns 1 when the update is unreliable
 * (the caller then solves directly). */
/* Element j's change of impedance at omega. */
static cplx element_d(const element_t *e, double omega, double dk, double dc, double dm,
                      double da)
{
    if (e->pot) /* dc, da: the point's c and alpha */
        return dk + dc * cpow(I * omega, da) - e->c0 * cpow(I * omega, e->alpha0);
    return dk - omega * omega * dm + I * omega * dc;
}

int wci_sweep_fast_at(const wc_sweep_t *sw, size_t k, const double *dk,
                   const double *dc, const double *dm, const double *da, double *mag2,
                   double *re, double *im)
{
    size_t r = sw->nel, nr = sw->nrows;
    double omega = 2 * M_PI * sw->grid.f[k];
    double cr[WC_SWEEP_MAX_ELEMENTS], ci[WC_SWEEP_MAX_ELEMENTS];
    double yr[2 * WC_SWEEP_MAX_SERIES], yi[2 * WC_SWEEP_MAX_SERIES];
    const cplx *Y0 = sw->Y0 + k * nr, *U = sw->U + k * nr * r;
    const cplx *S = sw->S + k * r * r, *W = sw->W + k * r;
    if (r == 1) { /* Sherman-Morrison */
        cplx d0 = element_d(&sw->el[0], omega, dk[0], dc[0], dm[0], da[0]);
        double dr = creal(d0), di = cimag(d0);
        double sr = creal(S[0]), si = cimag(S[0]), dsr, dsi;
        MUL(dsr, dsi, dr, di, sr, si);
        double er = 1 + dsr, ei = dsi, a2 = er * er + ei * ei;
        double scale = 1 + dsr * dsr + dsi * dsi; /* >= (1 + |ds|)^2 / 2 */
        if (a2 < 2 * COND_TOL * COND_TOL * scale)
            return 1;
        double gr = sw->el[0].ground ? dr : 0, gi = sw->el[0].ground ? di : 0;
        double tr, ti, nr_, ni_;
        MUL(tr, ti, sr, si, gr, gi);
        tr += creal(W[0]);
        ti += cimag(W[0]);
        MUL(nr_, ni_, dr, di, tr, ti); /* d (w + s d g) */
        double xr = (nr_ * er + ni_ * ei) / a2, xi = (ni_ * er - nr_ * ei) / a2;
        cr[0] = gr - xr;
        ci[0] = gi - xi;
    } else if (r > 1) { /* Woodbury: an r x r solve */
        cplx d[WC_SWEEP_MAX_ELEMENTS], dg[WC_SWEEP_MAX_ELEMENTS];
        cplx A[WC_SWEEP_MAX_ELEMENTS * WC_SWEEP_MAX_ELEMENTS];
        cplx b[WC_SWEEP_MAX_ELEMENTS];
        for (size_t j = 0; j < r; j++) {
            d[j] = element_d(&sw->el[j], omega, dk[j], dc[j], dm[j], da[j]);
            dg[j] = sw->el[j].ground ? d[j] : 0;
        }
        for (size_t i = 0; i < r; i++) {
            cplx sdg = 0;
            for (size_t j = 0; j < r; j++) {
                A[i * r + j] = (i == j) + d[i] * S[i * r + j];
                sdg += S[i * r + j] * dg[j];
            }
            b[i] = d[i] * (W[i] + sdg);
        }
        if (small_solve(r, A, b))
            return 1;
        for (size_t j = 0; j < r; j++) {
            cr[j] = creal(dg[j] - b[j]);
            ci[j] = cimag(dg[j] - b[j]);
        }
    }
    for (size_t q = 0; q < nr; q++) {
        double ur = 0, ui = 0;
        for (size_t j = 0; j < r; j++) {
            double pr, pi;
            MUL(pr, pi, creal(U[q * r + j]), cimag(U[q * r + j]), cr[j], ci[j]);
            ur += pr;
            ui += pi;
        }
        double y0r = creal(Y0[q]), y0i = cimag(Y0[q]);
        yr[q] = y0r + ur;
        yi[q] = y0i + ui;
        /* cancellation: |Y| tiny against its two terms */
        double big2 = 2 * (y0r * y0r + y0i * y0i + ur * ur + ui * ui);
        if (yr[q] * yr[q] + yi[q] * yi[q] < CANCEL_TOL * CANCEL_TOL * big2)
            return 1;
    }
    for (size_t s = 0; s < sw->nseries; s++) {
        size_t a = sw->snum[s], b = sw->sden[s];
        double n2 = yr[a] * yr[a] + yi[a] * yi[a];
        if (b == (size_t) -1) {
            mag2[s] = n2;
            re[s] = yr[a];
            im[s] = yi[a];
        } else { /* T = y_a / y_b has the phase of y_a conj(y_b) */
            mag2[s] = n2 / (yr[b] * yr[b] + yi[b] * yi[b]);
            re[s] = yr[a] * yr[b] + yi[a] * yi[b];
            im[s] = yi[a] * yr[b] - yr[a] * yi[b];
        }
    }
    return 0;
}
