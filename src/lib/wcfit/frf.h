/* frf.h: steady-state frequency response (displacement transmissibility).
 *
 * For a ground input y0 e^{iwt}, every mass moves as Y e^{iwt} with
 *   Z(w) Y = F(w) y0,  Z = K - w^2 M + i w C,  F = kg + i w cg
 * (see assemble.h); wc_frf_eval returns Y / y0.  Methods are chosen by name
 * from a const table, as GSL does for its solvers:
 *   "direct": complex LU of Z(w) at each frequency (gsl_linalg_complex_LU_*);
 *   "modal":  superposition of the 2n complex modes of the state-space form,
 *             exact for non-proportional damping.
 *
 * Threads: a wc_frf_t is one thread's (its method keeps state between
 * frequencies); the system is only read; wc_frf_observable and
 * wc_phase_deg are pure. */
#ifndef WC_FRF_H
#define WC_FRF_H

#include <gsl/gsl_complex.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>
#include <gsl/gsl_vector.h>

#include "assemble.h"
#include "impedance.h"
#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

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
