/* zeros.c: zeros of one mass's response to the ground input.
 *
 * Y_d(s) = 0 exactly where Rosenbrock's system matrix
 *   P(s) = [Z(s) -F(s); e_d^T 0]
 * is singular (Rosenbrock, State-space and Multivariable Theory, 1970,
 * ch. 3: its finite zeros are the transmission zeros).  Y_d = 0 removes
 * column d of Z, the input u takes its place: Q(s) v = 0 with Q(s) = Z(s),
 * column d replaced by -F(s), a quadratic K' + s C' + s^2 M'.  Scaled
 * (s = g t, g^2 = ||K'|| / ||M'||, divided by ||K'||: Fan, Lin & Van
 * Dooren, SIAM J. Matrix Anal. Appl. 26(1), 2004) and linearised as the
 * first companion pencil ([0 I; -K' -C'], [I 0; 0 M']) (Tisseur &
 * Meerbergen, SIAM Review 43(2), 2001, sec. 3.4), solved by QZ
 * (gsl_eigen_gen; Moler & Stewart, SIAM J. Numer. Anal. 10, 1973).
 * M' has a zero column at d and at each massless node: their eigenvalues
 * are infinite (beta = 0) and dropped.
 *
 * The cheaper estimate solves the undamped pencil (K', M') of size n (as
 * a real matrix of n - 1 by Francis QR where the masses allow, else by
 * QZ) and damps each real zero to first order, as a simple eigenvalue of
 * a nonsymmetric pencil moves by -(y^T dQ x) / (y^T Q' x) (Wilkinson,
 * The Algebraic Eigenvalue Problem, 1965, ch. 2), its vectors x and y
 * from two sparse solves with K - w0^2 M (inverse iteration where that
 * does not factorise sparse). */
#include "zeros.h"

#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_blas.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_permute_vector.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "impedance_internal.h"
#include "simd_internal.h"

int wc_zeros_alloc(size_t n, wc_zeros_t **out)
{
    wc_zeros_t *w = calloc(1, sizeof *w);
    *out = NULL;
    if (!w || n == 0 || n > ((size_t) -1) / 4) {
        free(w);
        return wc_error(WC_EFAIL, "out of memory");
    }
    size_t N = 2 * n;
    w->n = n;
    w->A = gsl_matrix_alloc(N, N);
    w->B = gsl_matrix_alloc(N, N);
    w->alpha = gsl_vector_complex_alloc(N);
    w->beta = gsl_vector_alloc(N);
    w->s = gsl_vector_complex_alloc(N);
    w->gw = gsl_eigen_gen_alloc(N);
    w->gw1 = gsl_eigen_gen_alloc(n);
    w->Kp = gsl_matrix_alloc(n, n);
    w->Mp = gsl_matrix_alloc(n, n);
    w->Kc = gsl_matrix_alloc(n, n);
    w->Mc = gsl_matrix_alloc(n, n);
    w->X = gsl_matrix_alloc(n, n);
    w->Yl = gsl_matrix_alloc(n, n);
    w->LU = gsl_matrix_alloc(n, n);
    w->perm = gsl_permutation_alloc(n);
    w->v = gsl_vector_alloc(n);
    w->w0 = wc_malloc_n(n, 1, sizeof *w->w0);
    w->ym = wc_malloc_n(n, 1, sizeof *w->ym);
    w->cx = wc_malloc_n(n, 1, sizeof *w->cx);
    w->zb = gsl_vector_complex_alloc(n);
    w->zx = gsl_vector_complex_alloc(n);
    if (wc_impedance_alloc(n, &w->imp)) {
        wc_zeros_free(w);
        return WC_EFAIL;
    }
    w->cache_d = WC_NONE;
    if (n >= 3) {
        w->G = gsl_matrix_alloc(n - 1, n - 1);
        w->ev = gsl_vector_complex_alloc(n - 1);
        w->nw = gsl_eigen_nonsymm_alloc(n - 1);
        if (!w->G || !w->ev || !w->nw) {
            wc_zeros_free(w);
            return wc_error(WC_EFAIL, "out of memory");
        }
        gsl_eigen_nonsymm_params(0, 1, w->nw); /* balanced */
    }
    if (!w->A || !w->B || !w->alpha || !w->beta || !w->s || !w->gw || !w->gw1 || !w->Kp ||
        !w->Mp || !w->Kc || !w->Mc || !w->X || !w->Yl || !w->LU || !w->perm || !w->v ||
        !w->w0 || !w->ym || !w->cx || !w->zb || !w->zx) {
        wc_zeros_free(w);
        return wc_error(WC_EFAIL, "out of memory");
    }
    *out = w;
    return WC_OK;
}

