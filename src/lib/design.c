/* design.c: a design's quantities (parsed by name), its set-up, and the
 * evaluation of its objective and constraints with their derivatives in
 * closed form where they exist; the search is in design_search.c (see
 * design.h for the method and its references). */
#include "design.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_multimin.h>

#include "assemble.h"
#include "error.h"
#include "frf.h"
#include "modes.h"
#include "peaks.h"
#include "design_internal.h"
#include "series.h"
#include "model_internal.h"

static int ends_with(const char *s, const char *suffix, size_t *stem)
{
    size_t ls = strlen(s), lx = strlen(suffix);
    if (ls <= lx || strcmp(s + ls - lx, suffix) != 0)
        return 0;
    *stem = ls - lx;
    return 1;
}

static size_t find_series_n(const wc_model_t *m, const char *name, size_t len)
{
    char buf[128];
    if (len >= sizeof buf)
        return WC_NONE;
    memcpy(buf, name, len);
    buf[len] = '\0';
    return wc_series_find(m, buf);
}

static size_t find_mass_n(const wc_model_t *m, const char *name, size_t len)
{
    for (size_t i = 0; i < m->n_mass; i++)
        if (strlen(m->mass[i].name) == len && strncmp(m->mass[i].name, name, len) == 0)
            return i;
    return WC_NONE;
}

static size_t find_link_n(const wc_model_t *m, const char *name, size_t len)
{
    for (size_t i = 0; i < m->n_link; i++)
        if (strlen(m->link[i].name) == len && strncmp(m->link[i].name, name, len) == 0)
            return i;
    return WC_NONE;
}

/* 1 if name is one of a passage's values (passage.h) for model. */
static int surface_name(const wc_model_t *model, const char *name)
{
    static const char *const run[] = {"lift_offs", "touch_downs", "stop_closes", "airborne_s",
                                      "seat_peak_acc_ms2", "seat_wrms_ms2", "seat_vdv_ms175",
                                      "seat_mtvv_ms2", "seat_dz_ms2", "seat_force_peak_n",
                                      "seat_force_static_n", "seat_force_rise_s"};
    static const char *const mass[] = {"_peak_acc_ms2", "_peak_acc_at_s", "_peak_disp_m",
                                       "_mtvv_ms2", "_dz_ms2"};
    static const char *const link[] = {"_force_peak_n", "_force_peak_at_s", "_force_min_n",
                                       "_force_static_n", "_rise_s", "_compression_peak_mm"};
    size_t stem;
    for (size_t k = 0; k < sizeof run / sizeof *run; k++)
        if (strcmp(name, run[k]) == 0)
            return 1;
    for (size_t k = 0; k < sizeof mass / sizeof *mass; k++)
        if (ends_with(name, mass[k], &stem) && find_mass_n(model, name, stem) != WC_NONE)
            return 1;
    for (size_t k = 0; k < sizeof link / sizeof *link; k++)
        if (ends_with(name, link[k], &stem) && find_link_n(model, name, stem) != WC_NONE)
            return 1;
    return 0;
}

