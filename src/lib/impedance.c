/* impedance.c: Z(w) = K - w^2 M + i w C (and the quadratic eigenproblem's
 * Q(lambda) = lambda^2 M + lambda C + K) factorised at one frequency, and
 * solves with the factors (see impedance.h).
 *
 * Sparse: complex symmetric L D L^T without pivoting along the system's
 * minimum-degree elimination order (Tinney & Walker, Proc. IEEE 55(11),
 * 1967), accepted while every pivot stays above a fraction of its row's
 * scale and the factors' growth stays bounded, so that the backward error
 * stays within a few hundred eps of |Z| (Higham, Accuracy and Stability of
 * Numerical Algorithms, 2nd ed., 2002, sec. 9.3); otherwise complex LU
 * with partial pivoting (gsl_linalg_complex_LU_*).  Singularity is judged
 * on the equilibrated matrix's pivots. */
#include "impedance_internal.h"

#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_math.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"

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
    w->rowscale = wc_malloc_n(n, 1, sizeof *w->rowscale);
    w->growth = wc_malloc_n(n, 1, sizeof *w->growth);
    w->dinv = wc_malloc_n(2 * n, 1, sizeof *w->dinv);
    if (!w->LU || !w->perm || !w->F || !w->rowscale || !w->growth || !w->dinv) {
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
    free(w->rowscale);
    free(w->growth);
    free(w->dinv);
    free(w);
}

/* The message of a singular impedance (out of the hot path: its buffer
 * would cost every factorisation a stack guard). */
static __attribute__((noinline, cold)) int singular(double hz, double pmin)
{
    char cond[32];
    if (pmin > 0)
        snprintf(cond, sizeof cond, "%.2g", 1 / pmin);
    else
        snprintf(cond, sizeof cond, "infinite");
    return wc_error(WC_EFAIL,
                    "impedance matrix singular at %.10g Hz (condition "
                    "estimate %s): an undamped mode at that frequency?",
                    hz, cond);
}

/* Adds springpot p's c lambda^alpha (principal branch: at lambda = i w, c
 * w^alpha e^{i pi alpha / 2}) to Q's entries: z at aa (and bb), -z at ab
 * (and ba; NULL: one triangle only) for a link between masses, and its
 * size to the row scales rs. */
static void pot_add(const wc_springpot_t *p, double br, double bi, double *aa, double *bb,
                    double *ab, double *ba, double *rs)
{
    double r = pow(hypot(br, bi), p->alpha), th = p->alpha * atan2(bi, br);
    double zr = p->c * r * cos(th), zi = p->c * r * sin(th), za = p->c * r;
    aa[0] += zr, aa[1] += zi;
    rs[p->a] += za;
    if (p->b == WC_GROUND)
        return;
    bb[0] += zr, bb[1] += zi;
    ab[0] -= zr, ab[1] -= zi;
    if (ba)
        ba[0] -= zr, ba[1] -= zi;
    rs[p->a] += za;
    rs[p->b] += 2 * za;
}

/* The sparse L D L^T of Q = K + a M + b C (a, b complex: Z(omega) is a =
 * -omega^2, b = i omega) along sys->elim, in w->LU (position (r, k) of
 * the elimination order at LU[r][k]), with the row scales |K| + |a| |M| +
 * |b| |C|.  Returns 0, or 1 when a pivot or the growth says to factorise
 * densely. */
