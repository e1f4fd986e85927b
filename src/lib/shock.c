/* shock.c: ISO 2631-5:2018's spinal response, dose and Annex C (see
 * shock.h): Formula (1)'s zero (34 rad/s, 0.35) and poles (31, 0.21; 230,
 * 0.88; 260, 0.80; 320, 0.40; 380, 0.75; 420, 0.65), Formula (3)'s 1.07
 * and sixth power, Annex C's m_z 0.029 / 0.025 MPa per m/s^2, S_age 0.052 /
 * 0.039 MPa a year and Weibull alpha, beta 1.613, 2.799 / 0.959, 3.709
 * (male / female).  The transforms are fft.c's (any length). */
#include "shock.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "fft_internal.h"
#include "ride.h"

static const double zero_w = 34, zero_z = 0.35;
static const double pole_w[6] = {31, 230, 260, 320, 380, 420};
static const double pole_z[6] = {0.21, 0.88, 0.80, 0.40, 0.75, 0.65};

/* (re, im) *= or /= 1 + 2 z s/w + (s/w)^2 at s = i om */
static void quad(double om, double w, double z, int divide, double *re, double *im)
{
    double u = om / w, qr = 1 - u * u, qi = 2 * z * u, r = *re, i = *im;
    if (divide) {
        double d = qr * qr + qi * qi;
        *re = (r * qr + i * qi) / d;
        *im = (i * qr - r * qi) / d;
    } else {
        *re = r * qr - i * qi;
        *im = r * qi + i * qr;
    }
}

void wc_shock_transfer(double f, double *re, double *im)
{
    double om = 2 * M_PI * f;
    *re = 1;
    *im = 0;
    quad(om, zero_w, zero_z, 0, re, im);
    for (int k = 0; k < 6; k++)
        quad(om, pole_w[k], pole_z[k], 1, re, im);
}

/* The conditioning of 5.1.3 at f Hz: a 2nd-order Butterworth high-pass at
   0.01 Hz, s^2 / (s^2 + sqrt2 wc s + wc^2), and a 4th-order Butterworth
   low-pass at 80 Hz, 1 / prod_k (1 + s / (wc Q_k) + (s / wc)^2) with 1/Q_k
   = 2 cos(pi/8), 2 cos(3 pi/8); into (re, im) *=. */
static void condition(double f, double *re, double *im)
{
    double om = 2 * M_PI * f, wh = 2 * M_PI * 0.01, wl = 2 * M_PI * 80;
    if (om > 0) { /* s^2 / (s^2 + sqrt2 wh s + wh^2) = 1 / (1 + sqrt2 wh/s + (wh/s)^2) */
        double u = wh / om, qr = 1 - u * u, qi = -M_SQRT2 * u, r = *re, i = *im,
               d = qr * qr + qi * qi;
        *re = (r * qr + i * qi) / d;
        *im = (i * qr - r * qi) / d;
    } else {
        *re = *im = 0;
    }
    quad(om, wl, cos(M_PI / 8), 1, re, im);
    quad(om, wl, cos(3 * M_PI / 8), 1, re, im);
}

int wc_shock_response(const double *x, size_t n, double fs, double *az)
{
    if (n < 2 || !(fs > 0) || !isfinite(fs))
        return wc_error(WC_EINPUT, "a spinal response needs 2 samples or more at a rate > 0");
    if (n > SIZE_MAX / 4)
        return wc_error(WC_EFAIL, "a record of %zu samples is too long to transform", n);
    size_t N = wc_fft_length(2 * n);
    double *X = wc_calloc_n(N, 1, sizeof *X), *work = NULL, m = 0;
    wci_rfft_t *p = NULL;
    int status = X ? wci_rfft_alloc(N, &p) : wc_error(WC_EFAIL, "out of memory");
    if (!status && wci_rfft_work(p) &&
        !(work = wc_malloc_n(wci_rfft_work(p), 1, sizeof *work)))
        status = wc_error(WC_EFAIL, "out of memory");
    if (status)
        goto done;
    for (size_t i = 0; i < n; i++)
        m += x[i] / (double) n;
    for (size_t i = 0; i < n; i++)
        X[i] = x[i] - m; /* the padding: zeros, the record's mean */
    if ((status = wci_rfft_forward(p, X, work)))
        goto done;
    X[0] = 0; /* halfcomplex: X[0] DC, X[2k-1] + i X[2k] bin k, X[N-1] Nyquist */
    for (size_t k = 1; 2 * k <= N; k++) {
        double f = (double) k * fs / (double) N, hr, hi;
        wc_shock_transfer(f, &hr, &hi);
        condition(f, &hr, &hi);
        if (2 * k == N) {
            X[N - 1] *= hr; /* a real bin: its real part's response */
            continue;
        }
        double re = X[2 * k - 1], im = X[2 * k];
        X[2 * k - 1] = re * hr - im * hi;
        X[2 * k] = re * hi + im * hr;
    }
    if ((status = wci_rfft_inverse(p, X, work)))
        goto done;
    memcpy(az, X, n * sizeof *az);
done:
    wci_rfft_free(p);
    free(work);
    free(X);
    return status;
}

