/* ci.h: confidence intervals of fitted parameters, at 1, 2 and 3 sigma
 * (probabilities erf(k / sqrt 2): 68.27, 95.45, 99.73 %).
 *
 * covariance: where the parameters are fitted, ln p -+ t stderr / p, t
 *   the Student t quantile with N - P degrees of freedom (exact for a model
 *   linear in ln p with Gaussian errors): p e^(-+ t stderr / p), positive
 *   and asymmetric.
 * profile: the values where the profile chi-square, minimised over the
 *   other parameters with this one held, reaches
 *   chi2_best (1 + F^-1(P; 1, N - P) / (N - P)), the F-test form of
 *   lmfit's conf_interval (Newville et al., doi:10.5281/zenodo.11813;
 *   Bates & Watts, Nonlinear Regression Analysis, 1988, sec. 6.1):
 *   asymmetric, from constrained re-fits.
 * bootstrap: percentiles of the parameters re-fitted to B data sets made
 *   by resampling the standardised residuals, scaled by sqrt(N / (N - P))
 *   for the degrees of freedom the fit took (Davison & Hinkley, Bootstrap
 *   Methods and their Application, 1997, sec. 6.2.3), onto the fitted curve
 *   (Efron & Tibshirani, An Introduction to the Bootstrap, 1993, ch. 9);
 *   replicate b draws from its own generator seeded from (seed, b), so the
 *   result is the same on any number of threads.
 *
 * Threads: the intervals start threads of their own; their inputs are
 * only read. */
#ifndef WC_CI_H
#define WC_CI_H

#include <stddef.h>

#include "data.h"
#include "fit.h"
#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

#define WC_CI_NLEVELS 3 /* 1, 2, 3 sigma */
#define WC_CI_BOOT_MIN_DOF 10 /* fewer degrees of freedom: a bootstrap is unreliable */
#define WC_CI_BOOT_MAX 10000000 /* replicates at most */

typedef enum { WC_CI_COVARIANCE, WC_CI_PROFILE, WC_CI_BOOTSTRAP } wc_ci_kind_t;

typedef struct {
    const char *name; /* "covariance", "profile", "bootstrap" */
    wc_ci_kind_t kind;
    const char *description;
} wc_ci_method_t;

/* Methods, ended by an entry with name NULL. */
extern const wc_ci_method_t wc_ci_methods[];

/* The method called name, or NULL. */
const wc_ci_method_t *wc_ci_method_lookup(const char *name);

/* The probability of the k-sigma level, erf(k / sqrt 2). */
double wc_ci_probability(double k);

/* A parameter's intervals, level l = 0, 1, 2 for 1, 2, 3 sigma, in the
 * parameter's unit.  at_lo[l] (at_hi[l]): the interval reached the
 * parameter's bound (any method; within 1e-3 of it, or beyond, held there)
 * or the profile's search limit first: it is at least that wide there.  NaN where none could be computed (no standard error). */
typedef struct {
    double lo[WC_CI_NLEVELS], hi[WC_CI_NLEVELS];
    int at_lo[WC_CI_NLEVELS], at_hi[WC_CI_NLEVELS];
} wc_ci_t;

/* The profile chi-square at v: chi-square minimised over the other
 * parameters with this one held at v.  Returns a status. */
typedef int (*wc_ci_chi2_fn)(void *ctx, double v, double *chi2);

/* Profile intervals of one parameter from its profile chi2 (any model):
 * best value and chi2 there, ndata residuals, nparams fitted; each level
 * where chi2 reaches the F-test form above, or with absolute (the sd are
 * the true ones) chi2_best + k^2 at k sigma; the search
 * steps out from best by step (the parameter's unit, > 0; doubling),
 * within [lo_limit, hi_limit], then brackets each level's crossing to
 * 1e-10 of its distance from best (Illinois method).  Returns WC_OK, WC_EINPUT (ndata <= nparams) or
 * f's status. */
