/* ci.c: confidence intervals of fitted parameters (see ci.h). */
#include "ci.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sf_erf.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "error.h"

#define ROOT_RTOL 1e-10   /* crossings to this of their distance from the value */
#define MAX_EVALS 200     /* profile evaluations per side at most */
#define MAX_THREADS 64    /* bootstrap threads at most */

const wc_ci_method_t wc_ci_methods[] = {
    {"covariance", WC_CI_COVARIANCE, "covariance matrix, Student t"},
    {"profile", WC_CI_PROFILE, "profile likelihood, F test"},
    {"bootstrap", WC_CI_BOOTSTRAP, "residual bootstrap, percentiles"},
    {NULL, WC_CI_COVARIANCE, NULL},
};

const wc_ci_method_t *wc_ci_method_lookup(const char *name)
{
    for (const wc_ci_method_t *m = wc_ci_methods; m->name; m++)
        if (strcmp(m->name, name) == 0)
            return m;
    return NULL;
}

double wc_ci_probability(double k)
{
    return gsl_sf_erf(k / M_SQRT2);
}

/* ---- profile of one parameter ---------------------------------------- */

/* The crossing of f = target between a (f < target) and b (f >= target)
 * by the Illinois method (regula falsi that halves the stale end). */
/* The fit's chi2 over every residual it fitted (|T|'s, and the phase's
 * when fitted) and their number. */
static double fitted_chi2(const wc_fit_result_t *res)
{
    return res->nres ? res->chi2 : res->gof_after.chi2;
}

static size_t fitted_n(const wc_fit_result_t *res, const wc_data_t *data)
{
    return res->nres ? res->nres : data->n;
}

static int crossing(wc_ci_chi2_fn f, void *ctx, double target, double best, double a,
                    double fa, double b, double fb, double *root, size_t *evals)
{
    double ga = fa - target, gb = fb - target, c = b;
    int last = 0, status;
    while (*evals < MAX_EVALS) {
        c = gb - ga != 0 ? (a * gb - b * ga) / (gb - ga) : 0.5 * (a + b);
        if (!(c > GSL_MIN(a, b) && c < GSL_MAX(a, b)))
            c = 0.5 * (a + b);
        if (fabs(b - a) <= ROOT_RTOL * fabs(c - best) + 4 * GSL_DBL_EPSILON * fabs(c))
            break;
        double fc;
        (*evals)++;
        if ((status = f(ctx, c, &fc)))
            return status;
        double gc = fc - target;
        if (gc == 0)
            break;
        if (gc > 0) {
            b = c;
            gb = gc;
            if (last == 1)
                ga *= 0.5;
            last = 1;
        } else {
            a = c;
            ga = gc;
            if (last == -1)
                gb *= 0.5;
            last = -1;
        }
    }
    *root = c;
    return WC_OK;
}

int wc_ci_profile(wc_ci_chi2_fn f, void *ctx, double best, double chi2_best, size_t ndata,
                  size_t nparams, int absolute, double step, double lo_limit, double hi_limit,
                  wc_ci_t *out)
{
    double target[WC_CI_NLEVELS];
    int status;
    if (ndata <= nparams)
        return wc_error(WC_EINPUT, "profile intervals need more data points (%zu) than "
                        "fitted parameters (%zu)", ndata, nparams);
    if (!(step > 0) || !isfinite(step) || !(lo_limit <= best && best <= hi_limit))
        return wc_error(WC_EINPUT, "profile: bad step %g or limits %g..%g around %g", step,
                        lo_limit, hi_limit, best);
    double nfree = (double) (ndata - nparams);
    for (int l = 0; l < WC_CI_NLEVELS; l++) /* absolute: chi2 with 1 df, k^2 at k sigma */
        target[l] = absolute ? chi2_best + (l + 1.0) * (l + 1.0)
                             : chi2_best * (1 + gsl_cdf_fdist_Pinv(wc_ci_probability(l + 1.0),
                                                                   1, nfree) / nfree);
    for (int side = -1; side <= 1; side += 2) {
        double limit = side < 0 ? lo_limit : hi_limit;
        double xa = best, fa = chi2_best, xb = best, fb = chi2_best, h = step;
        size_t evals = 0;
        int have_b = 0;
        for (int l = 0; l < WC_CI_NLEVELS; l++) {
            double *bound = side < 0 ? &out->lo[l] : &out->hi[l];
            int *at = side < 0 ? &out->at_lo[l] : &out->at_hi[l];
            /* an outer point at or above this level's target */
            while (!(have_b && fb >= target[l])) {
                if (have_b) { /* below this target: the new inner point */
                    xa = xb;
                    fa = fb;
                }
                if (xa == limit || evals >= MAX_EVALS)
                    break;
                xb = xa + side * h;
                if ((side < 0 && xb < limit) || (side > 0 && xb > limit))
                    xb = limit;
                evals++;
                if ((status = f(ctx, xb, &fb)))
                    return status;
                have_b = 1;
                h *= 2;
            }
            if (!(have_b && fb >= target[l])) { /* the limit first */
                for (int m = l; m < WC_CI_NLEVELS; m++) {
                    (side < 0 ? out->lo : out->hi)[m] = limit;
                    (side < 0 ? out->at_lo : out->at_hi)[m] = 1;
                }
                break;
            }
            double r;
            if ((status = crossing(f, ctx, target[l], best, xa, fa, xb, fb, &r, &evals)))
                return status;
            *bound = r;
            *at = 0;
            xa = r; /* the next level lies beyond */
            fa = target[l];
        }
    }
    return WC_OK;
}

