/* model_internal.h: the layout of a model (model.h's wc_model_t), for the
 * library's own modules (not installed: callers use model.h's accessors). */
#ifndef WC_MODEL_INTERNAL_H
#define WC_MODEL_INTERNAL_H

#include "model.h"

struct wc_model {
    size_t n_mass, n_link, n_obs, n_group;
    size_t n_branch;        /* Maxwell branches (zener and maxwell links) */
    size_t n_link_all;      /* n_link + 2 n_branch: with the internal links */
    size_t n_dof;           /* n_mass + n_branch degrees of freedom */
    wc_group_t *groups;     /* n_group groups */
    wc_mass_t *mass;        /* n_mass masses, in model order */
    wc_link_t *link;        /* n_link_all links: the model's, then internal */
    wc_observable_t *obs;   /* n_obs observables (complex ratios num/den) */
    double y0;              /* ground displacement amplitude, m (default 1) */
    char **files;           /* every file read, owned; wc_pos_t.file points here */
    size_t n_files;
    char *driven;           /* the mass whose motion is prescribed (wc_model_drive),
                               owned; NULL: the ground's */
};

/* *m replaced by the model with mass's motion prescribed (wc_model_drive;
 * *m freed, NULL on failure): the model file's "drive: MASS", pos where it
 * says so.  Returns WC_OK, WC_EINPUT ("FILE:LINE:COL: drive: ...") or
 * WC_EFAIL. */
int wci_model_drive_named(wc_model_t **m, const char *mass, const wc_pos_t *pos);

#endif
