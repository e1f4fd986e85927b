/* gof.c: goodness of fit: the paper's epsilon (Weerapong et al. 2023, eq.
 * 36) and the usual least-squares statistics; AIC and BIC as in lmfit
 * (Newville et al., LMFIT, doi:10.5281/zenodo.11813): n ln(chi2/n) + 2p and
 * n ln(chi2/n) + p ln n; the lack-of-fit tests: the chi-square test and
 * the runs test of A. Wald and J. Wolfowitz, "On a test whether two samples
 * are from the same population", Ann. Math. Statist. 11 (1940) 147-162
 * (mean 2 n1 n2 / N + 1, variance 2 n1 n2 (2 n1 n2 - N) / (N^2 (N - 1))). */
#include "gof.h"

#include <gsl/gsl_cdf.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"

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

typedef struct {
    double f, d; /* a point's frequency and residual */
} point_t;

static int by_f(const void *a, const void *b)
{
    double x = ((const point_t *) a)->f, y = ((const point_t *) b)->f;
    return (x > y) - (x < y);
}

int wc_gof_lack_of_fit(const double *f, const double *tm, const double *tc, const double *sd,
                       size_t n, size_t np, const wc_gof_t *g, wc_gof_lack_t *out)
{
    memset(out, 0, sizeof *out);
    out->r2 = g->r2;
    out->p_chi2 = out->p_runs = out->runs_expected = NAN;
    size_t len = 0;
    /* chi-square: with sd, n - np degrees of freedom */
    if (sd && n > np)
        out->p_chi2 = gsl_cdf_chisq_Q(g->chi2, (double) (n - np));
    /* runs of the residuals' signs in frequency order */
    point_t *pt = wc_malloc_n(n ? n : 1, 1, sizeof *pt);
    if (!pt)
        return wc_error(WC_EFAIL, "out of memory");
    for (size_t i = 0; i < n; i++)
        pt[i] = (point_t){f[i], tm[i] - tc[i]};
    qsort(pt, n, sizeof *pt, by_f);
    double n1 = 0, n2 = 0;
    int last = 0;
    for (size_t k = 0; k < n; k++) {
        double d = pt[k].d;
        int s = d > 0 ? 1 : d < 0 ? -1 : 0;
        if (!s)
            continue; /* a zero residual has no sign */
        n1 += s > 0;
        n2 += s < 0;
        out->runs += s != last;
        last = s;
    }
    free(pt);
    double N = n1 + n2;
    if (N >= 10 && n1 >= 1 && n2 >= 1) {
        double mu = 2 * n1 * n2 / N + 1, var = 2 * n1 * n2 * (2 * n1 * n2 - N) / (N * N * (N - 1));
        out->runs_expected = mu;
        out->p_runs = var > 0 ? gsl_cdf_ugaussian_P(((double) out->runs - mu + 0.5) / sqrt(var))
                              : NAN;
    } else if (N >= 10) { /* every residual of one sign: as few runs as can be */
        out->runs_expected = NAN;
        out->p_runs = ldexp(1.0, -(int) (N - 1));
    }
    /* the verdict's reasons */
    char *r = out->reason;
    size_t cap = sizeof out->reason;
#define ADD(...)                                                                      \
    do {                                                                              \
        if (len < cap) {                                                              \
            int w_ = snprintf(r + len, cap - len, "%s", len ? "; " : "");             \
            len += w_ > 0 ? (size_t) w_ : 0;                                          \
        }                                                                             \
        if (len < cap) {                                                              \
            int w_ = snprintf(r + len, cap - len, __VA_ARGS__);                       \
            len += w_ > 0 ? (size_t) w_ : 0;                                          \
        }                                                                             \
    } while (0)
    if (g->r2 <= 0) {
        out->flagged = 1;
        ADD("R^2 %.3g <= 0: no better than the data's mean", g->r2);
    }
    if (out->p_chi2 < WC_GOF_LACK_P && g->chi2_red > WC_GOF_LACK_CHI2_RED) {
        out->flagged = 1;
        ADD("chi2_red %.3g with the data's sd (chi-square p %.2g, %zu degrees of freedom)",
            g->chi2_red, out->p_chi2, n - np);
    }
    /* residuals at rounding's level (an exact model of noiseless data) have
       signs but no shape to speak of */
    if (out->p_runs < WC_GOF_LACK_P && !(g->r2 > 1 - WC_GOF_EXACT)) {
        out->flagged = 1;
        if (isnan(out->runs_expected))
            ADD("every residual of one sign: systematic");
        else
            ADD("the residuals change sign in %zu runs where %.1f are expected (runs test p "
                "%.2g): systematic, the curve's shape is not the data's", out->runs,
                out->runs_expected, out->p_runs);
    }
#undef ADD
    return WC_OK;
}