void wc_zeros_free(wc_zeros_t *w)
{
    if (!w)
        return;
    gsl_matrix_free(w->A);
    gsl_matrix_free(w->B);
    gsl_vector_complex_free(w->alpha);
    gsl_vector_free(w->beta);
    gsl_vector_complex_free(w->s);
    if (w->gw)
        gsl_eigen_gen_free(w->gw);
    if (w->gw1)
        gsl_eigen_gen_free(w->gw1);
    gsl_matrix_free(w->G);
    gsl_vector_complex_free(w->ev);
    if (w->nw)
        gsl_eigen_nonsymm_free(w->nw);
    gsl_matrix *m[] = {w->Kp, w->Mp, w->Kc, w->Mc, w->X, w->Yl, w->LU};
    for (size_t i = 0; i < sizeof m / sizeof m[0]; i++)
        gsl_matrix_free(m[i]);
    gsl_permutation_free(w->perm);
    gsl_vector_free(w->v);
    free(w->w0);
    free(w->ym);
    free(w->cx);
    gsl_vector_complex_free(w->zb);
    gsl_vector_complex_free(w->zx);
    wc_impedance_free(w->imp);
    free(w);
}

/* Adds z * sg (a spring k and a dashpot c) at Q'(i, j) into the lower
 * blocks of A, which hold -K' and -C'. */
static void add_z(wc_zeros_t *w, size_t i, size_t j, double k, double c, double sg)
{
    size_t n = w->n;
    *gsl_matrix_ptr(w->A, n + i, j) -= sg * k;
    *gsl_matrix_ptr(w->A, n + i, n + j) -= sg * c;
}

/* Adds the springpots at omega as the spring and dashpot equal to them
 * there: z into Z (column d dropped: Y_d = 0), and for one to the ground,
 * z into F, so -z into column d. */
static void add_pots(wc_zeros_t *w, const wc_system_t *sys, size_t d, double omega)
{
    for (size_t t = 0; t < sys->npot; t++) {
        const wc_springpot_t *p = &sys->pot[t];
        gsl_complex z = wc_springpot_z(p->c, p->alpha, omega);
        double k = GSL_REAL(z), c = GSL_IMAG(z) / omega;
        size_t a = p->a, b = p->b;
        if (a != d)
            add_z(w, a, a, k, c, 1);
        if (b == WC_GROUND) {
            add_z(w, a, d, k, c, -1);
            continue;
        }
        if (b != d)
            add_z(w, b, b, k, c, 1), add_z(w, a, b, k, c, -1);
        if (a != d)
            add_z(w, b, a, k, c, -1);
    }
}

/* Adds the zero s (Im s >= 0) to w->s, kept in ascending Im s. */
static void push(wc_zeros_t *w, gsl_complex s)
{
    size_t k = w->nz++;
    while (k > 0 && GSL_IMAG(gsl_vector_complex_get(w->s, k - 1)) > GSL_IMAG(s)) {
        gsl_vector_complex_set(w->s, k, gsl_vector_complex_get(w->s, k - 1));
        k--;
    }
    gsl_vector_complex_set(w->s, k, s);
}

/* C'(a, b): C with column d replaced by -cg. */
static double cprime(const wc_system_t *sys, size_t d, size_t a, size_t b)
{
    return b == d ? -gsl_vector_get(sys->cg, a) : gsl_matrix_get(sys->C, a, b);
}

/* K'(i, j): K with column d replaced by -kg; M'(i, j): M with column d
 * zeroed. */
static double kprime(const wc_system_t *sys, size_t d, size_t i, size_t j)
{
    return j == d ? -gsl_vector_get(sys->kg, i) : gsl_matrix_get(sys->K, i, j);
}

static double mprime(const wc_system_t *sys, size_t d, size_t i, size_t j)
{
    return i == j && j != d ? gsl_matrix_get(sys->M, i, i) : 0;
}