static int sparse_factor(wc_impedance_t *w, const wc_system_t *sys, double ar,
                         double ai, double br, double bi, int strict)
{
    const wc_elim_t *e = sys->elim;
    const size_t n = sys->n, *perm = e->perm, *cp = e->colptr, *ri = e->rowind;
    const double aa = ai == 0 ? fabs(ar) : hypot(ar, ai), ba = br == 0 ? fabs(bi) : hypot(br, bi);
    double *W = (double *) w->LU->data, *rs = w->rowscale, *g = w->growth;
    const size_t td = w->LU->tda, kt = sys->K->tda, ct = sys->C->tda, mt = sys->M->tda;
    const double *K = sys->K->data, *C = sys->C->data, *M = sys->M->data;
    for (size_t i = 0; i < n; i++) {
        const double *ra = sys->rowabs + 3 * i;
        rs[i] = ra[0] + aa * ra[1] + ba * ra[2];
    }
    for (size_t k = 0; k < n; k++) { /* Q at the pattern (fill reads 0) */
        size_t pk = perm[k];
        double *z = W + 2 * (k * td + k);
        double m = M[pk * mt + pk], c = C[pk * ct + pk];
        z[0] = K[pk * kt + pk] + ar * m + br * c;
        z[1] = ai * m + bi * c;
        g[k] = 0;
        for (size_t t = cp[k]; t < cp[k + 1]; t++) {
            size_t pr = perm[ri[t]];
            z = W + 2 * (ri[t] * td + k);
            m = M[pr * mt + pk];
            c = C[pr * ct + pk];
            z[0] = K[pr * kt + pk] + ar * m + br * c;
            z[1] = ai * m + bi * c;
        }
    }
    for (size_t t = 0; t < sys->npot; t++) { /* fractional links, on the pattern */
        const wc_springpot_t *p = &sys->pot[t];
        size_t ka = e->iperm[p->a], kb = p->b == WC_GROUND ? ka : e->iperm[p->b];
        size_t hi = ka > kb ? ka : kb, lo = ka > kb ? kb : ka;
        pot_add(p, br, bi, W + 2 * (ka * td + ka), W + 2 * (kb * td + kb),
                W + 2 * (hi * td + lo), NULL, rs);
    }
    for (size_t k = 0; k < n; k++) {
        const double *z = W + 2 * (k * td + k);
        double dr = z[0], di = z[1], d2 = dr * dr + di * di, dabs = sqrt(d2);
        double s = rs[perm[k]];
        if (!(dabs > (strict ? WC_IMPEDANCE_SPARSE_PIVOT * s : 0)) || !isfinite(dabs))
            return 1;
        g[k] += dabs;
        if (strict && !(g[k] <= WC_IMPEDANCE_SPARSE_GROWTH * s))
            return 1;
        double ir = dr / d2, ii = -di / d2; /* 1 / d */
        w->dinv[2 * k] = ir;
        w->dinv[2 * k + 1] = ii;
        for (size_t t = cp[k]; t < cp[k + 1]; t++) {
            double *l = W + 2 * (ri[t] * td + k), lr = l[0], li = l[1];
            l[0] = lr * ir - li * ii;
            l[1] = lr * ii + li * ir;
        }
        for (size_t t = cp[k]; t < cp[k + 1]; t++) {
            size_t r = ri[t];
            const double *l = W + 2 * (r * td + k);
            /* l_r d */
            double xr = l[0] * dr - l[1] * di, xi = l[0] * di + l[1] * dr;
            g[r] += (l[0] * l[0] + l[1] * l[1]) * dabs;
            for (size_t u = cp[k]; u <= t; u++) { /* Q[r][q] -= l_r d l_q */
                size_t q = ri[u];
                const double *lq = W + 2 * (q * td + k);
                double *zq = W + 2 * (r * td + q);
                zq[0] -= xr * lq[0] - xi * lq[1];
                zq[1] -= xr * lq[1] + xi * lq[0];
            }
        }
    }
    w->sparse = e;
    return 0;
}