int wc_quantity_parse(const wc_model_t *model, const char *name, wc_quantity_t *q)
{
    size_t stem;
    memset(q, 0, sizeof *q);
    q->index = WC_NONE;
    if (strlen(name) >= sizeof q->name)
        return wc_error(WC_EINPUT, "quantity name of %zu characters is too long", strlen(name));
    strcpy(q->name, name);
    if (strcmp(name, "seat_percent") == 0) {
        q->kind = WC_QTY_SEAT;
        q->index = 0;
        return WC_OK;
    }
    if (name[0] == 'f' && isdigit((unsigned char) name[1])) {
        char *end;
        unsigned long k = strtoul(name + 1, &end, 10);
        if (strcmp(end, "_hz") == 0) {
            if (k < 1 || k > model->n_mass)
                return wc_error(WC_EINPUT, "quantity '%s': the model has natural "
                                "frequencies f1_hz to f%zu_hz", name, model->n_mass);
            q->kind = WC_QTY_NATURAL;
            q->index = (size_t) k - 1;
            return WC_OK;
        }
    }
    static const struct {
        const char *suffix;
        wc_quantity_kind_t kind;
        int what; /* 0 series, 1 mass, 2 link */
    } forms[] = {{"_peak", WC_QTY_PEAK, 0},         {"_freq_hz", WC_QTY_PEAK_FREQ, 0},
                 {"_wrms_ms2", WC_QTY_WRMS, 1},     {"_vdv_ms175", WC_QTY_VDV, 1},
                 {"_deflection_mm", WC_QTY_DEFLECTION, 2}};
    for (size_t f = 0; f < sizeof forms / sizeof forms[0]; f++) {
        if (!ends_with(name, forms[f].suffix, &stem))
            continue;
        size_t i = forms[f].what == 0   ? find_series_n(model, name, stem)
                   : forms[f].what == 1 ? find_mass_n(model, name, stem)
                                        : find_link_n(model, name, stem);
        if (i == WC_NONE && surface_name(model, name)) { /* seat_wrms_ms2: the seat's */
            q->kind = WC_QTY_SURFACE;
            q->index = 0;
            return WC_OK;
        }
        if (i == WC_NONE)
            return wc_error(WC_EINPUT, "quantity '%s': the model has no %s '%.*s'", name,
                            forms[f].what == 0   ? "mass or observable"
                            : forms[f].what == 1 ? "mass"
                                                 : "link",
                            (int) stem, name);
        q->kind = forms[f].kind;
        q->index = i;
        return WC_OK;
    }
    if (surface_name(model, name)) {
        q->kind = WC_QTY_SURFACE;
        q->index = 0;
        return WC_OK;
    }
    return wc_error(WC_EINPUT, "unknown quantity '%s' (expected SERIES_peak, SERIES_freq_hz, "
                    "fN_hz, MASS_wrms_ms2, MASS_vdv_ms175, seat_percent, "
                    "LINK_deflection_mm, or over a surface seat_dz_ms2, MASS_peak_acc_ms2, "
                    "MASS_dz_ms2, LINK_force_peak_n, LINK_compression_peak_mm, stop_closes, "
                    "...)", name);
}

int wc_quantity_is_ride(const wc_quantity_t *q)
{
    return q->kind == WC_QTY_WRMS || q->kind == WC_QTY_VDV || q->kind == WC_QTY_SEAT;
}

/* s[0..len) without surrounding blanks, into buf (size n). */
static int trimmed(const char *s, size_t len, char *buf, size_t n)
{
    while (len && isspace((unsigned char) *s))
        s++, len--;
    while (len && isspace((unsigned char) s[len - 1]))
        len--;
    if (len == 0 || len >= n)
        return -1;
    memcpy(buf, s, len);
    buf[len] = '\0';
    return 0;
}

int wc_design_parse_objective(const wc_model_t *model, const char *text,
                              wc_design_term_t *terms, size_t *n)
{
    const char *p = text;
    *n = 0;
    for (;;) {
        const char *plus = strchr(p, '+');
        /* a '+' of an exponent (2e+3) is not a term's end */
        while (plus && plus > p && (plus[-1] == 'e' || plus[-1] == 'E') && plus - 1 > p &&
               isdigit((unsigned char) plus[-2]))
            plus = strchr(plus + 1, '+');
        size_t len = plus ? (size_t) (plus - p) : strlen(p);
        char term[200], qn[160];
        if (trimmed(p, len, term, sizeof term))
            return wc_error(WC_EINPUT, "objective '%.100s': an empty or too long term", text);
        if (*n == WC_DESIGN_MAX_TERMS)
            return wc_error(WC_EINPUT, "objective '%.100s': more than %d terms", text,
                            WC_DESIGN_MAX_TERMS);
        wc_design_term_t *t = &terms[*n];
        char *star = strchr(term, '*');
        t->weight = 1;
        if (star) {
            *star = '\0';
            if (wc_parse_double(term, &t->weight) || !(t->weight > 0))
                return wc_error(WC_EINPUT, "objective '%.100s': the weight '%s' must be a "
                                "number > 0", text, term);
            if (trimmed(star + 1, strlen(star + 1), qn, sizeof qn))
                return wc_error(WC_EINPUT, "objective '%.100s': a weight without a quantity",
                                text);
        } else
            strcpy(qn, term);
        int status = wc_quantity_parse(model, qn, &t->q);
        if (status)
            return wc_error_prefix(status, "objective");
        (*n)++;
        if (!plus)
            return WC_OK;
        p = plus + 1;
    }
}

