/* modes_damped.c: damped (complex) modes (see modes.h): the eigenpairs of
 * the first-order state matrix (Meirovitch, Principles and Techniques of
 * Vibrations, 1997, sec. 4.11), from GSL's nonsymmv (Francis QR on the
 * Hessenberg form), each refined by Newton's method on the quadratic
 * eigenproblem with the normalisation x_k = 1 on its largest component
 * (Tisseur & Meerbergen, SIAM Review 43(2), 2001, sec. 6), and judged by
 * its backward error. */
#include "modes.h"

#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_math.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"

/* |Q(l) x| for Q(l) = l^2 M + l C + K, with x in w->d[0..n-1].  With be
 * not NULL, *be gets the componentwise backward error of (l, x): the
 * largest over rows r of |(Q(l) x)_r| / sum_c (|l|^2 |M_rc| + |l| |C_rc| +
 * |K_rc|) |x_c| (after Tisseur, Linear Algebra Appl. 309, 2000; row by
 * row, so that a badly scaled model's soft modes are judged on their own
 * rows); with eta not NULL, *eta gets the normwise one, max_r |(Q(l)
 * x)_r| over the largest row sum.  Over the links when sys has its
 * pattern (O(n + links)), else dense; uses w->q and w->acc. */
static double qep_residual(wc_modes_t *w, const wc_system_t *sys,
                           gsl_complex l, double *be, double *eta)
{
    size_t n = w->n;
    double lr = GSL_REAL(l), li = GSL_IMAG(l);
    double l2r = lr * lr - li * li, l2i = 2 * lr * li, al = hypot(lr, li);
    const double *x = w->d->data; /* stride 1: allocated as a vector */
    double res = 0, worst = 0, *xa = w->xabs, rmax = 0, smax = 0;
    double *acc = w->q->data, *sc = w->acc; /* (Q x)_r and its scale */
    const wc_elim_t *e = sys->elim;
    for (size_t c = 0; c < n; c++)
        xa[c] = hypot(x[2 * c], x[2 * c + 1]);
    if (e) { /* M diagonal, K and C on the links: O(n + links) */
        for (size_t r = 0; r < n; r++) {
            double m = gsl_matrix_get(sys->M, r, r), c = gsl_matrix_get(sys->C, r, r);
            double k = gsl_matrix_get(sys->K, r, r);
            double qr = l2r * m + lr * c + k, qi = l2i * m + li * c;
            acc[2 * r] = qr * x[2 * r] - qi * x[2 * r + 1];
            acc[2 * r + 1] = qr * x[2 * r + 1] + qi * x[2 * r];
            sc[r] = (al * al * fabs(m) + al * fabs(c) + fabs(k)) * xa[r];
        }
        for (size_t kk = 0; kk < n; kk++)
            for (size_t t = e->colptr[kk]; t < e->colptr[kk + 1]; t++) {
                size_t a = e->perm[kk], b = e->perm[e->rowind[t]];
                double c = gsl_matrix_get(sys->C, a, b), k = gsl_matrix_get(sys->K, a, b);
                double qr = lr * c + k, qi = li * c, q = al * fabs(c) + fabs(k);
                acc[2 * a] += qr * x[2 * b] - qi * x[2 * b + 1];
                acc[2 * a + 1] += qr * x[2 * b + 1] + qi * x[2 * b];
                acc[2 * b] += qr * x[2 * a] - qi * x[2 * a + 1];
                acc[2 * b + 1] += qr * x[2 * a + 1] + qi * x[2 * a];
                sc[a] += q * xa[b];
                sc[b] += q * xa[a];
            }
    } else {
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
                scale += (al * al * fabs(M[c]) + al * fabs(C[c]) + fabs(K[c])) * xa[c];
            }
            acc[2 * r] = sr;
            acc[2 * r + 1] = si;
            sc[r] = scale;
        }
    }
    for (size_t r = 0; r < n; r++) {
        double sr = acc[2 * r], si = acc[2 * r + 1], a = hypot(sr, si);
        res += sr * sr + si * si;
        if (sc[r] > 0)
            worst = GSL_MAX(worst, a / sc[r]);
        rmax = GSL_MAX(rmax, a);
        smax = GSL_MAX(smax, sc[r]);
    }
    if (be)
        *be = worst;
    if (eta)
        *eta = smax > 0 ? rmax / smax : rmax;
    return sqrt(res);
}

/* q = Q'(l) x = (2 l M + C) x for x of stride xs (complex entries),
 * over the links when sys has its pattern. */