/* ---- intervals of a fit ---------------------------------------------- */

typedef struct {
    wc_model_t *model;
    const wc_data_t *data;
    size_t series, np, j;
    const wc_fit_spec_t *spec;
    wc_fit_spec_t *sub;          /* spec without j */
    const wc_fit_options_t *opt;
    const wc_fit_result_t *res;
    wc_fit_t *fit1;              /* np == 1: the fit itself, evaluated at v */
    double *r;                   /* residuals (np == 1) */
} profile_t;

/* The model at the fitted values. */
static void put_best(wc_model_t *model, const wc_fit_spec_t *spec, size_t np,
                     const wc_fit_result_t *res)
{
    for (size_t i = 0; i < np; i++)
        wc_model_set(model, spec[i].path, res->param[i].value);
}

static int profile_chi2(void *ctx, double v, double *chi2)
{
    profile_t *P = ctx;
    int status;
    put_best(P->model, P->spec, P->np, P->res);
    if ((status = wc_model_set(P->model, P->spec[P->j].path, v)))
        return status;
    if (P->np == 1) {
        if ((status = wc_fit_eval(P->fit1, &v, P->r, NULL)))
            return status;
        double s = 0;
        for (size_t i = 0; i < fitted_n(P->res, P->data); i++)
            s += P->r[i] * P->r[i];
        *chi2 = s;
        return WC_OK;
    }
    wc_fit_t *fit = NULL;
    wc_fit_result_t r;
    memset(&r, 0, sizeof r);
    if (!(status = wc_fit_alloc(P->model, P->data, P->series, P->sub, P->np - 1, P->opt,
                                &fit)) &&
        !(status = wc_fit_run(fit, &r)))
        *chi2 = fitted_chi2(&r);
    wc_fit_result_clear(&r);
    wc_fit_free(fit);
    return status;
}

/* The search limits of parameter q: its bounds, else six decades around
 * its value (within the model's domain for masses). */
static void limits(const wc_fit_param_t *q, double *lo, double *hi)
{
    if (q->bounded) {
        *lo = q->lo;
        *hi = q->hi;
        return;
    }
    *lo = q->value * 1e-6;
    *hi = q->value * 1e6;
    if (q->ref.kind == WC_PARAM_MASS || q->ref.kind == WC_PARAM_BODY_MASS) {
        *lo = GSL_MAX(*lo, WC_MODEL_MIN_MASS);
        *hi = GSL_MIN(*hi, WC_MODEL_MAX_MASS);
    } else if (q->ref.kind == WC_PARAM_K || q->ref.kind == WC_PARAM_C) {
        *hi = GSL_MIN(*hi, WC_MODEL_MAX_KC);
    } else if (q->ref.kind == WC_PARAM_ALPHA) {
        *hi = GSL_MIN(*hi, 1.0);
    }
}

