/* spectral.c: Welch spectra and frequency response estimates (see
 * spectral.h).  FFTs by GSL's mixed-radix real transform (any length;
 * GSL manual, "Fast Fourier Transforms", halfcomplex storage). */
#include "spectral.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "fft_internal.h"

const wc_window_t wc_windows[] = {
    {"hann", WC_WINDOW_HANN, "Hann, periodic", 2, 0.444},
    {"hamming", WC_WINDOW_HAMMING, "Hamming, periodic", 2, 0.391},
    {"boxcar", WC_WINDOW_BOXCAR, "rectangular", 1, 0},
    {"flattop", WC_WINDOW_FLATTOP, "flat top (scipy's five terms), periodic", 4, 0.828},
    {NULL, WC_WINDOW_HANN, NULL, 1, 0},
};

const wc_detrend_t wc_detrends[] = {
    {"none", WC_DETREND_NONE},
    {"mean", WC_DETREND_MEAN},
    {"linear", WC_DETREND_LINEAR},
    {NULL, WC_DETREND_NONE},
};

const wc_estimator_t wc_estimators[] = {
    {"h1", 1, "H1 = Pxy / Pxx (noise at the output)"},
    {"h2", 2, "H2 = Pyy / Pyx (noise at the input)"},
    {"hv", 0, "Hv, total least squares (noise at both)"},
    {NULL, 0, NULL},
};

const wc_window_t *wc_window_lookup(const char *name)
{
    for (const wc_window_t *w = wc_windows; w->name; w++)
        if (strcmp(w->name, name) == 0)
            return w;
    return NULL;
}

const wc_detrend_t *wc_detrend_lookup(const char *name)
{
    for (const wc_detrend_t *d = wc_detrends; d->name; d++)
        if (strcmp(d->name, name) == 0)
            return d;
    return NULL;
}

const wc_estimator_t *wc_estimator_lookup(const char *name)
{
    for (const wc_estimator_t *e = wc_estimators; e->name; e++)
        if (strcmp(e->name, name) == 0)
            return e;
    return NULL;
}

void wc_window_fill(wc_window_kind_t kind, size_t n, double *w)
{
    static const double ft[5] = {0.21557895, 0.41663158, 0.277263158, 0.083578947, 0.006947368};
    for (size_t i = 0; i < n; i++) {
        double t = 2 * M_PI * (double) i / (double) n;
        switch (kind) {
        case WC_WINDOW_HANN:
            w[i] = 0.5 - 0.5 * cos(t);
            break;
        case WC_WINDOW_HAMMING:
            w[i] = 0.54 - 0.46 * cos(t);
            break;
        case WC_WINDOW_BOXCAR:
            w[i] = 1;
            break;
        default:
            w[i] = ft[0] - ft[1] * cos(t) + ft[2] * cos(2 * t) - ft[3] * cos(3 * t) +
                   ft[4] * cos(4 * t);
        }
    }
}

struct wc_welch {
    size_t nch, nperseg, noverlap, nbins;
    wc_detrend_kind_t detrend;
    double *win;       /* nperseg */
    double wss;        /* sum w^2 */
    double *rho2;      /* rho(j)^2 for the steps j whose segments overlap */
    size_t nrho;
    double *seg;       /* nch x nperseg: the segments' transforms, halfcomplex */
    double *auto_;     /* nch x nbins: sums of |X|^2 */
    double *cross;     /* nch x 2 nbins: sums of conj(X0) Xc */
    size_t nseg;
    double neq;
    wci_rfft_t *fft;   /* any length in O(n log n) */
    double *work;      /* its work, or NULL */
};

void wc_welch_free(wc_welch_t *w)
{
    if (!w)
        return;
    free(w->win);
    free(w->rho2);
    free(w->seg);
    free(w->auto_);
    free(w->cross);
    wci_rfft_free(w->fft);
    free(w->work);
    free(w);
}

