/* gof.c: goodness of fit: the paper's epsilon (Weerapong et al. 2023, eq.
 * 36) and the usual least-squares statistics; AIC and BIC as in lmfit
 * (Newville et al., LMFIT, doi:10.5281/zenodo.11813): n ln(chi2/n) + 2p and
 * n ln(chi2/n) + p ln n. */
#include "gof.h"

#include <math.h>

double wc_gof_epsilon(const double *tm, const double *tc, size_t n)
{
    double ss = 0, sum = 0;
    if (n <= 2)
        return NAN;
    for (size_t i = 0; i < n; i++) {
        ss += (tm[i] - tc[i]) * (tm[i] - tc[i]);
        sum += tm[i];
    }
    if (sum == 0)
        return NAN;
    return 1 - sqrt(ss / (double) (n - 2)) / (sum / (double) n);
}

void wc_gof_compute(const double *tm, const double *tc, const double *sd,
                    size_t n, size_t np, wc_gof_t *g)
{
    double ss = 0, sa = 0, chi2 = 0, mean = 0, tot = 0;
    for (size_t i = 0; i < n; i++)
        mean += tm[i];
    mean /= (double) n;
    for (size_t i = 0; i < n; i++) {
        double d = tm[i] - tc[i], w = sd ? d / sd[i] : d;
        ss += d * d;
        sa += fabs(d);
        chi2 += w * w;
        tot += (tm[i] - mean) * (tm[i] - mean);
    }
    g->n = n;
    g->np = np;
    g->epsilon = wc_gof_epsilon(tm, tc, n);
    g->has_epsilon = !isnan(g->epsilon);
    g->rmse = sqrt(ss / (double) n);
    g->mae = sa / (double) n;
    g->r2 = tot > 0 ? 1 - ss / tot : NAN;
    g->chi2 = chi2;
    g->chi2_red = n > np ? chi2 / (double) (n - np) : NAN;
    g->aic = (double) n * log(chi2 / (double) n) + 2.0 * (double) np;
    g->bic = (double) n * log(chi2 / (double) n) + (double) np * log((double) n);
}