static int ci_profile(wc_model_t *model, const wc_data_t *data, size_t series,
                      const wc_fit_spec_t *spec, size_t np, const wc_fit_options_t *opt,
                      const wc_fit_result_t *res, wc_ci_t *ci)
{
    profile_t P;
    int status = WC_OK;
    memset(&P, 0, sizeof P);
    P.model = model;
    P.data = data;
    P.series = series;
    P.np = np;
    P.spec = spec;
    P.opt = opt;
    P.res = res;
    P.sub = calloc(np, sizeof *P.sub);
    P.r = wc_malloc_n((fitted_n(res, data) + np), 1, sizeof *P.r);
    if (!P.sub || !P.r) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    if (np == 1) {
        put_best(model, spec, np, res);
        if ((status = wc_fit_alloc(model, data, series, spec, 1, opt, &P.fit1)))
            goto cleanup;
    }
    for (size_t j = 0; j < np && !status; j++) {
        const wc_fit_param_t *q = &res->param[j];
        double lo, hi;
        P.j = j;
        for (size_t i = 0, k = 0; i < np; i++)
            if (i != j)
                P.sub[k++] = spec[i];
        limits(q, &lo, &hi);
        double step = isfinite(q->stderr_) && q->stderr_ > 0 ? q->stderr_ : 0.05 * q->value;
        if (opt->progress)
            opt->progress(j, np);
        status = wc_ci_profile(profile_chi2, &P, q->value, fitted_chi2(res), fitted_n(res, data), np,
                               opt->absolute_sigma, step, lo, hi, &ci[j]);
        if (opt->progress && !status)
            opt->progress(j + 1, np);
    }
cleanup:
    wc_fit_free(P.fit1);
    free(P.sub);
    free(P.r);
    put_best(model, spec, np, res);
    return status;
}

/* An interval end beyond the parameter's bounds, or on them within the
   fit's at-bound tolerance, is held at the bound and marked (the interval
   is at least that wide there, as a profile's that reaches a bound). */
static void mark_bounds(const wc_fit_param_t *q, wc_ci_t *c, int l)
{
    if (!q->bounded)
        return;
    if (c->lo[l] <= q->lo * (1 + 1e-3)) {
        c->lo[l] = q->lo;
        c->at_lo[l] = 1;
    }
    if (c->hi[l] >= q->hi * (1 - 1e-3)) {
        c->hi[l] = q->hi;
        c->at_hi[l] = 1;
    }
}

static int ci_covariance(const wc_fit_result_t *res, size_t ndata, wc_ci_t *ci)
{
    if (!res->have_covar || ndata <= res->np)
        return wc_error(WC_EINPUT, "covariance intervals need more data points (%zu) than "
                        "fitted parameters (%zu)", ndata, res->np);
    double nfree = (double) (ndata - res->np);
    for (size_t j = 0; j < res->np; j++)
        for (int l = 0; l < WC_CI_NLEVELS; l++) {
            double t = gsl_cdf_tdist_Pinv(0.5 * (1 + wc_ci_probability(l + 1.0)), nfree);
            const wc_fit_param_t *q = &res->param[j];
            /* where the parameter is fitted: ln p -+ t s_ln, s_ln = stderr / p */
            double v = q->value, s = q->stderr_ / v;
            ci[j].lo[l] = isfinite(s) ? v * exp(-t * s) : GSL_NAN;
            ci[j].hi[l] = isfinite(s) ? v * exp(t * s) : GSL_NAN;
            ci[j].at_lo[l] = ci[j].at_hi[l] = 0;
            mark_bounds(q, &ci[j], l);
        }
    return WC_OK;
}

/* ---- bootstrap --------------------------------------------------------- */

/* The 1-3 sigma percentile intervals of v[0], v[stride], ... (n values)
 * into lo[l * lstride], hi[l * lstride]; col: n doubles of scratch. */
static void percentiles(const double *v, size_t stride, size_t n, double *col, double *lo,
                        double *hi, size_t lstride)
{
    for (size_t b = 0; b < n; b++)
        col[b] = v[b * stride];
    gsl_sort(col, 1, n);
    for (int l = 0; l < WC_CI_NLEVELS; l++) {
        double p = wc_ci_probability(l + 1.0);
        lo[l * lstride] = gsl_stats_quantile_from_sorted_data(col, 1, n, 0.5 * (1 - p));
        hi[l * lstride] = gsl_stats_quantile_from_sorted_data(col, 1, n, 0.5 * (1 + p));
    }
}

