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
#include <string.h>

#include "error.h"

/* Frees the sparse undamped modes' arrays (NULL after). */
static void sparse_free(wc_modes_t *w)
{
    double **d[] = {&w->sp_ad, &w->sp_ao, &w->sp_a2, &w->sp_d, &w->sp_o,
                    &w->sp_x, &w->sp_b, &w->sp_ss};
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++) {
        free(*d[i]);
        *d[i] = NULL;
    }
    free(w->sp_tgt);
    free(w->sp_sc);
    w->sp_tgt = w->sp_sc = NULL;
    w->sp_elim = NULL;
}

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
    w->xabs = wc_malloc_n(n, 1, sizeof *w->xabs);
    w->acc = wc_malloc_n(n, 1, sizeof *w->acc);
    if (!w->xabs || !w->acc || !w->freq_hz || !w->U || !w->lambda || !w->V || !w->A ||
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
    gsl_matrix_free(w->gA);
    gsl_matrix_free(w->gB);
    gsl_matrix_free(w->Kc);
    gsl_matrix_complex_free(w->gV);
    gsl_vector_complex_free(w->galpha);
    gsl_vector_free(w->gbeta);
    if (w->gw)
        gsl_eigen_genv_free(w->gw);
    if (w->sw_nm)
        gsl_eigen_symmv_free(w->sw_nm);
    free(w->gorder);
    if (w->sw)
        gsl_eigen_symmv_free(w->sw);
    if (w->nw)
        gsl_eigen_nonsymmv_free(w->nw);
    sparse_free(w);
    gsl_vector_complex_free(w->q);
    gsl_vector_complex_free(w->y);
    gsl_vector_complex_free(w->d);
    wc_impedance_free(w->imp);
    free(w->xabs);
    free(w->acc);
    free(w);
}

/* ---- sparse undamped modes ------------------------------------------- */

/* Sizes the sparse arrays for sys->elim and finds where each update of
 * the right-looking factorisation lands: for column k with later rows
 * r_u < r_t, entry (r_t, r_u) is in column r_u's list. */
static int sparse_setup(wc_modes_t *w, const wc_system_t *sys)
{
    const wc_elim_t *e = sys->elim;
    size_t n = w->n, nnz = e->colptr[n], npair = 0;
    if (w->sp_elim == e && w->sp_nnz == nnz)
        return WC_OK;
    for (size_t k = 0; k < n; k++) {
        size_t c = e->colptr[k + 1] - e->colptr[k];
        npair += c * (c - 1) / 2;
    }
    sparse_free(w);
    w->sp_ad = wc_malloc_n(n, 1, sizeof *w->sp_ad);
    w->sp_ao = wc_malloc_n((nnz + 1), 1, sizeof *w->sp_ao);
    w->sp_d = wc_malloc_n(n, 1, sizeof *w->sp_d);
    w->sp_o = wc_malloc_n((nnz + 1), 1, sizeof *w->sp_o);
    w->sp_a2 = wc_malloc_n((nnz + 1), 1, sizeof *w->sp_a2);
    w->sp_tgt = wc_malloc_n((npair + 1), 1, sizeof *w->sp_tgt);
    w->sp_x = wc_malloc_n(n, 1, sizeof *w->sp_x);
    w->sp_b = wc_malloc_n(n, 1, sizeof *w->sp_b);
    w->sp_ncap = 64 * n + 64;
    w->sp_ss = wc_malloc_n(w->sp_ncap, 1, sizeof *w->sp_ss);
    w->sp_sc = wc_malloc_n(w->sp_ncap, 1, sizeof *w->sp_sc);
    w->sp_elim = NULL;
    if (!w->sp_ad || !w->sp_ao || !w->sp_a2 || !w->sp_d || !w->sp_o || !w->sp_tgt || !w->sp_x ||
        !w->sp_b || !w->sp_ss || !w->sp_sc)
        return wc_error(WC_EFAIL, "out of memory");
    size_t p = 0;
    for (size_t k = 0; k < n; k++)
        for (size_t t = e->colptr[k]; t < e->colptr[k + 1]; t++)
            for (size_t u = e->colptr[k]; u < t; u++) {
                size_t q = e->rowind[u], r = e->rowind[t]; /* q < r */
                size_t lo = e->colptr[q], hi = e->colptr[q + 1];
                while (lo < hi) { /* rows of column q are ascending */
                    size_t mid = (lo + hi) / 2;
                    if (e->rowind[mid] < r)
                        lo = mid + 1;
                    else
                        hi = mid;
                }
                if (lo == e->colptr[q + 1] || e->rowind[lo] != r)
                    return wc_error(WC_EFAIL, "elimination pattern misses its fill");
                w->sp_tgt[p++] = lo;
            }
    w->sp_elim = e;
    w->sp_nnz = nnz;
    w->sp_npair = npair;
    return WC_OK;
}

