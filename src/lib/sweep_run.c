/* sweep_run.c: the sweep's per-point work (the low-rank update or the
 * direct solve per frequency, refined peaks, the lowest natural frequency)
 * and the threads over points (see sweep.h). */
/* gsl_complex stays the struct of GSL's other modules (same layout as
 * double complex); this file computes in C99 complex arithmetic. */
#define GSL_COMPLEX_LEGACY 1
#include <complex.h>
#include <errno.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "assemble.h"
#include "error.h"
#include "frf.h"
#include "modes.h"
#include "peaks.h"
#include "peaks_internal.h"
#include "series.h"
#include "simd_internal.h"
#include "sweep_internal.h"
#include "model_internal.h"

/* ---- per-thread work ---------------------------------------------------- */

#define GROUP 8    /* points whose refinements are solved in one batch */
#define PLAN_CAP WCI_PEAKS_PLAN_CAP

/* the rank-one table at one (dk, dm), by field (see r1_prepare) */
enum { R1K_AR, R1K_AI, R1K_CR, R1K_CI, R1K_TN, R1K_TD, R1K_STRIDE };

typedef struct {
    wc_model_t *model;      /* private copy */
    wc_system_t *sys;
    wc_impedance_t *imp;
    wc_modes_t *modes;
    gsl_vector_complex *Y;
    double *km_prev;        /* K/M axis values of the last f1 computed */
    int km_valid;
    double f1_prev;
    int sys_point;          /* sys holds this point's values */
    unsigned long fallbacks;
    unsigned long batched;  /* refinements that started from a batch */
    wc_peaks_workspace_t *pw; /* refined peaks */
    wc_series_t *ser;       /* nseries: the series as masses */
    double *mag;            /* nseries x nf: |T|^2 on the grid */
    double *r1k;            /* R1K_STRIDE x r1n: the rank-one table at r1_dk,
                               r1_dm (see r1_prepare) */
    double r1_dk, r1_dm;    /* N/m, kg: the element's changes r1k is for */
    int r1_valid;
    unsigned char *r1bad;   /* r1n: where the rank-one pass was unreliable */
    wc_param_ref_t *ref;    /* naxes: the axes in the private model */
    size_t model_point;     /* 1 + the point the model holds, 0: none */
    wc_system_t *sys0;      /* the base model's, where points patch it (see
                               load_point), else NULL */
    int delta;              /* dk, dc, dm hold this point's changes */
    double dk[WC_SWEEP_MAX_ELEMENTS], dc[WC_SWEEP_MAX_ELEMENTS],
        dm[WC_SWEEP_MAX_ELEMENTS]; /* N/m, N s/m, kg */
    /* groups of GROUP points whose refinements' first solves are batched
       (point_group): lane j's system, magnitudes and solves; sys and mag
       point at the lane being worked on */
    wci_peaks_batch_t *batch; /* NULL: no groups */
    wc_system_t *lsys[GROUP]; /* lsys[0]: the worker's own sys */
    double *lmag;           /* GROUP x magsize */
    size_t magsize;
    wci_peaks_plan_t lplan[GROUP]; /* their refinements */
    double *ly;             /* GROUP x PLAN_CAP x 8 n: the plans' solves */
} worker_t;

static void worker_free(worker_t *w)
{
    wc_model_free(w->model);
    for (size_t j = 0; j < GROUP; j++)
        wc_system_free(w->lsys[j]);
    wci_peaks_batch_free(w->batch);
    free(w->ly);
    wc_system_free(w->sys0);
    wc_impedance_free(w->imp);
    wc_modes_free(w->modes);
    gsl_vector_complex_free(w->Y);
    free(w->km_prev);
    wc_peaks_workspace_free(w->pw);
    free(w->ser);
    free(w->lmag);
    free(w->r1k);
    free(w->r1bad);
    free(w->ref);
}

