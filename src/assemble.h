/* assemble.h: mass, damping and stiffness matrices of a model.
 *
 * For masses y (n), ground displacement y0 and links (k, c):
 *   M y'' + C y' + K y = kg y0 + cg y0'
 * where kg, cg hold the stiffness and damping of the links to ground.  In
 * the frequency domain (y = Y e^{iwt}): Z(w) Y = F(w) y0 with
 *   Z(w) = K - w^2 M + i w C,   F(w) = kg + i w cg. */
#ifndef WC_ASSEMBLE_H
#define WC_ASSEMBLE_H

#include <gsl/gsl_matrix.h>
#include <gsl/gsl_vector.h>

#include "model.h"

typedef struct {
    size_t n;       /* number of masses (degrees of freedom) */
    gsl_matrix *M;  /* mass matrix, kg (diagonal) */
    gsl_matrix *C;  /* damping matrix, N s/m (symmetric) */
    gsl_matrix *K;  /* stiffness matrix, N/m (symmetric) */
    gsl_vector *kg; /* stiffness of links to ground, per mass, N/m */
    gsl_vector *cg; /* damping of links to ground, per mass, N s/m */
} wc_system_t;

/* Allocates a system for model and fills it (wc_system_fill).  Returns
 * WC_OK or WC_EFAIL (no memory); on failure *out is NULL. */
int wc_system_alloc(const wc_model_t *model, wc_system_t **out);

/* Refills sys from model's current values without allocating; model must
 * have as many masses as sys was allocated for. */
void wc_system_fill(wc_system_t *sys, const wc_model_t *model);

/* Frees a system; NULL is a no-op. */
void wc_system_free(wc_system_t *sys);

#endif
