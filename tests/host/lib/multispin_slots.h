/* multispin_slots.h - reading a multispin word (core/sca/multispin.h) slot by slot, for
 * the multispin suites (tests/host/lib/multispin_slots.c; host only): the two words they run,
 * the chances they set, a slot's bits and counters compared with a lattice's,
 * and the pooled Pearson chi-square their statistical tests judge by.
 */
#ifndef MULTISPIN_SLOTS_H
#define MULTISPIN_SLOTS_H

#include <stdbool.h>
#include <stdint.h>
#include "sca/multispin.h"
#include "fixture.h"
#include "sca/sca.h"

#define P_050 ((prob_t)1073741824u) /* 0.5 */
#define P_075 ((prob_t)1610612736u) /* 0.75 */
#define ONE RNG_PROB_ONE

/* The words the tests run (270 KB each, so shared by the suites). */
extern multispin_t multispin_a, multispin_b;

/* m started (multispin_init) on the nslots slots p at lane length L, its pick
 * stream seeded seed, then mcs MCS run: multispin_init's code (AJ_OK; else nothing
 * was run). */
int slots_run(multispin_t *m, uint16_t L, uint64_t seed, const sca_params_t *p, unsigned nslots,
              uint32_t mcs);

/* Occupancy, directions of particles and pheromone equal on columns < L. */
bool slots_same_lattice(const lattice_t *a, const lattice_t *b, unsigned L);

/* Bit s of cell (y, x) of a plane, from the words. */
bool slots_bit(const multispin_t *m, int plane, unsigned s, unsigned y, unsigned x);

/* Every counter equal. */
bool slots_same_counts(const sca_counts_t *a, const sca_counts_t *b);

/* Pearson's X^2 of hist (runs samples) against law over ns cells: cells
 * expecting fewer than 5 runs are pooled into one (merged with the smallest
 * other cell while it expects fewer than 5); false when a cell of chance 0
 * was seen. */
bool slots_chi_square(const uint32_t *hist, const double *law, unsigned ns, unsigned runs,
                      double *x2, unsigned *df);

#endif
