/* series.h: the series of a model, what every per-series output is about.
 *
 * Series s is |T| of one response: the masses first (s = i: Y_i / y0,
 * mass i over the ground), then the observables (s = n_mass + j: Y_num /
 * Y_den of observable j).  frf columns, peaks rows, fit and sweep
 * observables all use this order.
 *
 * Threads: these only read the model. */
#ifndef WC_SERIES_H
#define WC_SERIES_H

#include <gsl/gsl_vector_complex_double.h>
#include <stddef.h>

#include "data.h"
#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A series as masses: |T| of mass num over mass den (WC_GROUND: over the
 * ground's displacement). */
typedef struct {
    size_t num, den;
} wc_series_t;

/* The apparent mass at the input (the driven mass of a driven model,
 * drive.h), kg: the force the input passes to the model over the input's
 * acceleration, M = sum_i m_i Y_i for the responses Y to a unit input
 * displacement (every external force comes through the input, so it is
 * the masses' inertia: exact as w -> 0, where M -> the total mass, with
 * none of the cancellation of the links' forces); the driving-point
 * impedance is Z = i w M (N s/m).  A series of wc_series_name, _complex
 * and _value and of fits ("# observable: apparent_mass" in a data file,
 * unless a mass or an observable has that name), not one of the
 * wc_series_count series that frf columns, peaks and sweeps take. */
#define WC_SERIES_APPARENT_MASS ((size_t) -3)
#define WC_SERIES_APPARENT_MASS_NAME "apparent_mass"

/* Number of series of model: n_mass + n_obs. */
size_t wc_series_count(const wc_model_t *model);

/* Series s as masses. */
wc_series_t wc_series_of(const wc_model_t *model, size_t s);

/* The series called name (an observable or a mass; their names never
 * clash), or WC_NONE (also for name NULL). */
size_t wc_series_find(const wc_model_t *model, const char *name);

/* The name of series s (borrowed from model). */
const char *wc_series_name(const wc_model_t *model, size_t s);

/* T of series s given the mass responses Y (n_mass): Y_s for a mass,
 * Y_num / Y_den for an observable. */
gsl_complex wc_series_complex(const wc_model_t *model, size_t s, const gsl_vector_complex *Y);

/* |T| of series s given the mass responses Y (n_mass); its phase, in
 * degrees in (-180, 180], into *phase_deg if not NULL. */
double wc_series_value(const wc_model_t *model, size_t s, const gsl_vector_complex *Y,
                       double *phase_deg);

/* The series called name into *series: WC_OK, or WC_EINPUT with a
 * message at pos (NULL: none) naming the model's observables; *series is
 * then WC_NONE. */
int wc_series_named(const wc_model_t *model, const char *name, const wc_pos_t *pos,
                    size_t *series);

/* The series data measure: its "# observable:" (an observable or a
 * mass), else the model's first observable.  Returns WC_OK, or WC_EINPUT
 * (an unknown name, with data's position and the model's observables; no
 * name and no observable): *series is then WC_NONE. */
int wc_series_of_data(const wc_model_t *model, const wc_data_t *data, size_t *series);

#ifdef __cplusplus
}
#endif

#endif
