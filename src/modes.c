/* modes.c: undamped and damped (complex) modes.
 *
 * Undamped modes solve the symmetric-definite pencil (K, M) with GSL's
 * gensymmv (Cholesky reduction to a standard symmetric problem, Golub & Van
 * Loan, Matrix Computations, 4th ed., sec. 8.7).  Damped modes are the
 * eigenpairs of the first-order state matrix (Meirovitch, Principles and
 * Techniques of Vibrations, 1997, sec. 4.11), from GSL's nonsymmv (Francis
 * QR on the Hessenberg form), each refined by Newton's method on the
 * quadratic eigenproblem with the normalisation x_k = 1 on its largest
 * component (Tisseur & Meerbergen, SIAM Review 43(2), 2001, sec. 6). */
#include "modes.h"

#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_math.h>
#include <stdlib.h>

#include "error.h"

int wc_modes_alloc(size_t n, wc_modes_t **out)
{
    wc_modes_t *w = calloc(1, sizeof *w);
    *out = NULL;
    if (!w || n == 0)
        goto fail;
    w->n = n;
    w->freq_hz = gsl_vector_alloc(n);
    w->U = gsl_matrix_alloc(n, n);
    w->lambda = gsl_vector_complex_alloc(2 * n);
    w->V = gsl_matrix_complex_alloc(2 * n, 2 * n);
    w->A = gsl_matrix_alloc(n, n);
    w->B = gsl_matrix_alloc(n, n);
    w->S = gsl_matrix_alloc(2 * n, 2 * n);
    w->gw = gsl_eigen_gensymmv_alloc(n);
    w->nw = gsl_eigen_nonsymmv_alloc(2 * n);
    w->J = gsl_matrix_complex_alloc(n + 1, n + 1);
    w->r = gsl_vector_complex_alloc(n + 1);
    w->d = gsl_vector_complex_alloc(n + 1);
    w->perm = gsl_permutation_alloc(n + 1);
    if (!w->freq_hz || !w->U || !w->lambda || !w->V || !w->A || !w->B ||
        !w->S || !w->gw || !w->nw || !w->J || !w->r || !w->d || !w->perm)
        goto fail;
    *out = w;
    return WC_OK;
fail:
    wc_modes_free(w);
    return wc_error(WC_EFAIL, "out of memory");
}

void wc_modes_free(wc_modes_t *w)
{
    if (!w)
        return;
    gsl_vector_free(w->freq_hz);
    gsl_matrix_free(w->U);
    gsl_vector_complex_free(w->lambda);
    gsl_matrix_complex_free(w->V);
    gsl_matrix_free(w->A);
    gsl_matrix_free(w->B);
    gsl_matrix_free(w->S);
    if (w->gw)
        gsl_eigen_gensymmv_free(w->gw);
    if (w->nw)
        gsl_eigen_nonsymmv_free(w->nw);
    gsl_matrix_complex_free(w->J);
    gsl_vector_complex_free(w->r);
    gsl_vector_complex_free(w->d);
    gsl_permutation_free(w->perm);
    free(w);
}

int wc_modes_undamped(wc_modes_t *w, const wc_system_t *sys)
{
    size_t n = w->n;
    int status;
    if ((status = gsl_matrix_memcpy(w->A, sys->K)) ||
        (status = gsl_matrix_memcpy(w->B, sys->M)))
        return wc_error(WC_EFAIL, "mode workspace does not fit the system: %s",
                        gsl_strerror(status));
    status = gsl_eigen_gensymmv(w->A, w->B, w->freq_hz, w->U, w->gw);
    if (status)
        return wc_error(WC_EFAIL, "undamped eigenproblem failed: %s",
                        gsl_strerror(status));
    status = gsl_eigen_gensymmv_sort(w->freq_hz, w->U, GSL_EIGEN_SORT_VAL_ASC);
    if (status)
        return wc_error(WC_EFAIL, "sorting modes failed: %s",
                        gsl_strerror(status));
    for (size_t j = 0; j < n; j++) {
        double w2 = gsl_vector_get(w->freq_hz, j), mu = 0, big = 0;
        if (!(w2 > 0) || !gsl_finite(w2)) {
            double kmin = GSL_POSINF, kmax = 0;
            for (size_t r = 0; r < n; r++) {
                double k = gsl_matrix_get(sys->K, r, r);
                kmin = GSL_MIN(kmin, k);
                kmax = GSL_MAX(kmax, k);
            }
            if (kmax > 1e15 * kmin)
                return wc_error(WC_EFAIL,
                                "undamped eigenvalue %zu is %g: the stiffnesses "
                                "span %g to %g N/m, more than double precision "
                                "resolves (the stiffness matrix is not "
                                "numerically positive definite)",
                                j + 1, w2, kmin, kmax);
            return wc_error(WC_EFAIL,
                            "undamped eigenvalue %zu is %g: stiffness matrix "
                            "is not positive definite",
                            j + 1, w2);
        }
        gsl_vector_set(w->freq_hz, j, sqrt(w2) / (2 * M_PI));
        for (size_t r = 0; r < n; r++)
            for (size_t c = 0; c < n; c++)
                mu += gsl_matrix_get(w->U, r, j) * gsl_matrix_get(sys->M, r, c) *
                      gsl_matrix_get(w->U, c, j);
        for (size_t r = 0; r < n; r++) {
            double u = gsl_matrix_get(w->U, r, j);
            if (fabs(u) > fabs(big))
                big = u;
        }
        double scale = (big < 0 ? -1.0 : 1.0) / sqrt(mu);
        for (size_t r = 0; r < n; r++)
            gsl_matrix_set(w->U, r, j, gsl_matrix_get(w->U, r, j) * scale);
    }
    return WC_OK;
}

