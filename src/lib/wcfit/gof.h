/* gof.h: goodness-of-fit statistics of a computed curve against data.
 *
 * Threads: pure. */
#ifndef WC_GOF_H
#define WC_GOF_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    size_t n;         /* data points */
    size_t np;        /* fitted parameters (0 when scoring) */
    int has_epsilon;  /* epsilon needs n > 2 */
    double epsilon;   /* eq. 36 of Weerapong et al. 2023 (fraction, 1 = exact) */
    double rmse;      /* sqrt(sum (tm - tc)^2 / n) */
    double mae;       /* sum |tm - tc| / n */
    double r2;        /* 1 - SS_res / SS_tot (NaN when the data are constant) */
    double chi2;      /* sum ((tm - tc) / sd)^2 (sd = 1 without weights) */
    double chi2_red;  /* chi2 / (n - np) (NaN when n <= np) */
    double aic;       /* n ln(chi2 / n) + 2 np */
    double bic;       /* n ln(chi2 / n) + np ln n */
} wc_gof_t;

/* Lack of fit: whether a fitted model can describe the data at all, by
 * three tests, each at a false-alarm rate of WC_GOF_LACK_P or less on data
 * the model describes:
 *   R^2 <= 0: the model is no better than the data's mean;
 *   with sd: chi2_red above WC_GOF_LACK_CHI2_RED and the chi-square
 *     test's p-value (chi2 with n - np degrees of freedom) below
 *     WC_GOF_LACK_P (the factor leaves room for an sd a few tens of per
 *     cent off, as an estimate's are);
 *   the runs test (Wald and Wolfowitz 1940, normal approximation with
 *     continuity correction): the residuals' signs in frequency order run
 *     in fewer runs than chance gives, p below WC_GOF_LACK_P (systematic
 *     residuals: the curve's shape is not the data's), unless the fit is
 *     exact to rounding (1 - R^2 below WC_GOF_EXACT). */
#define WC_GOF_LACK_P 1e-3
#define WC_GOF_LACK_CHI2_RED 3.0
#define WC_GOF_EXACT 1e-9 /* 1 - R^2 below it: exact to rounding, no runs test */

typedef struct {
    int flagged;       /* 1: the model cannot describe these data */
    double r2;         /* as in wc_gof_t */
    double p_chi2;     /* the chi-square test's p-value (NaN: no sd) */
    double p_runs;     /* the runs test's (NaN: fewer than 10 points or of
                          one sign) */
    size_t runs;       /* runs of the residuals' signs, */
    double runs_expected; /* and their expectation */
    char reason[400];  /* why, "" when not flagged */
} wc_gof_lack_t;

/* The lack-of-fit tests of measured tm[n] against computed tc[n] at
 * frequencies f[n] (any order), with sd[n] (NULL: unweighted, no chi-square
 * test), np parameters fitted and g their wc_gof_compute.  Returns WC_OK
 * or WC_EFAIL (no memory). */
int wc_gof_lack_of_fit(const double *f, const double *tm, const double *tc, const double *sd,
                       size_t n, size_t np, const wc_gof_t *g, wc_gof_lack_t *out);

/* Goodness-of-fit epsilon (Weerapong et al. 2023, eq. 36, after Liang and
 * Chiang):
 *   epsilon = 1 - sqrt(sum (tm - tc)^2 / (N - 2)) / mean(tm).
 * Requires n > 2 and mean(tm) != 0; returns NaN otherwise. */
double wc_gof_epsilon(const double *tm, const double *tc, size_t n);

/* Fills g for measured tm, computed tc, optional sd (NULL: unweighted) and
 * np fitted parameters. */
void wc_gof_compute(const double *tm, const double *tc, const double *sd,
                    size_t n, size_t np, wc_gof_t *g);

#ifdef __cplusplus
}
#endif

#endif
