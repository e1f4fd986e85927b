/* spec.h: the command line's spellings of engine inputs.  The engine takes
 * values (a path and a range, a bound, a road input); these parse what a
 * user types, "PATH=LO:HI:N[:log]", "PATH=LO:HI", "halfsine:H:D", and put
 * the option in front of any message, the engine's included. */
#ifndef WC_SPEC_H
#define WC_SPEC_H

#include <stddef.h>

#include "fit.h"
#include "model.h"
#include "sweep.h"
#include "transient.h"

/* --vary SPEC: "PATH=LO:HI[:N][:log]" (N required when need_n, else 1)
 * into axis (wc_sweep_axis_init).  Returns WC_OK, WC_EINPUT or WC_EFAIL. */
int wc_cli_axis(wc_model_t *model, const char *spec, int need_n, wc_sweep_axis_t *axis);

/* A range PATH=LO:HI[:log] of option opt (for its messages): as
 * wc_cli_axis, with no count (refused) and LO != HI. */
int wc_cli_range(wc_model_t *model, const char *opt, const char *spec, wc_sweep_axis_t *axis);

/* The fitted parameters of "wcfit fit": params[np] (--param PATH; none:
 * cushion.k and cushion.c, the paper's pair) with bounds[nb] (--bound
 * PATH=LO:HI) over the command's defaults (cushion.k 1e3..1e7 N/m,
 * cushion.c 1e1..1e5 N s/m).  *out gets *n specs (free() it; their paths
 * are borrowed from params or static) and, in (*defaulted)[j], 1 where the
 * bounds of spec j are those defaults (free() it).  Returns WC_OK,
 * WC_EINPUT (a bound that is malformed or of an unfitted path) or
 * WC_EFAIL. */
int wc_cli_fit_specs(char *const *params, size_t np, char *const *bounds, size_t nb,
                     wc_fit_spec_t **out, size_t *n, int **defaulted);

/* --chi2-map SPEC: "PATH1,PATH2=FILE", two of the fitted parameters
 * spec[np], into their indices *a, *b and the file (borrowed from spec).
 * Returns WC_OK or WC_EINPUT. */
int wc_cli_map_spec(const char *arg, const wc_fit_spec_t *spec, size_t np, size_t *a, size_t *b,
                    const char **file);

/* --input SPEC: "halfsine:HEIGHT_M:DURATION_S", "step:HEIGHT_M" or
 * "file:CSV" into in (free with wc_input_clear).  Returns WC_OK, WC_EINPUT
 * or WC_EFAIL. */
int wc_cli_input(const char *spec, wc_input_t *in);

#endif
