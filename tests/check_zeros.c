/* check_zeros.c: the zeros of a mass's response (zeros.c) against QZ of
 * the pencil they are defined by. */
#include <check.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_sort.h>
#include <math.h>
#include <stdlib.h>
#include "assemble.h"
#include "genmodel.h"
#include "suites.h"
#include "testutil.h"
#include "zeros.h"

/* The undamped zeros of Y_d for sys by QZ of (K', M') (K with column d
 * replaced by -kg, M' = M but 0 at d), classified as zeros.c does: the
 * real ones' frequencies into w0 (sorted, *nr), the count of those off
 * the axis into *ncx. */
static void qz_zeros(const wc_system_t *sys, size_t d, double *w0, size_t *nr, size_t *ncx)
{
    size_t n = sys->n;
    gsl_matrix *A = gsl_matrix_alloc(n, n), *B = gsl_matrix_calloc(n, n);
    gsl_vector_complex *al = gsl_vector_complex_alloc(n);
    gsl_vector *be = gsl_vector_alloc(n);
    gsl_eigen_gen_workspace *gw = gsl_eigen_gen_alloc(n);
    for (size_t i = 0; i < n; i++) {
        for (size_t j = 0; j < n; j++)
            gsl_matrix_set(A, i, j, j == d ? -gsl_vector_get(sys->kg, i)
                                           : gsl_matrix_get(sys->K, i, j));
        if (i != d)
            gsl_matrix_set(B, i, i, gsl_matrix_get(sys->M, i, i));
    }
    ck_assert_int_eq(gsl_eigen_gen(A, B, al, be, gw), 0);
    *nr = *ncx = 0;
    for (size_t j = 0; j < n; j++) {
        double b = gsl_vector_get(be, j);
        gsl_complex a = gsl_vector_complex_get(al, j);
        if (!(b != 0) || !(gsl_complex_abs(a) < 1e24 * fabs(b)))
            continue;
        gsl_complex lam = gsl_complex_div_real(a, b);
        if (fabs(GSL_IMAG(lam)) <= 1e-8 * gsl_complex_abs(lam) && GSL_REAL(lam) > 0) {
            w0[(*nr)++] = sqrt(GSL_REAL(lam));
            continue;
        }
        gsl_complex s = gsl_complex_mul_imag(gsl_complex_sqrt(lam), 1.0);
        if (GSL_IMAG(s) < 0)
            s = gsl_complex_negative(s);
        *ncx += GSL_IMAG(s) > 0 && GSL_IMAG(lam) <= 0;
    }
    gsl_sort(w0, 1, *nr);
    gsl_eigen_gen_free(gw);
    gsl_vector_free(be);
    gsl_vector_complex_free(al);
    gsl_matrix_free(B);
    gsl_matrix_free(A);
}

/* For every mass d of m: wc_zeros_undamped's real zeros and the number
 * off the axis equal QZ's (frequencies to 1e-9 of the largest). */
static void same_as_qz(const wc_model_t *m, const char *what)
{
    wc_system_t *sys = tu_system(m);
    size_t n = sys->n;
    wc_zeros_t *zw = NULL;
    double *w0 = malloc(n * sizeof *w0), *mine = malloc(n * sizeof *mine);
    ck_assert_int_eq(wc_zeros_alloc(n, &zw), WC_OK);
    for (size_t d = 0; d < sys->nm; d++) {
        size_t nr, ncx;
        qz_zeros(sys, d, w0, &nr, &ncx);
        ck_assert_int_eq(wc_zeros_undamped(zw, sys, d, 0, 1e12), WC_OK);
        ck_assert_msg(zw->nr == nr && zw->ncx == ncx,
                      "%s, mass %zu: %zu real and %zu complex zeros, QZ %zu and %zu", what, d,
                      zw->nr, zw->ncx, nr, ncx);
        for (size_t j = 0; j < nr; j++)
            mine[j] = zw->w0[j];
        gsl_sort(mine, 1, nr);
        for (size_t j = 0; j < nr; j++)
            ck_assert_msg(fabs(mine[j] - w0[j]) <= 1e-9 * w0[nr - 1],
                          "%s, mass %zu, zero %zu: %.15g rad/s, QZ %.15g", what, d, j,
                          mine[j], w0[j]);
    }
    free(w0);
    free(mine);
    wc_zeros_free(zw);
    wc_system_free(sys);
}

