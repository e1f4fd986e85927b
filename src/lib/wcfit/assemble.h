/* assemble.h: mass, damping and stiffness matrices of a model.
 *
 * For the degrees of freedom y (n: masses, then the massless nodes of
 * Maxwell branches), ground displacement y0 and links (k, c):
 *   M y'' + C y' + K y = kg y0 + cg y0'
 * where kg, cg hold the stiffness and damping of the links to ground.  In
 * the frequency domain (y = Y e^{iwt}): Z(w) Y = F(w) y0 with
 *   Z(w) = K - w^2 M + i w C + sum_l c_l (i w)^alpha_l b_l b_l^T,
 *   F(w) = kg + i w cg + sum_l c_l (i w)^alpha_l [b_l to ground] e_a,
 * the sum over the springpots of fractional links (b_l = e_a - e_b, or e_a
 * to ground), which K and C leave out (their k is in K).
 *
 * Threads: wc_system_alloc and wc_elim_alloc only read the model.  A
 * system is written by wc_system_fill and read by every solver: threads
 * may share one while none fills it. */
#ifndef WC_ASSEMBLE_H
#define WC_ASSEMBLE_H

#include <gsl/gsl_complex.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_vector.h>

#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* An elimination order of Z's graph (masses, links between them) with the
 * fill it makes: Z = P L D L^T P^T needs column k of L only at rows
 * rowind[colptr[k] .. colptr[k+1]-1] (positions in the order, ascending,
 * all > k).  Minimum degree (Tinney & Walker, Proc. IEEE 55(11), 1967):
 * leaves first, so a chain or tree has no fill and solves in O(n). */
typedef struct {
    size_t n;
    size_t *perm;   /* n: the mass eliminated k-th */
    size_t *iperm;  /* n: where mass i is eliminated (perm's inverse) */
    size_t *colptr; /* n + 1 */
    size_t *rowind; /* colptr[n] entries */
    double flops;   /* complex multiply-adds of one factorisation */
} wc_elim_t;

/* A fractional link's springpot: c (i w)^alpha between a and b. */
typedef struct {
    size_t a, b;    /* ends: degrees of freedom, b may be WC_GROUND */
    double c;       /* N s^alpha / m (scaled with its group's tissue) */
    double alpha;   /* 0 < alpha <= 1 */
    int rear;       /* to ground through the rear input */
} wc_springpot_t;

typedef struct {
    size_t n;       /* degrees of freedom: the masses, then the internal
                       massless nodes of Maxwell branches (model.h) */
    size_t nm;      /* of which masses (M[i][i] > 0 exactly for i < nm) */
    gsl_matrix *M;  /* mass matrix, kg (diagonal) */
    gsl_matrix *C;  /* damping matrix, N s/m (symmetric) */
    gsl_matrix *K;  /* stiffness matrix, N/m (symmetric) */
    gsl_vector *kg; /* stiffness of links to ground, per mass, N/m */
    gsl_vector *cg; /* damping of links to ground, per mass, N s/m */
    /* set by wc_system_alloc (NULL for a system built by hand: dense) */
    wc_elim_t *elim; /* sparse elimination of Z, NULL where dense is cheaper */
    double *rowabs;  /* 3n: per row, sum of |K|, N/m; of |M|, kg; of |C|, N s/m */
    size_t npot;     /* springpots (fractional links) */
    wc_springpot_t *pot; /* npot, refilled by wc_system_fill */
} wc_system_t;

/* A springpot's impedance c (i w)^alpha at w > 0 (principal branch: c
 * w^alpha e^{i pi alpha / 2}). */
gsl_complex wc_springpot_z(double c, double alpha, double omega);

/* Link l's impedance at w > 0, force over end displacement, from its own
 * k and c: k + i w c, or k + c (i w)^alpha for a fractional link (a zener
 * or maxwell link's branch is its internal links'). */
gsl_complex wc_link_z(const wc_link_t *l, double omega);

/* Allocates a system for model and fills it (wc_system_fill).  Returns
 * WC_OK or WC_EFAIL (no memory); on failure *out is NULL. */
int wc_system_alloc(const wc_model_t *model, wc_system_t **out);

/* Refills sys from model's current values without allocating; model must
 * have as many masses as sys was allocated for. */
void wc_system_fill(wc_system_t *sys, const wc_model_t *model);

/* Adds a spring k (N/m) and dashpot c (N s/m) between a and b (b =
 * WC_GROUND: to ground, into kg and cg too) to sys, and to its row sums;
 * negative k, c take back as much (a change of a link's values). */
void wc_system_add_link(wc_system_t *sys, size_t a, size_t b, double k, double c);

/* Adds m (kg) to mass i of sys, and to its row sums. */
void wc_system_add_mass(wc_system_t *sys, size_t i, double m);

/* The minimum-degree elimination order of model's link graph and its fill
 * (wc_elim_t).  Returns WC_OK or WC_EFAIL; on failure *out is NULL. */
int wc_elim_alloc(const wc_model_t *model, wc_elim_t **out);

/* Frees; NULL is a no-op. */
void wc_elim_free(wc_elim_t *e);

/* Frees a system; NULL is a no-op. */
void wc_system_free(wc_system_t *sys);

#ifdef __cplusplus
}
#endif

#endif
