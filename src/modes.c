/* modes.c: undamped and damped (complex) modes.
 *
 * Undamped modes solve the symmetric-definite pencil (K, M), M diagonal,
 * as the standard symmetric problem M^-1/2 K M^-1/2 (Golub & Van Loan,
 * Matrix Computations, 4th ed., sec. 8.7) with GSL's symmv.  Damped modes are the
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
    w->S = gsl_matrix_alloc(2 * n, 2 * n);
    w->sw = gsl_eigen_symmv_alloc(n);
    w->nw = gsl_eigen_nonsymmv_alloc(2 * n);
    w->q = gsl_vector_complex_alloc(n);
    w->y = gsl_vector_complex_alloc(n);
    w->d = gsl_vector_complex_alloc(n);
    w->xabs = malloc(n * sizeof *w->xabs);
    if (!w->xabs || !w->freq_hz || !w->U || !w->lambda || !w->V || !w->A ||
        !w->S || !w->sw || !w->nw || !w->q || !w->y || !w->d ||
        wc_impedance_alloc(n, &w->imp))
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
    gsl_matrix_free(w->S);
    if (w->sw)
        gsl_eigen_symmv_free(w->sw);
    if (w->nw)
        gsl_eigen_nonsymmv_free(w->nw);
    gsl_vector_complex_free(w->q);
    gsl_vector_complex_free(w->y);
    gsl_vector_complex_free(w->d);
    wc_impedance_free(w->imp);
    free(w->xabs);
    free(w);
}

int wc_modes_undamped(wc_modes_t *w, const wc_system_t *sys)
{
    size_t n = w->n;
    int status;
    if (sys->M->size1 != n || sys->K->size1 != n)
        return wc_error(WC_EFAIL, "mode workspace does not fit the system");
    /* M is diagonal: the standard form M^-1/2 K M^-1/2 v = w^2 v takes
       O(n^2) (gensymmv's Cholesky reduction would take O(n^3)), u =
       M^-1/2 v */
    double *s = w->xabs;
    for (size_t i = 0; i < n; i++) {
        double m = gsl_matrix_get(sys->M, i, i);
        if (!(m > 0))
            return wc_error(WC_EFAIL, "mass %zu is not positive", i + 1);
        s[i] = 1 / sqrt(m);
    }
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++)
            gsl_matrix_set(w->A, i, j, s[i] * gsl_matrix_get(sys->K, i, j) * s[j]);
    status = gsl_eigen_symmv(w->A, w->freq_hz, w->U, w->sw);
    if (status)
        return wc_error(WC_EFAIL, "undamped eigenproblem failed: %s",
                        gsl_strerror(status));
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++)
            gsl_matrix_set(w->U, i, j, s[i] * gsl_matrix_get(w->U, i, j));
    status = gsl_eigen_symmv_sort(w->freq_hz, w->U, GSL_EIGEN_SORT_VAL_ASC);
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
        for (size_t r = 0; r < n; r++) { /* M is diagonal */
            double u = gsl_matrix_get(w->U, r, j);
            mu += u * gsl_matrix_get(sys->M, r, r) * u;
        }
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

/* |Q(l) x| for Q(l) = l^2 M + l C + K, with x in w->d[0..n-1].  With be
 * not NULL, *be gets the componentwise backward error of (l, x): the
 * largest over rows r of |(Q(l) x)_r| / sum_c (|l|^2 |M_rc| + |l| |C_rc| +
 * |K_rc|) |x_c| (after Tisseur, Linear Algebra Appl. 309, 2000; row by
 * row, so that a badly scaled model's soft modes are judged on their own
 * rows); with eta not NULL, *eta gets the normwise one, max_r |(Q(l)
 * x)_r| over the largest row sum.  Plain arithmetic: O(n^2). */
static double qep_residual(wc_modes_t *w, const wc_system_t *sys,
                           gsl_complex l, double *be, double *eta)
{
    size_t n = w->n;
    double lr = GSL_REAL(l), li = GSL_IMAG(l);
    double l2r = lr * lr - li * li, l2i = 2 * lr * li, al = hypot(lr, li);
    const double *x = w->d->data; /* stride 1: allocated as a vector */
    double res = 0, worst = 0, *xa = w->xabs, rmax = 0, smax = 0;
    if (be)
        for (size_t c = 0; c < n; c++)
            xa[c] = hypot(x[2 * c], x[2 * c + 1]);
    for (size_t r = 0; r < n; r++) {
        const double *M = gsl_matrix_const_ptr(sys->M, r, 0);
        const double *C = gsl_matrix_const_ptr(sys->C, r, 0);
        const double *K = gsl_matrix_const_ptr(sys->K, r, 0);
        double sr = 0, si = 0, scale = 0;
        for (size_t c = 0; c < n; c++) {
            double qr = l2r * M[c] + lr * C[c] + K[c], qi = l2i * M[c] + li * C[c];
            double xr = x[2 * c], xi = x[2 * c + 1];
            sr += qr * xr - qi * xi;
            si += qr * xi + qi * xr;
            if (be)
                scale += (al * al * fabs(M[c]) + al * fabs(C[c]) + fabs(K[c])) * xa[c];
        }
        res += sr * sr + si * si;
        if (be && scale > 0)
            worst = GSL_MAX(worst, hypot(sr, si) / scale);
        rmax = GSL_MAX(rmax, hypot(sr, si));
        smax = GSL_MAX(smax, scale);
    }
    if (be)
        *be = worst;
    if (eta)
        *eta = smax > 0 ? rmax / smax : rmax;
    return sqrt(res);
}