int wc_welch_alloc(size_t nch, size_t nperseg, size_t noverlap, const wc_window_t *win,
                   const wc_detrend_t *det, wc_welch_t **out)
{
    *out = NULL;
    if (nch < 1 || nperseg < 4 || noverlap >= nperseg || !win || !det)
        return wc_error(WC_EINPUT, "Welch spectra need a segment of at least 4 samples and "
                        "an overlap below it (got %zu and %zu)", nperseg, noverlap);
    wc_welch_t *w = calloc(1, sizeof *w);
    if (!w)
        return wc_error(WC_EFAIL, "out of memory");
    w->nch = nch;
    w->nperseg = nperseg;
    w->noverlap = noverlap;
    w->nbins = nperseg / 2 + 1;
    w->detrend = det->kind;
    size_t step = nperseg - noverlap;
    w->nrho = (nperseg - 1) / step; /* steps j >= 1 with j step < nperseg */
    w->win = wc_malloc_n(nperseg, 1, sizeof *w->win);
    w->rho2 = wc_malloc_n(w->nrho, 1, sizeof *w->rho2);
    w->seg = wc_malloc_n(nch, nperseg, sizeof *w->seg);
    w->auto_ = wc_calloc_n(nch, w->nbins, sizeof *w->auto_);
    w->cross = wc_calloc_n(nch, 2 * w->nbins, sizeof *w->cross);
    int fs = wci_rfft_alloc(nperseg, &w->fft);
    if (!fs && wci_rfft_work(w->fft))
        w->work = wc_malloc_n(wci_rfft_work(w->fft), 1, sizeof *w->work);
    if (!w->win || !w->rho2 || !w->seg || !w->auto_ || !w->cross || fs ||
        (wci_rfft_work(w->fft) && !w->work)) {
        wc_welch_free(w);
        return wc_error(WC_EFAIL, "out of memory");
    }
    wc_window_fill(win->kind, nperseg, w->win);
    for (size_t i = 0; i < nperseg; i++)
        w->wss += w->win[i] * w->win[i];
    for (size_t j = 1; j <= w->nrho; j++) {
        double r = 0;
        for (size_t i = 0; i + j * step < nperseg; i++)
            r += w->win[i] * w->win[i + j * step];
        w->rho2[j - 1] = (r / w->wss) * (r / w->wss);
    }
    *out = w;
    return WC_OK;
}

/* Detrends, windows and transforms s[nperseg] in place. */
static int transform(wc_welch_t *w, double *s)
{
    size_t n = w->nperseg;
    if (w->detrend == WC_DETREND_MEAN) {
        double m = 0;
        for (size_t i = 0; i < n; i++)
            m += s[i];
        m /= (double) n;
        for (size_t i = 0; i < n; i++)
            s[i] -= m;
    } else if (w->detrend == WC_DETREND_LINEAR) {
        /* least squares a + b (i - c), c the middle index */
        double c = 0.5 * (double) (n - 1), sy = 0, sty = 0, stt = 0;
        for (size_t i = 0; i < n; i++) {
            double t = (double) i - c;
            sy += s[i];
            sty += t * s[i];
            stt += t * t;
        }
        double a = sy / (double) n, b = sty / stt;
        for (size_t i = 0; i < n; i++)
            s[i] -= a + b * ((double) i - c);
    }
    for (size_t i = 0; i < n; i++)
        s[i] *= w->win[i];
    return wci_rfft_forward(w->fft, s, w->work);
}

/* Bin k of a halfcomplex transform s of n points. */
static void bin(const double *s, size_t n, size_t k, double *re, double *im)
{
    if (k == 0) {
        *re = s[0];
        *im = 0;
    } else if (2 * k == n) {
        *re = s[n - 1];
        *im = 0;
    } else {
        *re = s[2 * k - 1];
        *im = s[2 * k];
    }
}

