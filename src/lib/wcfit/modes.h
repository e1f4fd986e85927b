/* modes.h: undamped normal modes and damped complex modes of a system.
 *
 * Undamped: K u = w^2 M u (M diagonal: gsl_eigen_symmv of M^-1/2 K M^-1/2;
 * the massless nodes of Maxwell branches condensed out statically, so each
 * branch is at rest: the relaxed stiffness),
 * frequencies ascending, shapes
 * mass-normalised (u^T M u = 1) with their largest component positive.
 * Damped: eigenvalues lambda of the 2n state matrix
 *   A = [0 I; -M^-1 K  -M^-1 C]   (gsl_eigen_nonsymmv)
 * sorted by |lambda|, each pair then refined by Newton's method on the
 * quadratic eigenproblem (l^2 M + l C + K) x = 0 to machine precision; for
 * each, natural frequency |lambda|/2pi, damping ratio -Re(lambda)/|lambda|;
 * a real lambda is an over-damped pole.  With massless branch nodes, the
 * eigenvalues are the finite ones of the pencil [0 I; -K -C] - l [I 0; 0 M]
 * (gsl_eigen_genv; one infinite eigenvalue per node is dropped): 2 nm plus
 * one real relaxation pole per branch, refined the same way.
 *
 * Threads: a wc_modes_t is one thread's; the system is only read. */
#ifndef WC_MODES_H
#define WC_MODES_H

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_permutation.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_vector.h>

#include "assemble.h"
#include "impedance.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    size_t n;                   /* degrees of freedom */
    size_t nm;                  /* of which masses (sys->nm of the last
                                   computation); the rest are the massless
                                   nodes of Maxwell branches */
    size_t nlambda;             /* finite damped eigenvalues: 2 nm + (n - nm) */
    gsl_vector *freq_hz;        /* nm undamped natural frequencies, Hz (of n) */
    gsl_matrix *U;              /* nm mode shapes (columns), kg^-1/2, in the
                                   leading nm columns of n x n; a branch
                                   node's row is its static recovery from
                                   the masses (it follows its spring's end) */
    gsl_vector_complex *lambda; /* nlambda state-space eigenvalues, 1/s (of 2n) */
    gsl_matrix_complex *V;      /* 2n x nlambda eigenvectors (columns): [x; l x] */
    /* with branch nodes: the generalized eigenproblem (allocated once) */
    gsl_matrix *gA, *gB, *Kc;
    gsl_matrix_complex *gV;
    gsl_vector_complex *galpha;
    gsl_vector *gbeta;
    gsl_eigen_genv_workspace *gw;
    gsl_eigen_symmv_workspace *sw_nm; /* for nm < n */
    size_t *gorder;
    /* workspace */
    gsl_matrix *A, *S;
    gsl_vector_complex *q, *y, *d; /* n: Newton vectors */
    wc_impedance_t *imp;        /* Q(lambda) factorised */
    double *xabs;               /* n: |x|, backward errors */
    double *acc;                /* n: row scales, backward errors */
    gsl_eigen_symmv_workspace *sw;
    gsl_eigen_nonsymmv_workspace *nw;
    /* sparse undamped modes (sized for the last system's pattern) */
    const wc_elim_t *sp_elim;   /* the pattern the arrays below are for */
    size_t sp_nnz, sp_npair;
    double *sp_ad, *sp_ao;      /* n, nnz: M^-1/2 K M^-1/2 on the pattern */
    double *sp_a2;              /* nnz: sp_ao squared */
    double *sp_d, *sp_o;        /* n, nnz: factors of A - sigma I */
    size_t *sp_tgt;             /* npair: where each fill update lands */
    double *sp_x, *sp_b;        /* n: inverse iteration */
    double *sp_ss;              /* sp_ncap: Sturm count shifts ... */
    size_t *sp_sc, sp_ncap;     /* ... and counts */
    int sparse_off;             /* 1: always symmv (tests) */
} wc_modes_t;

/* Masses from which wc_modes_undamped takes the sparse path (a system
 * with an elimination order): eigenvalues by bisection on Sturm counts
 * (the inertia of the L D L^T of A - sigma I, Sylvester), vectors by
 * inverse iteration, O(n^2) for a tree; dense symmv below, or where the
 * sparse result fails its residual check. */
#define WC_MODES_SPARSE_MIN 40

/* Above this many masses `wcfit modes` shows damped modes only when asked
 * (--damped): their eigenproblem is O((2n)^3), minutes at n = 1000. */
#define WC_MODES_TABLE_DAMPED_MAX 200

/* One damped mode as reported: a conjugate pair counts once. */
typedef struct {
    double natural_hz; /* |lambda| / 2 pi, Hz */
    double zeta;       /* damping ratio -Re(lambda)/|lambda| (1 for real poles) */
    double damped_hz;  /* |Im(lambda)| / 2 pi, Hz (0 for real poles) */
    double re, im;     /* lambda, 1/s (im >= 0) */
    int underdamped;   /* 1: complex pair, 0: real (over-damped) pole */
} wc_damped_mode_t;

/* Allocates mode storage and workspaces for n degrees of freedom. Returns
 * WC_OK or WC_EFAIL; on failure *out is NULL. */
int wc_modes_alloc(size_t n, wc_modes_t **out);

/* Frees; NULL is a no-op. */
void wc_modes_free(wc_modes_t *w);

/* Computes freq_hz and U for sys (sparse from WC_MODES_SPARSE_MIN masses,
 * see above). Returns WC_OK or WC_EFAIL (eigensolver failure, or a
 * non-positive eigenvalue: K not positive definite). */
int wc_modes_undamped(wc_modes_t *w, const wc_system_t *sys);

/* Computes lambda and V for sys (refined; see above). M must be diagonal.
 * Returns WC_OK or WC_EFAIL. */
int wc_modes_damped(wc_modes_t *w, const wc_system_t *sys);

/* Summarises w->lambda (after wc_modes_damped) into out[], which must have
 * room for 2n entries; *count receives the number written (real poles plus
 * one per conjugate pair), in order of natural frequency. */
void wc_modes_damped_summary(const wc_modes_t *w, wc_damped_mode_t *out,
                             size_t *count);

#ifdef __cplusplus
}
#endif

#endif
