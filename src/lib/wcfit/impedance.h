/* impedance.h: the impedance Z(w) = K - w^2 M + i w C of an assembled
 * system factorised at one frequency, and solves with it: the kernel that
 * the frequency response (frf.h), the complex modes' inverse iteration
 * (modes.h) and the refined peaks (peaks.h) share.
 *
 * Threads: a wc_impedance_t is one thread's; the system is only read. */
#ifndef WC_IMPEDANCE_H
#define WC_IMPEDANCE_H

#include <gsl/gsl_complex.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>
#include <gsl/gsl_vector.h>

#include "assemble.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Z(w) factorised, with F(w), at one frequency: by sparse complex
 * symmetric L D L^T along the system's elimination order (sys->elim: no
 * pivoting, O(n) for a chain or tree), accepted when every pivot is above
 * WC_IMPEDANCE_SPARSE_PIVOT of its row's scale and the factors' growth
 * max_i (|L| |D| |L^T|)_ii / s_i stays below WC_IMPEDANCE_SPARSE_GROWTH (so
 * the backward error stays within a few hundred eps of |Z|: Higham,
 * Accuracy and Stability of Numerical Algorithms, 2nd ed., sec. 9.3);
 * otherwise, or with dense_only, by complex LU with partial pivoting. */
typedef struct {
    size_t n;
    double omega;           /* rad/s of the current factorisation */
    gsl_matrix_complex *LU; /* LU factors of Z(omega); or, sparse, L below
                               the diagonal and D on it, in elimination order */
    gsl_permutation *perm;
    gsl_vector_complex *F;  /* F(omega) = kg + i omega cg */
    double *rowscale;       /* n: sum over the row of |K| + w^2 |M| + w |C| */
    double *growth;         /* n: (|L| |D| |L^T|)_ii, sparse factorisation */
    double *dinv;           /* 2n: 1/D (re, im), sparse factorisation */
    const wc_elim_t *sparse; /* the order of the current sparse factors, or
                               NULL: the factors are dense LU */
    int dense_only;         /* 1: never sparse (tests, benchmarks) */
} wc_impedance_t;

#define WC_IMPEDANCE_SPARSE_PIVOT 1e-6
#define WC_IMPEDANCE_SPARSE_GROWTH 1e3

/* Allocates an n-DOF impedance workspace. Returns WC_OK or WC_EFAIL. */
int wc_impedance_alloc(size_t n, wc_impedance_t **out);

/* Frees; NULL is a no-op. */
void wc_impedance_free(wc_impedance_t *w);

/* Smallest LU pivot relative to the scale of Z's terms below which Z(w)
 * counts as singular (a condition estimate above 1e13). */
#define WC_IMPEDANCE_RCOND 1e-13

/* Builds Z(omega) and F(omega) from sys and factorises Z. Allocates
 * nothing. Returns WC_OK or WC_EFAIL ("impedance matrix singular at F Hz
 * (condition estimate ...)"). */
int wc_impedance_factor(wc_impedance_t *w, const wc_system_t *sys,
                        double omega);

/* Factorises Q(lambda) = lambda^2 M + lambda C + K (the quadratic
 * eigenproblem's matrix; Z(w) = Q(i w)) for inverse iteration near an
 * eigenvalue: sparse (no pivoting) accepting any nonzero pivot, or with
 * dense = 1 by pivoted LU accepting any nonzero pivot; the caller judges
 * the result by its residual.  F is not touched.  Returns WC_OK or
 * WC_EFAIL (a zero pivot). */
int wc_impedance_factor_qep(wc_impedance_t *w, const wc_system_t *sys,
                            gsl_complex lambda, int dense);

/* x = Z^-1 b with the current factors (b and x may not alias). Returns
 * WC_OK or WC_EFAIL (singular Z). */
int wc_impedance_solve(const wc_impedance_t *w, const gsl_vector_complex *b,
                       gsl_vector_complex *x);

#ifdef __cplusplus
}
#endif

#endif
