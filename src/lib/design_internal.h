/* design_internal.h: what design.c (quantities, set-up, evaluation) and
 * design_search.c (the searches and the multi-start run) share.  Not
 * installed; the wci_ names are not exported from the library. */
#ifndef WC_DESIGN_INTERNAL_H
#define WC_DESIGN_INTERNAL_H

#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multimin.h>
#include <gsl/gsl_vector.h>

#include "assemble.h"
#include "design.h"
#include "frf.h"
#include "modes.h"
#include "passage.h"
#include "peaks.h"

struct wc_design {
    wc_model_t *model; /* owned copy */
    size_t np, nterms, ncons;
    wc_param_ref_t ref[WC_DESIGN_MAX_PARAMS];
    char path[WC_DESIGN_MAX_PARAMS][128]; /* the parameters' paths, for messages */
    double lo[WC_DESIGN_MAX_PARAMS], hi[WC_DESIGN_MAX_PARAMS]; /* log where logscale */
    int logscale[WC_DESIGN_MAX_PARAMS];
    wc_design_term_t terms[WC_DESIGN_MAX_TERMS];
    wc_design_constraint_t cons[WC_DESIGN_MAX_CONSTRAINTS];
    wc_design_options_t opt;
    int need_peaks, need_modes, need_ride, need_static, need_surface;
    wc_passage_t pass;    /* the last run over the surface */
    double *loads;        /* 2 (links + 1): static loads, orientations */
    size_t surface_mass;  /* the one the runs weigh and dose (WC_NONE: all) */
    wc_system_t *sys;
    wc_frf_t *frf;
    wc_peak_t *pk;        /* wc_series_count entries */
    wc_modes_t *modes;
    wc_ride_ws_t *ride;   /* the ride input's nodes, computed once */
    gsl_matrix *Kf;       /* n x n: K factorised for the static solve */
    gsl_vector *y;        /* n: static displacement, m */
    double *x;            /* np: scratch parameter values */
    double *cv;           /* ncons: scratch */
    size_t evals;
    double extra[WC_DESIGN_MAX_EXTRA][WC_DESIGN_MAX_PARAMS]; /* added starts */
    size_t nextra;
    double own[WC_DESIGN_MAX_PARAMS]; /* the model's values of the parameters */
    int failed;           /* an evaluation failed (its message kept) */
    int have_scale;       /* scale_exp set: the first feasible objective seen */
    int scale_exp;        /* its binary exponent (ranks are objective / 2^scale_exp) */
    char fail_msg[300];
    const wc_design_method_t *method;
    int analytic;         /* derivatives in closed form (see wci_design_eval_at) */
    int grad_done;        /* the last evaluation filled them */
    size_t link;          /* the one link whose k and c are the parameters */
    double dscale[WC_DESIGN_MAX_PARAMS]; /* the value used per path value */
    double *dws;          /* 2 n: the ride's mean squares' derivatives */
    gsl_vector *ke;       /* n: K^-1 e, for the deflections' derivatives */
    double fscale;        /* a SQP run's objective divisor (a power of 2) */
    size_t run_start;     /* evals when the current start began */
    gsl_multimin_fminimizer *nm; /* the simplex's */
};

/* wc_design_eval, and with gobj[np] and gcv[ncons np] non-NULL (where
 * d->analytic) the derivatives by the parameters' path values (gcv[k np +
 * j]: constraint k's quantity by parameter j), d->grad_done 1 when they
 * were filled (0 where the rank-one path is near singular: the caller
 * differences).  Returns WC_OK or WC_EFAIL. */
int wci_design_eval_at(wc_design_t *d, const double *p, double *obj, double *cv, double *gobj,
                       double *gcv);

#endif