static void qep_derivative(const wc_system_t *sys, gsl_complex l, const double *x,
                           size_t xs, gsl_vector_complex *q)
{
    size_t n = sys->n;
    double lr = GSL_REAL(l), li = GSL_IMAG(l), *o = q->data;
    const wc_elim_t *e = sys->elim;
    if (!e) {
        for (size_t r = 0; r < n; r++) {
            const double *M = gsl_matrix_const_ptr(sys->M, r, 0);
            const double *C = gsl_matrix_const_ptr(sys->C, r, 0);
            double sr = 0, si = 0;
            for (size_t c = 0; c < n; c++) {
                double qr = 2 * lr * M[c] + C[c], qi = 2 * li * M[c];
                sr += qr * x[c * xs] - qi * x[c * xs + 1];
                si += qr * x[c * xs + 1] + qi * x[c * xs];
            }
            o[2 * r] = sr;
            o[2 * r + 1] = si;
        }
        return;
    }
    for (size_t r = 0; r < n; r++) {
        double m = gsl_matrix_get(sys->M, r, r), c = gsl_matrix_get(sys->C, r, r);
        double qr = 2 * lr * m + c, qi = 2 * li * m;
        o[2 * r] = qr * x[r * xs] - qi * x[r * xs + 1];
        o[2 * r + 1] = qr * x[r * xs + 1] + qi * x[r * xs];
    }
    for (size_t k = 0; k < n; k++)
        for (size_t t = e->colptr[k]; t < e->colptr[k + 1]; t++) {
            size_t a = e->perm[k], b = e->perm[e->rowind[t]];
            double c = gsl_matrix_get(sys->C, a, b);
            o[2 * a] += c * x[b * xs];
            o[2 * a + 1] += c * x[b * xs + 1];
            o[2 * b] += c * x[a * xs];
            o[2 * b + 1] += c * x[a * xs + 1];
        }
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
        qep_derivative(sys, l, top.vector.data, 2 * top.vector.stride, w->q);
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

/* Damped modes with massless branch nodes: the finite eigenvalues of the
 * pencil (A, B), A = [0 I; -K -C], B = [I 0; 0 M], sorted by |lambda|, into
 * w->lambda and the leading columns of w->V. */
static int damped_pencil(wc_modes_t *w, const wc_system_t *sys)
{
    size_t n = w->n, N = 2 * n, nz = n - sys->nm;
    int status;
    if (!w->gA) {
        w->gA = gsl_matrix_alloc(N, N);
        w->gB = gsl_matrix_alloc(N, N);
        w->gV = gsl_matrix_complex_alloc(N, N);
        w->galpha = gsl_vector_complex_alloc(N);
        w->gbeta = gsl_vector_alloc(N);
        w->gw = gsl_eigen_genv_alloc(N);
        w->gorder = wc_malloc_n(N, 1, sizeof *w->gorder);
        if (!w->gA || !w->gB || !w->gV || !w->galpha || !w->gbeta || !w->gw || !w->gorder)
            return wc_error(WC_EFAIL, "out of memory");
    }
    gsl_matrix_set_zero(w->gA);
    gsl_matrix_set_zero(w->gB);
    for (size_t i = 0; i < n; i++) {
        gsl_matrix_set(w->gA, i, n + i, 1.0);
        gsl_matrix_set(w->gB, i, i, 1.0);
        gsl_matrix_set(w->gB, n + i, n + i, gsl_matrix_get(sys->M, i, i));
        for (size_t j = 0; j < n; j++) {
            gsl_matrix_set(w->gA, n + i, j, -gsl_matrix_get(sys->K, i, j));
            gsl_matrix_set(w->gA, n + i, n + j, -gsl_matrix_get(sys->C, i, j));
        }
    }
    status = gsl_eigen_genv(w->gA, w->gB, w->galpha, w->gbeta, w->gV, w->gw);
    if (status)
        return wc_error(WC_EFAIL, "damped (generalized state-space) eigenproblem "
                        "failed: %s", gsl_strerror(status));
    /* |lambda| = |alpha| / |beta|: the nz largest (beta = 0 in exact
       arithmetic) are the nodes' infinite eigenvalues */
    for (size_t j = 0; j < N; j++)
        w->gorder[j] = j;
    for (size_t j = 1; j < N; j++) { /* insertion sort by |lambda| */
        size_t t = w->gorder[j], i = j;
        double bt = fabs(gsl_vector_get(w->gbeta, t));
        double at = gsl_complex_abs(gsl_vector_complex_get(w->galpha, t));
        while (i > 0) {
            size_t u = w->gorder[i - 1];
            double bu = fabs(gsl_vector_get(w->gbeta, u));
            double au = gsl_complex_abs(gsl_vector_complex_get(w->galpha, u));
            if (!(au * bt > at * bu)) /* |l_u| <= |l_t|: in order */
                break;
            w->gorder[i] = u;
            i--;
        }
        w->gorder[i] = t;
    }
    w->nlambda = N - nz;
    for (size_t j = 0; j < w->nlambda; j++) {
        size_t t = w->gorder[j];
        double b = gsl_vector_get(w->gbeta, t);
        if (!(fabs(b) > 0))
            return wc_error(WC_EFAIL, "damped eigenproblem: fewer finite "
                            "eigenvalues than expected");
        gsl_complex l = gsl_complex_div_real(gsl_vector_complex_get(w->galpha, t), b);
        gsl_vector_complex_set(w->lambda, j, l);
        gsl_vector_complex_view src = gsl_matrix_complex_column(w->gV, t);
        gsl_vector_complex_view dst = gsl_matrix_complex_column(w->V, j);
        if ((status = gsl_vector_complex_memcpy(&dst.vector, &src.vector)))
            return wc_error(WC_EFAIL, "damped eigenproblem: %s", gsl_strerror(status));
    }
    return WC_OK;
}

int wc_modes_damped(wc_modes_t *w, const wc_system_t *sys)
{
    size_t n = w->n;
    int status;
    w->nm = sys->nm;
    w->nlambda = 2 * n;
    if (sys->npot)
        return wc_error(WC_EINPUT, "damped modes: a fractional link (c (i w)^alpha) has no "
                        "finite state, so the model has no finite set of complex modes "
                        "(its undamped modes are the relaxed model's)");
    if (sys->nm < n) {
        if ((status = damped_pencil(w, sys)))
            return status;
        for (size_t j = 0; j < w->nlambda; j++)
            if ((status = refine_pair(w, sys, j)))
                return status;
        return WC_OK;
    }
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
    for (size_t j = 0; j < w->nlambda; j++) {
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