/* |Q(l) x| for Q(l) = l^2 M + l C + K, with x in w->d[0..n-1]; also fills
 * w->J's top-left block with Q(l) and w->r with -Q(l) x when fill is set.
 * With be not NULL, *be gets the componentwise backward error of (l, x):
 * the largest over rows r of |(Q(l) x)_r| / sum_c (|l|^2 |M_rc| + |l|
 * |C_rc| + |K_rc|) |x_c| (after Tisseur, Linear Algebra Appl. 309, 2000;
 * row by row, so that a badly scaled model's soft modes are judged on
 * their own rows).  Plain arithmetic on real and imaginary parts: this is
 * the O(n^2) inner loop of every mode. */
static double qep_residual(wc_modes_t *w, const wc_system_t *sys,
                           gsl_complex l, int fill, double *be)
{
    size_t n = w->n;
    double lr = GSL_REAL(l), li = GSL_IMAG(l);
    double l2r = lr * lr - li * li, l2i = 2 * lr * li, al = hypot(lr, li);
    const double *x = w->d->data; /* stride 1: allocated as a vector */
    double res = 0, worst = 0;
    for (size_t r = 0; r < n; r++) {
        const double *M = gsl_matrix_const_ptr(sys->M, r, 0);
        const double *C = gsl_matrix_const_ptr(sys->C, r, 0);
        const double *K = gsl_matrix_const_ptr(sys->K, r, 0);
        double *J = fill ? (double *) gsl_matrix_complex_ptr(w->J, r, 0) : NULL;
        double sr = 0, si = 0, scale = 0;
        for (size_t c = 0; c < n; c++) {
            double qr = l2r * M[c] + lr * C[c] + K[c], qi = l2i * M[c] + li * C[c];
            double xr = x[2 * c], xi = x[2 * c + 1];
            sr += qr * xr - qi * xi;
            si += qr * xi + qi * xr;
            if (J) {
                J[2 * c] = qr;
                J[2 * c + 1] = qi;
            }
            if (be)
                scale += (al * al * fabs(M[c]) + al * fabs(C[c]) + fabs(K[c])) *
                         hypot(xr, xi);
        }
        if (fill)
            gsl_vector_complex_set(w->r, r, gsl_complex_rect(-sr, -si));
        res += sr * sr + si * si;
        if (be && scale > 0)
            worst = GSL_MAX(worst, hypot(sr, si) / scale);
    }
    if (be)
        *be = worst;
    return sqrt(res);
}

/* Newton's method on (Q(l) x = 0, x_k = 1) for eigenpair j of w; keeps the
 * better of the GSL pair and the refined one.  A pair whose componentwise
 * backward error is already below 16 eps is kept as it is: the O(n^3)
 * Newton step is spent only where the eigensolver's pair asks for it. */
