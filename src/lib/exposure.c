/* exposure.c: ISO 2631-1 values of measured accelerations (see exposure.h). */
#include "exposure.h"

#include <gsl/gsl_complex_math.h>
#include <math.h>
#include <stdlib.h>

#include "error.h"
#include "file.h"
#include "spectral.h"

/* One analog section (b0 s^2 + b1 s + b2) / (s^2 + a1 s + a2) into the
   digital one by the bilinear transform s = k (z - 1) / (z + 1), k =
   wp / tan(wp / (2 fs)): exact at wp, the section's own frequency. */
static void bilinear(const double *b, const double *a, double wp, double fs, wc_biquad_t *d)
{
    double k = wp / tan(wp / (2 * fs)), k2 = k * k;
    double n0 = b[0] * k2 + b[1] * k + b[2], n1 = 2 * (b[2] - b[0] * k2),
           n2 = b[0] * k2 - b[1] * k + b[2];
    double d0 = k2 + a[0] * k + a[1], d1 = 2 * (a[1] - k2), d2 = k2 - a[0] * k + a[1];
    d->b[0] = n0 / d0;
    d->b[1] = n1 / d0;
    d->b[2] = n2 / d0;
    d->a[0] = 1;
    d->a[1] = d1 / d0;
    d->a[2] = d2 / d0;
}

int wc_wfilter_init(wc_wfilter_t *f, const wc_weighting_t *w, double fs)
{
    f->w = w;
    f->fs = fs;
    f->n = 0;
    if (!(fs > 0))
        return wc_error(WC_EINPUT, "a sample rate must be > 0");
    if (!w)
        return WC_OK;
    if (!(fs / 2 > w->f2))
        return wc_error(WC_EINPUT, "%s: a rate of %g Hz cannot carry its band up to %g Hz (the "
                        "Nyquist frequency must be above it: record at more than %g Hz)",
                        w->name, fs, w->f2, 2 * w->f2);
    wc_wsection_t a[WC_WEIGHTING_MAX_SECTIONS];
    f->n = wc_weighting_sections(w, a);
    for (size_t k = 0; k < f->n; k++)
        bilinear(a[k].b, a[k].a, a[k].wp, fs, &f->s[k]);
    return WC_OK;
}

void wc_wfilter_run(const wc_wfilter_t *f, const double *x, size_t n, double *y)
{
    if (y != x)
        for (size_t i = 0; i < n; i++)
            y[i] = x[i];
    if (n == 0)
        return;
    for (size_t k = 0; k < f->n; k++) { /* transposed direct form II */
        const wc_biquad_t *s = &f->s[k];
        /* the steady state of a constant input u = y[0]: out = g u with g
           the section's DC gain, z1 = out - b0 u, z2 = b2 u - a2 out */
        double u = y[0], g = (s->b[0] + s->b[1] + s->b[2]) / (1 + s->a[1] + s->a[2]);
        double z1 = g * u - s->b[0] * u, z2 = s->b[2] * u - s->a[2] * g * u;
        for (size_t i = 0; i < n; i++) {
            double in = y[i], out = s->b[0] * in + z1;
            z1 = s->b[1] * in - s->a[1] * out + z2;
            z2 = s->b[2] * in - s->a[2] * out;
            y[i] = out;
        }
    }
}

double wc_exposure_weigh(const wc_wfilter_t *f, const double *x, size_t n, double *aw,
                         double *sd)
{
    double m = 0, ss = 0;
    for (size_t i = 0; i < n; i++) /* pairwise would be no better here: */
        m += x[i];                 /* the mean's error is far below a_w's */
    m = n ? m / (double) n : 0;
    for (size_t i = 0; i < n; i++) {
        aw[i] = x[i] - m;
        ss += aw[i] * aw[i];
    }
    if (sd)
        *sd = n ? sqrt(ss / (double) n) : 0;
    wc_wfilter_run(f, aw, n, aw);
    return m;
}

double wc_wfilter_error(const wc_wfilter_t *f, double hz)
{
    if (!f->w)
        return 0;
    double th = 2 * M_PI * hz / f->fs;
    gsl_complex z = gsl_complex_polar(1, th), z2 = gsl_complex_mul(z, z), h = GSL_COMPLEX_ONE;
    for (size_t k = 0; k < f->n; k++) {
        const wc_biquad_t *s = &f->s[k];
        gsl_complex num = gsl_complex_add(
            gsl_complex_add(gsl_complex_mul_real(z2, s->b[0]), gsl_complex_mul_real(z, s->b[1])),
            gsl_complex_rect(s->b[2], 0));
        gsl_complex den = gsl_complex_add(
            gsl_complex_add(z2, gsl_complex_mul_real(z, s->a[1])), gsl_complex_rect(s->a[2], 0));
        h = gsl_complex_mul(h, gsl_complex_div(num, den));
    }
    return gsl_complex_abs(h) / wc_weighting_eval(f->w, hz) - 1;
}

#define WFILTER_PSD_SEGMENTS 64