/* L D L^T of A - sigma I (A in sp_ad, sp_ao; elimination order) into sp_d
 * (D) and sp_o (L below the diagonal); a zero pivot becomes -tiny.
 * Returns the number of negative pivots: by Sylvester's law of inertia,
 * the number of eigenvalues of A below sigma. */
static size_t sparse_count(wc_modes_t *w, double sigma, double tiny);

static size_t sparse_ldl(wc_modes_t *w, double sigma, double tiny)
{
    const wc_elim_t *e = w->sp_elim;
    size_t n = w->n, neg = 0, p = 0;
    double *d = w->sp_d, *o = w->sp_o;
    for (size_t k = 0; k < n; k++)
        d[k] = w->sp_ad[k] - sigma;
    memcpy(o, w->sp_ao, w->sp_nnz * sizeof *o);
    for (size_t k = 0; k < n; k++) {
        double piv = d[k];
        if (piv == 0)
            piv = d[k] = -tiny;
        neg += piv < 0;
        size_t c0 = e->colptr[k], c1 = e->colptr[k + 1];
        for (size_t t = c0; t < c1; t++) {
            double ot = o[t];
            d[e->rowind[t]] -= ot * ot / piv;
            for (size_t u = c0; u < t; u++)
                o[w->sp_tgt[p++]] -= ot * o[u] / piv;
        }
        for (size_t t = c0; t < c1; t++)
            o[t] /= piv; /* l */
    }
    return neg;
}

/* The count of sparse_ldl alone: on a tree (no fill) the off-diagonal
 * entries stay A's, so only the pivots are formed (sp_o holds A's squared
 * off-diagonal entries then). */
static size_t sparse_count(wc_modes_t *w, double sigma, double tiny)
{
    if (w->sp_npair)
        return sparse_ldl(w, sigma, tiny);
    const wc_elim_t *e = w->sp_elim;
    size_t n = w->n, neg = 0;
    double *d = w->sp_d;
    const double *a2 = w->sp_a2;
    for (size_t k = 0; k < n; k++)
        d[k] = w->sp_ad[k] - sigma;
    for (size_t k = 0; k < n; k++) {
        double piv = d[k];
        if (piv == 0)
            piv = -tiny;
        neg += piv < 0;
        double inv = 1 / piv;
        for (size_t t = e->colptr[k]; t < e->colptr[k + 1]; t++)
            d[e->rowind[t]] -= a2[t] * inv;
    }
    return neg;
}

/* x = (A - sigma I)^-1 x with the factors of sparse_ldl (positions in the
 * elimination order). */
static void sparse_ldl_solve(wc_modes_t *w, double *x)
{
    const wc_elim_t *e = w->sp_elim;
    size_t n = w->n;
    const double *d = w->sp_d, *o = w->sp_o;
    for (size_t k = 0; k < n; k++)
        for (size_t t = e->colptr[k]; t < e->colptr[k + 1]; t++)
            x[e->rowind[t]] -= o[t] * x[k];
    for (size_t k = 0; k < n; k++)
        x[k] /= d[k];
    for (size_t k = n; k-- > 0;)
        for (size_t t = e->colptr[k]; t < e->colptr[k + 1]; t++)
            x[k] -= o[t] * x[e->rowind[t]];
}