typedef struct {
    const wc_model_t *model;
    const wc_data_t *data;
    size_t series, np, nboot;
    const wc_fit_spec_t *spec;
    const wc_fit_options_t *opt;
    const wc_fit_result_t *res;
    unsigned long seed;
    const double *e;       /* standardised residuals (tm - fitted) / sd */
    const double *ep;      /* the phase's (deg / phase sd), or NULL */
    double *samples;       /* nboot x np */
    size_t next, ndone;
    int status;            /* the first failure, and its message (a worker's
                              message is its own thread's) */
    char msg[1024];
    pthread_mutex_t lock;
} boot_t;

/* A generator seed for replicate b (splitmix64 of seed and b). */
static unsigned long replicate_seed(unsigned long seed, size_t b)
{
    uint64_t z = (uint64_t) seed * 0x9E3779B97F4A7C15ull + (uint64_t) b + 1;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return (unsigned long) (z ^ (z >> 31));
}

static void *boot_worker(void *arg)
{
    boot_t *B = arg;
    const wc_data_t *d = B->data;
    wc_model_t *model = NULL;
    wc_data_t copy = *d;
    double *tm = wc_malloc_n(d->n, 1, sizeof *tm);
    double *tp = B->ep ? wc_malloc_n(d->n, 1, sizeof *tp) : NULL;
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    int status = WC_OK;
    if (!tm || (B->ep && !tp) || !rng || wc_model_copy(B->model, &model)) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto done;
    }
    copy.value = tm;
    if (tp)
        copy.phase_deg = tp;
    for (;;) {
        pthread_mutex_lock(&B->lock);
        size_t b = B->next++;
        int stop = B->status != WC_OK;
        pthread_mutex_unlock(&B->lock);
        if (b >= B->nboot || stop)
            break;
        gsl_rng_set(rng, replicate_seed(B->seed, b));
        for (size_t i = 0; i < d->n; i++) {
            /* a bin's magnitude and phase residuals are drawn together */
            size_t k = gsl_rng_uniform_int(rng, d->n);
            double sd = d->sd ? d->sd[i] : 1.0;
            double v = B->res->after[i] + sd * B->e[k];
            tm[i] = v > 0 ? v : 0; /* a magnitude */
            if (tp)
                tp[i] = B->res->phase_after[i] +
                        (d->phase_sd_deg ? d->phase_sd_deg[i] : 1.0) * B->ep[k];
        }
        put_best(model, B->spec, B->np, B->res);
        wc_fit_t *fit = NULL;
        wc_fit_result_t r;
        memset(&r, 0, sizeof r);
        if (!(status = wc_fit_alloc(model, &copy, B->series, B->spec, B->np, B->opt, &fit)) &&
            !(status = wc_fit_run(fit, &r)))
            for (size_t j = 0; j < B->np; j++)
                B->samples[b * B->np + j] = r.param[j].value;
        wc_fit_result_clear(&r);
        wc_fit_free(fit);
        if (status)
            break;
        if (B->opt->progress) {
            pthread_mutex_lock(&B->lock);
            size_t nd = ++B->ndone;
            pthread_mutex_unlock(&B->lock);
            B->opt->progress(nd, B->nboot);
        }
    }
done:
    if (status) {
        pthread_mutex_lock(&B->lock);
        if (!B->status) {
            B->status = status;
            snprintf(B->msg, sizeof B->msg, "%s", wc_error_message());
        }
        pthread_mutex_unlock(&B->lock);
    }
    gsl_rng_free(rng);
    wc_model_free(model);
    free(tm);
    free(tp);
    return NULL;
}