/* x = Z^-1 b with the sparse factors: L z = P^T b, D, L^T, x = P y. */
static void sparse_solve(const wc_impedance_t *w, const gsl_vector_complex *b,
                         gsl_vector_complex *x)
{
    const wc_elim_t *e = w->sparse;
    const size_t n = w->n, *perm = e->perm, *cp = e->colptr, *ri = e->rowind;
    const size_t td = w->LU->tda, xs = 2 * x->stride;
    const double *W = w->LU->data;
    const double *B = b->data, *dinv = w->dinv;
    double *X = x->data;
    if (x->stride == 1 && b->stride == 1)
        memcpy(X, B, 2 * n * sizeof *X);
    else
        gsl_vector_complex_memcpy(x, b);
    for (size_t k = 0; k < n; k++) {
        const double *xk = X + perm[k] * xs;
        double zr = xk[0], zi = xk[1];
        for (size_t t = cp[k]; t < cp[k + 1]; t++) {
            const double *l = W + 2 * (ri[t] * td + k);
            double *xr = X + perm[ri[t]] * xs;
            xr[0] -= l[0] * zr - l[1] * zi;
            xr[1] -= l[0] * zi + l[1] * zr;
        }
    }
    for (size_t k = 0; k < n; k++) { /* D^-1 */
        double *xk = X + perm[k] * xs, zr = xk[0], zi = xk[1];
        xk[0] = zr * dinv[2 * k] - zi * dinv[2 * k + 1];
        xk[1] = zr * dinv[2 * k + 1] + zi * dinv[2 * k];
    }
    for (size_t k = n; k-- > 0;) {
        double *xk = X + perm[k] * xs;
        double zr = xk[0], zi = xk[1];
        for (size_t t = cp[k]; t < cp[k + 1]; t++) {
            const double *l = W + 2 * (ri[t] * td + k);
            const double *xr = X + perm[ri[t]] * xs;
            zr -= l[0] * xr[0] - l[1] * xr[1];
            zi -= l[0] * xr[1] + l[1] * xr[0];
        }
        xk[0] = zr;
        xk[1] = zi;
    }
}

enum { FACTOR_STRICT, FACTOR_LOOSE, FACTOR_DENSE };

/* Factorises Q = K + a M + b C, sparse where it can (FACTOR_STRICT: with
 * the pivot and growth tests; FACTOR_LOOSE: any nonzero pivot, for inverse
 * iteration, whose result the caller checks), else by pivoted LU;
 * returns WC_OK, or WC_EFAIL with *pmin (the smallest equilibrated pivot)
 * when Q is singular to working precision (the caller says so). */
static int factor_q(wc_impedance_t *w, const wc_system_t *sys, double ar,
                    double ai, double br, double bi, int mode, double *pmin)
{
    size_t n = sys->n;
    *pmin = GSL_POSINF;
    w->sparse = NULL;
    if (mode != FACTOR_DENSE && sys->elim && sys->rowabs && !w->dense_only &&
        n == w->n && sparse_factor(w, sys, ar, ai, br, bi, mode == FACTOR_STRICT) == 0)
        return WC_OK;
    w->sparse = NULL;
    int signum, status;
    double aa = ai == 0 ? fabs(ar) : hypot(ar, ai), ba = br == 0 ? fabs(bi) : hypot(br, bi);
    double *restrict rs = w->rowscale;
    for (size_t i = 0; i < n; i++) {
        const double *K = gsl_matrix_const_ptr(sys->K, i, 0);
        const double *M = gsl_matrix_const_ptr(sys->M, i, 0);
        const double *C = gsl_matrix_const_ptr(sys->C, i, 0);
        double *z = (double *) gsl_matrix_complex_ptr(w->LU, i, 0), row = 0;
        for (size_t j = 0; j < n; j++) {
            z[2 * j] = K[j] + ar * M[j] + br * C[j];
            z[2 * j + 1] = ai * M[j] + bi * C[j];
            row += fabs(K[j]) + aa * fabs(M[j]) + ba * fabs(C[j]);
        }
        rs[i] = row;
    }
    for (size_t t = 0; t < sys->npot; t++) { /* fractional links */
        const wc_springpot_t *p = &sys->pot[t];
        size_t b = p->b == WC_GROUND ? p->a : p->b;
#define AT(i, j) ((double *) gsl_matrix_complex_ptr(w->LU, i, j))
        pot_add(p, br, bi, AT(p->a, p->a), AT(b, b), AT(p->a, b), AT(b, p->a), rs);
#undef AT
    }
    status = gsl_linalg_complex_LU_decomp(w->LU, w->perm, &signum);
    if (status)
        return wc_error(WC_EFAIL, "LU factorisation failed: %s", gsl_strerror(status));
    /* The smallest pivot of the equilibrated D Q D, D = diag(1/sqrt(s_i))
     * with s_i the scale of the terms that make row i (|K| + |a| |M| +
     * |b| |C|): from P Q = L U, P (D Q D) = (D_p L D_p^-1)(D_p U D) with
     * D_p = P D P^T, so its pivots are U_ii d_p(i) d_i.  At an undamped
     * resonance K - w^2 M cancels and a pivot vanishes; a model whose
     * stiffnesses span many decades (1e15 and 1e-3 N/m) is not singular. */
    for (size_t i = 0; i < n; i++) {
        size_t pi = gsl_permutation_get(w->perm, i);
        double p = gsl_complex_abs(gsl_matrix_complex_get(w->LU, i, i)) /
                   sqrt(w->rowscale[i] * w->rowscale[pi]);
        *pmin = GSL_MIN(*pmin, p);
    }
    return *pmin > WC_IMPEDANCE_RCOND ? WC_OK : WC_EFAIL;
}

