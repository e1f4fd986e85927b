/* shock.h: repeated shocks by ISO 2631-5:2018 (vertical, seated): the
 * spinal response of Clause 5 (Formula 1, the seat-to-lumbar transfer
 * function, applied by FFT as Formula 2 says), the acceleration dose Dz
 * (Formula 3) and the daily dose Dzd (Formula 4), and Annex C's health
 * assessment: the daily compressive stress Sd (C.1), the factor R (C.3,
 * C.4) and the probability of an adverse health effect P (C.5).  The
 * standard itself could not be read; its constants are as two independent
 * public implementations give them (jmrplens/phonometry, vibration/human/
 * multiple_shock.py; joaoavila2/human-vibration-evaluatorGRAVISH,
 * iso26315/annexc.py), which agree on every one.  The strength data behind
 * Annex C are of able-bodied, cadaveric and driver studies: a wheelchair
 * user's bone below a spinal cord lesion is often weaker.
 *
 * Threads: pure; wc_shock_response allocates its own workspace. */
#ifndef WC_SHOCK_H
#define WC_SHOCK_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define WC_SHOCK_SCOPE 137.3 /* m/s^2: the largest peak the standard covers (14 g) */

/* Formula (1) at f Hz: H = (1 + 2 z0 s/w0 + (s/w0)^2) / prod_k (1 + 2 zk s/wk
 * + (s/wk)^2), s = i 2 pi f, |H(0)| = 1; into *re, *im. */
void wc_shock_transfer(double f, double *re, double *im);

/* The spinal response az[n] of the seat's vertical acceleration x[n] at fs
 * Hz (az may be x): the record less its mean, conditioned (5.1.3: a 2nd-
 * order Butterworth high-pass at 0.01 Hz and a 4th-order Butterworth low-
 * pass at 80 Hz) and through Formula (1), all in the frequency domain of
 * one transform padded to twice the record (the padding the record's mean,
 * so that its end rings into nothing).  Returns WC_OK, WC_EINPUT (fewer
 * than 2 samples, a rate <= 0) or WC_EFAIL (no memory). */
int wc_shock_response(const double *x, size_t n, double fs, double *az);

/* Formula (3) on the response az[n]: Dz = 1.07 (sum A_i^6)^(1/6) over the
 * positive peaks A_i, one a run of positive samples (the largest between
 * zero crossings); into *npeaks the number of those of at least
 * WC_SHOCK_COUNTED of the largest (a rounding's ripple about zero is no
 * shock, and adds nothing to Dz), the largest into *top (both may be
 * NULL).  Returns Dz, m/s^2 (0 with no positive peak). */
#define WC_SHOCK_COUNTED 0.01
double wc_shock_dose(const double *az, size_t n, size_t *npeaks, double *top);

/* Formula (5): the daily dose of n conditions, Dzd = (sum_j Dz_j^6 td_j /
 * tm_j)^(1/6), of condition j's dose dz[j] (m/s^2) measured over tm[j] s
 * and lasting td[j] s a day.  NaN for n = 0 or a time not > 0. */
double wc_shock_daily(const double *dz, const double *tm, const double *td, size_t n);

/* Annex C for a sex: its m_z (MPa per m/s^2), S_age (MPa a year) and the
 * Weibull alpha, beta of C.5. */
typedef enum { WC_SHOCK_MALE, WC_SHOCK_FEMALE } wc_shock_sex_t;

typedef struct {
    double mz, sage, alpha, beta;
} wc_shock_annex_t;

/* The constants of sex (Annex C). */
const wc_shock_annex_t *wc_shock_annex(wc_shock_sex_t sex);

/* C.3, C.4: R = [sum_{i<years} (Sd N^(1/6) / (Su_i - Sstat))^6]^(1/6) with
 * Su_i = 6.75 - S_age (start_age + i) MPa and Sstat = m_z 9.81, for the
 * daily stress sd_mpa over days_per_year N.  NaN where a year's Su_i is at
 * or below Sstat (past the model's ages). */
double wc_shock_r(const wc_shock_annex_t *a, double sd_mpa, double days_per_year,
                  double start_age, size_t years);

/* C.5: P = 1 - exp(-(R / alpha)^beta). */
double wc_shock_risk(const wc_shock_annex_t *a, double r);

#ifdef __cplusplus
}
#endif

#endif
