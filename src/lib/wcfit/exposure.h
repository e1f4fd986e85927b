/* exposure.h: ISO 2631-1 values of measured accelerations: frequency
 * weighting in the time domain, weighted r.m.s., peak and crest factor,
 * running r.m.s. (1 s, linear and exponential) and MTVV, VDV, the ratios
 * of ISO 2631-1:1997 sec. 6.3, and the daily exposure A(8) of the EU
 * directive 2002/44/EC.
 *
 * The weighting filter is ISO 2631-1:1997 Annex A's (eqs. A.1-A.5: band
 * limiting, acceleration-velocity transition, upward step) as the cascade
 * of its second-order sections (ride.h's wc_weighting_sections, which
 * wc_weighting_eval evaluates), each mapped
 * to the sample rate by the bilinear transform prewarped at its own
 * characteristic frequency (Oppenheim & Schafer, Discrete-Time Signal
 * Processing, 3rd ed., 2010, sec. 7.2.2); its deviation from Annex A's
 * magnitude is reported (wc_wfilter_deviation), and a rate whose Nyquist
 * frequency is not above the band limit f2 is refused.
 *
 * Threads: a wc_wfilter_t is one thread's; the rest is pure. */
#ifndef WC_EXPOSURE_H
#define WC_EXPOSURE_H

#include <stddef.h>

#include "ride.h"

#ifdef __cplusplus
extern "C" {
#endif

#define WC_WFILTER_MAX_SECTIONS WC_WEIGHTING_MAX_SECTIONS

typedef struct {
    double b[3], a[3]; /* a[0] = 1 */
} wc_biquad_t;

typedef struct {
    const wc_weighting_t *w; /* NULL: no weighting */
    double fs;               /* Hz */
    size_t n;                /* sections */
    wc_biquad_t s[WC_WFILTER_MAX_SECTIONS];
} wc_wfilter_t;

/* The digital weighting w (NULL: none) at fs Hz into f.  Returns WC_OK or
 * WC_EINPUT (fs / 2 at or below w's f2: the rate cannot carry its band). */
int wc_wfilter_init(wc_wfilter_t *f, const wc_weighting_t *w, double fs);

/* y[n] = x[n] weighted (y may be x), from the steady state of a constant
 * x[0]: a constant offset in x, which every weighting's band limit stops,
 * leaves y as it is instead of ringing through it as a step would. */
void wc_wfilter_run(const wc_wfilter_t *f, const double *x, size_t n, double *y);

/* aw[n] = x[n] less its mean, weighted (wc_wfilter_run; aw may be x):
 * the weighted values of a recording do not depend on a constant offset
 * (a DC-coupled accelerometer's 1 g, a sensor's bias), with a weighting or
 * without one.  Returns the mean removed, in x's units; *sd (unless NULL)
 * the samples' standard deviation about it (the offset's scale). */
double wc_exposure_weigh(const wc_wfilter_t *f, const double *x, size_t n, double *aw,
                         double *sd);

/* |H_digital(f)| / |W(f)| - 1 at f Hz (< fs / 2). */
double wc_wfilter_error(const wc_wfilter_t *f, double hz);

/* The largest |wc_wfilter_error| over fmin..fmax Hz (log-spaced, 200
 * points), and where, into *at_hz. */
double wc_wfilter_deviation(const wc_wfilter_t *f, double fmin, double fmax, double *at_hz);

/* The relative error of the weighted r.m.s. of x[n] that the digital
 * filter makes against Annex A's weighting, where x has its energy:
 *   sqrt(sum_k P_k |H(f_k)|^2 / sum_k P_k |W(f_k)|^2) - 1
 * over the bins of x's Welch PSD P (Hann, segments of up to 8 s, a power
 * of 2 samples, each less its mean; at most 64 of them, spread evenly over
 * the record) below fs / 2.  NaN
 * with no weighting, a record of fewer than 64 samples, or no memory. */
double wc_wfilter_aw_error(const wc_wfilter_t *f, const double *x, size_t n);

typedef struct {
    double duration_s;  /* T = n / fs */
    double rms;         /* a_w, weighted r.m.s., m/s^2 */
    double peak;        /* largest |a_w(t)| */
    double crest;       /* peak / rms */
    double mtvv;        /* largest running r.m.s., linear 1 s window */
    double mtvv_exp;    /* largest running r.m.s., exponential tau = 1 s */
    double vdv;         /* (int a_w^4 dt)^1/4, m/s^1.75 */
    double mtvv_ratio;  /* MTVV / a_w (ISO 2631-1 eq. 9: above 1.5, report MTVV) */
    double vdv_ratio;   /* VDV / (a_w T^1/4) (eq. 10: above 1.75, report VDV) */
} wc_exposure_t;

/* The values of the weighted acceleration aw[n] at fs Hz (n >= 1).  The
 * running r.m.s. of ISO 2631-1 eqs. 7 (linear: the mean square over the
 * last tau seconds, from the first full window) and 8 (exponential, exact
 * for a signal constant between samples); a record shorter than tau has no
 * running r.m.s.: mtvv, mtvv_exp and mtvv_ratio are then NaN (undefined,
 * for the caller to say so). */
void wc_exposure_compute(const double *aw, size_t n, double fs, double tau,
                         wc_exposure_t *out);

/* ISO 2631-1 Annex C's comfort reaction to an overall value a m/s^2: "not
 * uncomfortable" (below 0.315) ... "extremely uncomfortable" (above 2);
 * the standard's ranges overlap, so two reactions may be given ("a little
 * uncomfortable to fairly uncomfortable"). */
const char *wc_exposure_comfort(double a);

/* EU directive 2002/44/EC: A(8) = a sqrt(T / 8 h) with a the largest of
 * 1.4 a_wx, 1.4 a_wy, a_wz (any may be NaN: absent), and T the daily
 * exposure, hours; its exposure action value 0.5 and limit value 1.15
 * m/s^2. */
#define WC_EU_ACTION 0.5
#define WC_EU_LIMIT 1.15
double wc_exposure_a8(double awx, double awy, double awz, double hours);

#ifdef __cplusplus
}
#endif

#endif