int wc_design_parse_constraint(const wc_model_t *model, const char *text,
                               wc_design_constraint_t *c)
{
    const char *le = strstr(text, "<="), *ge = strstr(text, ">=");
    const char *op = le ? le : ge;
    char qn[160];
    if (!op || (le && ge))
        return wc_error(WC_EINPUT, "constraint '%.100s': expected QUANTITY<=VALUE or "
                        "QUANTITY>=VALUE", text);
    if (trimmed(text, (size_t) (op - text), qn, sizeof qn))
        return wc_error(WC_EINPUT, "constraint '%.100s': no quantity", text);
    c->upper = op == le;
    if (wc_parse_double(op + 2, &c->bound))
        return wc_error(WC_EINPUT, "constraint '%.100s': the bound '%.40s' is not a finite "
                        "number", text, op + 2);
    int status = wc_quantity_parse(model, qn, &c->q);
    return status ? wc_error_prefix(status, "constraint") : WC_OK;
}

void wc_design_options_default(wc_design_options_t *opt)
{
    memset(opt, 0, sizeof *opt);
    opt->frame = WC_GROUND;
    opt->duration = 3600;
    opt->starts = 8;
    opt->seed = 1;
    opt->max_evals = 4000;
    opt->xtol = 1e-10;
    opt->progress = NULL;
    opt->method = NULL;
    opt->adaptive = 1;
}

void wc_design_options_ride(wc_design_options_t *opt, const wc_ride_input_t *in)
{
    opt->spec = &in->spec;
    opt->weighting = in->weighting;
    opt->seat = in->seat;
    opt->frame = in->frame;
    opt->wheelbase = in->wheelbase;
    opt->speed = in->speed;
    opt->duration = in->duration;
}

void wc_design_free(wc_design_t *d)
{
    if (!d)
        return;
    wc_frf_free(d->frf);
    wc_system_free(d->sys);
    wc_modes_free(d->modes);
    wc_ride_ws_free(d->ride);
    if (d->nm)
        gsl_multimin_fminimizer_free(d->nm);
    gsl_matrix_free(d->Kf);
    gsl_vector_free(d->y);
    gsl_vector_free(d->ke);
    wc_passage_clear(&d->pass);
    free(d->loads);
    free(d->dws);
    free(d->pk);
    free(d->x);
    free(d->cv);
    wc_model_free(d->model);
    free(d);
}

static void need(wc_design_t *d, const wc_quantity_t *q)
{
    switch (q->kind) {
    case WC_QTY_PEAK:
    case WC_QTY_PEAK_FREQ:
        d->need_peaks = 1;
        break;
    case WC_QTY_NATURAL:
        d->need_modes = 1;
        break;
    case WC_QTY_DEFLECTION:
        d->need_static = 1;
        break;
    case WC_QTY_SURFACE:
        d->need_surface = 1;
        break;
    default:
        d->need_ride = 1;
    }
}

/* With a surface and no ride input, a mass's wrms and VDV are the run's. */
static void to_surface(const wc_design_options_t *opt, wc_quantity_t *q)
{
    if (opt->surface && !opt->spec && (q->kind == WC_QTY_WRMS || q->kind == WC_QTY_VDV))
        q->kind = WC_QTY_SURFACE;
}