/* The undamped zeros, found by a real eigenproblem of n - 1 where every
 * other mass is positive (a mass with and without a ground link: e != 0
 * and e = 0 with its extra eigenvalue dropped) and by QZ elsewhere
 * (massless Maxwell nodes), against QZ of the pencil: chains, trees and
 * loops of 8 and 30 masses, the paper's model. */
START_TEST(test_undamped_as_qz)
{
    static const wc_gen_kind_t kinds[] = {WC_GEN_CHAIN, WC_GEN_TREE, WC_GEN_LOOPS};
    static const size_t sizes[] = {8, 30};
    char what[64];
    for (size_t k = 0; k < 3; k++)
        for (size_t s = 0; s < 2; s++) {
            char *yaml = NULL;
            ck_assert_int_eq(wc_gen_model(kinds[k], sizes[s], 11 + k + 7 * s, 0.02, &yaml),
                             WC_OK);
            wc_model_t *m = tu_model(yaml);
            free(yaml);
            snprintf(what, sizeof what, "kind %zu, %zu masses", k, sizes[s]);
            same_as_qz(m, what);
            wc_model_free(m);
        }
    wc_model_t *m = tu_model_file("params/foam.yaml");
    same_as_qz(m, "foam");
    wc_model_free(m);
    m = tu_model("masses: [{name: a, m: 2}, {name: b, m: 1}, {name: c, m: 0.5}]\n"
                 "links:\n"
                 "  - {name: g, between: [a, ground], k: 4000, c: 10}\n"
                 "  - {name: ab, between: [a, b], k: 2000, c: 5}\n"
                 "  - {name: abr, between: [a, b], model: maxwell, k1: 800, c1: 50}\n"
                 "  - {name: bc, between: [b, c], k: 1000, c: 1}\n"
                 "  - {name: cg, between: [c, ground], k: 300, c: 1}\n");
    same_as_qz(m, "maxwell");
    wc_model_free(m);
}
END_TEST

/* max |Q v| / (|Q| |v|) (right) or max |v^T Q| / (|Q| |v|) (left), Q =
 * K' - w0^2 M' for mass d, v column j of V. */
static double null_residual(const wc_system_t *sys, size_t d, double w0, const gsl_matrix *V,
                            size_t j, int left)
{
    size_t n = sys->n;
    double r = 0, qmax = 0, vmax = 0;
    for (size_t a = 0; a < n; a++) {
        double sum = 0;
        for (size_t b = 0; b < n; b++) {
            size_t i = left ? b : a, k = left ? a : b; /* Q(i, k) */
            double q = k == d ? -gsl_vector_get(sys->kg, i) : gsl_matrix_get(sys->K, i, k);
            if (i == k && k != d)
                q -= w0 * w0 * gsl_matrix_get(sys->M, i, i);
            sum += q * gsl_matrix_get(V, b, j);
            qmax = GSL_MAX(qmax, fabs(q));
        }
        r = GSL_MAX(r, fabs(sum));
        vmax = GSL_MAX(vmax, fabs(gsl_matrix_get(V, a, j)));
    }
    return r / (qmax * vmax);
}

/* The real zeros' null vectors: from two sparse solves (the default) and
 * from inverse iteration (the impedance kept dense), both null vectors of
 * Q to 1e-10, and the first-order damped zeros the same to 1e-8: chains
 * and trees of 8 and 30 masses, the paper's model; a third or more of
 * each model's vectors from the sparse solves (the rest meet a pivot of
 * K - w0^2 M too small to eliminate unpivoted). */