static int ci_bootstrap(wc_model_t *model, const wc_data_t *data, size_t series,
                        const wc_fit_spec_t *spec, size_t np, const wc_fit_options_t *opt,
                        const wc_fit_result_t *res, size_t nboot, unsigned long seed,
                        size_t threads, wc_ci_t *ci, double *samples_out)
{
    boot_t B;
    pthread_t tid[MAX_THREADS];
    size_t nt = 0;
    int status = WC_OK;
    if (data->n <= np)
        return wc_error(WC_EINPUT, "bootstrap intervals need more data points (%zu) than "
                        "fitted parameters (%zu)", data->n, np);
    if (nboot < 10)
        return wc_error(WC_EINPUT, "a bootstrap needs at least 10 replicates, got %zu", nboot);
    memset(&B, 0, sizeof B);
    double *e = wc_malloc_n(data->n, 1, sizeof *e);
    double *ep = res->phase_after ? wc_malloc_n(data->n, 1, sizeof *ep) : NULL;
    double *s = samples_out ? samples_out : wc_malloc_n(nboot, np, sizeof *s);
    double *col = wc_malloc_n(nboot, 1, sizeof *col);
    if (!e || !s || !col || (res->phase_after && !ep)) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    /* the residuals are smaller than the noise by sqrt((N - P) / N): the
       fit took P degrees of freedom from them (N the residuals fitted) */
    size_t nr = fitted_n(res, data);
    double infl = sqrt((double) nr / (double) (nr - np));
    for (size_t i = 0; i < data->n; i++) {
        e[i] = infl * (data->value[i] - res->after[i]) / (data->sd ? data->sd[i] : 1.0);
        if (ep) { /* wrapped as the fit's residuals are */
            double dph = fmod(data->phase_deg[i] - res->phase_after[i], 360.0);
            dph += dph > 180 ? -360 : dph <= -180 ? 360 : 0;
            ep[i] = infl * dph / (data->phase_sd_deg ? data->phase_sd_deg[i] : 1.0);
        }
    }
    put_best(model, spec, np, res);
    B.model = model;
    B.data = data;
    B.series = series;
    B.np = np;
    B.nboot = nboot;
    B.spec = spec;
    B.opt = opt;
    B.res = res;
    B.seed = seed;
    B.e = e;
    B.ep = ep;
    B.samples = s;
    pthread_mutex_init(&B.lock, NULL);
    if (threads == 0) {
        long cores = sysconf(_SC_NPROCESSORS_ONLN);
        threads = cores > 0 ? (size_t) cores : 1;
    }
    threads = GSL_MIN(GSL_MIN(threads, MAX_THREADS), nboot);
    for (size_t t = 1; t < threads; t++)
        if (pthread_create(&tid[nt], NULL, boot_worker, &B) == 0)
            nt++;
    boot_worker(&B);
    for (size_t t = 0; t < nt; t++)
        pthread_join(tid[t], NULL);
    pthread_mutex_destroy(&B.lock);
    if ((status = B.status)) {
        wc_error(status, "%s", B.msg);
        goto cleanup;
    }
    for (size_t j = 0; j < np; j++) {
        percentiles(s + j, np, nboot, col, ci[j].lo, ci[j].hi, 1);
        for (int l = 0; l < WC_CI_NLEVELS; l++) {
            ci[j].at_lo[l] = ci[j].at_hi[l] = 0;
            mark_bounds(&res->param[j], &ci[j], l);
        }
    }
cleanup:
    free(e);
    free(ep);
    free(col);
    if (s != samples_out)
        free(s);
    return status;
}

int wc_fit_ci(wc_model_t *model, const wc_data_t *data, size_t series,
              const wc_fit_spec_t *spec, size_t np, const wc_fit_options_t *opt,
              const wc_fit_result_t *res, wc_ci_kind_t kind, size_t nboot,
              unsigned long seed, size_t threads, wc_ci_t *ci, double *samples)
{
    const char *name = kind == WC_CI_PROFILE ? "profile" : kind == WC_CI_BOOTSTRAP ? "bootstrap"
                                                                                  : "covariance";
    if (kind == WC_CI_BOOTSTRAP && wc_seed_check(seed))
        return WC_EINPUT;
    if (data->kind == WC_DATA_PEAK)
        return wc_error(WC_EINPUT, "%s intervals need curve data: a peak (two numbers) "
                        "leaves no degrees of freedom", name);
    if (np != res->np)
        return wc_error(WC_EINPUT, "%zu parameters given for a fit of %zu", np, res->np);
    switch (kind) {
    case WC_CI_PROFILE:
        return ci_profile(model, data, series, spec, np, opt, res, ci);
    case WC_CI_BOOTSTRAP:
        return ci_bootstrap(model, data, series, spec, np, opt, res, nboot, seed, threads, ci,
                            samples);
    default:
        return ci_covariance(res, fitted_n(res, data), ci);
    }
}

/* ---- prediction bands ---------------------------------------------------- */

