/* sqp_internal.h: a small dense SQP for design.c: minimise a smooth f(t)
 * over the unit box t in [0,1]^n under smooth constraints c_k(t) <= 0.
 * Not installed; the wci_ names are not exported from the library.
 *
 * Method: Fletcher's S-l1-QP (Fletcher, Practical Methods of Optimization,
 * 2nd ed., 1987, ch. 14; Nocedal & Wright, Numerical Optimization, 2nd ed.,
 * 2006, sec. 18.5): each step minimises the quadratic model
 * g.d + d.B.d/2 + rho sum max(0, c + J d) within the box, the l1 penalty
 * keeping the subproblem feasible when the linearised constraints are not;
 * the step is accepted on the l1 merit f + rho sum max(0, c) by backtracking,
 * after one second-order correction of a rejected full step (against the
 * Maratos effect); B is the BFGS approximation of the Lagrangian's Hessian
 * with Powell's damping (Powell, in Numerical Analysis Dundee 1977, LNM 630,
 * 1978).  The subproblem is solved in its dual, a bound-constrained QP in
 * the multipliers (0 <= lambda <= rho for the constraints, >= 0 for the
 * box), by projected Gauss-Seidel (Hildreth, Naval Res. Logist. Q. 4, 1957)
 * finished by an exact solve on the free multipliers. */
#ifndef WC_SQP_INTERNAL_H
#define WC_SQP_INTERNAL_H

#include <stddef.h>

#define WCI_SQP_MAX_N 16 /* parameters */
#define WCI_SQP_MAX_M 16 /* constraints */

/* f, c[m] at t[n]; with g and J non-NULL also df/dt (g[n]) and dc_k/dt
 * (J[k n + j]).  Returns 0, or non-zero where it cannot be evaluated (the
 * step is then shortened). */
typedef int (*wci_sqp_fn)(void *data, const double *t, double *f, double *c, double *g,
                          double *J);

typedef struct {
    size_t n, m;      /* parameters (<= WCI_SQP_MAX_N), constraints (<= WCI_SQP_MAX_M) */
    double xtol;      /* a step shorter than this (max norm, in t) ends the run */
    size_t max_iter;  /* steps at most */
    int cheap_gradient; /* 1: ask for the gradient at every trial point (it
                           costs about an evaluation); 0: only where a step
                           is accepted (differences: n or 2n evaluations) */
} wci_sqp_opts_t;

/* Minimises from t[n] (in the box; moved into it), leaving the best point
 * on the merit in t.  *calls counts fn's calls.  Returns 0, or fn's
 * non-zero status where the start itself cannot be evaluated. */
int wci_sqp_minimize(wci_sqp_fn fn, void *data, const wci_sqp_opts_t *o, double *t,
                     size_t *calls);

#endif