double wc_wfilter_aw_error(const wc_wfilter_t *f, const double *x, size_t n)
{
    if (!f->w || n < 64)
        return NAN;
    size_t seg = 64;
    while (2 * seg <= n && 2 * seg <= 8 * f->fs)
        seg *= 2;
    wc_welch_t *w = NULL;
    double *p = NULL, num = 0, den = 0;
    if (wc_welch_alloc(1, seg, 0, wc_window_lookup("hann"), wc_detrend_lookup("mean"), &w) ||
        !(p = wc_malloc_n(seg / 2 + 1, 1, sizeof *p))) {
        wc_welch_free(w);
        wc_error_clear();
        return NAN;
    }
    /* at most WFILTER_PSD_SEGMENTS segments, spread evenly over the record:
       a ratio of two integrals over the PSD needs no more averages, and an
       hour at 1 kHz costs 0.01 s instead of 0.3 s a channel */
    size_t nseg = n / seg, use = nseg < WFILTER_PSD_SEGMENTS ? nseg : WFILTER_PSD_SEGMENTS;
    for (size_t s = 0; s < use; s++) {
        const double *ch[1] = {x + (s * nseg / use) * seg};
        wc_welch_add(w, ch, seg);
    }
    int st = wc_welch_spectra(w, f->fs, 0, p, NULL);
    for (size_t k = 1; !st && 2 * k < seg; k++) {
        double hz = (double) k * f->fs / (double) seg, W = wc_weighting_eval(f->w, hz);
        double e = 1 + wc_wfilter_error(f, hz);
        den += p[k] * W * W;
        num += p[k] * W * W * e * e;
    }
    wc_welch_free(w);
    free(p);
    wc_error_clear();
    return !st && den > 0 ? sqrt(num / den) - 1 : NAN;
}

double wc_wfilter_deviation(const wc_wfilter_t *f, double fmin, double fmax, double *at_hz)
{
    double worst = 0;
    *at_hz = fmin;
    for (int i = 0; i < 200; i++) {
        double hz = fmin * pow(fmax / fmin, i / 199.0), e = fabs(wc_wfilter_error(f, hz));
        if (e > worst) {
            worst = e;
            *at_hz = hz;
        }
    }
    return worst;
}

void wc_exposure_compute(const double *aw, size_t n, double fs, double tau, wc_exposure_t *out)
{
    double dt = 1 / fs, s2 = 0, s4 = 0, peak = 0;
    for (size_t i = 0; i < n; i++) {
        double a2 = aw[i] * aw[i];
        s2 += a2;
        s4 += a2 * a2;
        peak = fabs(aw[i]) > peak ? fabs(aw[i]) : peak;
    }
    out->duration_s = (double) n * dt;
    out->rms = sqrt(s2 / (double) n);
    out->peak = peak;
    out->crest = out->rms > 0 ? peak / out->rms : NAN;
    out->vdv = pow(s4 * dt, 0.25);
    /* eq. 7: the mean square over the last L = tau fs samples */
    size_t L = (size_t) floor(tau * fs + 0.5);
    if (L < 1)
        L = 1;
    if (L > n) { /* no whole window: undefined */
        out->mtvv = NAN;
    } else {
        double win = 0, best = 0;
        for (size_t i = 0; i < n; i++) {
            win += aw[i] * aw[i];
            if (i >= L)
                win -= aw[i - L] * aw[i - L];
            if (i + 1 >= L && win > best)
                best = win;
        }
        out->mtvv = sqrt(fmax(best, 0.0) / (double) L);
    }
    /* eq. 8: (1/tau) int a^2 e^((t - t0)/tau) dt, a constant over each step */
    double decay = exp(-dt / tau), m = 0, mbest = 0;
    for (size_t i = 0; i < n; i++) {
        m = m * decay + aw[i] * aw[i] * (1 - decay);
        mbest = m > mbest ? m : mbest;
    }
    out->mtvv_exp = L > n ? NAN : sqrt(mbest);
    out->mtvv_ratio = out->rms > 0 ? out->mtvv / out->rms : NAN;
    out->vdv_ratio = out->rms > 0 ? out->vdv / (out->rms * pow(out->duration_s, 0.25)) : NAN;
}

const char *wc_exposure_comfort(double a)
{
    /* ISO 2631-1:1997 Annex C (C.2.3), overlapping as the standard gives them */
    if (!(a >= 0))
        return "undefined";
    if (a < 0.315)
        return "not uncomfortable";
    if (a < 0.5)
        return "a little uncomfortable";
    if (a <= 0.63)
        return "a little uncomfortable to fairly uncomfortable";
    if (a < 0.8)
        return "fairly uncomfortable";
    if (a <= 1.0)
        return "fairly uncomfortable to uncomfortable";
    if (a < 1.25)
        return "uncomfortable";
    if (a <= 1.6)
        return "uncomfortable to very uncomfortable";
    if (a < 2.0)
        return "very uncomfortable";
    if (a <= 2.5)
        return "very uncomfortable to extremely uncomfortable";
    return "extremely uncomfortable";
}

double wc_exposure_a8(double awx, double awy, double awz, double hours)
{
    double a = 0;
    if (!isnan(awx))
        a = fmax(a, 1.4 * awx);
    if (!isnan(awy))
        a = fmax(a, 1.4 * awy);
    if (!isnan(awz))
        a = fmax(a, awz);
    return a * sqrt(hours / 8);
}