/* The mass whose weighted values and dose the surface runs need: the
 * seat's, unless a quantity wants another mass's (WC_NONE: every mass). */
static size_t surface_mass(const wc_design_t *d)
{
    int others = 0;
    for (size_t t = 0; t < d->nterms + d->ncons; t++) {
        const char *nm = t < d->nterms ? d->terms[t].q.name : d->cons[t - d->nterms].q.name;
        others |= strncmp(nm, "seat_", 5) != 0 &&
                  (strstr(nm, "_wrms_ms2") || strstr(nm, "_vdv_ms175") ||
                   strstr(nm, "_mtvv_ms2") || strstr(nm, "_dz_ms2"));
    }
    return !others && d->model->n_obs ? d->model->obs[0].num : WC_NONE;
}

int wc_design_alloc(const wc_model_t *model, const wc_sweep_axis_t *params, size_t np,
                    const wc_design_term_t *terms, size_t nterms,
                    const wc_design_constraint_t *cons, size_t ncons,
                    const wc_design_options_t *opt, wc_design_t **out)
{
    wc_design_t *d = NULL;
    int status = WC_OK;
    *out = NULL;
    if (np < 1 || np > WC_DESIGN_MAX_PARAMS)
        return wc_error(WC_EINPUT, "a design needs 1 to %d parameters, got %zu",
                        WC_DESIGN_MAX_PARAMS, np);
    if (nterms < 1 || nterms > WC_DESIGN_MAX_TERMS)
        return wc_error(WC_EINPUT, "a design needs an objective of 1 to %d terms",
                        WC_DESIGN_MAX_TERMS);
    if (ncons > WC_DESIGN_MAX_CONSTRAINTS)
        return wc_error(WC_EINPUT, "more than %d constraints", WC_DESIGN_MAX_CONSTRAINTS);
    if (opt->starts < 1 || opt->max_evals < 10 || !(opt->xtol > 0) || !opt->grid)
        return wc_error(WC_EINPUT, "design options: at least 1 start, 10 evaluations, "
                        "xtol > 0 and a frequency grid");
    if ((status = wc_seed_check(opt->seed)))
        return status;
    if (!(d = calloc(1, sizeof *d)))
        return wc_error(WC_EFAIL, "out of memory");
    d->np = np;
    d->nterms = nterms;
    d->ncons = ncons;
    d->opt = *opt;
    memcpy(d->terms, terms, nterms * sizeof *terms);
    if (ncons)
        memcpy(d->cons, cons, ncons * sizeof *cons);
    if ((status = wc_model_copy(model, &d->model)))
        goto fail;
    for (size_t j = 0; j < np; j++) {
        const wc_sweep_axis_t *a = &params[j];
        for (size_t i = 0; i < j; i++)
            if (strcmp(params[i].path, a->path) == 0) {
                status = wc_error(WC_EINPUT, "%s is a design parameter twice", a->path);
                goto fail;
            }
        if ((status = wc_model_param_ref(d->model, a->path, &d->ref[j])))
            goto fail;
        if (d->ref[j].kind == WC_PARAM_SCALE_TISSUE || d->ref[j].kind == WC_PARAM_AMPLITUDE) {
            status = wc_error(WC_EINPUT, "%s cannot be a design parameter (a switch or the "
                              "input's amplitude)", a->path);
            goto fail;
        }
        if (!(a->hi > a->lo) || (status = wc_model_check_value(d->model, &d->ref[j], a->path,
                                                                a->lo)) ||
            (status = wc_model_check_value(d->model, &d->ref[j], a->path, a->hi))) {
            if (!status)
                status = wc_error(WC_EINPUT, "%s: the range %g..%g needs lo < hi", a->path,
                                  a->lo, a->hi);
            goto fail;
        }
        d->logscale[j] = a->logscale != 0;
        if (d->logscale[j] && !(a->lo > 0)) {
            status = wc_error(WC_EINPUT, "%s: a log range needs lo > 0", a->path);
            goto fail;
        }
        d->own[j] = *d->ref[j].value;
        snprintf(d->path[j], sizeof d->path[j], "%s", a->path);
        d->lo[j] = d->logscale[j] ? log(a->lo) : a->lo;
        d->hi[j] = d->logscale[j] ? log(a->hi) : a->hi;
    }
    if ((status = wc_sweep_axes_check(d->model, params, np)))
        goto fail;
    for (size_t t = 0; t < nterms; t++) {
        to_surface(opt, &d->terms[t].q);
        need(d, &d->terms[t].q);
    }
    for (size_t k = 0; k < ncons; k++) {
        to_surface(opt, &d->cons[k].q);
        need(d, &d->cons[k].q);
    }
    if (d->need_surface && !opt->surface) {
        status = wc_error(WC_EINPUT, "surface quantities (seat_dz_ms2, MASS_peak_acc_ms2, "
                          "LINK_force_peak_n, ...) need a surface to drive over, at a speed");
        goto fail;
    }
    if (d->need_ride && !opt->spec) {
        status = wc_error(WC_EINPUT, "ride quantities (wrms, VDV, SEAT) need a ride input: "
                          "a road's class and speed, or a measured PSD");
        goto fail;
    }
    size_t n = d->model->n_dof;
    if ((status = wc_system_alloc(d->model, &d->sys)))
        goto fail;
    if (d->need_peaks) {
        if ((status = wc_frf_alloc(wc_frf_direct, d->sys, &d->frf)))
            goto fail;
        if (!(d->pk = calloc(wc_series_count(d->model), sizeof *d->pk)))
            goto nomem;
    }
    if (d->need_modes && (status = wc_modes_alloc(n, &d->modes)))
        goto fail;
    if (d->need_ride && (status = wc_ride_ws_alloc(opt->spec, opt->weighting, opt->wheelbase,
                                                   opt->speed, n, &d->ride)))
        goto fail;
    /* a cushion's k and c (one kelvin link's, nothing else): the ride by the
       rank-one path from the model's own values */
    size_t link = wc_ride_lowrank_link(d->model, d->sys, d->ref, np);
    if (d->need_ride && link != WC_NONE &&
        (status = wc_ride_ws_lowrank(d->ride, d->model, d->sys, link)))
        goto fail;
    if (d->need_static && (!(d->Kf = gsl_matrix_alloc(n, n)) || !(d->y = gsl_vector_alloc(n)) ||
                           !(d->ke = gsl_vector_alloc(n))))
        goto nomem;
    if (d->need_surface && !(d->loads = wc_calloc_n(2 * d->model->n_link + 2, 1,
                                                    sizeof *d->loads)))
        goto nomem;
    d->surface_mass = surface_mass(d);
    /* closed-form derivatives: every parameter a k or c (not coupled to
       another path) of one kelvin link, every quantity a ride one by the
       rank-one path or a static deflection */
    d->analytic = link != WC_NONE && !d->need_peaks && !d->need_modes && !d->need_surface;
    for (size_t j = 0; j < np && d->analytic; j++) {
        int coupled = 0;
        d->dscale[j] = wc_model_param_scale(d->model, &d->ref[j], &coupled);
        d->analytic = !coupled && isfinite(d->dscale[j]);
    }
    d->link = link;
    if (d->analytic && !(d->dws = wc_malloc_n(n, 2, sizeof *d->dws)))
        goto nomem;
    /* a peak (several resonances trading places) and a run with contact
       (lift-offs and stops that come and go) are not smooth in the
       parameters */
    int smooth = !d->need_peaks && !d->need_surface;
    d->method = opt->method ? opt->method : &wc_design_methods[smooth ? 0 : 1];
    if (!(d->nm = gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, np)))
        goto nomem;
    if (!(d->x = wc_malloc_n(np, 1, sizeof *d->x)) || !(d->cv = wc_malloc_n(ncons, 1, sizeof *d->cv)))
        goto nomem;
    *out = d;
    return WC_OK;
