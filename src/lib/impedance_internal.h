/* impedance_internal.h: the impedance kernel's entry for other modules of
 * the library (not installed). */
#ifndef WC_IMPEDANCE_INTERNAL_H
#define WC_IMPEDANCE_INTERNAL_H

#include "impedance.h"

/* The sparse L D L^T of the real K + a M (no C, no springpots) along
 * sys->elim, with impedance.h's pivot and growth tests, for
 * wc_impedance_solve.  Returns 0, or 1 where it has no sparse order or
 * the tests refuse (w is then unusable until factorised again); sets no
 * error. */
int wci_impedance_factor_km(wc_impedance_t *w, const wc_system_t *sys, double a);

#endif
