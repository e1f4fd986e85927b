/* fft.c: real discrete Fourier transforms of any length in O(n log n)
 * (fft_internal.h).  Lengths whose prime factors are all small go to GSL's
 * mixed-radix code (R. C. Singleton, "An algorithm for computing the mixed
 * radix fast Fourier transform", IEEE Trans. Audio Electroacoust. 17
 * (1969) 93-103), which costs O(n p) for a factor p; any other length to
 * Bluestein's chirp-z algorithm (L. I. Bluestein, "A linear filtering
 * approach to the computation of the discrete Fourier transform", IEEE
 * Trans. Audio Electroacoust. 18 (1970) 451-455): the DFT as a convolution
 * with the chirp w_j = exp(-i pi j^2 / n), done by radix-2 transforms of
 * length M >= 2n - 1, with j^2 reduced mod 2n in integers so that the
 * chirp's phase is exact for any n. */
#include "fft_internal.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fft_complex.h>
#include <gsl/gsl_fft_halfcomplex.h>
#include <gsl/gsl_fft_real.h>
#include <math.h>
#include <stdlib.h>

#include "error.h"
#include "file.h"

#define SMALL_PRIME 13 /* largest prime factor for GSL's mixed radix */

struct wci_rfft {
    size_t n;
    /* GSL */
    gsl_fft_real_wavetable *rw;
    gsl_fft_halfcomplex_wavetable *hw;
    gsl_fft_real_workspace *ws;
    /* Bluestein */
    size_t m;        /* radix-2 length */
    double *w;       /* 2n: the chirp exp(-i pi j^2 / n), interleaved re, im */
    double *b;       /* 2m: the transform of its conjugate, wrapped */
    double *a;       /* 2m: work */
};

static size_t largest_prime_factor(size_t n)
{
    size_t p = 1;
    for (size_t f = 2; f * f <= n; f++)
        while (n % f == 0) {
            p = f;
            n /= f;
        }
    return n > 1 ? n : p;
}

void wci_rfft_free(wci_rfft_t *p)
{
    if (!p)
        return;
    if (p->rw)
        gsl_fft_real_wavetable_free(p->rw);
    if (p->hw)
        gsl_fft_halfcomplex_wavetable_free(p->hw);
    if (p->ws)
        gsl_fft_real_workspace_free(p->ws);
    free(p->w);
    free(p->b);
    free(p->a);
    free(p);
}

int wci_rfft_alloc(size_t n, wci_rfft_t **out)
{
    *out = NULL;
    if (n < 1)
        return wc_error(WC_EINPUT, "a transform of no points");
    wci_rfft_t *p = calloc(1, sizeof *p);
    if (!p)
        return wc_error(WC_EFAIL, "out of memory");
    p->n = n;
    if (largest_prime_factor(n) <= SMALL_PRIME) {
        p->rw = gsl_fft_real_wavetable_alloc(n);
        p->hw = gsl_fft_halfcomplex_wavetable_alloc(n);
        p->ws = gsl_fft_real_workspace_alloc(n);
        if (!p->rw || !p->hw || !p->ws)
            goto nomem;
        *out = p;
        return WC_OK;
    }
    for (p->m = 1; p->m < 2 * n - 1; p->m *= 2)
        ;
    p->w = wc_malloc_n(n, 2, sizeof *p->w);
    p->b = wc_calloc_n(p->m, 2, sizeof *p->b);
    p->a = wc_malloc_n(p->m, 2, sizeof *p->a);
    if (!p->w || !p->b || !p->a)
        goto nomem;
    unsigned long long two_n = 2ULL * n;
    for (size_t j = 0; j < n; j++) {
        unsigned long long q = (unsigned long long) j * j % two_n;
        double th = M_PI * (double) q / (double) n;
        p->w[2 * j] = cos(th);
        p->w[2 * j + 1] = -sin(th);
    }
    /* b = conj(w), wrapped: b_j = b_{m-j} = conj(w_j) */
    for (size_t j = 0; j < n; j++) {
        p->b[2 * j] = p->w[2 * j];
        p->b[2 * j + 1] = -p->w[2 * j + 1];
        if (j) {
            p->b[2 * (p->m - j)] = p->w[2 * j];
            p->b[2 * (p->m - j) + 1] = -p->w[2 * j + 1];
        }
    }
    if (gsl_fft_complex_radix2_forward(p->b, 1, p->m)) {
        wci_rfft_free(p);
        return wc_error(WC_EFAIL, "FFT of %zu points failed", p->m);
    }
    *out = p;
    return WC_OK;
nomem:
    wci_rfft_free(p);
    return wc_error(WC_EFAIL, "out of memory for a %zu-point transform", n);
}

