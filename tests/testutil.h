/* testutil.h: helpers shared by the unit tests. */
#ifndef WC_TESTUTIL_H
#define WC_TESTUTIL_H

#include <gsl/gsl_complex.h>

#include "assemble.h"
#include "model.h"

/* Loads a model from YAML text; fails the test (with the message) if the
 * text does not load. */
wc_model_t *tu_model(const char *yaml);

/* Loads a model file relative to the source tree (TOP_SRCDIR). */
wc_model_t *tu_model_file(const char *relpath);

/* Loads YAML text expected to fail; returns the status and copies the
 * message into msg (size n). */
int tu_model_error(const char *yaml, char *msg, size_t n);

/* TOP_SRCDIR "/" relpath in a static buffer. */
const char *tu_path(const char *relpath);

/* |a - b| / |b| (|a - b| when b is 0). */
double tu_crel(gsl_complex a, gsl_complex b);

/* Builds a system for model; fails the test on error. */
wc_system_t *tu_system(const wc_model_t *model);



/* Reads a CSV file of the source tree (TOP_SRCDIR/relpath) skipping '#'
 * lines and the header; calls row(fields, nfields, ctx) per data row.
 * Fields are split on commas (no quoting); returns the number of rows. */
size_t tu_csv_rows(const char *relpath,
                   void (*row)(char **fields, size_t nfields, void *ctx),
                   void *ctx);
#endif
