/* exact_chain.h - the SCA's Markov chain, exactly, on lattices of 2L <= 8
 * cells (tests/host/lib/exact_chain.c; host only). A state is each cell's occupancy,
 * its particle's direction and its pheromone (6 values per cell) and has an
 * index, the cells' values as the digits of a base-6 number (< 6^8). The
 * law of the state is a hash table of the states reached so far, over
 * ch_used[0 .. ch_n_used): slot h holds state ch_slot_key[h] - 1 with chance
 * ch_slot_p[h]. Owns that table (one law at a time).
 */
#ifndef EXACT_CHAIN_H
#define EXACT_CHAIN_H

#include <stdbool.h>
#include <stdint.h>
#include "base/rng.h"
#include "sca/sca.h"

#define MAX_CELLS 8    /* 2L for L = 4 */
#define CAP (1u << 18) /* hash slots for the reachable states of one law */

/* A state, cell by cell; cell c is lane c / L, column c % L, the order in
 * which the engines number their picks. */
typedef struct {
    int L, cells;
    uint8_t occ[MAX_CELLS], right[MAX_CELLS], phe[MAX_CELLS];
} ch_state_t;

/* The chain's parameters as chances (prob_t / 2^31, as the engines use them). */
typedef struct {
    int L;
    double Q, q, f;
} ch_model_t;

/* One possible result of an update of a given cell. */
typedef struct {
    uint32_t to;
    double p;
    bool moved, flux, leaving;
} ch_outcome_t;

/* The most results an update of one cell has (stay, move, move and
 * evaporate). */
#define CH_OUTCOMES_MAX 3u

/* The expected counts of a law's propagation. */
typedef struct {
    double moves, flux, leaving; /* expected counts over the k updates */
    double n_sum, s_sum;         /* expected snapshot sums at the MCS boundaries */
} ch_expect_t;

/* The law being propagated: an open-address hash table of state indices
 * (key + 1; 0 marks a free slot), with each state's chance (exact_chain.c
 * also keeps the chance after the update under way). */
extern uint32_t ch_slot_key[CAP], ch_used[CAP], ch_n_used;
extern double ch_slot_p[CAP];

/* A cell's value 0 .. 5: 3 * pheromone + (0 empty, 1 rightward, 2 leftward),
 * and the state's index: the cells' values as the digits of a base-6 number. */
uint32_t ch_index_of(const ch_state_t *t);

/* The state of index i on a lattice of length L. */
void ch_from_index(ch_state_t *t, int L, uint32_t i);

/* A fixed state written lane 0 then lane 1, L characters each: '.' empty,
 * '*' empty with pheromone, 'r' / 'l' a rightward / leftward particle on a
 * bare cell, 'R' / 'L' the same on pheromone. */
void ch_from_text(ch_state_t *t, int L, const char *s);

/* The number of particles of a state. */
int ch_particles_of(const ch_state_t *t);

/* n(t) and round(S(t) * 2^16), half up: what a snapshot adds to n_sum, s_sum. */
void ch_snapshot_of(const ch_state_t *t, double *n, double *s16);

/* The results of picking cell c (0 .. 2L-1) in state `from` into o[], at
 * most CH_OUTCOMES_MAX of them, each of chance > 0 given the pick (they add
 * up to 1); returns their number. */
unsigned ch_outcomes_of(const ch_model_t *m, uint32_t from, int c, ch_outcome_t *o);

/* Empty the law (no state reached). */
void ch_law_clear(void);

/* The slot of a state, added with chance 0 if it is new. */
uint32_t ch_slot_of(uint32_t key);

/* A probability of the engines (units of 2^-31) as a double. */
double ch_prob(prob_t p);

/* One update of the whole law; adds the chances of the counted events. */
void ch_propagate(const ch_model_t *m, ch_expect_t *e);

/* The `random` initial condition's law: every set of N cells alike, every
 * direction 1/2, no pheromone. */
void ch_random_start_law(int L, int N);

#endif