/* All eigenpairs of A = M^-1/2 K M^-1/2 on sys's elimination pattern:
 * eigenvalues (ascending) into w->freq_hz as omega^2 by bisection of
 * Sturm counts to rounding (Wilkinson, The Algebraic Eigenvalue Problem,
 * 1965, ch. 5; Barth, Martin & Wilkinson, Numer. Math. 9, 1967), vectors
 * (in elimination order, unscaled) into w->U: an eigenvalue alone in a
 * bracket of 1e-3 relative is finished by Rayleigh quotient iteration
 * inside it (Parlett, The Symmetric Eigenvalue Problem, 1980, ch. 4),
 * others are bisected to rounding and get their vector by inverse
 * iteration, orthogonalised against the previous vectors whose eigenvalue
 * is within 1e-6 ||A|| (Peters & Wilkinson, Comm. ACM 22(4), 1979; LAPACK's
 * dstein).  Returns 0, or 1 when a residual check fails (dense instead). */
static int sparse_eigen(wc_modes_t *w, const wc_system_t *sys, const double *s)
{
    const wc_elim_t *e = sys->elim;
    size_t n = w->n;
    double lo = GSL_POSINF, hi = GSL_NEGINF, norm = 0;
    for (size_t k = 0; k < n; k++) {
        size_t pk = e->perm[k];
        w->sp_ad[k] = s[pk] * gsl_matrix_get(sys->K, pk, pk) * s[pk];
        w->sp_x[k] = 0; /* radius */
    }
    for (size_t k = 0; k < n; k++)
        for (size_t t = e->colptr[k]; t < e->colptr[k + 1]; t++) {
            size_t pk = e->perm[k], pr = e->perm[e->rowind[t]];
            double a = s[pr] * gsl_matrix_get(sys->K, pr, pk) * s[pk];
            w->sp_ao[t] = a;
            w->sp_x[k] += fabs(a);
            w->sp_x[e->rowind[t]] += fabs(a);
        }
    for (size_t t = 0; t < w->sp_nnz; t++)
        w->sp_a2[t] = w->sp_ao[t] * w->sp_ao[t];
    for (size_t k = 0; k < n; k++) { /* Gershgorin */
        lo = GSL_MIN(lo, w->sp_ad[k] - w->sp_x[k]);
        hi = GSL_MAX(hi, w->sp_ad[k] + w->sp_x[k]);
        norm = GSL_MAX(norm, fabs(w->sp_ad[k]) + w->sp_x[k]);
    }
    if (!(norm > 0) || !isfinite(norm))
        return 1;
    double tiny = GSL_DBL_EPSILON * norm * 1e-3;
    lo -= 2 * GSL_DBL_EPSILON * norm;
    hi += 2 * GSL_DBL_EPSILON * norm;
    double *ev = w->freq_hz->data; /* stride 1 */
    size_t clo = sparse_count(w, lo, tiny), chi = sparse_count(w, hi, tiny);
    if (clo != 0 || chi != n)
        return 1;
    /* every count taken, (sigma, count), for the brackets of the next
       eigenvalues */
    size_t ns = 0, cap = w->sp_ncap;
    double *ss = w->sp_ss;
    size_t *sc = w->sp_sc;
#define SAMPLE(sig, cnt)                                                       \
    do {                                                                       \
        if (ns < cap) {                                                        \
            ss[ns] = (sig);                                                    \
            sc[ns++] = (cnt);                                                  \
        }                                                                      \
    } while (0)
    for (size_t j = 0; j < n; j++) {
        /* the tightest bracket known: count(a) <= j < count(b) */
        double a = lo, b = hi;
        size_t ca = 0, cb = n;
        for (size_t i = 0; i < ns; i++) {
            if (sc[i] <= j && ss[i] > a)
                a = ss[i], ca = sc[i];
            else if (sc[i] > j && ss[i] < b)
                b = ss[i], cb = sc[i];
        }
        /* bisect until eigenvalue j is alone in (a, b) and the interval is
           short (1e-3 relative), or to rounding where it is not alone */
        int alone = cb == j + 1 && ca == j;
        while (b - a > 2 * GSL_DBL_EPSILON * GSL_MAX(fabs(a), fabs(b)) &&
               b - a > 1e-300 &&
               !(alone && b - a <= 1e-3 * GSL_MAX(fabs(a), fabs(b)))) {
            double mid = 0.5 * (a + b);
            if (mid <= a || mid >= b)
                break;
            size_t c = sparse_count(w, mid, tiny);
            SAMPLE(mid, c);
            if (c > j)
                b = mid, cb = c;
            else
                a = mid, ca = c;
            alone = cb == j + 1 && ca == j;
        }
        double *x = w->sp_x;
        for (size_t k = 0; k < n; k++) /* a start with no special direction */
            x[k] = 1 + 0.37 * (double) ((k * 7919 + j * 104729) % 101) / 101;
        double sig = 0.5 * (a + b);
        if (alone) {
            /* Rayleigh quotient iteration inside (a, b): cubic.  From the
               middle it may head for a neighbour nearer than eigenvalue j
               (then rho leaves the bracket): the bracket is bisected three
               more times and the iteration restarted, twice */
            int ok = 0;
            for (int attempt = 0; attempt < 3 && !ok; attempt++) {
                if (attempt) {
                    for (int h = 0; h < 3; h++) {
                        double mid = 0.5 * (a + b);
                        if (sparse_count(w, mid, tiny) > j)
                            b = mid;
                        else
                            a = mid;
                    }
                    sig = 0.5 * (a + b);
                    for (size_t k = 0; k < n; k++)
                        x[k] = 1 + 0.37 * (double) ((k * 7919 + j * 104729) % 101) / 101;
                }
                for (int it = 0; it < 8; it++) {
                    sparse_ldl(w, sig, tiny);
                    sparse_ldl_solve(w, x);
                    double nx = 0;
                    for (size_t k = 0; k < n; k++)
                        nx += x[k] * x[k];
                    nx = sqrt(nx);
                    if (!(nx > 0) || !isfinite(nx))
                        break;
                    for (size_t k = 0; k < n; k++)
                        x[k] /= nx;
                    /* rho = x^T A x */
                    double rho = 0;
                    for (size_t k = 0; k < n; k++)
                        rho += w->sp_ad[k] * x[k] * x[k];
                    for (size_t k = 0; k < n; k++)
                        for (size_t t = e->colptr[k]; t < e->colptr[k + 1]; t++)
                            rho += 2 * w->sp_ao[t] * x[k] * x[e->rowind[t]];
                    if (!(rho > a && rho < b))
                        break; /* left its bracket */
                    double d = fabs(rho - sig);
                    sig = rho;
                    /* converged: to rounding, relative, or (x^T A x is
                       good to about eps ||A||) absolute */
                    if (d <= 4 * GSL_DBL_EPSILON * fabs(rho) || d <= 1e-14 * norm) {
                        ok = 1;
                        break;
                    }
                }
            }
            if (!ok) { /* to rounding by bisection, then as below */
                while (b - a > 2 * GSL_DBL_EPSILON * GSL_MAX(fabs(a), fabs(b))) {
                    double mid = 0.5 * (a + b);
                    if (mid <= a || mid >= b)
                        break;
                    if (sparse_count(w, mid, tiny) > j)
                        b = mid;
                    else
                        a = mid;
                }
                sig = 0.5 * (a + b);
                alone = 0;
            }
        }
        ev[j] = sig;
        /* a vector close to earlier ones (eigenvalues within 1e-6 ||A||,
           where a backward-stable vector's error eps ||A|| / gap passes
           2e-10) is orthogonalised against them; one not found by the
           Rayleigh iteration comes from inverse iteration at the bisected
           value */
        int close = j && ev[j] - ev[j - 1] <= 1e-6 * norm;
        if (!alone || close) {
            sparse_ldl(w, sig, tiny);
            for (int it = 0; it < (alone ? 1 : 3); it++) {
                sparse_ldl_solve(w, x);
                for (size_t i = j; i-- > 0 && ev[j] - ev[i] <= 1e-6 * norm;) {
                    double dot = 0;
                    for (size_t k = 0; k < n; k++)
                        dot += gsl_matrix_get(w->U, k, i) * x[k];
                    for (size_t k = 0; k < n; k++)
                        x[k] -= dot * gsl_matrix_get(w->U, k, i);
                }
                double nx = 0;
                for (size_t k = 0; k < n; k++)
                    nx += x[k] * x[k];
                nx = sqrt(nx);
                if (!(nx > 0) || !isfinite(nx))
                    return 1;
                for (size_t k = 0; k < n; k++)
                    x[k] /= nx;
            }
        }
        for (size_t k = 0; k < n; k++)
            gsl_matrix_set(w->U, k, j, x[k]);
        /* residual |A x - l x|, against ||A|| */
        double res = 0;
        for (size_t k = 0; k < n; k++)
            w->sp_b[k] = (w->sp_ad[k] - ev[j]) * x[k];
        for (size_t k = 0; k < n; k++)
            for (size_t t = e->colptr[k]; t < e->colptr[k + 1]; t++) {
                size_t r = e->rowind[t];
                w->sp_b[r] += w->sp_ao[t] * x[k];
                w->sp_b[k] += w->sp_ao[t] * x[r];
            }
        for (size_t k = 0; k < n; k++)
            res = GSL_MAX(res, fabs(w->sp_b[k]));
        if (!(res <= 1e-12 * norm))
            return 1;
    }
#undef SAMPLE
    /* from elimination order to mass order, in place: column j's entry k
       belongs to mass perm[k] (U is rebuilt row by row through A) */
    for (size_t j = 0; j < n; j++)
        for (size_t k = 0; k < n; k++)
            gsl_matrix_set(w->A, e->perm[k], j, gsl_matrix_get(w->U, k, j));
    gsl_matrix_memcpy(w->U, w->A);
    return 0;
}