/* Calls peak(ctx, A) for each positive run's largest sample A. */
static void runs(const double *az, size_t n, void (*peak)(void *, double), void *ctx)
{
    double run = 0;
    int in = 0;
    for (size_t i = 0; i <= n; i++) {
        double v = i < n ? az[i] : 0;
        if (v > 0) {
            run = in ? fmax(run, v) : v;
            in = 1;
        } else if (in) { /* a run of positive samples ends: its peak */
            peak(ctx, run);
            in = 0;
        }
    }
}

typedef struct {
    double s6, best, floor;
    size_t counted;
} dose_t;

static void add6(void *ctx, double a)
{
    dose_t *d = ctx;
    double a3 = a * a * a;
    d->s6 += a3 * a3;
    d->best = fmax(d->best, a);
}

static void count(void *ctx, double a)
{
    dose_t *d = ctx;
    d->counted += a >= d->floor;
}

double wc_shock_dose(const double *az, size_t n, size_t *npeaks, double *top)
{
    dose_t d = {0, 0, 0, 0};
    runs(az, n, add6, &d);
    d.floor = WC_SHOCK_COUNTED * d.best;
    if (npeaks)
        runs(az, n, count, &d);
    if (npeaks)
        *npeaks = d.best > 0 ? d.counted : 0;
    if (top)
        *top = d.best;
    return 1.07 * pow(d.s6, 1.0 / 6);
}

static const wc_shock_annex_t annex[2] = {
    {0.029, 0.052, 1.613, 2.799}, /* male: 49 % of 82 kg over a 14 cm^2 endplate */
    {0.025, 0.039, 0.959, 3.709}, /* female: 45 % of 64 kg over 11.6 cm^2 */
};

const wc_shock_annex_t *wc_shock_annex(wc_shock_sex_t sex)
{
    return &annex[sex == WC_SHOCK_FEMALE];
}

double wc_shock_r(const wc_shock_annex_t *a, double sd_mpa, double days_per_year,
                  double start_age, size_t years)
{
    double sstat = a->mz * 9.81, s = 0, n6 = pow(days_per_year, 1.0 / 6);
    for (size_t i = 0; i < years; i++) {
        double su = 6.75 - a->sage * (start_age + (double) i);
        if (!(su > sstat))
            return NAN;
        double q = sd_mpa * n6 / (su - sstat), q3 = q * q * q;
        s += q3 * q3;
    }
    return pow(s, 1.0 / 6);
}

double wc_shock_risk(const wc_shock_annex_t *a, double r)
{
    return 1 - exp(-pow(r / a->alpha, a->beta));
}

double wc_shock_daily(const double *dz, const double *tm, const double *td, size_t n)
{
    double s = 0, top = 0;
    if (n == 0)
        return NAN;
    for (size_t j = 0; j < n; j++) {
        if (!(tm[j] > 0) || !(td[j] > 0) || !(dz[j] >= 0))
            return NAN;
        top = fmax(top, dz[j]);
    }
    if (top == 0)
        return 0;
    for (size_t j = 0; j < n; j++) /* scaled by the largest: no overflow of the sixth power */
        s += pow(dz[j] / top, 6) * td[j] / tm[j];
    return top * pow(s, 1.0 / 6);
}