/* K' and M' into w->Kp, w->Mp. */
static void fill_prime(wc_zeros_t *w, const wc_system_t *sys, size_t d)
{
    size_t n = w->n;
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++) {
            gsl_matrix_set(w->Kp, i, j, kprime(sys, d, i, j));
            gsl_matrix_set(w->Mp, i, j, mprime(sys, d, i, j));
        }
}

/* Whether K' and M' of sys for mass d are the cached ones (w->Kc, w->Mc),
 * without building them; then w->Kp and w->Mp (built with the cache) hold
 * them too.  K' is K but for column d (-kg), M' the diagonal of M but for
 * d (0): each row of K compared around d as bytes (a -0 for a 0 is a miss,
 * which only recomputes). */
static int prime_cached(const wc_zeros_t *w, const wc_system_t *sys, size_t d)
{
    size_t n = w->n, tk = sys->K->tda, tc = w->Kc->tda;
    const double *K = sys->K->data, *Kc = w->Kc->data;
    for (size_t i = 0; i < n; i++) {
        const double *k = K + i * tk, *c = Kc + i * tc;
        if (memcmp(c, k, d * sizeof *k) ||
            memcmp(c + d + 1, k + d + 1, (n - d - 1) * sizeof *k) ||
            c[d] != kprime(sys, d, i, d) ||
            gsl_matrix_get(w->Mc, i, i) != mprime(sys, d, i, i))
            return 0;
    }
    return 1;
}

int wc_zeros_compute(wc_zeros_t *w, const wc_system_t *sys, size_t d, double omega_ref)
{
    size_t n = sys->n, N = 2 * n;
    if (n != w->n || d >= sys->nm)
        return wc_error(WC_EFAIL, "zeros: workspace or mass out of range");
    gsl_matrix_set_zero(w->A);
    gsl_matrix_set_zero(w->B);
    /* K', C' into the lower blocks, negated: A = [0 I; -K' -C'] */
    fill_prime(w, sys, d);
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++) {
            gsl_matrix_set(w->A, n + i, j, -gsl_matrix_get(w->Kp, i, j));
            gsl_matrix_set(w->A, n + i, n + j, -cprime(sys, d, i, j));
        }
    w->approx = sys->npot > 0;
    if (sys->npot)
        add_pots(w, sys, d, omega_ref);
    /* the scaling: g from the largest entries of K' and M' */
    double kmax = 0, mmax = 0;
    for (size_t i = 0; i < n; i++) {
        for (size_t j = 0; j < n; j++)
            kmax = GSL_MAX(kmax, fabs(gsl_matrix_get(w->A, n + i, j)));
        mmax = GSL_MAX(mmax, gsl_matrix_get(w->Mp, i, i));
    }
    w->nz = 0;
    if (!(kmax > 0) || !(mmax > 0))
        return WC_OK; /* no stiffness or no other mass: no finite zero */
    double g = sqrt(kmax / mmax), dk = 1 / kmax;
    for (size_t i = 0; i < n; i++) {
        gsl_matrix_set(w->A, i, n + i, 1.0);
        gsl_matrix_set(w->B, i, i, 1.0);
        gsl_matrix_set(w->B, n + i, n + i, dk * g * g * gsl_matrix_get(w->Mp, i, i));
        for (size_t j = 0; j < n; j++) {
            *gsl_matrix_ptr(w->A, n + i, j) *= dk;
            *gsl_matrix_ptr(w->A, n + i, n + j) *= dk * g;
        }
    }
    int status = gsl_eigen_gen(w->A, w->B, w->alpha, w->beta, w->gw);
    if (status)
        return wc_error(WC_EFAIL, "zeros of the response of a mass: QZ failed: %s",
                        gsl_strerror(status));
    for (size_t j = 0; j < N; j++) {
        double b = gsl_vector_get(w->beta, j);
        gsl_complex a = gsl_vector_complex_get(w->alpha, j);
        if (!(b != 0) || !(gsl_complex_abs(a) < 1e12 * fabs(b)))
            continue; /* infinite */
        gsl_complex s = gsl_complex_mul_real(a, g / b);
        if (GSL_IMAG(s) < 0)
            continue; /* a conjugate's */
        push(w, s);
    }
    return WC_OK;
}