static int refine_pair(wc_modes_t *w, const wc_system_t *sys, size_t j)
{
    size_t n = w->n, k = 0;
    gsl_complex l = gsl_vector_complex_get(w->lambda, j), best_l;
    int real = GSL_IMAG(l) == 0.0, signum, status;
    gsl_vector_complex_view x = gsl_vector_complex_subvector(w->d, 0, n);
    gsl_vector_complex_view col = gsl_matrix_complex_column(w->V, j);
    gsl_vector_complex_view top = gsl_vector_complex_subvector(&col.vector, 0, n);
    for (size_t i = 1; i < n; i++)
        if (gsl_complex_abs(gsl_vector_complex_get(&top.vector, i)) >
            gsl_complex_abs(gsl_vector_complex_get(&top.vector, k)))
            k = i;
    gsl_complex xk = gsl_vector_complex_get(&top.vector, k);
    if (gsl_complex_abs(xk) == 0)
        return wc_error(WC_EFAIL, "complex mode %zu has a zero shape", j + 1);
    if ((status = gsl_vector_complex_memcpy(&x.vector, &top.vector)) ||
        (status = gsl_vector_complex_scale(&x.vector, gsl_complex_inverse(xk))) ||
        (status = gsl_vector_complex_memcpy(&top.vector, &x.vector))) /* best so far */
        return wc_error(WC_EFAIL, "complex mode refinement: %s", gsl_strerror(status));
    double be;
    double best = qep_residual(w, sys, l, 0, &be);
    best_l = l;
    if (be <= 16 * GSL_DBL_EPSILON) {
        for (size_t i = 0; i < n; i++) /* the lower half: l x */
            gsl_matrix_complex_set(w->V, n + i, j,
                                   gsl_complex_mul(l, gsl_matrix_complex_get(w->V, i, j)));
        return WC_OK;
    }
    for (int it = 0; it < 4 && best > 0; it++) {
        qep_residual(w, sys, l, 1, NULL);
        const double *xd = w->d->data;
        for (size_t r = 0; r < n; r++) { /* column n: Q'(l) x = (2 l M + C) x */
            const double *M = gsl_matrix_const_ptr(sys->M, r, 0);
            const double *C = gsl_matrix_const_ptr(sys->C, r, 0);
            double sr = 0, si = 0;
            for (size_t c = 0; c < n; c++) {
                double qr = 2 * GSL_REAL(l) * M[c] + C[c], qi = 2 * GSL_IMAG(l) * M[c];
                sr += qr * xd[2 * c] - qi * xd[2 * c + 1];
                si += qr * xd[2 * c + 1] + qi * xd[2 * c];
            }
            gsl_matrix_complex_set(w->J, r, n, gsl_complex_rect(sr, si));
        }
        for (size_t c = 0; c <= n; c++)
            gsl_matrix_complex_set(w->J, n, c,
                                   c == k ? GSL_COMPLEX_ONE : GSL_COMPLEX_ZERO);
        gsl_vector_complex_set(w->r, n, GSL_COMPLEX_ZERO);
        status = gsl_linalg_complex_LU_decomp(w->J, w->perm, &signum);
        if (!status)
            status = gsl_linalg_complex_LU_svx(w->J, w->perm, w->r);
        if (status)
            break; /* singular Newton matrix: keep the best pair */
        for (size_t i = 0; i < n; i++)
            gsl_vector_complex_set(
                w->d, i,
                gsl_complex_add(gsl_vector_complex_get(w->d, i),
                                gsl_vector_complex_get(w->r, i)));
        l = gsl_complex_add(l, gsl_vector_complex_get(w->r, n));
        if (real) /* a real pole stays real */
            l = gsl_complex_rect(GSL_REAL(l), 0.0);
        double res = qep_residual(w, sys, l, 0, NULL);
        if (!(res < best))
            break;
        best = res;
        best_l = l;
        if ((status = gsl_vector_complex_memcpy(&top.vector, &x.vector)))
            return wc_error(WC_EFAIL, "complex mode refinement: %s",
                            gsl_strerror(status));
    }
    gsl_vector_complex_set(w->lambda, j, best_l);
    for (size_t i = 0; i < n; i++)
        gsl_matrix_complex_set(
            w->V, n + i, j,
            gsl_complex_mul(best_l, gsl_matrix_complex_get(w->V, i, j)));
    return WC_OK;
}

int wc_modes_damped(wc_modes_t *w, const wc_system_t *sys)
{
    size_t n = w->n;
    int status;
    gsl_matrix_set_zero(w->S);
    for (size_t i = 0; i < n; i++) {
        double m = gsl_matrix_get(sys->M, i, i);
        gsl_matrix_set(w->S, i, n + i, 1.0);
        for (size_t j = 0; j < n; j++) {
            gsl_matrix_set(w->S, n + i, j, -gsl_matrix_get(sys->K, i, j) / m);
            gsl_matrix_set(w->S, n + i, n + j,
                           -gsl_matrix_get(sys->C, i, j) / m);
        }
    }
    status = gsl_eigen_nonsymmv(w->S, w->lambda, w->V, w->nw);
    if (status)
        return wc_error(WC_EFAIL, "damped (state-space) eigenproblem failed: %s",
                        gsl_strerror(status));
    status = gsl_eigen_nonsymmv_sort(w->lambda, w->V, GSL_EIGEN_SORT_ABS_ASC);
    if (status)
        return wc_error(WC_EFAIL, "sorting complex modes failed: %s",
                        gsl_strerror(status));
    for (size_t j = 0; j < 2 * n; j++)
        if ((status = refine_pair(w, sys, j)))
            return status;
    return WC_OK;
}

void wc_modes_damped_summary(const wc_modes_t *w, wc_damped_mode_t *out,
                             size_t *count)
{
    size_t k = 0;
    for (size_t j = 0; j < 2 * w->n; j++) {
        gsl_complex l = gsl_vector_complex_get(w->lambda, j);
        double re = GSL_REAL(l), im = GSL_IMAG(l), mag = gsl_complex_abs(l);
        if (im < 0)
            continue; /* the conjugate of a pair already reported */
        out[k].natural_hz = mag / (2 * M_PI);
        out[k].zeta = mag > 0 ? -re / mag : 1.0;
        out[k].damped_hz = im / (2 * M_PI);
        out[k].re = re;
        out[k].im = im;
        out[k].underdamped = im > 0;
        k++;
    }
    *count = k;
}