nomem:
    status = wc_error(WC_EFAIL, "out of memory");
fail:
    wc_design_free(d);
    return status;
}

void wc_design_set_bound(wc_design_t *d, size_t k, double bound)
{
    if (k < d->ncons)
        d->cons[k].bound = bound;
}

void wc_design_add_start(wc_design_t *d, const double *p)
{
    if (d->nextra < WC_DESIGN_MAX_EXTRA)
        memcpy(d->extra[d->nextra++], p, d->np * sizeof *p);
}

/* The static displacement under the model's weight: K y = -g M 1. */
static int static_solve(wc_design_t *d)
{
    const wc_system_t *s = d->sys;
    int status = gsl_matrix_memcpy(d->Kf, s->K);
    for (size_t i = 0; i < s->n; i++)
        gsl_vector_set(d->y, i, -WC_DESIGN_GRAVITY * gsl_matrix_get(s->M, i, i));
    if (!status)
        status = gsl_linalg_cholesky_decomp1(d->Kf);
    if (!status)
        status = gsl_linalg_cholesky_svx(d->Kf, d->y);
    if (status)
        return wc_error(WC_EFAIL, "static deflection: the stiffness matrix is not positive "
                        "definite (%s)", gsl_strerror(status));
    return WC_OK;
}

static double quantity(const wc_design_t *d, const wc_quantity_t *q, const wc_ride_t *ride)
{
    const wc_model_t *m = d->model;
    switch (q->kind) {
    case WC_QTY_PEAK:
        return d->pk[q->index].peak;
    case WC_QTY_PEAK_FREQ:
        return d->pk[q->index].freq_hz;
    case WC_QTY_NATURAL:
        return gsl_vector_get(d->modes->freq_hz, q->index);
    case WC_QTY_WRMS:
        return ride->wrms[q->index];
    case WC_QTY_VDV:
        return ride->vdv[q->index];
    case WC_QTY_SEAT:
        return ride->seat_percent;
    case WC_QTY_DEFLECTION: {
        const wc_link_t *l = &m->link[q->index];
        double ya = gsl_vector_get(d->y, l->a);
        double yb = l->b == WC_GROUND ? 0 : gsl_vector_get(d->y, l->b);
        return 1e3 * fabs(ya - yb);
    }
    case WC_QTY_SURFACE: {
        double v;
        return wc_passage_lookup(&d->pass, q->name, &v) ? v : GSL_NAN;
    }
    }
    return GSL_NAN;
}

