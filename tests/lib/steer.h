/* steer.h - the rule tests' way to make one cell's update happen on a lattice
 * built by hand, with the rejection-free engine (test_sca_rules.c,
 * test_observables.c). Owns no state.
 *
 * The sequential engine is steered by its stream: a copy of the stream shows
 * which cell the next update picks (each suite's aim). The rejection-free
 * engine picks only among the cells whose update can change the state, from
 * a stream of its own, so it is steered by conditioning instead: start it
 * from the lattice, run it update by update until the state first changes,
 * and when that change was another cell's update, start again from the
 * lattice. The first change that is the wanted cell's update is kept. Which
 * cell changes first, and what its update does, are the chain's: the kept
 * change has the law docs/model.md gives that cell's update, given that it
 * changes something, so a rule read off it is the chain's rule and not the
 * engine's draw order.
 */
#ifndef STEER_H
#define STEER_H

#include <stdbool.h>
#include "sca/lattice.h"

/* The same occupancy and pheromone, and the same direction wherever a
 * particle is (a direction bit on an empty cell means nothing, lattice.h). */
bool steer_same_lattice(const lattice_t *a, const lattice_t *b);

#ifndef ANTJAM_NO_RFREE
#include "sca/rfree.h"

/* Starts tried, and updates per start, before steer_rfree_update_of gives up. */
#define STEER_TRIES 200u
#define STEER_CAP 4000u

/* rf from the lattice `from` (its L must be rf's): the PBC and the classes
 * rebuilt, the counters zeroed, no skip pending. */
void steer_rfree_load(rfree_t *rf, const lattice_t *from);

/* From `from`, run rf until the update of cell (y, x) is the first to change
 * the state, starting again from `from` whenever another cell's update is.
 * true when it happened: rf holds the state just after that update, and its
 * counters count that update alone. false when (y, x) was never first in
 * STEER_TRIES starts, or nothing at all changed in STEER_CAP updates: the
 * update of (y, x) then changes nothing (as far as a test can tell). */
bool steer_rfree_update_of(rfree_t *rf, const lattice_t *from, int y, int x);
#endif

#endif