static int worker_init(worker_t *w, const wc_sweep_t *sw)
{
    memset(w, 0, sizeof *w);
    size_t n = sw->model->n_dof;
    int status;
    if ((status = wc_model_copy(sw->model, &w->model)) ||
        (status = wc_system_alloc(w->model, &w->sys)) ||
        (status = wc_impedance_alloc(n, &w->imp)) ||
        (status = wc_modes_alloc(n, &w->modes)))
        return status;
    w->Y = gsl_vector_complex_alloc(n);
    w->km_prev = calloc(sw->naxes, sizeof *w->km_prev);
    w->ser = wc_malloc_n(sw->nseries, 1, sizeof *w->ser);
    w->lsys[0] = w->sys;
    w->ref = wc_malloc_n(sw->naxes, 1, sizeof *w->ref);
    w->r1k = wc_malloc_n(GSL_MAX(sw->r1n, 1), R1K_STRIDE, sizeof *w->r1k);
    w->r1bad = wc_malloc_n(GSL_MAX(sw->r1n, sw->grid.n), 1, sizeof *w->r1bad);
    if (!w->Y || !w->km_prev || !w->ser || !w->ref || !w->r1k || !w->r1bad)
        return wc_error(WC_EFAIL, "out of memory");
    for (size_t a = 0; a < sw->naxes; a++)
        if ((status = wc_model_param_ref(w->model, sw->axis[a].path, &w->ref[a])))
            return status;
    if (!sw->peak_grid &&
        (status = wc_peaks_workspace_alloc(w->model, sw->grid.n, &w->pw)))
        return status;
    int patch = sw->nel > 0;
    for (size_t j = 0; j < sw->nel; j++)
        patch = patch && !sw->el[j].pot;
    if (patch && (status = wc_system_alloc(sw->model, &w->sys0)))
        return status;
    for (size_t s = 0; s < sw->nseries; s++)
        w->ser[s] = wc_series_of(sw->model, sw->series[s]);
    /* the reference case's refinements in batches (see point_group) */
    if (w->pw && w->sys0 && sw->r1 && (status = wci_peaks_batch_alloc(w->sys, &w->batch)))
        return status;
    w->magsize = GSL_MAX(sw->nseries * sw->grid.n, sw->r1n);
    w->mag = w->lmag = wc_malloc_n(w->batch ? GROUP : 1, w->magsize, sizeof *w->lmag);
    if (!w->lmag || (w->batch && !(w->ly = wc_malloc_n(GROUP * PLAN_CAP, 8 * n, sizeof *w->ly))))
        return wc_error(WC_EFAIL, "out of memory");
    for (size_t j = 1; w->batch && j < GROUP; j++)
        if ((status = wc_system_alloc(w->model, &w->lsys[j])))
            return status;
    return WC_OK;
}

/* Puts point p's values into the worker's model (once per point). */
static void set_point(worker_t *w, const wc_sweep_t *sw, size_t p)
{
    if (w->model_point == p + 1)
        return;
    wc_model_params_put(w->model, w->ref, sw->values + p * sw->naxes, sw->naxes);
    w->model_point = p + 1;
}

/* ... and into its system: where the point's changes are known and no
 * element is a springpot, the base system with each element's change
 * added as wc_system_fill adds a link or a mass, else filled from the
 * model.  The two agree to rounding. */
