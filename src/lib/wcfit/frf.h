/* frf.h: steady-state frequency response (displacement transmissibility).
 *
 * For a ground input y0 e^{iwt}, every mass moves as Y e^{iwt} with
 *   Z(w) Y = F(w) y0,  Z = K - w^2 M + i w C,  F = kg + i w cg
 * (see assemble.h); wc_frf_eval returns Y / y0.  Methods are chosen by name
 * from a const table, as GSL does for its solvers:
 *   "direct": complex LU of Z(w) at each frequency (gsl_linalg_complex_LU_*);
 *   "modal":  superposition of the 2n complex modes of the state-space form,
 *             exact for non-proportional damping. */
#ifndef WC_FRF_H
#define WC_FRF_H

#include <gsl/gsl_complex.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>
#include <gsl/gsl_vector.h>

#include "assemble.h"
#include "model.h"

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

typedef struct {
    const char *name;
    size_t size; /* bytes of method state */
    int (*alloc)(void *state, size_t n);
    int (*init)(void *state, const wc_system_t *sys);
    int (*eval)(void *state, const wc_system_t *sys, double omega,
                gsl_vector_complex *Y);
    void (*free)(void *state);
} wc_frf_type;

typedef struct {
    const wc_frf_type *type;
    const wc_system_t *sys; /* borrowed */
    void *state;
} wc_frf_t;

extern const wc_frf_type *wc_frf_direct;
extern const wc_frf_type *wc_frf_modal;

/* NULL-terminated table of all methods. */
extern const wc_frf_type *const wc_frf_types[];

/* The method called name, or NULL. */
const wc_frf_type *wc_frf_lookup(const char *name);

/* Allocates an evaluator of method type for sys (borrowed: it must outlive
 * the evaluator) and initialises it.  Returns WC_OK or WC_EFAIL; on failure
 * *out is NULL. */
int wc_frf_alloc(const wc_frf_type *type, const wc_system_t *sys,
                 wc_frf_t **out);

/* Re-initialises after sys's values changed (wc_system_fill). */
int wc_frf_update(wc_frf_t *frf);

/* Y[i] = Y_i / y0 at freq_hz (> 0) for every mass i; Y has n entries.
 * Allocates nothing. Returns WC_OK or WC_EFAIL (singular Z). */
int wc_frf_eval(wc_frf_t *frf, double freq_hz, gsl_vector_complex *Y);

/* Frees; NULL is a no-op. */
void wc_frf_free(wc_frf_t *frf);

/* The observable's complex ratio Y_num / Y_den (den may be ground: y0). */
gsl_complex wc_frf_observable(const wc_observable_t *obs,
                              const gsl_vector_complex *Y);

/* Phase of z in degrees, in (-180, 180]. */
double wc_phase_deg(gsl_complex z);

#ifdef __cplusplus
}
#endif

#endif