START_TEST(test_vectors_direct)
{
    static const wc_gen_kind_t kinds[] = {WC_GEN_CHAIN, WC_GEN_TREE};
    static const size_t sizes[] = {8, 30};
    size_t checked = 0, damped = 0;
    for (size_t c = 0; c < 5; c++) {
        wc_model_t *m;
        if (c < 4) {
            char *yaml = NULL;
            ck_assert_int_eq(wc_gen_model(kinds[c / 2], sizes[c % 2], 5 + c, 0.02, &yaml),
                             WC_OK);
            m = tu_model(yaml);
            free(yaml);
        } else
            m = tu_model_file("params/foam.yaml");
        wc_system_t *sys = tu_system(m);
        size_t n = sys->n, checked_model = 0;
        double mmax = 0;
        for (size_t i = 0; i < n; i++)
            mmax = GSL_MAX(mmax, gsl_matrix_get(sys->M, i, i));
        wc_zeros_t *zs = NULL, *zd = NULL;
        ck_assert_int_eq(wc_zeros_alloc(n, &zs), WC_OK);
        ck_assert_int_eq(wc_zeros_alloc(n, &zd), WC_OK);
        zd->imp->dense_only = 1;
        ck_assert_ptr_nonnull(sys->elim);
        for (size_t d = 0; d < sys->nm; d++) {
            ck_assert_int_eq(wc_zeros_undamped(zs, sys, d, 0, 1e12), WC_OK);
            ck_assert_int_eq(wc_zeros_undamped(zd, sys, d, 0, 1e12), WC_OK);
            ck_assert_uint_eq(zs->nr, zd->nr);
            ck_assert_uint_eq(zs->nz, zd->nz);
            for (size_t j = 0; j < zs->nr; j++)
                for (int left = 0; left < 2; left++) {
                    const gsl_matrix *Vs = left ? zs->Yl : zs->X, *Vd = left ? zd->Yl : zd->X;
                    double rs = null_residual(sys, d, zs->w0[j], Vs, j, left),
                           rd = null_residual(sys, d, zd->w0[j], Vd, j, left);
                    ck_assert_msg(rs <= GSL_MAX(1e-10, rd) && rd <= 1e-8,
                                  "model %zu, mass %zu, zero %zu, %s: residuals %.3g (sparse), "
                                  "%.3g (inverse iteration)", c, d, j, left ? "left" : "right",
                                  rs, rd);
                }
            /* the damped estimates of the real zeros with y^T M' x away
               from 0 (near 0 the first-order damping means nothing: a
               zero of a part the input cannot reach, say) */
            for (size_t q = 0; q < zs->nr; q++) {
                if (!(fabs(zs->ym[q]) >= 1e-6 * mmax && fabs(zd->ym[q]) >= 1e-6 * mmax))
                    continue;
                double rs = GSL_NAN, rd = GSL_NAN;
                for (size_t t = 0; t < zs->nz; t++) {
                    if (GSL_IMAG(gsl_vector_complex_get(zs->s, t)) == zs->w0[q])
                        rs = GSL_REAL(gsl_vector_complex_get(zs->s, t));
                    if (GSL_IMAG(gsl_vector_complex_get(zd->s, t)) == zd->w0[q])
                        rd = GSL_REAL(gsl_vector_complex_get(zd->s, t));
                }
                ck_assert_msg(fabs(rs - rd) <= 1e-8 * hypot(rd, zd->w0[q]),
                              "model %zu, mass %zu, zero at %.15g rad/s: Re s %.15g, inverse "
                              "iteration %.15g", c, d, zs->w0[q], rs, rd);
                damped++;
            }
            checked += zs->nr;
            checked_model += zs->nr;
            ck_assert_uint_eq(zd->nsparse, 0);
        }
        ck_assert_msg(zs->nsparse * 3 >= checked_model,
                      "model %zu: %zu of %zu real zeros' vectors from sparse solves", c,
                      zs->nsparse, checked_model);
        wc_zeros_free(zs);
        wc_zeros_free(zd);
        wc_system_free(sys);
        wc_model_free(m);
    }
    ck_assert_uint_gt(checked, 50);
    ck_assert_uint_gt(damped, 40);
}
END_TEST

Suite *zeros_suite(void)
{
    Suite *s = suite_create("zeros");
    TCase *tc = tcase_create("undamped");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_undamped_as_qz);
    tcase_add_test(tc, test_vectors_direct);
    suite_add_tcase(s, tc);
    return s;
}