static void load_point(worker_t *w, const wc_sweep_t *sw, size_t p)
{
    set_point(w, sw, p);
    w->sys_point = 1;
    if (!w->delta || !w->sys0) {
        wc_system_fill(w->sys, w->model);
        return;
    }
    wc_system_t *s = w->sys;
    const wc_system_t *s0 = w->sys0;
    const gsl_matrix *from[] = {s0->K, s0->C, s0->M};
    gsl_matrix *to[] = {s->K, s->C, s->M};
    for (int m = 0; m < 3; m++) /* rows by memcpy (gsl_matrix_memcpy: by element) */
        for (size_t i = 0; i < s->n; i++)
            memcpy(to[m]->data + i * to[m]->tda, from[m]->data + i * from[m]->tda,
                   s->n * sizeof *to[m]->data);
    gsl_vector_memcpy(s->kg, s0->kg);
    gsl_vector_memcpy(s->cg, s0->cg);
    memcpy(s->rowabs, s0->rowabs, 3 * s->n * sizeof *s->rowabs);
    memcpy(s->pot, s0->pot, s->npot * sizeof *s->pot);
    for (size_t j = 0; j < sw->nel; j++) {
        const element_t *e = &sw->el[j];
        if (e->mass)
            wc_system_add_mass(s, e->a, w->dm[j]);
        else
            wc_system_add_link(s, e->a, e->b, w->dk[j], w->dc[j]);
    }
}

/* |T|^2 of each series from the worker's full solution Y, and T itself
 * (re, im: only its phase is used). */
static void series_from_full(const wc_sweep_t *sw, const worker_t *w,
                             double *mag2, double *re, double *im)
{
    const wc_model_t *m = w->model;
    for (size_t s = 0; s < sw->nseries; s++) {
        size_t q = sw->series[s];
        gsl_complex t = wc_series_complex(m, q, w->Y);
        re[s] = GSL_REAL(t);
        im[s] = GSL_IMAG(t);
        mag2[s] = re[s] * re[s] + im[s] * im[s];
    }
}

static int direct_at(worker_t *w, const wc_sweep_t *sw, size_t p, double omega,
                     double *mag2, double *re, double *im)
{
    int status;
    if (!w->sys_point)
        load_point(w, sw, p);
    if ((status = wc_impedance_factor(w->imp, w->sys, omega)) ||
        (status = wc_impedance_solve(w->imp, w->imp->F, w->Y)))
        return status;
    series_from_full(sw, w, mag2, re, im);
    return WC_OK;
}


/* Lowest undamped natural frequency at point p, reusing the last one when
 * no axis that changes K or M moved. */
static int f1_at(worker_t *w, const wc_sweep_t *sw, size_t p, double *f1)
{
    int same = w->km_valid;
    for (size_t a = 0; a < sw->naxes && same; a++)
        if (sw->km_axis[a] && sw->values[p * sw->naxes + a] != w->km_prev[a])
            same = 0;
    if (!same) {
        int status;
        if (!w->sys_point)
            load_point(w, sw, p);
        if ((status = wc_modes_undamped(w->modes, w->sys)))
            return status;
        w->f1_prev = gsl_vector_get(w->modes->freq_hz, 0);
        for (size_t a = 0; a < sw->naxes; a++)
            w->km_prev[a] = sw->values[p * sw->naxes + a];
        w->km_valid = 1;
    }
    *f1 = w->f1_prev;
    return WC_OK;
}

/* The rank-one update of the reference case (one element, one series):
 * T = (A + d B) / (C + d D) (sweep_internal.h) with d = dr + i omega dc,
 * dr = dk - omega^2 dm.  r1_prepare puts A + dr B, C + dr D and the
 * cancellation tests' dc-free scales into the worker's table r1k once per
 * (dk, dm), which a k x c map's points share along c; r1_pass then costs
 * per frequency two complex multiply-adds, two norms and a division, four
 * frequencies at a time (GCC's and clang's vector extensions: SIMD on any
 * target): |T|^2 into mag[nf] and bad[k] 1 where the numerator or the
 * denominator cancels below CANCEL_TOL of its terms (solve directly). */
