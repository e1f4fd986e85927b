/* respond.h: a model's response to a sampled input signal at its ground
 * (for a prescribed mass, drive the model first: drive.h), through its
 * transmissibility in the frequency domain:
 *   y_i = IFFT(H_i(f_k) FFT(x)_k),
 * exact for a band-limited signal sampled above twice its bandwidth (the
 * sampling theorem's reconstruction), for every link model (fractional
 * links too).  The model is linear, so the signal may be any quantity: an
 * acceleration in gives the masses' accelerations out.  A periodic signal
 * (one whole period: a periodic random shaker test, wcfit road's profiles)
 * is taken as it is, so the result is its exact steady state; any other is
 * padded to at least twice its length by a slow raised-cosine return from
 * its last sample to its first: no edge to ring at its end (a band-limited
 * jump rings before it too), and the model starts settled at the first
 * sample (as for a recording that starts at rest) with a response that
 * has decayed within the padding wrapping onto nothing.
 *
 * Threads: reads model and sys only; allocates its own workspace. */
#ifndef WC_RESPOND_H
#define WC_RESPOND_H

#include <stddef.h>

#include "assemble.h"
#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

#define WC_RESPOND_PERIODIC 1u /* flags: x is one period */

/* y[j * n + i], i < n, the response of mass masses[j] (j < nout) of sys
 * (built from model) to x[0 .. n-1] sampled at rate_hz at the ground (the
 * rear links as well: no delay).  A periodic x may have any length (its
 * transform is O(n log n) for any n).  progress, if not NULL, is called
 * now and then with the frequency bins done of all.  Returns WC_OK,
 * WC_EINPUT (bad sizes, a non-finite sample) or WC_EFAIL (no memory, a
 * singular frequency); y is then unspecified. */
int wc_respond(const wc_model_t *model, const wc_system_t *sys, const double *x, size_t n,
               double rate_hz, unsigned flags, const size_t *masses, size_t nout, double *y,
               void (*progress)(size_t done, size_t total));

#ifdef __cplusplus
}
#endif

#endif