int wc_ci_profile(wc_ci_chi2_fn f, void *ctx, double best, double chi2_best, size_t ndata,
                  size_t nparams, int absolute, double step, double lo_limit, double hi_limit,
                  wc_ci_t *out);

/* Intervals of the fitted parameters res (from wc_fit_run of a fit set up
 * with model, data, series, spec[np] and opt) by kind, into ci[np].
 * model is used for the re-fits and left at res's values.  Bootstrap:
 * nboot replicates (>= 10) from seed on threads threads (0: one per
 * core); samples, if not NULL, gets them (nboot x np, row-major).
 * Returns WC_OK, WC_EINPUT (peak data, or no more data than parameters:
 * profile and bootstrap need curve data with N > P) or WC_EFAIL. */
int wc_fit_ci(wc_model_t *model, const wc_data_t *data, size_t series,
              const wc_fit_spec_t *spec, size_t np, const wc_fit_options_t *opt,
              const wc_fit_result_t *res, wc_ci_kind_t kind, size_t nboot,
              unsigned long seed, size_t threads, wc_ci_t *ci, double *samples);

/* The chi-square of the fit over a grid of two of its parameters, a and
 * b (indices into spec), at xa[na] x xb[nb] (row-major: chi2[i * nb +
 * k] at xa[i], xb[k]): the other parameters re-fitted at each point from
 * res's values (none when np is 2).  model is left at res's values.
 * Returns WC_OK, WC_EINPUT (peak data, a == b) or WC_EFAIL. */
int wc_fit_chi2_map(wc_model_t *model, const wc_data_t *data, size_t series,
                    const wc_fit_spec_t *spec, size_t np, const wc_fit_options_t *opt,
                    const wc_fit_result_t *res, size_t a, size_t b, const double *xa, size_t na,
                    const double *xb, size_t nb, double *chi2);

/* The probability that the true pair lies inside the contour through a
 * point of the map with chi-square chi2 (F test with 2 fixed parameters,
 * ndata points, nparams fitted; absolute: chi-square with 2 degrees of
 * freedom on chi2 - chi2_best, the sd being the true ones), and the Gaussian sigma with that
 * two-sided probability (1, 2, 3: the 68.27, 95.45, 99.73 % regions). */
double wc_ci_map_probability(double chi2, double chi2_best, size_t ndata, size_t nparams,
                             int absolute);
double wc_ci_map_sigma(double probability);

/* The fitted transmissibility of series at freqs[n] Hz (ascending, > 0)
 * into T[n], and its confidence bands (where the true curve lies) at 1, 2,
 * 3 sigma into lo[l * n + i], hi[l * n + i]: with samples NULL, from res's
 * covariance by the delta method, var T_i = g_i^T S g_i with g_i = dT_i/dp
 * from the analytic Jacobian and S from the standard errors and
 * correlations (so correlated parameters narrow or widen it as they
 * should), T -+ t sqrt(var) with t Student's (N - np degrees of freedom, N
 * data's points); with samples (nboot x np, from wc_fit_ci's bootstrap),
 * the percentiles of T over the replicates.  plo, phi (NULL: not computed)
 * get the prediction bands (where a new measurement lies): each side's
 * half-width h of the confidence band widened to sqrt(h^2 + (t s_i)^2),
 * s_i the measurement noise at freqs[i]: the data's sd interpolated
 * linearly in frequency (held beyond its ends) times sqrt(chi2_red) (not
 * scaled when absolute: the fit's absolute_sigma), or without sd the
 * residuals' sqrt(chi2 / (N - np)).  data is res's data.
 * model is left at res's values.  Returns WC_OK, WC_EINPUT (no covariance,
 * N < np + 1, a parameter without a standard error for a covariance band)
 * or WC_EFAIL. */
int wc_fit_band(wc_model_t *model, size_t series, const wc_fit_spec_t *spec, size_t np,
                const wc_fit_result_t *res, const wc_data_t *data, int absolute,
                const double *freqs, size_t n, const double *samples, size_t nboot, double *T,
                double *lo, double *hi, double *plo, double *phi);

#ifdef __cplusplus
}
#endif

#endif