static void r1_prepare(worker_t *w, const wc_sweep_t *sw, double dk, double dm)
{
    size_t n = sw->r1n;
    const double *r1 = sw->r1, can2 = 2 * CANCEL_TOL * CANCEL_TOL;
    double *t = w->r1k;
    for (size_t k = 0; k < n; k++) {
        double dr = dk - r1[R1_OM2 * n + k] * dm;
        t[R1K_AR * n + k] = r1[R1_AR * n + k] + dr * r1[R1_BR * n + k];
        t[R1K_AI * n + k] = r1[R1_AI * n + k] + dr * r1[R1_BI * n + k];
        t[R1K_CR * n + k] = r1[R1_CR * n + k] + dr * r1[R1_DR * n + k];
        t[R1K_CI * n + k] = r1[R1_CI * n + k] + dr * r1[R1_DI * n + k];
        t[R1K_TN * n + k] = can2 * (r1[R1_A2 * n + k] + dr * dr * r1[R1_B2 * n + k]);
        t[R1K_TD * n + k] = can2 * (r1[R1_C2 * n + k] + dr * dr * r1[R1_D2 * n + k]);
    }
    w->r1_dk = dk;
    w->r1_dm = dm;
    w->r1_valid = 1;
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
/* an AVX2 build besides the baseline's, chosen at load time (no FMA: the
   same roundings, so the same numbers) */
__attribute__((target_clones("avx2", "default")))
#endif
static size_t r1_pass(const wc_sweep_t *sw, const double *t, double dc, double *mag,
                      unsigned char *bad)
{
    size_t n = sw->r1n, nbad = 0;
    const double *r1 = sw->r1, can2 = 2 * CANCEL_TOL * CANCEL_TOL;
    const v4d vdc = {dc, dc, dc, dc}, vcan = {can2, can2, can2, can2};
    v4l any = {0, 0, 0, 0};
    /* four frequencies from k: n2 / d2 = |T|^2, b: the lanes that cancel */
#define F(f) V4_LOAD(r1 + (f) * n + k)
#define G(f) V4_LOAD(t + (f) * n + k)
#define R1_BLOCK()                                                              \
    v4d y = F(R1_OM) * vdc, y2 = y * y;                                         \
    v4d br = F(R1_BR), bi = F(R1_BI), dr = F(R1_DR), di = F(R1_DI);             \
    v4d nr = G(R1K_AR) - y * bi, ni = G(R1K_AI) + y * br;                       \
    v4d er = G(R1K_CR) - y * di, ei = G(R1K_CI) + y * dr;                       \
    v4d n2 = nr * nr + ni * ni, d2 = er * er + ei * ei;                         \
    v4l b = (n2 < G(R1K_TN) + vcan * y2 * F(R1_B2)) |                           \
            (d2 < G(R1K_TD) + vcan * y2 * F(R1_D2))
    for (size_t k = 0; k < n; k += R1_LANES) { /* r1n: a multiple of 4 */
        R1_BLOCK();
        V4_STORE(mag + k, n2 / d2);
        any |= b;
    }
    if (!V4L_ANY(any))
        return 0;
    for (size_t k = 0; k < n; k += R1_LANES) { /* rare: which ones */
        R1_BLOCK();
        (void) n2;
        for (int j = 0; j < R1_LANES; j++) {
            bad[k + j] = b[j] != 0;
            nbad += b[j] != 0;
        }
    }
#undef R1_BLOCK
#undef F
#undef G
    return nbad;
}

/* T at grid frequency k by the same update (times |C + d D|^2: only its
 * phase is used). */
static double complex r1_T(const wc_sweep_t *sw, const double *t, double dc, size_t k)
{
    size_t n = sw->r1n;
    const double *r1 = sw->r1;
    double y = r1[R1_OM * n + k] * dc;
    double complex num = t[R1K_AR * n + k] - y * r1[R1_BI * n + k] +
                         I * (t[R1K_AI * n + k] + y * r1[R1_BR * n + k]);
    double complex den = t[R1K_CR * n + k] - y * r1[R1_DI * n + k] +
                         I * (t[R1K_CI * n + k] + y * r1[R1_DR * n + k]);
    return num * conj(den);
}

/* Point p's grid: |T|^2 of every series at every grid frequency into
 * w->mag (the low-rank update where it applies), and out's grid maxima. */
static int point_grid(worker_t *w, const wc_sweep_t *sw, wc_sweep_method_t method,
                      size_t p, double *out)
{
    size_t ns = sw->nseries, nf = sw->grid.n;
    double mag2[WC_SWEEP_MAX_SERIES], best[WC_SWEEP_MAX_SERIES], re[WC_SWEEP_MAX_SERIES],
        im[WC_SWEEP_MAX_SERIES], bre[WC_SWEEP_MAX_SERIES], bim[WC_SWEEP_MAX_SERIES],
        dk[WC_SWEEP_MAX_ELEMENTS] = {0},
                                   dc[WC_SWEEP_MAX_ELEMENTS] = {0},
                                   dm[WC_SWEEP_MAX_ELEMENTS] = {0},
                                   da[WC_SWEEP_MAX_ELEMENTS] = {0};
    size_t at[WC_SWEEP_MAX_SERIES];
    int fast = wci_sweep_uses_lowrank(sw, method) && sw->precomputed, status;
    w->sys_point = 0;
    w->delta = 0;
    if (fast) { /* the elements' changes, from the point's model */
        set_point(w, sw, p);
        for (size_t j = 0; j < sw->nel; j++) {
            const element_t *e = &sw->el[j];
            if (e->mass) {
                dm[j] = w->model->mass[e->index].m - e->m0;
            } else {
                const wc_link_t *l = &w->model->link[e->index];
                dk[j] = l->k - e->k0;
                dc[j] = e->pot ? l->c : l->c - e->c0; /* a springpot: the value */
                da[j] = l->alpha;
            }
        }
        memcpy(w->dk, dk, sizeof dk);
        memcpy(w->dc, dc, sizeof dc);
        memcpy(w->dm, dm, sizeof dm);
        w->delta = 1;
    }
    for (size_t s = 0; s < ns; s++) {
        best[s] = -1;
        at[s] = 0;
    }
    if (fast && sw->r1) { /* rank 1, one series: the reference case */
        if (!w->r1_valid || w->r1_dk != dk[0] || w->r1_dm != dm[0])
            r1_prepare(w, sw, dk[0], dm[0]);
        size_t nbad = r1_pass(sw, w->r1k, dc[0], w->mag, w->r1bad);
        for (size_t k = 0; k < nf && nbad; k++)
            if (w->r1bad[k]) {
                w->fallbacks++;
                if ((status = direct_at(w, sw, p, 2 * M_PI * sw->grid.f[k], mag2, re, im)))
                    return status;
                w->mag[k] = mag2[0];
            }
        if (sw->peak_grid) { /* the grid's maximum and its phase */
            for (size_t k = 1; k < nf; k++)
                if (w->mag[k] > w->mag[at[0]])
                    at[0] = k;
            best[0] = w->mag[at[0]];
            double complex T = r1_T(sw, w->r1k, dc[0], at[0]);
            if (nbad && w->r1bad[at[0]]) { /* (flags only where nbad) */
                if ((status = direct_at(w, sw, p, 2 * M_PI * sw->grid.f[at[0]], mag2, re,
                                        im)))
                    return status;
                T = re[0] + I * im[0];
            }
            bre[0] = creal(T);
            bim[0] = cimag(T);
        } else {
            best[0] = bre[0] = bim[0] = 0; /* the search's */
        }
        nf = 0; /* done */
    }
    for (size_t k = 0; k < nf; k++) {
        if (!fast || wci_sweep_fast_at(sw, k, dk, dc, dm, da, mag2, re, im)) {
            if (fast)
                w->fallbacks++;
            if ((status = direct_at(w, sw, p, 2 * M_PI * sw->grid.f[k], mag2, re, im)))
                return status;
        }
        for (size_t s = 0; s < ns; s++) {
            w->mag[s * sw->grid.n + k] = mag2[s];
            if (mag2[s] > best[s]) {
                best[s] = mag2[s];
                bre[s] = re[s];
                bim[s] = im[s];
                at[s] = k;
            }
        }
    }
    for (size_t s = 0; s < ns; s++) {
        out[3 * s] = sqrt(best[s]);
        out[3 * s + 1] = sw->grid.f[at[s]];
        out[3 * s + 2] = wc_phase_deg(gsl_complex_rect(bre[s], bim[s]));
    }
    return WC_OK;
}

/* ... then its lowest natural frequency, refined peaks and the test for
 * an undamped resonance, from w->mag. */
static int point_finish(worker_t *w, const wc_sweep_t *sw, size_t p, double *out)
{
    size_t ns = sw->nseries;
    int status;
    if ((status = f1_at(w, sw, p, &out[3 * ns])))
        return status;
    wc_peak_t pk[WC_SWEEP_MAX_SERIES];
    if (!w->sys_point)
        load_point(w, sw, p);
    if (!sw->peak_grid) {
        /* refined peaks: wc_peaks_find's search on this point's system,
           from its grid magnitudes and the seeds of its undamped modes */
        if ((status = wc_peaks_seeds(w->pw, w->sys, &sw->grid, 0, w->modes)) ||
            (status = wc_peaks_search(w->pw, w->sys, w->ser, ns, &sw->grid, w->mag, pk)))
            return status;
        for (size_t s = 0; s < ns; s++) {
            out[3 * s] = pk[s].peak;
            out[3 * s + 1] = pk[s].freq_hz;
            out[3 * s + 2] = pk[s].phase_deg;
        }
    } else {
        for (size_t s = 0; s < ns; s++)
            pk[s].undamped = 0;
    }
    /* an undamped resonance in range: no finite number is its peak */
    size_t hit;
    double first;
    wc_peaks_mark_undamped(w->modes, w->sys, sw->peak_grid ? NULL : w->pw->mdamp, w->ser,
                           ns, sw->grid.f[0], sw->grid.f[sw->grid.n - 1], pk, &hit,
                           &first);
    for (size_t s = 0; s < ns; s++)
        if (pk[s].undamped)
            return wc_error(WC_EFAIL,
                            "%s is unbounded at %.10g Hz (an undamped resonance, or "
                            "for a ratio an undamped zero of its denominator's "
                            "response: no damping reaches it); give it some damping",
                            wc_series_name(sw->model, sw->series[s]),
                            pk[s].freq_hz);
    return WC_OK;
}

static int point(worker_t *w, const wc_sweep_t *sw, wc_sweep_method_t method,
                 size_t p, double *out)
{
    int status = point_grid(w, sw, method, p, out);
    return status ? status : point_finish(w, sw, p, out);
}

/* Points p[ng] (ng <= GROUP) of the reference case with refined peaks:
 * each one's grid into its lane, its system patched, the first solves of
 * its refinements planned (wci_peaks_plan); those solved four at a time
 * (wci_peaks_batch_solve: the scalar solve's numbers); then each point
 * finished in order with its solves handed to the search.  *done gets
 * how many points are complete.  A grid that fails makes *redo 1 (the
 * caller runs the points one by one, which reports it where it belongs);
 * else returns the status of point p[*done]. */
static int point_group(worker_t *w, const wc_sweep_t *sw, wc_sweep_method_t method,
                       const size_t *p, double *const *out, size_t ng, size_t *done,
                       int *redo)
{
    size_t n = sw->model->n_dof;
    unsigned long fallbacks = w->fallbacks;
    size_t lane[GROUP * PLAN_CAP], slot[GROUP * PLAN_CAP], nreq = 0, j;
    int status = WC_OK;
    *done = 0;
    *redo = 0;
    for (j = 0; j < ng; j++) {
        w->sys = w->lsys[j];
        w->mag = w->lmag + j * w->magsize;
        if ((status = point_grid(w, sw, method, p[j], out[j])))
            break;
        if (!w->sys_point) /* the lane's system holds its point from here on */
            load_point(w, sw, p[j]);
        wci_peaks_plan_t *pl = &w->lplan[j];
        pl->y = w->ly + j * PLAN_CAP * 8 * n;
        wci_peaks_plan(w->pw, w->ser, sw->nseries, &sw->grid, w->mag, pl);
        for (size_t i = 0; i < pl->n; i++) {
            lane[nreq] = j;
            slot[nreq++] = i;
        }
    }
    if (status) {
        wc_error_clear();
        w->fallbacks = fallbacks;
        w->sys = w->lsys[0];
        w->mag = w->lmag;
        *redo = 1;
        return WC_OK;
    }
    for (size_t r = 0; r + 1 < nreq; r += WCI_PEAKS_LANES) { /* a lone one: the search's */
        size_t nl = GSL_MIN(WCI_PEAKS_LANES, nreq - r);
        const wc_system_t *ls[WCI_PEAKS_LANES];
        double om[WCI_PEAKS_LANES], *y[WCI_PEAKS_LANES];
        int ok[WCI_PEAKS_LANES];
        for (size_t l = 0; l < nl; l++) {
            size_t a = lane[r + l], i = slot[r + l];
            ls[l] = w->lsys[a];
            om[l] = w->lplan[a].omega[i];
            y[l] = w->lplan[a].y + i * 8 * n;
        }
        wci_peaks_batch_solve(w->batch, ls, om, nl, y, ok);
        for (size_t l = 0; l < nl; l++)
            w->lplan[lane[r + l]].ok[slot[r + l]] = ok[l];
    }
    for (j = 0; j < ng && !status; j++) {
        w->sys = w->lsys[j];
        w->mag = w->lmag + j * w->magsize;
        w->sys_point = 1; /* so nothing loads another point's changes */
        wci_peaks_prepare(w->pw, &w->lplan[j]);
        status = point_finish(w, sw, p[j], out[j]);
        wci_peaks_prepare(w->pw, NULL);
        w->batched += w->lplan[j].used;
        if (!status)
            (*done)++;
    }
    w->sys = w->lsys[0];
    w->mag = w->lmag;
    return status;
}

/* ---- threads ------------------------------------------------------------ */

typedef struct {
    wc_sweep_t *sw;
    wc_sweep_method_t method;
    size_t shard_i, shard_n, ntodo;
    double *out;
    unsigned char *ok;      /* per shard point: computed */
    pthread_mutex_t lock;
    size_t next;            /* next shard point to hand out */
    size_t ndone;
    int stop;
    int status;
    char msg[1024];
    unsigned long fallbacks, batched;
} run_t;

static void *run_worker(void *arg)
{
    run_t *R = arg;
    worker_t w;
    int status = worker_init(&w, R->sw);
    size_t nv = wc_sweep_nvalues(R->sw);
    while (!status) {
        pthread_mutex_lock(&R->lock);
        size_t k0 = R->stop ? R->ntodo : R->next;
        R->next = GSL_MIN(R->ntodo, k0 + BLOCK);
        pthread_mutex_unlock(&R->lock);
        if (k0 >= R->ntodo)
            break;
        size_t k1 = GSL_MIN(R->ntodo, k0 + BLOCK), k = k0;
        /* the reference case with refined peaks: in groups */
        int group = w.batch && !R->sw->unbatched &&
                    wci_sweep_uses_lowrank(R->sw, R->method) && R->sw->precomputed;
        while (k < k1 && !status) {
            size_t ng = group ? GSL_MIN(GROUP, k1 - k) : 1, done = 0, p[GROUP];
            double *out[GROUP];
            int redo = 1;
            for (size_t j = 0; j < ng; j++) {
                p[j] = R->shard_i + (k + j) * R->shard_n;
                out[j] = R->out + (k + j) * nv;
            }
            if (ng > 1)
                status = point_group(&w, R->sw, R->method, p, out, ng, &done, &redo);
            for (; redo && done < ng && !status; done += !status) /* one by one */
                status = point(&w, R->sw, R->method, p[done], out[done]);
            for (size_t j = 0; j < done; j++)
                R->ok[k + j] = 1;
            k += done;
            if (status) {
                char where[64];
                snprintf(where, sizeof where, "sweep point %zu", p[done]);
                wc_error_prefix(status, where);
            }
        }
        pthread_mutex_lock(&R->lock);
        R->ndone += k - k0;
        pthread_mutex_unlock(&R->lock);
    }
    pthread_mutex_lock(&R->lock);
    R->fallbacks += w.fallbacks;
    R->batched += w.batched;
    if (status && !R->status) {
        R->status = status;
        snprintf(R->msg, sizeof R->msg, "%s", wc_error_message());
    }
    if (status)
        R->stop = 1;
    pthread_mutex_unlock(&R->lock);
    worker_free(&w);
    return NULL;
}

int wc_sweep_run(wc_sweep_t *sw, wc_sweep_method_t method, size_t threads,
                 size_t shard_i, size_t shard_n, double *out, size_t *done,
                 unsigned long *fallbacks,
                 void (*progress)(size_t done, size_t total))
{
    run_t R;
    pthread_t tid[WC_SWEEP_MAX_THREADS];
    size_t nt = 0;
    int status;
    if (done)
        *done = 0;
    if (fallbacks)
        *fallbacks = 0;
    sw->batched = 0;
    if (shard_n == 0 || shard_i >= shard_n)
        return wc_error(WC_EINPUT, "shard %zu of %zu: need shard < shards", shard_i,
                        shard_n);
    memset(&R, 0, sizeof R);
    R.sw = sw;
    R.method = method;
    R.shard_i = shard_i;
    R.shard_n = shard_n;
    R.ntodo = sw->npoints > shard_i ? (sw->npoints - shard_i - 1) / shard_n + 1 : 0;
    R.out = out;
    if (R.ntodo == 0)
        return WC_OK;
    if (wci_sweep_uses_lowrank(sw, method) && !sw->precomputed &&
        (status = wci_sweep_precompute(sw)))
        return status;
    R.ok = calloc(R.ntodo, 1);
    if (!R.ok)
        return wc_error(WC_EFAIL, "out of memory");
    if (threads == 0) {
        long cores = sysconf(_SC_NPROCESSORS_ONLN);
        threads = cores > 0 ? (size_t) cores : 1;
    }
    threads = GSL_MIN(GSL_MIN(threads, WC_SWEEP_MAX_THREADS), (R.ntodo + BLOCK - 1) / BLOCK);
    pthread_mutex_init(&R.lock, NULL);
    /* With progress, this thread only watches; otherwise it works too. */
    for (size_t t = progress ? 0 : 1; t < threads; t++)
        if (pthread_create(&tid[nt], NULL, run_worker, &R) == 0)
            nt++;
    if (!progress || nt == 0) {
        run_worker(&R);
    } else {
        for (;;) {
            pthread_mutex_lock(&R.lock);
            size_t d = R.ndone;
            int stop = R.stop;
            pthread_mutex_unlock(&R.lock);
            progress(d, R.ntodo);
            if (d >= R.ntodo || stop)
                break;
            struct timespec ts = {0, 100000000};
            nanosleep(&ts, NULL);
        }
    }
    for (size_t t = 0; t < nt; t++)
        pthread_join(tid[t], NULL);
    pthread_mutex_destroy(&R.lock);
    size_t lead = 0;
    while (lead < R.ntodo && R.ok[lead])
        lead++;
    free(R.ok);
    if (done)
        *done = lead;
    if (fallbacks)
        *fallbacks = R.fallbacks;
    sw->batched = R.batched;
    if (R.status)
        return wc_error(R.status, "%s", R.msg);
    return WC_OK;
}
