/* modes.c: the modes' workspace and the undamped modes (the damped ones:
 * modes_damped.c).
 *
 * Undamped modes solve the symmetric-definite pencil (K, M), M diagonal,
 * as the standard symmetric problem M^-1/2 K M^-1/2 (Golub & Van Loan,
 * Matrix Computations, 4th ed., sec. 8.7) with GSL's symmv. */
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
