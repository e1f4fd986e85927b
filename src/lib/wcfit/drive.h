/* drive.h: prescribed motion.  A mass whose motion is given (a shaker's
 * platform, a wheelchair frame whose acceleration was measured) becomes
 * the model's ground: its equation is removed and its motion drives the
 * links to it (the right-hand side).  The driven model is an ordinary
 * model, so every solver (FRF, modes, peaks, fits, time responses) works
 * on it unchanged, and its "ground" transmissibility of a mass is that
 * mass's motion over the driven mass's.
 *
 * Threads: wc_model_drive reads src only. */
#ifndef WC_DRIVE_H
#define WC_DRIVE_H

#include <stddef.h>

#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The model src with the motion of mass d prescribed, into a new *out:
 * d's links end at ground (a Maxwell branch keeps its spring k1 on the
 * free end), links of d to ground go, and so does every mass that is tied
 * to the true ground by some path that avoids d (a wheel below a driven
 * frame: its motion needs the road as well), with its links.  Observables
 * whose masses remain are kept (a denominator d becomes ground).  The
 * values are those src uses (m, k, c): groups keep their names but no
 * longer rescale (their body_mass is the kept masses' sum).  d WC_GROUND:
 * a copy.  Returns WC_OK, WC_EINPUT (d is not a mass, or no mass is left)
 * or WC_EFAIL; on failure *out is NULL. */
int wc_model_drive(const wc_model_t *src, size_t d, wc_model_t **out);

/* As wc_model_drive for the mass called mass.  Returns WC_OK, WC_EINPUT
 * ("no mass 'NAME' in the model", or wc_model_drive's) or WC_EFAIL; on
 * failure *out is NULL. */
int wc_model_drive_mass(const wc_model_t *src, const char *mass, wc_model_t **out);

#ifdef __cplusplus
}
#endif

#endif
