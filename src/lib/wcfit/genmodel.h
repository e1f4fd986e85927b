/* genmodel.h: synthetic models for tests and scaling benchmarks: chains,
 * random trees and trees with a few extra links, reproducible from a seed.
 *
 * Threads: each call writes only the model it makes (the caller's). */
#ifndef WC_GENMODEL_H
#define WC_GENMODEL_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum { WC_GEN_CHAIN, WC_GEN_TREE, WC_GEN_LOOPS } wc_gen_kind_t;

/* A model of n masses (2 <= n <= 100000) as YAML text in *yaml (malloc'd;
 * the caller frees): mass 0 sits on ground; mass i > 0 hangs from mass
 * i - 1 (chain) or from a uniformly drawn earlier mass (tree); loops adds
 * n / 10 links between random pairs.  Masses are log-uniform in 1..50 kg,
 * stiffnesses in 1e3..1e5 N/m, each link damped to a ratio zeta0 .. 10
 * zeta0 of its own mass-spring (c = 2 zeta sqrt(k m)); one observable,
 * "top", mass n-1 over mass 0.  Returns WC_OK or WC_EFAIL (no memory) or
 * WC_EINPUT (bad n). */
int wc_gen_model(wc_gen_kind_t kind, size_t n, unsigned long seed, double zeta0,
                 char **yaml);

#ifdef __cplusplus
}
#endif

#endif
