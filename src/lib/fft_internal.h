/* fft_internal.h: real discrete Fourier transforms of any length in
 * O(n log n) (fft.c): GSL's mixed radix where n's prime factors are small,
 * Bluestein's algorithm elsewhere, in GSL's halfcomplex layout either way
 * (x[0] the DC term; x[2k-1], x[2k] the real and imaginary parts of bin k;
 * x[n-1] the Nyquist bin's real part for even n).
 *
 * Threads: a plan is one thread's. */
#ifndef WC_FFT_INTERNAL_H
#define WC_FFT_INTERNAL_H

#include <stddef.h>

typedef struct wci_rfft wci_rfft_t;

/* A plan for n points.  Returns WC_OK or WC_EFAIL; on failure *out is
 * NULL. */
int wci_rfft_alloc(size_t n, wci_rfft_t **out);

/* Frees; NULL is a no-op. */
void wci_rfft_free(wci_rfft_t *p);

/* Doubles of work the transforms need (0: none; else pass that many). */
size_t wci_rfft_work(const wci_rfft_t *p);

/* x[n] into its transform sum_j x_j exp(-2 pi i j k / n), halfcomplex, in
 * place; work: wci_rfft_work(p) doubles (or NULL when 0).  Returns WC_OK
 * or WC_EFAIL. */
int wci_rfft_forward(wci_rfft_t *p, double *x, double *work);

/* The inverse of wci_rfft_forward, scaled by 1/n (x back from its
 * halfcomplex transform), in place.  Returns WC_OK or WC_EFAIL. */
int wci_rfft_inverse(wci_rfft_t *p, double *x, double *work);

#endif