int wc_impedance_factor(wc_impedance_t *w, const wc_system_t *sys,
                        double omega)
{
    size_t n = sys->n;
    double pmin;
    for (size_t i = 0; i < n; i++)
        gsl_vector_complex_set(
            w->F, i,
            gsl_complex_rect(gsl_vector_get(sys->kg, i),
                             omega * gsl_vector_get(sys->cg, i)));
    for (size_t t = 0; t < sys->npot; t++) /* springpots to ground */
        if (sys->pot[t].b == WC_GROUND) {
            gsl_complex *f = gsl_vector_complex_ptr(w->F, sys->pot[t].a);
            *f = gsl_complex_add(*f, wc_springpot_z(sys->pot[t].c, sys->pot[t].alpha, omega));
        }
    w->omega = omega;
    int status = factor_q(w, sys, -omega * omega, 0, 0, omega, FACTOR_STRICT, &pmin);
    if (status && pmin <= WC_IMPEDANCE_RCOND)
        return singular(omega / (2 * M_PI), pmin);
    if (status && isnan(pmin)) /* a NaN pivot: no number went in right */
        return wc_error(WC_EFAIL, "the impedance matrix at %g Hz is not finite (a mass, "
                        "stiffness or damping of inf or NaN)", omega / (2 * M_PI));
    return status;
}

int wc_impedance_factor_qep(wc_impedance_t *w, const wc_system_t *sys,
                            gsl_complex lambda, int dense)
{
    double lr = GSL_REAL(lambda), li = GSL_IMAG(lambda), pmin;
    w->omega = GSL_NAN;
    int status = factor_q(w, sys, lr * lr - li * li, 2 * lr * li, lr, li,
                          dense ? FACTOR_DENSE : FACTOR_LOOSE, &pmin);
    if (status && pmin > 0 && isfinite(pmin))
        return WC_OK; /* nearly singular: what inverse iteration wants */
    if (status)
        return wc_error(WC_EFAIL, "Q(lambda) singular at lambda = %g%+gi", lr, li);
    return WC_OK;
}

int wci_impedance_factor_km(wc_impedance_t *w, const wc_system_t *sys, double a)
{
    w->omega = GSL_NAN;
    w->sparse = NULL;
    if (!sys->elim || !sys->rowabs || w->dense_only || sys->n != w->n || sys->npot)
        return 1;
    return sparse_factor(w, sys, a, 0, 0, 0, 1);
}

int wc_impedance_solve(const wc_impedance_t *w, const gsl_vector_complex *b,
                       gsl_vector_complex *x)
{
    if (b->size != w->n || x->size != w->n)
        return wc_error(WC_EFAIL, "vectors of %zu and %zu entries for an impedance of "
                        "%zu degrees of freedom", b->size, x->size, w->n);
    if (w->sparse) {
        sparse_solve(w, b, x);
        return WC_OK;
    }
    int status = gsl_linalg_complex_LU_solve(w->LU, w->perm, b, x);
    if (status)
        return wc_error(WC_EFAIL, "impedance matrix singular at %g Hz: %s",
                        w->omega / (2 * M_PI), gsl_strerror(status));
    return WC_OK;
}