/* e^T v for link l's ends (e = e_a - e_b). */
static double link_diff(const wc_link_t *l, const gsl_vector *v)
{
    return gsl_vector_get(v, l->a) - (l->b == WC_GROUND ? 0 : gsl_vector_get(v, l->b));
}

/* dq/d(value used) of q by the link d->link's k (p 0) or c (p 1), at the
 * evaluation just made (d->analytic): the ride's from the rank-one path's
 * d(wrms^2) (wrms = sqrt(ms), VDV = (3 T)^1/4 sqrt(ms), SEAT = 100
 * sqrt(ms_seat / ms_frame)); a deflection's from K dy = -dK y, dK/dk =
 * e e^T (d->ke = K^-1 e), nothing by c. */
static double quantity_deriv(const wc_design_t *d, const wc_quantity_t *q, const wc_ride_t *ride,
                             int p)
{
    size_t n = d->model->n_dof;
    const double *dms = d->dws ? d->dws + p * n : NULL;
    switch (q->kind) {
    case WC_QTY_WRMS:
        return dms[q->index] / (2 * ride->wrms[q->index]);
    case WC_QTY_VDV: {
        double w = ride->wrms[q->index];
        return ride->vdv[q->index] * dms[q->index] / (2 * w * w);
    }
    case WC_QTY_SEAT: {
        double ws = ride->wrms[ride->seat], dl = dms[ride->seat] / (ws * ws);
        if (ride->frame != WC_GROUND) {
            double wf = ride->wrms[ride->frame];
            dl -= dms[ride->frame] / (wf * wf);
        }
        return ride->seat_percent * dl / 2;
    }
    case WC_QTY_DEFLECTION: {
        if (p == 1)
            return 0;
        const wc_link_t *l = &d->model->link[q->index], *c = &d->model->link[d->link];
        double dq = -link_diff(c, d->y) * link_diff(l, d->ke);
        return 1e3 * (link_diff(l, d->y) < 0 ? -dq : dq);
    }
    default:
        return GSL_NAN;
    }
}