/* Column j of X and Yl directly where K - lambda M (S) factorises sparse:
 * Q = K' - lambda M' = S + u e_d^T with u = -kg - S e_d (M diagonal), so
 * x = S^-1 kg + e_d and y = S^-1 e_d (S symmetric) leave Q x = -f (kg +
 * S e_d) and y^T Q = -f e_d^T, f = (S^-1 kg)_d: null vectors where f is
 * 0, as it is at an exact zero (Y_d = 0).  lambda's rounding makes f
 * grow as S nears singular (a zero near a pole): the vectors are taken
 * where both residuals are below DIRECT_TOL of |Q| |x| and |Q| |y|.
 * Returns 0, or 1 where S has no sparse order, a pivot too small (K -
 * w0^2 M unpivoted) or larger residuals: inverse iteration then. */
#define DIRECT_TOL 1e-11

static int direct_vectors(wc_zeros_t *w, const wc_system_t *sys, size_t d, double lambda,
                          size_t j)
{
    size_t n = w->n;
    if (wci_impedance_factor_km(w->imp, sys, -lambda))
        return 1;
    /* |Q| (bounded by its largest diagonal terms) and |kg + S e_d| */
    double qmax = 0, umax = 0, f = 0;
    for (size_t i = 0; i < n; i++) {
        double kg = gsl_vector_get(sys->kg, i), m = gsl_matrix_get(sys->M, i, i);
        qmax = GSL_MAX(qmax, GSL_MAX(fabs(kg), fabs(gsl_matrix_get(sys->K, i, i))));
        qmax = GSL_MAX(qmax, lambda * m);
        umax = GSL_MAX(umax, fabs(kg + gsl_matrix_get(sys->K, i, d) - (i == d) * lambda * m));
    }
    for (int left = 0; left < 2; left++) {
        gsl_vector_complex_set_zero(w->zb);
        if (left)
            gsl_vector_complex_set(w->zb, d, GSL_COMPLEX_ONE);
        else
            for (size_t i = 0; i < n; i++)
                gsl_vector_complex_set(w->zb, i, gsl_complex_rect(gsl_vector_get(sys->kg, i), 0));
        if (wc_impedance_solve(w->imp, w->zb, w->zx)) {
            wc_error_clear();
            return 1;
        }
        gsl_matrix *V = left ? w->Yl : w->X;
        double nv = 0;
        for (size_t i = 0; i < n; i++) {
            double x = GSL_REAL(gsl_vector_complex_get(w->zx, i)) + (!left && i == d);
            gsl_matrix_set(V, i, j, x);
            nv = GSL_MAX(nv, fabs(x));
        }
        if (!left)
            f = gsl_matrix_get(V, d, j) - 1; /* (S^-1 kg)_d */
        /* |Q x| = |f| |kg + S e_d|, |y^T Q| = |f| */
        if (!(nv > 0) || !isfinite(nv) || !(fabs(f) * (left ? 1 : umax) <= DIRECT_TOL * qmax * nv))
            return 1;
        for (size_t i = 0; i < n; i++)
            gsl_matrix_set(V, i, j, gsl_matrix_get(V, i, j) / nv);
    }
    w->nsparse++;
    return 0;
}

/* The right and left null vectors of Q = K' - lambda M' into column j of
 * w->X and w->Yl: by direct_vectors where it can, else by two steps of
 * inverse iteration each from a vector of ones on one LU factorisation
 * (P Q = L U; the left ones solve U^T L^T P y = v), at lambda (1 + 1e-10)
 * so that Q is not exactly singular (an exactly zero pivot is made a tiny
 * one). */
