/* passage.h: what a time response gives a wheelchair lab (a kerb descent,
 * a run over slats): each mass's peak acceleration and displacement, its
 * ISO 2631-1 weighted r.m.s., VDV and MTVV and its ISO 2631-5:2018 dose
 * Dz; each link's largest, smallest and static force and the rise time of
 * its largest; the contact changes and the time in the air; and the same
 * for "seat" (the first observable's numerator: its mass, and the links
 * between it and the denominator's, the cushion).
 *
 * Fed one output time after another (wc_passage_add; from
 * wc_transient_contact's samples, or wc_transient_stream's without
 * forces), then finished.  Values are named for sweeps, designs and
 * tables: "seat_dz_ms2", "head_peak_acc_ms2", "cushion_force_peak_n",
 * "cushion_compression_peak_mm" (the largest compression beyond the
 * static one of a link between masses: against a stop's gap, bottoming
 * out), ...
 *
 * Threads: a passage is one thread's. */
#ifndef WC_PASSAGE_H
#define WC_PASSAGE_H

#include <stddef.h>

#include "model.h"
#include "ride.h"
#include "transient.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    const wc_model_t *model;
    size_t n, nl, nt, k;     /* masses, links, output times, times added */
    double dt;               /* s */
    const wc_weighting_t *w; /* the weighting of wrms, vdv, mtvv */
    int have_force;          /* forces were added */
    double *acc;             /* nt x n, m/s^2 (kept for the weighting) */
    /* per mass */
    double *peak_acc, *peak_acc_t, *peak_disp, *peak_disp_t; /* m/s^2, s, m, s */
    double *wrms, *vdv, *mtvv, *dz; /* m/s^2, m/s^1.75, m/s^2 (NaN: < 1 s), m/s^2 */
    /* per link */
    double *force;           /* nt x nl, N (kept for the rise times) */
    double *force_static, *force_max, *force_max_t, *force_min, *rise; /* N, N, s, N, s */
    double *sigma;           /* per link: orientation (NULL: not known) */
    double *squeeze;         /* per link between masses: the largest
                                compression beyond the static one, m */
    size_t lifts, touches, stop_closes;
    double airborne_s;       /* s with every unilateral link to ground open */
    size_t seat, frame;      /* the first observable's masses (frame may be
                                WC_GROUND); seat WC_NONE: no observable */
    /* contact tracking */
    size_t nground, nopen;   /* unilateral links to ground, open ones */
    unsigned char *open;     /* per link */
    double open_since;       /* s: since when all are open (-1: not) */
    size_t only;             /* the mass weighted and dosed (WC_NONE: all) */
    int finished;
} wc_passage_t;

/* A passage of nt outputs every dt s of model (borrowed), weighted by w
 * (NULL: unweighted).  static_force: each model link's static compressive force
 * (wc_transient_static_loads), or NULL; sigma: their orientations (from
 * the same), or NULL: then no compressions.  Returns WC_OK, WC_EINPUT (w
 * cannot be applied at 1 / dt Hz: the message says the longest dt) or
 * WC_EFAIL; on failure nothing is left to free. */
int wc_passage_init(wc_passage_t *p, const wc_model_t *model, size_t nt, double dt,
                    const wc_weighting_t *w, const double *static_force, const double *sigma);

/* Output time k (0, 1, ... in order): displacements and accelerations of
 * the n masses and the forces of the links (NULL: not known).  Returns
 * WC_OK, or WC_EINPUT (k out of order, a value not finite). */
int wc_passage_add(wc_passage_t *p, size_t k, const double *disp, const double *acc,
                   const double *force);

/* A contact change (in time order). */
void wc_passage_event(wc_passage_t *p, const wc_contact_event_t *e);

/* Weighs and doses only mass (WC_NONE: every mass, as initialised): the
 * others' wrms, vdv, mtvv and dz stay undefined (a sweep's seat columns,
 * without a transform per mass).  Before wc_passage_finish. */
void wc_passage_only(wc_passage_t *p, size_t mass);

/* After the last time: the weighted values, the doses and the rise times.
 * Returns WC_OK or WC_EFAIL. */
int wc_passage_finish(wc_passage_t *p);

/* Value i (0 ..) of a finished passage: its name into *name (valid while
 * p is) and its value; returns 0 past the last.  Undefined values (MTVV
 * of a run under 1 s, a rise that starts above its 10 %, forces not known)
 * are left out.  buf (size n >= 128) holds the name. */
int wc_passage_value(const wc_passage_t *p, size_t i, char *buf, size_t n, double *value);

/* The value called name, into *value: 1 if there is one, else 0. */
int wc_passage_lookup(const wc_passage_t *p, const char *name, double *value);

/* Frees what p holds; NULL: no-op. */
void wc_passage_clear(wc_passage_t *p);

#ifdef __cplusplus
}
#endif

#endif