/* The measurement noise at f (see wc_fit_band). */
static double noise_at(const wc_data_t *d, const wc_fit_result_t *res, size_t np, double f,
                       int absolute)
{
    double red = absolute ? 1 : fitted_chi2(res) / (double) (fitted_n(res, d) - np);
    if (!d->sd)
        return sqrt(red);
    size_t i = 0;
    while (i + 1 < d->n && d->freq_hz[i + 1] < f)
        i++;
    double sd;
    if (f <= d->freq_hz[0])
        sd = d->sd[0];
    else if (i + 1 >= d->n)
        sd = d->sd[d->n - 1];
    else {
        double t = (f - d->freq_hz[i]) / (d->freq_hz[i + 1] - d->freq_hz[i]);
        sd = d->sd[i] + t * (d->sd[i + 1] - d->sd[i]);
    }
    return sd * sqrt(red);
}

int wc_fit_band(wc_model_t *model, size_t series, const wc_fit_spec_t *spec, size_t np,
                const wc_fit_result_t *res, const wc_data_t *data, int absolute,
                const double *freqs, size_t n, const double *samples, size_t nboot, double *T,
                double *lo, double *hi, double *plo, double *phi)
{
    wc_data_t grid;
    wc_fit_options_t opt;
    wc_fit_t *fit = NULL;
    int status = WC_OK;
    size_t ndata = fitted_n(res, data);
    if (ndata <= np || (!samples && !res->have_covar))
        return wc_error(WC_EINPUT, "a band needs a curve fit with more data points (%zu) "
                        "than parameters (%zu)", ndata, np);
    for (size_t j = 0; j < np && !samples; j++)
        if (!isfinite(res->param[j].stderr_) || !res->param[j].identifiable)
            return wc_error(WC_EINPUT, "a band from the covariance needs every fitted "
                            "parameter determined: %s is not (the data do not tell it from "
                            "the others); hold it at a value, or take the band from bootstrap "
                            "replicates", res->param[j].path);
    memset(&grid, 0, sizeof grid);
    double *zero = calloc(n ? n : 1, sizeof *zero), *J = wc_malloc_n(n, np, sizeof *J);
    double *p = wc_malloc_n(np, 1, sizeof *p), *Tb = samples ? wc_malloc_n(nboot, n, sizeof *Tb) : NULL;
    double *col = samples ? wc_malloc_n(nboot, 1, sizeof *col) : NULL;
    if (!zero || !J || !p || (samples && (!Tb || !col))) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    /* |T| at freqs as the residuals of a fit to zeros, its Jacobian dT/dp */
    grid.n = n;
    grid.freq_hz = (double *) freqs;
    grid.value = zero;
    grid.kind = WC_DATA_CURVE;
    grid.file = (char *) "band";
    wc_fit_options_default(&opt);
    put_best(model, spec, np, res);
    for (size_t j = 0; j < np; j++)
        p[j] = res->param[j].value;
    if ((status = wc_fit_alloc(model, &grid, series, spec, np, &opt, &fit)) ||
        (status = wc_fit_eval(fit, p, T, samples ? NULL : J)))
        goto cleanup;
    /* Student's t on N - P degrees of freedom at each level, for the
       covariance band and the prediction band alike */
    double t[WC_CI_NLEVELS];
    for (int l = 0; l < WC_CI_NLEVELS; l++)
        t[l] = gsl_cdf_tdist_Pinv(0.5 * (1 + wc_ci_probability(l + 1.0)), (double) (ndata - np));
    if (!samples) {
        for (size_t i = 0; i < n; i++) {
            double var = 0;
            for (size_t a = 0; a < np; a++)
                for (size_t b = 0; b < np; b++) {
                    double sab = res->param[a].stderr_ * res->param[b].stderr_ *
                                 (a == b ? 1 : res->corr[a * np + b]);
                    var += J[i * np + a] * sab * J[i * np + b];
                }
            double sd = sqrt(GSL_MAX(var, 0.0));
            for (int l = 0; l < WC_CI_NLEVELS; l++) {
                lo[l * n + i] = T[i] - t[l] * sd;
                hi[l * n + i] = T[i] + t[l] * sd;
            }
        }
    } else {
        for (size_t b = 0; b < nboot && !status; b++)
            status = wc_fit_eval(fit, samples + b * np, Tb + b * n, NULL);
        if (status)
            goto cleanup;
        for (size_t i = 0; i < n; i++)
            percentiles(Tb + i, n, nboot, col, lo + i, hi + i, n);
    }
    for (size_t i = 0; plo && phi && i < n; i++) {
        double s = noise_at(data, res, np, freqs[i], absolute);
        for (int l = 0; l < WC_CI_NLEVELS; l++) {
            double a = T[i] - lo[l * n + i], b = hi[l * n + i] - T[i], ts = t[l] * s;
            plo[l * n + i] = T[i] - sqrt(a * a + ts * ts);
            phi[l * n + i] = T[i] + sqrt(b * b + ts * ts);
        }
    }
cleanup:
    wc_fit_free(fit);
    put_best(model, spec, np, res);
    free(zero);
    free(J);
    free(p);
    free(Tb);
    free(col);
    return status;
}

