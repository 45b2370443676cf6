/* ref_engine.h - a naive reference engine for the SCA, written straight from
 * docs/model.md sections 1-2 so that the packed engine (core/sca/sca.c) has something
 * obvious to be compared with. Owns ref_t and ref_scan_t.
 *
 * Deliberately slow and plain: one byte per cell and per property, clusters
 * found by a column-by-column loop, and the PBC found by a full scan just
 * before and just after every move. Nothing is incremental, so there is
 * nothing clever to get wrong.
 *
 * It draws from the same random stream (rng.h) in the same order as the
 * packed engine, so with the same sca_params_t both must produce identical
 * lattices update by update and identical counters (tests/host/test_differential.c):
 *   seeding  rng_seed(seed)
 *   random   per particle: rng_below(2L) until the cell is empty, then
 *            rng_bernoulli(1/2) for "rightward"; pbc init draws nothing
 *   update   rng_below(2L) picks cell c (c < L: lane 0, x = c; else lane 1,
 *            x = c - L); if c holds a particle with a free target,
 *            rng_bernoulli(Q or q, by the target's pheromone); then, if c is
 *            empty and holds pheromone, rng_bernoulli(f)
 *   MCS      2L updates, then the snapshot (clusters, S(t), n(t))
 * It needs only core/base/rng.c, core/sca/sca.c (for sca_validate) and no libc, so it
 * can run on a board with small L too.
 */
#ifndef REF_ENGINE_H
#define REF_ENGINE_H

#include <stdbool.h>
#include <stdint.h>
#include "base/rng.h"
#include "plain_census.h"
#include "sca/sca.h"

/* The largest L the reference holds: 6 bytes per column. Override with -D to
 * fit a small board. */
#ifndef REF_MAX_L
#define REF_MAX_L 600
#endif

/* What a full scan of the columns finds: the census column by column
 * (tests/lib/plain_census.h), the PBC's count 0 when there is no cluster. */
typedef cluster_census_t ref_scan_t;

typedef struct {
    sca_params_t p;
    rng_t rng;
    int L;
    /* [lane][x]: 1 when the cell holds a particle / the particle is
     * rightward / the cell holds pheromone. dir is 0 on empty cells. */
    uint8_t occ[2][REF_MAX_L], dir[2][REF_MAX_L], phe[2][REF_MAX_L];
    sca_counts_t c;
    uint64_t t;        /* MCS done since ref_init */
    unsigned n_now;    /* n(t) at the last snapshot */
    uint32_t s_now;    /* round(S(t) * 2^16) at the last snapshot */
} ref_t;

/* sca_validate's code, or AJ_ERR_L when L > REF_MAX_L; then place the
 * particles and zero the counters. On an error r is untouched. */
int ref_init(ref_t *r, const sca_params_t *p);

/* One elementary update, steps 1-4 of docs/model.md section 1. */
void ref_update(ref_t *r);

/* The snapshot at the end of an MCS: a full scan, n(t) and S(t) into the
 * counters (mcs, n_sum, s_sum, cluster_sum, size_sum). */
void ref_snapshot(ref_t *r);

/* One MCS: 2L updates, then ref_snapshot. */
void ref_mcs(ref_t *r);

/* A full scan of the lattice as it is now. */
void ref_scan(const ref_t *r, ref_scan_t *out);

/* Particles on the lattice, counted cell by cell. */
unsigned ref_particles(const ref_t *r);

#endif
