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