static int null_vectors(wc_zeros_t *w, const wc_system_t *sys, size_t d, double lambda,
                        size_t j)
{
    size_t n = w->n;
    if (direct_vectors(w, sys, d, lambda, j) == 0)
        return WC_OK;
    double l = lambda * (1 + 1e-10);
    int sg, status;
    for (size_t a = 0; a < n; a++)
        for (size_t b = 0; b < n; b++)
            gsl_matrix_set(w->LU, a, b, gsl_matrix_get(w->Kp, a, b) -
                                            l * gsl_matrix_get(w->Mp, a, b));
    if ((status = gsl_linalg_LU_decomp(w->LU, w->perm, &sg)))
        return wc_error(WC_EFAIL, "zeros: LU failed: %s", gsl_strerror(status));
    for (size_t a = 0; a < n; a++)
        if (gsl_matrix_get(w->LU, a, a) == 0)
            gsl_matrix_set(w->LU, a, a, GSL_DBL_EPSILON * (1 + fabs(l)));
    for (int left = 0; left < 2; left++) {
        gsl_vector_set_all(w->v, 1.0);
        for (int it = 0; it < 2; it++) {
            if (!left)
                status = gsl_linalg_LU_svx(w->LU, w->perm, w->v);
            else if (!(status = gsl_blas_dtrsv(CblasUpper, CblasTrans, CblasNonUnit, w->LU,
                                               w->v)) &&
                     !(status = gsl_blas_dtrsv(CblasLower, CblasTrans, CblasUnit, w->LU,
                                               w->v)))
                status = gsl_permute_vector_inverse(w->perm, w->v);
            if (status)
                return wc_error(WC_EFAIL, "zeros: inverse iteration failed: %s",
                                gsl_strerror(status));
            double nv = gsl_blas_dnrm2(w->v);
            if (!(nv > 0) || !isfinite(nv))
                return wc_error(WC_EFAIL, "zeros: inverse iteration failed");
            gsl_vector_scale(w->v, 1 / nv);
        }
        gsl_vector_view col = gsl_matrix_column(left ? w->Yl : w->X, j);
        if ((status = gsl_vector_memcpy(&col.vector, w->v)))
            return wc_error(WC_EFAIL, "zeros: %s", gsl_strerror(status));
    }
    return WC_OK;
}

/* y^T C' x of every real zero j < w->nr (x, y: columns j of X, Yl) into
 * r[j]: over the nonzero entries of C' (C with column d replaced by -cg),
 * the zeros innermost (a row of X or Yl is contiguous over them), with the
 * springpots as the dashpots equal to them at each zero's frequency
 * (Im z / omega). */
static void damping_all(const wc_zeros_t *w, const wc_system_t *sys, size_t d, double *r)
{
    size_t n = w->n, nr = w->nr, tc = sys->C->tda, tx = w->X->tda, ty = w->Yl->tda;
    const double *C = sys->C->data, *X = w->X->data, *Y = w->Yl->data;
    const wc_elim_t *e = sys->elim;
    for (size_t j = 0; j < nr; j++)
        r[j] = 0;
#define TERM(a, b, c) wci_add_products(r, (c), Y + (a) * ty, X + (b) * tx, nr)
    for (size_t a = 0; a < n; a++) { /* column d: -cg */
        double c = -gsl_vector_get(sys->cg, a);
        if (c != 0)
            TERM(a, d, c);
    }
    if (e) { /* C's entries lie on the links' pattern (and its fill) */
        for (size_t k = 0; k < n; k++) {
            size_t a = e->perm[k];
            if (a != d && C[a * tc + a] != 0)
                TERM(a, a, C[a * tc + a]);
            for (size_t t = e->colptr[k]; t < e->colptr[k + 1]; t++) {
                size_t b = e->perm[e->rowind[t]];
                if (b != d && C[a * tc + b] != 0)
                    TERM(a, b, C[a * tc + b]);
                if (a != d && C[b * tc + a] != 0)
                    TERM(b, a, C[b * tc + a]);
            }
        }
    } else {
        for (size_t a = 0; a < n; a++)
            for (size_t b = 0; b < n; b++)
                if (b != d && C[a * tc + b] != 0)
                    TERM(a, b, C[a * tc + b]);
    }
#undef TERM
    for (size_t j = 0; j < nr && sys->npot; j++) {
        double omega = w->w0[j];
        for (size_t t = 0; t < sys->npot; t++) {
            const wc_springpot_t *p = &sys->pot[t];
            double c = GSL_IMAG(wc_springpot_z(p->c, p->alpha, omega)) / omega;
            double ya = gsl_matrix_get(w->Yl, p->a, j),
                   xa = p->a == d ? 0 : gsl_matrix_get(w->X, p->a, j);
            if (p->b == WC_GROUND) { /* Z(a, a) += z; F(a) += z: Q(a, d) -= z */
                r[j] += ya * c * xa - ya * c * gsl_matrix_get(w->X, d, j);
                continue;
            }
            double yb = gsl_matrix_get(w->Yl, p->b, j),
                   xb = p->b == d ? 0 : gsl_matrix_get(w->X, p->b, j);
            r[j] += c * (ya - yb) * (xa - xb);
        }
    }
}