/* The run over the options' surface at the current values, into d->pass. */
static int surface_run(wc_design_t *d)
{
    wc_passage_clear(&d->pass);
    return wc_sweep_surface_run(d->model, d->sys, d->opt.surface, d->surface_mass, d->loads,
                                &d->pass);
}

int wci_design_eval_at(wc_design_t *d, const double *p, double *obj, double *cv, double *gobj,
                       double *gcv)
{
    wc_ride_t ride;
    int status = WC_OK, have_ride = 0, grad = gobj && d->analytic;
    memset(&ride, 0, sizeof ride);
    wc_model_params_put(d->model, d->ref, p, d->np); /* O(masses + links) */
    wc_system_fill(d->sys, d->model);
    d->evals++;
    if (d->need_peaks && ((status = wc_frf_update(d->frf)) ||
                          (status = wc_peaks_find(d->frf, d->model, d->opt.grid, d->pk))))
        goto done;
    if (d->need_modes && (status = wc_modes_undamped(d->modes, d->sys)))
        goto done;
    if (d->need_static && (status = static_solve(d)))
        goto done;
    if (grad && d->need_static) {
        const wc_link_t *l = &d->model->link[d->link];
        gsl_vector_set_zero(d->ke);
        gsl_vector_set(d->ke, l->a, 1);
        if (l->b != WC_GROUND)
            gsl_vector_set(d->ke, l->b, -1);
        if ((status = gsl_linalg_cholesky_svx(d->Kf, d->ke))) {
            status = wc_error(WC_EFAIL, "static deflection: %s", gsl_strerror(status));
            goto done;
        }
    }
    if (d->need_surface && (status = surface_run(d)))
        goto done;
    if (d->need_ride) {
        const wc_design_options_t *o = &d->opt;
        int used = 0;
        if ((status = wc_ride_ws_compute_lowrank(d->ride, d->model, o->seat, o->frame,
                                                 o->duration, &used, &ride,
                                                 grad ? d->dws : NULL)) ||
            (!used && (status = wc_ride_ws_compute(d->ride, d->model, d->sys, o->seat, o->frame,
                                                   o->duration, &ride))))
            goto done;
        have_ride = 1;
        grad = grad && used; /* near the update's singularity: no derivatives */
    }
    double f = 0;
    for (size_t t = 0; t < d->nterms; t++)
        f += d->terms[t].weight * quantity(d, &d->terms[t].q, &ride);
    *obj = f;
    for (size_t k = 0; cv && k < d->ncons; k++)
        cv[k] = quantity(d, &d->cons[k].q, &ride);
    d->grad_done = grad;
    for (size_t j = 0; grad && j < d->np; j++) {
        int pc = d->ref[j].kind == WC_PARAM_C;
        double g = 0;
        for (size_t t = 0; t < d->nterms; t++)
            g += d->terms[t].weight * quantity_deriv(d, &d->terms[t].q, &ride, pc);
        gobj[j] = g * d->dscale[j];
        for (size_t k = 0; k < d->ncons; k++)
            gcv[k * d->np + j] = quantity_deriv(d, &d->cons[k].q, &ride, pc) * d->dscale[j];
    }
done:
    if (have_ride)
        wc_ride_clear(&ride);
    return status;
}

int wc_design_eval(wc_design_t *d, const double *p, double *obj, double *cv)
{
    return wci_design_eval_at(d, p, obj, cv, NULL, NULL);
}