/* Undamped modes of a system with massless branch nodes: K condensed
 * statically onto the masses, K_mm - K_mz K_zz^-1 K_zm (each node joins
 * one mass by its spring: K_zz is diagonal), dense. */
static int undamped_condensed(wc_modes_t *w, const wc_system_t *sys)
{
    size_t n = sys->n, nm = sys->nm;
    int status;
    if (!w->Kc && !(w->Kc = gsl_matrix_alloc(n, n)))
        return wc_error(WC_EFAIL, "out of memory");
    if (w->sw_nm && w->sw_nm->size != nm) {
        gsl_eigen_symmv_free(w->sw_nm);
        w->sw_nm = NULL;
    }
    if (!w->sw_nm && !(w->sw_nm = gsl_eigen_symmv_alloc(nm)))
        return wc_error(WC_EFAIL, "out of memory");
    double *s = w->xabs;
    for (size_t i = 0; i < nm; i++)
        s[i] = 1 / sqrt(gsl_matrix_get(sys->M, i, i));
    gsl_matrix_view A = gsl_matrix_submatrix(w->A, 0, 0, nm, nm);
    gsl_matrix_view U = gsl_matrix_submatrix(w->U, 0, 0, nm, nm);
    gsl_vector_view f = gsl_vector_subvector(w->freq_hz, 0, nm);
    for (size_t i = 0; i < nm; i++)
        for (size_t j = 0; j < nm; j++) {
            double k = gsl_matrix_get(sys->K, i, j);
            for (size_t p = nm; p < n; p++)
                k -= gsl_matrix_get(sys->K, i, p) * gsl_matrix_get(sys->K, p, j) /
                     gsl_matrix_get(sys->K, p, p);
            gsl_matrix_set(w->Kc, i, j, k);
            gsl_matrix_set(&A.matrix, i, j, s[i] * k * s[j]);
        }
    status = gsl_eigen_symmv(&A.matrix, &f.vector, &U.matrix, w->sw_nm);
    if (status)
        return wc_error(WC_EFAIL, "undamped eigenproblem failed: %s", gsl_strerror(status));
    for (size_t i = 0; i < nm; i++)
        for (size_t j = 0; j < nm; j++)
            gsl_matrix_set(&U.matrix, i, j, s[i] * gsl_matrix_get(&U.matrix, i, j));
    status = gsl_eigen_symmv_sort(&f.vector, &U.matrix, GSL_EIGEN_SORT_VAL_ASC);
    if (status)
        return wc_error(WC_EFAIL, "sorting modes failed: %s", gsl_strerror(status));
    for (size_t j = 0; j < nm; j++) {
        double w2 = gsl_vector_get(&f.vector, j), mu = 0, big = 0;
        if (!(w2 > 0) || !gsl_finite(w2))
            return wc_error(WC_EFAIL,
                            "undamped eigenvalue %zu is %g: the relaxed stiffness "
                            "matrix (Maxwell branches at rest carry no force) is "
                            "not positive definite",
                            j + 1, w2);
        gsl_vector_set(&f.vector, j, sqrt(w2) / (2 * M_PI));
        for (size_t r = 0; r < nm; r++) {
            double u = gsl_matrix_get(&U.matrix, r, j);
            mu += u * gsl_matrix_get(sys->M, r, r) * u;
            if (fabs(u) > fabs(big))
                big = u;
        }
        double scale = (big < 0 ? -1.0 : 1.0) / sqrt(mu);
        for (size_t r = 0; r < nm; r++)
            gsl_matrix_set(&U.matrix, r, j, gsl_matrix_get(&U.matrix, r, j) * scale);
        /* the nodes at rest follow from the masses (static recovery,
           u_p = -K_pp^-1 K_pm u_m: a branch's node moves with its spring's
           end), so that u^T C u sees the branches' dampers */
        for (size_t p = nm; p < n; p++) {
            double v = 0;
            for (size_t i = 0; i < nm; i++)
                v -= gsl_matrix_get(sys->K, p, i) * gsl_matrix_get(&U.matrix, i, j);
            gsl_matrix_set(w->U, p, j, v / gsl_matrix_get(sys->K, p, p));
        }
    }
    return WC_OK;
}

int wc_modes_undamped(wc_modes_t *w, const wc_system_t *sys)
{
    size_t n = w->n;
    int status;
    if (sys->M->size1 != n || sys->K->size1 != n)
        return wc_error(WC_EFAIL, "mode workspace does not fit the system");
    w->nm = sys->nm;
    if (sys->nm < n)
        return undamped_condensed(w, sys);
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
    int sparse = 0;
    if (sys->elim && n >= WC_MODES_SPARSE_MIN && !w->sparse_off) {
        if ((status = sparse_setup(w, sys)))
            return status;
        sparse = sparse_eigen(w, sys, s) == 0;
    }
    if (!sparse) {
        for (size_t i = 0; i < n; i++)
            for (size_t j = 0; j < n; j++)
                gsl_matrix_set(w->A, i, j, s[i] * gsl_matrix_get(sys->K, i, j) * s[j]);
        status = gsl_eigen_symmv(w->A, w->freq_hz, w->U, w->sw);
        if (status)
            return wc_error(WC_EFAIL, "undamped eigenproblem failed: %s",
                            gsl_strerror(status));
    }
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