/* The eigenvalues lambda of K' x = lambda M' x (w->Kp, w->Mp for mass d)
 * as those of a real matrix of n - 1, where every other mass is positive:
 * with x = (y, u) (u in d's place), K' = [A b; c^T e] and M' = [M1 0; 0 0]
 * (d last), the last row gives u = -c^T y / e when e != 0, so M1^-1 (A -
 * b c^T / e) y = lambda y; when e = 0 it says c^T y = 0, and u =
 * -c^T M1^-1 A y / c^T M1^-1 b makes it (I - v c^T / c^T v) M1^-1 A y =
 * lambda y (v = M1^-1 b), whose one extra eigenvalue, 0 to rounding (c^T
 * of the matrix is 0), is dropped.  Into w->ev[0 .. *m - 1]; returns 0,
 * or 1 where QZ must decide (no G, a mass at 0, c^T v or e cancelling, or
 * more than one eigenvalue at 0). */
static int reduced(wc_zeros_t *w, size_t d, size_t *m)
{
    size_t n = w->n, r = n - 1;
    if (!w->G)
        return 1;
    const gsl_matrix *K = w->Kp, *M = w->Mp;
    double *G = w->G->data, *v = w->v->data, e = gsl_matrix_get(K, d, d);
    size_t tg = w->G->tda;
#define IX(i) ((i) < d ? (i) : (i) + 1) /* index i of y in K' */
    double cv = 0, cvabs = 0, gmax = 0;
    for (size_t i = 0; i < r; i++) {
        double mi = gsl_matrix_get(M, IX(i), IX(i));
        if (!(mi > 0) || !isfinite(mi))
            return 1;
        v[i] = gsl_matrix_get(K, IX(i), d) / mi; /* M1^-1 b */
        for (size_t j = 0; j < r; j++)
            G[i * tg + j] = gsl_matrix_get(K, IX(i), IX(j)) / mi; /* M1^-1 A */
        double c = gsl_matrix_get(K, d, IX(i));
        cv += c * v[i];
        cvabs += fabs(c * v[i]);
    }
    if (e != 0) { /* G = M1^-1 A - v c^T / e */
        for (size_t i = 0; i < r; i++)
            for (size_t j = 0; j < r; j++)
                G[i * tg + j] -= v[i] * gsl_matrix_get(K, d, IX(j)) / e;
    } else { /* G = (I - v c^T / c^T v) M1^-1 A */
        if (!(fabs(cv) > 1e-8 * cvabs))
            return 1;
        double *cg = w->ym; /* scratch until the vectors: c^T M1^-1 A */
        for (size_t j = 0; j < r; j++) {
            cg[j] = 0;
            for (size_t i = 0; i < r; i++)
                cg[j] += gsl_matrix_get(K, d, IX(i)) * G[i * tg + j];
        }
        for (size_t i = 0; i < r; i++)
            for (size_t j = 0; j < r; j++)
                G[i * tg + j] -= v[i] / cv * cg[j];
    }
#undef IX
    for (size_t i = 0; i < r; i++)
        for (size_t j = 0; j < r; j++)
            gmax = GSL_MAX(gmax, fabs(G[i * tg + j]));
    if (!isfinite(gmax) || gsl_eigen_nonsymm(w->G, w->ev, w->nw))
        return 1;
    *m = r;
    if (e != 0)
        return 0;
    size_t at = 0, small = 0;
    for (size_t i = 0; i < r; i++) {
        double a = gsl_complex_abs(gsl_vector_complex_get(w->ev, i));
        small += a <= 1e-10 * r * gmax;
        if (a < gsl_complex_abs(gsl_vector_complex_get(w->ev, at)))
            at = i;
    }
    if (small != 1)
        return 1;
    gsl_vector_complex_set(w->ev, at, gsl_vector_complex_get(w->ev, r - 1));
    *m = r - 1;
    return 0;
}