/* Newton's method on (Q(l) x = 0, x_k = 1) for eigenpair j of w, by block
 * elimination of its bordered system: with y = Q(l)^-1 Q'(l) x (one
 * factorisation of Q(l), sparse along the system's elimination order where
 * it can be: O(n) for a chain or tree), the step is l <- l - 1 / y_k,
 * x <- y / y_k (Rayleigh-shifted inverse iteration; Tisseur & Meerbergen,
 * sec. 6).  Keeps the better of the GSL pair and the refined one.  A pair
 * whose componentwise backward error is already below 16 eps is kept as it
 * is. */
static int refine_pair(wc_modes_t *w, const wc_system_t *sys, size_t j)
{
    size_t n = w->n, k = 0;
    gsl_complex l = gsl_vector_complex_get(w->lambda, j), best_l;
    int real = GSL_IMAG(l) == 0.0, status;
    gsl_vector_complex_view col = gsl_matrix_complex_column(w->V, j);
    gsl_vector_complex_view top = gsl_vector_complex_subvector(&col.vector, 0, n);
    for (size_t i = 1; i < n; i++)
        if (gsl_complex_abs(gsl_vector_complex_get(&top.vector, i)) >
            gsl_complex_abs(gsl_vector_complex_get(&top.vector, k)))
            k = i;
    gsl_complex xk = gsl_vector_complex_get(&top.vector, k);
    if (gsl_complex_abs(xk) == 0)
        return wc_error(WC_EFAIL, "complex mode %zu has a zero shape", j + 1);
    if ((status = gsl_vector_complex_memcpy(w->d, &top.vector)) ||
        (status = gsl_vector_complex_scale(w->d, gsl_complex_inverse(xk))) ||
        (status = gsl_vector_complex_memcpy(&top.vector, w->d))) /* best so far */
        return wc_error(WC_EFAIL, "complex mode refinement: %s", gsl_strerror(status));
    double be, eta;
    double best = qep_residual(w, sys, l, &be, &eta);
    best_l = l;
    /* sparse inverse iteration first; a step that does not lower the
       residual is tried again with pivoted LU, and then stops */
    for (int it = 0, dense = 0;
         it < 6 && best > 0 && !(be <= 16 * GSL_DBL_EPSILON) && !(eta <= GSL_DBL_EPSILON);
         it++) {
        if (wc_impedance_factor_qep(w->imp, sys, l, dense)) {
            wc_error_clear(); /* Q(l) exactly singular: converged */
            break;
        }
        /* q = Q'(l) x = (2 l M + C) x, x the best pair */
        const double *xd = top.vector.data;
        size_t xs = 2 * top.vector.stride;
        for (size_t r = 0; r < n; r++) {
            const double *M = gsl_matrix_const_ptr(sys->M, r, 0);
            const double *C = gsl_matrix_const_ptr(sys->C, r, 0);
            double sr = 0, si = 0;
            for (size_t c = 0; c < n; c++) {
                double qr = 2 * GSL_REAL(l) * M[c] + C[c], qi = 2 * GSL_IMAG(l) * M[c];
                sr += qr * xd[c * xs] - qi * xd[c * xs + 1];
                si += qr * xd[c * xs + 1] + qi * xd[c * xs];
            }
            gsl_vector_complex_set(w->q, r, gsl_complex_rect(sr, si));
        }
        gsl_complex yk;
        if (wc_impedance_solve(w->imp, w->q, w->y) ||
            !((yk = gsl_vector_complex_get(w->y, k)), gsl_complex_abs(yk) > 0)) {
            wc_error_clear();
            break;
        }
        gsl_complex step = gsl_complex_inverse(yk);
        gsl_complex lt = gsl_complex_sub(l, step);
        if (real) /* a real pole stays real */
            lt = gsl_complex_rect(GSL_REAL(lt), 0.0);
        if ((status = gsl_vector_complex_memcpy(w->d, w->y)) ||
            (status = gsl_vector_complex_scale(w->d, step)))
            return wc_error(WC_EFAIL, "complex mode refinement: %s", gsl_strerror(status));
        if (real)
            for (size_t i = 0; i < n; i++)
                gsl_vector_complex_set(
                    w->d, i, gsl_complex_rect(GSL_REAL(gsl_vector_complex_get(w->d, i)), 0));
        double bt, et, res = qep_residual(w, sys, lt, &bt, &et);
        /* judged by the componentwise backward error (the 2-norm of the
           residual is the stiff rows' alone in a badly scaled model), or,
           where that stays large because the mode is localised (its tiny
           components carry absolute rounding), by the normwise one */
        if (!(bt < be || (bt <= 2 * be && et < eta))) {
            /* at rounding already (about as good), or a pivoted step was
               tried: stop; far worse: the sparse factors lost it */
            if (dense || ((bt < 8 * be || et < 8 * eta) &&
                          GSL_MIN(be, eta) <= 1e3 * GSL_DBL_EPSILON))
                break;
            dense = 1; /* the same step by pivoted LU */
            continue;
        }
        l = best_l = lt;
        best = res;
        be = bt;
        eta = et;
        if ((status = gsl_vector_complex_memcpy(&top.vector, w->d)))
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