size_t wc_welch_add(wc_welch_t *w, const double *const *x, size_t n)
{
    size_t step = w->nperseg - w->noverlap, added = 0;
    for (size_t start = 0; start + w->nperseg <= n; start += step) {
        for (size_t c = 0; c < w->nch; c++) {
            double *s = w->seg + c * w->nperseg;
            memcpy(s, x[c] + start, w->nperseg * sizeof *s);
            if (transform(w, s))
                return added; /* GSL refuses no length it was set up for */
        }
        for (size_t k = 0; k < w->nbins; k++) {
            double r0, i0;
            bin(w->seg, w->nperseg, k, &r0, &i0);
            for (size_t c = 0; c < w->nch; c++) {
                double rc, ic;
                bin(w->seg + c * w->nperseg, w->nperseg, k, &rc, &ic);
                w->auto_[c * w->nbins + k] += rc * rc + ic * ic;
                /* conj(X0) Xc */
                w->cross[c * 2 * w->nbins + 2 * k] += r0 * rc + i0 * ic;
                w->cross[c * 2 * w->nbins + 2 * k + 1] += r0 * ic - i0 * rc;
            }
        }
        added++;
    }
    if (added) { /* Welch's equivalent number of independent averages */
        double K = (double) added, d = 1;
        for (size_t j = 1; j <= w->nrho && j < added; j++)
            d += 2 * (1 - (double) j / K) * w->rho2[j - 1];
        w->neq += K / d;
    }
    w->nseg += added;
    return added;
}

size_t wc_welch_segments(const wc_welch_t *w)
{
    return w->nseg;
}

double wc_welch_equivalent(const wc_welch_t *w)
{
    return w->neq;
}

size_t wc_welch_bins(const wc_welch_t *w)
{
    return w->nbins;
}

int wc_welch_spectra(const wc_welch_t *w, double fs, size_t c, double *auto_, double *cross)
{
    if (!w->nseg || c >= w->nch || !(fs > 0))
        return wc_error(WC_EINPUT, "no spectra: %s", !w->nseg ? "no whole segment in any run"
                                                              : "no such channel or rate");
    double scale = 1 / (fs * w->wss * (double) w->nseg);
    for (size_t k = 0; k < w->nbins; k++) {
        /* one-sided: doubled but at 0 and at the Nyquist frequency */
        double d = (k == 0 || 2 * k == w->nperseg) ? 1 : 2;
        if (auto_)
            auto_[k] = d * scale * w->auto_[c * w->nbins + k];
        if (cross) {
            cross[2 * k] = d * scale * w->cross[c * 2 * w->nbins + 2 * k];
            cross[2 * k + 1] = d * scale * w->cross[c * 2 * w->nbins + 2 * k + 1];
        }
    }
    return WC_OK;
}

void wc_estimate_bin(const wc_estimator_t *e, double pxx, double pyy, const double *pxy,
                     double nd, double *H, double *coh, double *err)
{
    double xr = pxy[0], xi = pxy[1], a2 = xr * xr + xi * xi;
    double g2 = pxx > 0 && pyy > 0 ? a2 / (pxx * pyy) : NAN;
    *coh = g2;
    *err = g2 > 0 ? sqrt(fmax(1 - g2, 0.0)) / (sqrt(g2) * sqrt(2 * nd)) : NAN;
    if (e->kind == 1) { /* Pxy / Pxx */
        H[0] = pxx > 0 ? xr / pxx : NAN;
        H[1] = pxx > 0 ? xi / pxx : NAN;
        return;
    }
    /* over Pyx = conj(Pxy): num / conj(Pxy) = num Pxy / |Pxy|^2 */
    double num = e->kind == 2 ? pyy
                              : pyy - pxx + sqrt((pxx - pyy) * (pxx - pyy) + 4 * a2);
    double den = e->kind == 2 ? a2 : 2 * a2;
    H[0] = a2 > 0 ? num * xr / den : NAN;
    H[1] = a2 > 0 ? num * xi / den : NAN;
}
