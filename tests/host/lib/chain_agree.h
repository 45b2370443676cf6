/* chain_agree.h - an engine's runs against the exact chain, for the
 * exact-chain suites (tests/host/lib/chain_agree.c; host only). The exact law of the
 * state after k updates of each configuration (chain_runs.h), and the
 * expected counts, are computed on first use and kept; an engine's runs
 * agree when the final states' histogram passes Pearson's chi-square
 * against that law (cells expecting fewer than 5 runs pooled, with the
 * smallest others until the pool expects 5; p-value at least 1e-6), no run
 * reaches a state of chance 0, and the mean counts lie within 5 standard
 * errors of their expectations.
 */
#ifndef CHAIN_AGREE_H
#define CHAIN_AGREE_H

#include <stdbool.h>
#include <stdint.h>
#include "chain_runs.h"
#include "exact_chain.h"

/* The law after k updates of a configuration: the states of chance > 0
 * sorted by index in chain_pool_key[first .. first + n), their chances in
 * chain_pool_p. */
typedef struct {
    bool done;
    uint32_t first, n;
    ch_expect_t e;
} kept_t;

extern uint32_t chain_pool_key[];
extern double chain_pool_p[];

/* The exact law of the state after chain_cfgs[ci].k updates and the
 * expectations, computed on first use and kept. NULL on a failure. */
const kept_t *chain_exact(unsigned ci);

/* Engine w by `path` on every configuration, a soft failure (with the
 * reason printed) for each one where they disagree. */
void chain_check_engine(which_t w, path_t path);

#endif
