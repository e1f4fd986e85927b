/* zeros.h: the zeros (antiresonances) of one mass's response to the
 * ground input: the complex frequencies s where Y_d(s) = 0.  A ratio
 * observable num/d has its poles there (the system's poles cancel in the
 * ratio), so these are where its peaks are.
 *
 * Thread safety: a wc_zeros_t is one thread's; sys is only read. */
#ifndef WC_ZEROS_H
#define WC_ZEROS_H

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>
#include <gsl/gsl_vector.h>

#include "assemble.h"
#include "impedance.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    size_t n;                  /* degrees of freedom of the systems it takes */
    gsl_matrix *A, *B;         /* 2n x 2n: the linearised pencil */
    gsl_vector_complex *alpha; /* 2n */
    gsl_vector *beta;          /* 2n */
    gsl_eigen_gen_workspace *gw, *gw1; /* 2n; n */
    gsl_matrix *G;             /* n - 1 square (n >= 3): the undamped zeros'
                                  standard eigenproblem (NULL: QZ only) */
    gsl_vector_complex *ev;    /* n - 1: its eigenvalues */
    gsl_eigen_nonsymm_workspace *nw; /* n - 1 */
    size_t nz;                 /* zeros found (of 2n) */
    gsl_vector_complex *s;     /* 2n: the zeros, 1/s (s = -zeta w + i w_d),
                                  those with Im s >= 0, ascending Im s */
    int approx;                /* 1: estimates (springpots, or the
                                  undamped zeros with first-order damping) */
    /* the undamped zeros (wc_zeros_undamped), kept for the next system
       with the same K', M' */
    gsl_matrix *Kp, *Mp, *Kc, *Mc; /* n x n: K', M'; their cached copies */
    size_t cache_d;            /* the mass the cache is for (WC_NONE: none) */
    double cache_lo, cache_hi; /* and the range, rad/s */
    size_t nr;                 /* real undamped zeros in range, with vectors */
    size_t ncx;                /* undamped zeros off the axis */
    gsl_complex *cx;           /* n: those, 1/s */
    double *w0;                /* n: their frequencies, rad/s */
    double *ym;                /* n: y^T M' x of each (left and right null
                                  vectors), for their first-order damping */
    gsl_matrix *X, *Yl;        /* n x n: right and left null vectors (columns) */
    gsl_matrix *LU;            /* n x n */
    gsl_permutation *perm;     /* n */
    gsl_vector *v;             /* n */
    wc_impedance_t *imp;       /* n: K - w0^2 M, sparse, for the vectors */
    gsl_vector_complex *zb, *zx; /* n: its right-hand side and solution */
    size_t nsparse;            /* real zeros whose vectors came from the sparse
                                  solves, since allocated (diagnostics) */
} wc_zeros_t;

/* Allocates a workspace for systems of n degrees of freedom.  Returns
 * WC_OK or WC_EFAIL; on failure *out is NULL. */
int wc_zeros_alloc(size_t n, wc_zeros_t **out);

/* Frees; NULL is a no-op. */
void wc_zeros_free(wc_zeros_t *w);

/* The zeros of Y_d (d < sys->nm, a mass) with Im s >= 0 into w->s[0 ..
 * w->nz - 1]: the finite eigenvalues of the quadratic Q(s) = Z(s) with
 * column d replaced by -F(s) (Z = K + s C + s^2 M, F = kg + s cg; Y_d = 0
 * and the input is the unknown in d's place).  A springpot (c (i w)^alpha)
 * enters as the spring and dashpot equal to it at omega_ref (rad/s):
 * w->approx = 1, the zeros are estimates.  Returns WC_OK or WC_EFAIL. */
int wc_zeros_compute(wc_zeros_t *w, const wc_system_t *sys, size_t d, double omega_ref);

/* As wc_zeros_compute, cheaper: the zeros of the undamped Q (C = 0,
 * springpots left out: the relaxed model, as undamped modes), each real one
 * in [wlo, whi] rad/s given the first-order damping of C' and the
 * springpots at its frequency, Re s = -(y^T C' x) / (2 y^T M' x) for its
 * right and left null vectors x, y (w->approx = 1).  The undamped zeros
 * and vectors are kept: a system with the same K', M' (a sweep of
 * dampings) costs O(n^2) a zero.  Returns WC_OK or WC_EFAIL. */
int wc_zeros_undamped(wc_zeros_t *w, const wc_system_t *sys, size_t d, double wlo,
                      double whi);

#ifdef __cplusplus
}
#endif

#endif
