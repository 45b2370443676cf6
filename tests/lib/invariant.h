/* invariant.h - what must hold of a lattice and its counters at every MCS,
 * whichever engine made them (docs/model.md, section 1): for the unit tests
 * and for `make soak`. Each check returns NULL when everything holds, or a
 * short text naming the first thing that does not.
 *
 * The rules checked:
 * - N particles, one per cell at most (a bit plane cannot hold two), no bit
 *   set beyond column L - 1 in any plane, a direction bit only under a
 *   particle;
 * - pheromone under every particle that has moved: a particle without
 *   pheromone under it is one of the initial ones that never moved, so the
 *   cells holding a particle but no pheromone are a subset of those of the
 *   initial lattice; with f = 1, pheromone only under particles;
 * - counters monotone from one check to the next, one MCS more each time,
 *   flux events and leaving events never more than moves;
 * - for an sca_t: the PBC tracker equal to a full scan (same run, a bound
 *   at least the second cluster's count) after any update, not only at an
 *   MCS's end (where the snapshot resets it); on the host, the byte per cell
 *   equal to the lattice whenever it is marked current; n(t) and S(t) of
 *   the last snapshot those of a full scan;
 * - for an rfree_t going by events: every cell's class, the class sizes and the
 *   member lists equal a cell-by-cell recount from steps 2 and 4.
 */
#ifndef INVARIANT_H
#define INVARIANT_H

#include <stddef.h>
#include "sca/sca.h"
#ifndef ANTJAM_NO_RFREE
#include "sca/rfree.h"
#endif

typedef struct {
    lattice_t bare0;       /* the initial lattice's particles without pheromone */
    sca_counts_t prev; /* the counters at the last check */
    uint64_t t_prev;   /* MCS done at the last check */
    uint16_t N;
    bool f_one;        /* f = 1: pheromone only under particles */
} inv_t;

/* Start checking a lattice that is in its initial state (t = 0): its rules,
 * and what later checks compare with. */
const char *inv_start(inv_t *iv, const lattice_t *lat, uint16_t N, prob_t f, const sca_counts_t *c,
                      uint64_t t);

/* The lattice's rules alone (no counters). */
const char *inv_lattice(const inv_t *iv, const lattice_t *lat);

/* The lattice's rules, and counters c after exactly one more MCS than at the
 * last inv_start or inv_step (t is the engine's MCS count). */
const char *inv_step(inv_t *iv, const lattice_t *lat, const sca_counts_t *c, uint64_t t);

/* What the sequential engine keeps beside the lattice, at any time: the PBC
 * tracker and (host) the byte per cell. */
const char *inv_sca_tracker(const sca_t *s);

/* Right after an MCS's end: n(t) and S(t) of its snapshot. */
const char *inv_sca_snapshot(const sca_t *s);

#ifndef ANTJAM_NO_RFREE
/* The rejection-free engine's classes (NULL at once while it sweeps: its
 * classes are not kept then). */
const char *inv_rfree_classes(const rfree_t *rf);
#endif

#endif
