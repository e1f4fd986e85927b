/* transient_internal.h: the state-space system of a time response, shared
 * by transient.c (linear) and contact.c (contact that can be lost): one
 * builder for both, so a contact state is the linear model with links
 * left out and stops put in (not installed). */
#ifndef WC_TRANSIENT_INTERNAL_H
#define WC_TRANSIENT_INTERNAL_H

#include <gsl/gsl_matrix.h>

#include "assemble.h"
#include "model.h"

/* An extra spring and damper (a stop in action) between masses a and b,
 * or a and ground input `input` (b WC_GROUND). */
typedef struct {
    size_t a, b, input;
    double k, c; /* N/m, N s/m */
} wci_tr_extra_t;

/* One contact state of a model: inputs, links left out, extras, and a
 * constant force. */
typedef struct {
    size_t m;                 /* ground inputs */
    const size_t *input_of;   /* per link (n_link_all): a link to ground's
                                 input (< m); others unread */
    const unsigned char *off; /* per link (n_link_all) or NULL: 1 = left out
                                 (kelvin links only) */
    size_t nextra;
    const wci_tr_extra_t *extra;
    const double *f0;         /* n masses: constant force, N, or NULL */
} wci_tr_cfg_t;

/* The system s' = A s + B [u; 1] of state s = [y; q; r] (N = 2 n + nz: n
 * masses' displacements y, q = y' - M^-1 cg u, one state r per Maxwell
 * branch), and what makes it: K0 (n x n, the masses' stiffness without
 * the branches), kg and Minv_cg (m x n: each input's ground stiffness,
 * and its ground damping over the mass). */
typedef struct {
    size_t n, nz, N, m;
    gsl_matrix *A;  /* N x N */
    gsl_matrix *B;  /* N x (m + 1): the last column the constant force's */
    gsl_matrix *K0; /* n x n */
    double *kg, *Minv_cg; /* m x n each */
    double *work;   /* 2 n n + m n */
} wci_tr_sys_t;

int wci_tr_sys_alloc(size_t n, size_t nz, size_t m, wci_tr_sys_t *ts);
void wci_tr_sys_free(wci_tr_sys_t *ts);

/* Fills ts (allocated for sys->nm, sys->n - sys->nm, cfg->m) for cfg.
 * Returns WC_OK. */
int wci_tr_build(const wc_model_t *model, const wc_system_t *sys, const wci_tr_cfg_t *cfg,
                 wci_tr_sys_t *ts);

/* The static equilibrium of ts under constant inputs u (m) and its
 * constant force: K0 y = kg u + f0 (the branches' dampers carry no static
 * force), y' = 0, each branch's spring unstretched; into s (N).  Returns
 * WC_OK or WC_EFAIL (no equilibrium: a mass held by no spring). */
int wci_tr_settle(const wc_model_t *model, const wci_tr_cfg_t *cfg, const wci_tr_sys_t *ts,
                  const double *u, gsl_vector *s);

/* The static equilibrium under gravity g (m/s^2) of cfg (f0 unread; ts
 * is rebuilt), and from it each model link's compressive load load[j]
 * (N, >= 0) and orientation sigma[j] (+1: it pushes its first end up).
 * Returns WC_OK or WC_EFAIL. */
int wci_tr_static_loads(const wc_model_t *model, const wc_system_t *sys,
                        const wci_tr_cfg_t *cfg, wci_tr_sys_t *ts, double g, double *load,
                        double *sigma);

/* eE = exp(Ea) of Ea = [A h, B h, 0; 0, 0, I; 0, 0, 0] (N + 2 mb square,
 * mb = B's columns): Phi, G1 and G2 of a step of length h, s(h) = Phi s +
 * G1 u + G2 du for inputs linear from u to u + du (first-order hold); or,
 * for Ea of N + 3 mb, [A h, B h, 0, 0; 0, 0, I, 0; 0, 0, 0, I; 0, 0, 0, 0]:
 * s(h) = Phi s + G1 u + G2 d1 + G3 d2 for inputs u + d1 x + d2 x^2 / 2
 * over x = 0 .. 1 of the step (second-order hold).  Returns WC_OK or
 * WC_EFAIL. */
int wci_tr_discretise(const gsl_matrix *A, const gsl_matrix *B, double h, gsl_matrix *Ea,
                      gsl_matrix *eE);

#endif
