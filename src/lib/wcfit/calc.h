/* calc.h: one model's results in plain arrays of doubles (no GSL types),
 * for the bindings (Python, Octave/MATLAB) and for short programs.  Each
 * call builds the system, solver and workspaces it needs from the model as
 * it stands, and frees them before it returns.  Series are indexed as in
 * series.h (the masses, then the observables; wc_series_find).
 *
 * Threads: a call only reads the model and writes its outputs, so calls
 * may run at once in several threads on different models, or on one
 * model that no thread changes meanwhile (wc_model_set).  Errors are kept
 * per thread (wc_error_message). */
#ifndef WC_CALC_H
#define WC_CALC_H

#include <stddef.h>

#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* T of series s at the n frequencies freq_hz (Hz, finite, > 0) by method
 * "direct" or "modal" (NULL: "direct"): its real and imaginary parts into
 * re[n], im[n] (T = Y_num / Y_den; a mass over the ground input).  Returns
 * WC_OK, WC_EINPUT (no such series or method, a bad frequency, the modal
 * method refusing the model) or WC_EFAIL (Z singular at a frequency). */
int wc_calc_frf(const wc_model_t *model, size_t s, const char *method, const double *freq_hz,
                size_t n, double *re, double *im);

/* The peak of |T| of every series (wc_series_count(model) of them) over
 * fmin..fmax Hz, searched on the grid of step df Hz (at least 3 points)
 * and refined as `wcfit peaks` refines it: |T| into peak[], its frequency
 * into freq_hz[] (Hz) and its phase into phase_deg[] (degrees); where an
 * undamped resonance makes a series unbounded, peak INFINITY and phase
 * NaN at its frequency.  Returns WC_OK, WC_EINPUT (bad range) or
 * WC_EFAIL. */
int wc_calc_peaks(const wc_model_t *model, double fmin, double fmax, double df, double *peak,
                  double *freq_hz, double *phase_deg);

/* The undamped natural frequencies, Hz, ascending, into freq_hz[0 .. *nm
 * - 1] (*nm: the masses, at most model->n_mass; cap: the room in
 * freq_hz), and, with shape not NULL, the mass-normalised shapes, kg^-1/2,
 * mode j's of mass i at shape[i * cap + j] (n_mass x cap).  Returns WC_OK,
 * WC_EINPUT (cap too small: *nm then says how many there are) or WC_EFAIL
 * (K not positive definite). */
int wc_calc_modes(const wc_model_t *model, size_t cap, double *freq_hz, double *shape,
                  size_t *nm);

/* The damped (state-space) modes in order of natural frequency, a
 * conjugate pair once, into natural_hz, damping_ratio, damped_hz (Hz; 0
 * and ratio 1 for a real pole) [0 .. *count - 1] (cap: their room, 2
 * n_dof is always enough).  Returns WC_OK, WC_EINPUT (cap too small:
 * *count then says how many there are; or a fractional link, which has no
 * finite state) or WC_EFAIL. */
int wc_calc_damped(const wc_model_t *model, size_t cap, double *natural_hz,
                   double *damping_ratio, double *damped_hz, size_t *count);

#ifdef __cplusplus
}
#endif

#endif