int wc_zeros_undamped(wc_zeros_t *w, const wc_system_t *sys, size_t d, double wlo,
                      double whi)
{
    size_t n = sys->n;
    int status;
    if (n != w->n || d >= sys->nm)
        return wc_error(WC_EFAIL, "zeros: workspace or mass out of range");
    w->approx = 1;
    w->nz = 0;
    int hit = w->cache_d == d && w->cache_lo == wlo && w->cache_hi == whi &&
              prime_cached(w, sys, d);
    if (!hit) {
        fill_prime(w, sys, d);
        w->cache_d = WC_NONE;
        w->nr = w->ncx = 0;
        gsl_matrix_view A = gsl_matrix_submatrix(w->A, 0, 0, n, n),
                        B = gsl_matrix_submatrix(w->B, 0, 0, n, n);
        gsl_vector_complex_view al = gsl_vector_complex_subvector(w->alpha, 0, n);
        gsl_vector_view be = gsl_vector_subvector(w->beta, 0, n);
        size_t nl = n;
        if (reduced(w, d, &nl)) { /* QZ of the pencil */
            gsl_matrix_memcpy(&A.matrix, w->Kp);
            gsl_matrix_memcpy(&B.matrix, w->Mp);
            if ((status = gsl_eigen_gen(&A.matrix, &B.matrix, &al.vector, &be.vector,
                                        w->gw1)))
                return wc_error(WC_EFAIL, "zeros of the response of a mass: QZ failed: %s",
                                gsl_strerror(status));
        } else {
            for (size_t j = 0; j < nl; j++) {
                gsl_vector_complex_set(&al.vector, j, gsl_vector_complex_get(w->ev, j));
                gsl_vector_set(&be.vector, j, 1.0);
            }
        }
        for (size_t j = 0; j < nl; j++) {
            double b = gsl_vector_get(&be.vector, j);
            gsl_complex a = gsl_vector_complex_get(&al.vector, j);
            if (!(b != 0) || !(gsl_complex_abs(a) < 1e24 * fabs(b)))
                continue; /* infinite */
            gsl_complex lam = gsl_complex_div_real(a, b); /* s^2 = -lambda */
            if (fabs(GSL_IMAG(lam)) <= 1e-8 * gsl_complex_abs(lam) && GSL_REAL(lam) > 0) {
                double w0 = sqrt(GSL_REAL(lam));
                if (w0 >= wlo && w0 <= whi) { /* vectors only where asked for */
                    w->w0[w->nr] = w0;
                    if ((status = null_vectors(w, sys, d, w0 * w0, w->nr)))
                        return status;
                    double ym = 0;
                    for (size_t i = 0; i < n; i++)
                        ym += gsl_matrix_get(w->Yl, i, w->nr) * gsl_matrix_get(w->Mp, i, i) *
                              gsl_matrix_get(w->X, i, w->nr);
                    w->ym[w->nr] = ym;
                    w->nr++;
                }
                continue;
            }
            /* complex (or negative) lambda: a zero off the axis even
               undamped, s = i sqrt(lambda) taken with Im s > 0 */
            gsl_complex s = gsl_complex_mul_imag(gsl_complex_sqrt(lam), 1.0);
            if (GSL_IMAG(s) < 0)
                s = gsl_complex_negative(s);
            if (GSL_IMAG(s) > 0 && GSL_IMAG(lam) <= 0)
                w->cx[w->ncx++] = s; /* one of each conjugate pair */
        }
        gsl_matrix_memcpy(w->Kc, w->Kp);
        gsl_matrix_memcpy(w->Mc, w->Mp);
        w->cache_d = d;
        w->cache_lo = wlo;
        w->cache_hi = whi;
    }
    for (size_t j = 0; j < w->ncx; j++)
        push(w, w->cx[j]);
    double *r = w->v->data; /* v: scratch here */
    damping_all(w, sys, d, r);
    for (size_t j = 0; j < w->nr; j++) {
        double w0 = w->w0[j], ym = w->ym[j]; /* y^T M' x: with the cache */
        double re = ym != 0 ? -r[j] / (2 * ym) : 0;
        push(w, gsl_complex_rect(re, w0));
    }
    return WC_OK;
}