/* ---- 2-D chi-square maps ------------------------------------------------- */

int wc_fit_chi2_map(wc_model_t *model, const wc_data_t *data, size_t series,
                    const wc_fit_spec_t *spec, size_t np, const wc_fit_options_t *opt,
                    const wc_fit_result_t *res, size_t a, size_t b, const double *xa, size_t na,
                    const double *xb, size_t nb, double *chi2)
{
    int status = WC_OK;
    if (data->kind == WC_DATA_PEAK)
        return wc_error(WC_EINPUT, "a chi2 map needs curve data: a peak (two numbers) leaves "
                        "no degrees of freedom");
    if (a == b || a >= np || b >= np)
        return wc_error(WC_EINPUT, "a chi2 map needs two different fitted parameters");
    wc_fit_spec_t *sub = calloc(np, sizeof *sub);
    size_t nr = fitted_n(res, data);
    double *p = wc_malloc_n(np, 1, sizeof *p), *r = wc_malloc_n((nr + np), 1, sizeof *r);
    wc_fit_t *fit2 = NULL;
    if (!sub || !p || !r) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    for (size_t i = 0, k = 0; i < np; i++)
        if (i != a && i != b)
            sub[k++] = spec[i];
    put_best(model, spec, np, res);
    if (np == 2 && (status = wc_fit_alloc(model, data, series, spec, np, opt, &fit2)))
        goto cleanup;
    for (size_t i = 0; i < na && !status; i++)
        for (size_t k = 0; k < nb && !status; k++) {
            double *out = &chi2[i * nb + k];
            if (opt->progress)
                opt->progress(i * nb + k, na * nb);
            if (np == 2) {
                p[a] = xa[i];
                p[b] = xb[k];
                if (!(status = wc_fit_eval(fit2, p, r, NULL))) {
                    double s = 0;
                    for (size_t j = 0; j < nr; j++)
                        s += r[j] * r[j];
                    *out = s;
                }
                continue;
            }
            put_best(model, spec, np, res);
            if ((status = wc_model_set(model, spec[a].path, xa[i])) ||
                (status = wc_model_set(model, spec[b].path, xb[k])))
                break;
            wc_fit_t *fit = NULL;
            wc_fit_result_t rr;
            memset(&rr, 0, sizeof rr);
            if (!(status = wc_fit_alloc(model, data, series, sub, np - 2, opt, &fit)) &&
                !(status = wc_fit_run(fit, &rr)))
                *out = fitted_chi2(&rr);
            wc_fit_result_clear(&rr);
            wc_fit_free(fit);
        }
cleanup:
    wc_fit_free(fit2);
    put_best(model, spec, np, res);
    free(sub);
    free(p);
    free(r);
    return status;
}

double wc_ci_map_probability(double chi2, double chi2_best, size_t ndata, size_t nparams,
                             int absolute)
{
    if (absolute) /* chi2 with 2 degrees of freedom */
        return chi2 > chi2_best ? -expm1(-(chi2 - chi2_best) / 2) : 0;
    if (ndata <= nparams || !(chi2_best > 0))
        return GSL_NAN;
    double nfree = (double) (ndata - nparams);
    double x = (chi2 / chi2_best - 1) * nfree / 2;
    return x > 0 ? gsl_cdf_fdist_P(x, 2, nfree) : 0;
}

double wc_ci_map_sigma(double probability)
{
    if (!(probability >= 0))
        return GSL_NAN;
    if (probability >= 1)
        return GSL_POSINF;
    return gsl_cdf_ugaussian_Pinv(0.5 * (1 + probability));
}
