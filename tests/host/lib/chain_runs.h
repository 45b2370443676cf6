/* chain_runs.h - the exact-chain suites' configurations, and one run of an
 * engine on one of them (tests/host/lib/chain_runs.c; host only). A configuration is
 * a tiny lattice (L = 2, 3 or 4), its parameters, its start (the `random`
 * initial condition or a fixed state) and the number of updates k; an engine
 * (sequential, naive reference, or rejection-free under one of its policies)
 * makes them by single updates, whole MCS and the rest, or in pieces.
 */
#ifndef CHAIN_RUNS_H
#define CHAIN_RUNS_H

#include <stdint.h>
#include "exact_chain.h"
#include "sca/sca.h"

/* How the k updates are made. */
typedef enum {
    BY_UPDATES, /* k single updates (rfree_updates(rf, k) in one call) */
    BY_MCS,     /* k / 2L whole MCS with their snapshots, then the rest */
    BY_PIECES   /* rejection-free: rfree_updates in pieces of 1, 2, 3, ... */
} path_t;

typedef struct {
    uint16_t L, N;
    prob_t Q, q, f;
    const char *start; /* a fixed state (ch_from_text), or 0 for `random` */
    unsigned k;        /* updates */
    unsigned runs;     /* per engine and path */
} chain_cfg_t;

/* The configurations: CHAIN_N_CFGS of them (chain_runs.c checks the count). */
#define CHAIN_N_CFGS 20u
extern const chain_cfg_t chain_cfgs[];

/* CHAIN_RFREE: by events alone (RFREE_EVENTS_ONLY); CHAIN_RFREE_FLIP: switching between
 * events and sweeping at every MCS boundary; CHAIN_RFREE_AUTO: the default policy,
 * as antjam runs it. */
typedef enum { CHAIN_SEQ = 0, CHAIN_REF = 1, CHAIN_RFREE = 2, CHAIN_RFREE_FLIP = 3, CHAIN_RFREE_AUTO = 4 } which_t;

/* What one run leaves. */
typedef struct {
    uint32_t state;
    sca_counts_t c;
} result_t;

/* One run of engine w from a fresh seed: the start (the engine's own
 * `random` placement, or the fixed state written in), then k updates. */
void chain_run_once(which_t w, const chain_cfg_t *g, const ch_state_t *start, path_t path,
                    uint64_t seed, result_t *out);

#endif
