/* contact_internal.h: what contact.c (the run) and contact_input.c (the
 * inputs each wheel sees) share (not installed). */
#ifndef WC_CONTACT_INTERNAL_H
#define WC_CONTACT_INTERNAL_H

#include <gsl/gsl_matrix.h>
#include <stdint.h>

#include "transient.h"
#include "transient_internal.h"

#define WCI_MAX_ELEMS 62      /* unilateral links and stops at most */
#define WCI_CACHE 32          /* contact states kept discretised */
#define WCI_WHEEL_TRAVEL 1e-4 /* m: a wheel's envelope is sampled this often */

typedef struct {   /* a unilateral link or a stop */
    size_t link;   /* model link */
    size_t a, b;   /* b: mass or WC_GROUND */
    size_t input;  /* b ground: the link's input */
    double k, c;   /* N/m, N s/m */
    double sigma;  /* +1: pushes a away from b as a force up on a */
    double off;    /* N: its force at delta = 0 (P, or -k gap) */
    int stop;
} elem_t;

typedef struct {
    uint64_t mask;    /* elements in action */
    int used;
    gsl_matrix *A, *B; /* N x N, N x (m + 1) */
    double *Minv_cg;   /* m x n */
    gsl_matrix *ec, *ef; /* exp for the coarse and the fine step */
    double *tc, *tf;     /* their first N rows transposed (E x N): a step
                            is then N-long axpys, which vectorise */
    int have_fine;       /* ef, tf are made (when first needed) */
} state_t;

typedef struct {
    const wc_model_t *model;
    const wc_system_t *sys;
    const wc_contact_run_t *run;
    size_t n, nz, N, m, mb, E, ne;
    elem_t el[WCI_MAX_ELEMS];
    size_t *input_of;   /* per link (n_link_all) */
    size_t *track_link; /* per input: its link */
    double *load, *sigma; /* per model link: static load P (N), orientation */
    /* building */
    wci_tr_sys_t ts;
    unsigned char *off;
    wci_tr_extra_t extra[WCI_MAX_ELEMS];
    double *f0;
    state_t cache[WCI_CACHE];
    size_t next_slot;
    gsl_matrix *Ea, *eT; /* a step of any length */
    double hc, hf;       /* s: coarse and fine steps */
    double *z;           /* E: a step's augmented state */
    double *tT;          /* E x N: eT's rows transposed (in z's block) */
} ctx_t;

static inline int wci_is_on(uint64_t mask, size_t e) { return (int) ((mask >> e) & 1u); }

/* The inputs over a step (second-order hold): u(x) = u + v x + w x^2 / 2
 * for x = 0 .. tau from its start (mb each: the tracks, then the constant
 * force's 1). */
typedef struct {
    double *u, *v, *w;
} hold_t;

/* The first corner of track tr after t (+ tol), or INFINITY: a point
 * follower's vertex, an input's sample or jump. */
double wci_track_corner(const ctx_t *c, size_t tr, double t, double tol);

/* 1 if track tr needs the fine step over [t, t + hc]: a wheel with a
 * radius near a feature, a half-sine under way. */
int wci_track_fine(const ctx_t *c, size_t tr, double t);

/* The hold over [t0, t1] into in. */
void wci_inputs(const ctx_t *c, double t0, double t1, const hold_t *in);

/* The inputs' values ut and slopes vt a time x into the hold. */
void wci_hold_at(const ctx_t *c, const hold_t *in, double x, double *ut, double *vt);

#endif
