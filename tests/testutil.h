/* testutil.h: helpers shared by the unit tests. */
#ifndef WC_TESTUTIL_H
#define WC_TESTUTIL_H

#include <gsl/gsl_complex.h>
#include <gsl/gsl_rng.h>

#include "assemble.h"
#include "model.h"
#include "model_internal.h" /* the tests read models' fields */

/* Loads a model from YAML text; fails the test (with the message) if the
 * text does not load. */
wc_model_t *tu_model(const char *yaml);

/* Loads a model file relative to the source tree (TOP_SRCDIR). */
wc_model_t *tu_model_file(const char *relpath);

/* The shipped model, params/foam.yaml, loaded afresh for each test of a
 * TCase that has tu_foam_setup/tu_foam_teardown as its checked fixture
 * (tcase_add_checked_fixture): a test may change it freely. */
extern wc_model_t *tu_foam;
void tu_foam_setup(void);
void tu_foam_teardown(void);

/* Loads YAML text expected to fail; returns the status and copies the
 * message into msg (size n). */
int tu_model_error(const char *yaml, char *msg, size_t n);

/* TOP_SRCDIR "/" relpath in a static buffer. */
const char *tu_path(const char *relpath);

/* |a - b| / |b| (|a - b| when b is 0). */
double tu_crel(gsl_complex a, gsl_complex b);

/* CSV text (malloc'd) of model's series at n log-spaced frequencies
 * 0.5-15 Hz, with Gaussian noise of standard deviation sd (0: none) from
 * rng, and an sd column when sd > 0. */
char *tu_synthetic_csv(wc_model_t *m, size_t series, size_t n, double sd, gsl_rng *rng);

/* Builds a system for model; fails the test on error. */
wc_system_t *tu_system(const wc_model_t *model);



/* Two masses in a chain on the ground, p = {k1, k2, c1, c2, m1, m2} (N/m,
 * N s/m, kg): |Y2/y0| at w (rad/s), exactly, in long double:
 * (k1 + i w c1)(k2 + i w c2) / ((k1 + k2 - w^2 m1 + i w (c1 + c2))
 * (k2 - w^2 m2 + i w c2) - (k2 + i w c2)^2). */
long double tu_two_mass(long double w, const double *p);

/* Its largest value on [a, b] rad/s (at *at): a scan of 400000 points,
 * then golden sections, in long double; independent of any solver. */
long double tu_two_mass_peak(const double *p, long double a, long double b,
                             long double *at);

/* The two-mass model of p as wcfit YAML (masses a, b; links ga, ab). */
wc_model_t *tu_two_mass_model(const double *p);

/* Reads a CSV file of the source tree (TOP_SRCDIR/relpath) skipping '#'
 * lines and the header; calls row(fields, nfields, ctx) per data row.
 * Fields are split on commas (no quoting); returns the number of rows. */
size_t tu_csv_rows(const char *relpath,
                   void (*row)(char **fields, size_t nfields, void *ctx),
                   void *ctx);
#endif