/* X_k = sum_j z_j exp(-i 2 pi j k / n) (sign -1) or exp(+i ...) (sign +1)
   of z (interleaved, n points) into out (interleaved), by Bluestein. */
static int bluestein(wci_rfft_t *p, const double *z, double *out, int sign)
{
    size_t n = p->n, m = p->m;
    double *a = p->a;
    /* the inverse's chirp is the conjugate: conjugating in and out does it */
    for (size_t j = 0; j < n; j++) {
        double zr = z[2 * j], zi = sign < 0 ? z[2 * j + 1] : -z[2 * j + 1];
        double wr = p->w[2 * j], wi = p->w[2 * j + 1];
        a[2 * j] = zr * wr - zi * wi;
        a[2 * j + 1] = zr * wi + zi * wr;
    }
    for (size_t j = 2 * n; j < 2 * m; j++)
        a[j] = 0;
    if (gsl_fft_complex_radix2_forward(a, 1, m))
        return wc_error(WC_EFAIL, "FFT of %zu points failed", m);
    for (size_t k = 0; k < m; k++) {
        double ar = a[2 * k], ai = a[2 * k + 1], br = p->b[2 * k], bi = p->b[2 * k + 1];
        a[2 * k] = ar * br - ai * bi;
        a[2 * k + 1] = ar * bi + ai * br;
    }
    if (gsl_fft_complex_radix2_inverse(a, 1, m)) /* scaled by 1/m */
        return wc_error(WC_EFAIL, "FFT of %zu points failed", m);
    for (size_t k = 0; k < n; k++) {
        double cr = a[2 * k], ci = a[2 * k + 1], wr = p->w[2 * k], wi = p->w[2 * k + 1];
        double xr = cr * wr - ci * wi, xi = cr * wi + ci * wr;
        out[2 * k] = xr;
        out[2 * k + 1] = sign < 0 ? xi : -xi;
    }
    return WC_OK;
}

int wci_rfft_forward(wci_rfft_t *p, double *x, double *work)
{
    size_t n = p->n;
    if (p->rw) {
        int gs = gsl_fft_real_transform(x, 1, n, p->rw, p->ws);
        return gs ? wc_error(WC_EFAIL, "FFT failed: %s", gsl_strerror(gs)) : WC_OK;
    }
    /* work: 4n doubles, the input as complex and its transform */
    double *z = work, *X = work + 2 * n;
    for (size_t j = 0; j < n; j++) {
        z[2 * j] = x[j];
        z[2 * j + 1] = 0;
    }
    int status = bluestein(p, z, X, -1);
    if (status)
        return status;
    /* halfcomplex: X0, then re, im of bins 1 .. (n-1)/2, and X_{n/2} (n even) */
    x[0] = X[0];
    for (size_t k = 1; 2 * k < n; k++) {
        x[2 * k - 1] = X[2 * k];
        x[2 * k] = X[2 * k + 1];
    }
    if (n % 2 == 0)
        x[n - 1] = X[n];
    return WC_OK;
}

int wci_rfft_inverse(wci_rfft_t *p, double *x, double *work)
{
    size_t n = p->n;
    if (p->hw) {
        int gs = gsl_fft_halfcomplex_inverse(x, 1, n, p->hw, p->ws);
        return gs ? wc_error(WC_EFAIL, "inverse FFT failed: %s", gsl_strerror(gs)) : WC_OK;
    }
    double *Z = work, *z = work + 2 * n;
    /* the whole Hermitian spectrum from the halfcomplex one */
    Z[0] = x[0];
    Z[1] = 0;
    for (size_t k = 1; 2 * k < n; k++) {
        Z[2 * k] = x[2 * k - 1];
        Z[2 * k + 1] = x[2 * k];
        Z[2 * (n - k)] = x[2 * k - 1];
        Z[2 * (n - k) + 1] = -x[2 * k];
    }
    if (n % 2 == 0) {
        Z[n] = x[n - 1];
        Z[n + 1] = 0;
    }
    int status = bluestein(p, Z, z, +1);
    if (status)
        return status;
    for (size_t j = 0; j < n; j++)
        x[j] = z[2 * j] / (double) n;
    return WC_OK;
}

size_t wci_rfft_work(const wci_rfft_t *p)
{
    return p->rw ? 0 : 4 * p->n;
}
