/* baseline.h - the SCA of docs/model.md written the plain way, as a careful
 * newcomer would write it in an afternoon, to time antjam's engines against.
 * Owns base_t.
 *
 * One byte per cell (particle, direction and pheromone flags), one 64-bit
 * xorshift64* generator, multiply-shift bounded integers for the cell pick,
 * probabilities as doubles compared with a uniform in [0, 1), and J, S and n
 * measured once per MCS by a plain scan of the columns. The rules are
 * MODEL.md's: the same candidate order, evaporation on picked empty cells,
 * flux at x = 0, clusters split by two empty columns, the PBC the cluster
 * with the most particles, leftmost among equals. It does not count leaving
 * events (they need the PBC around every move) and its stream is its own, so
 * it agrees with antjam in distribution only (make bench checks J and S).
 * Host only: it uses doubles.
 */
#ifndef BASELINE_H
#define BASELINE_H

#include <stdint.h>

#define BASE_MAX_L 1000

/* The flags of a cell. */
enum { BASE_ANT = 1, BASE_RIGHT = 2, BASE_PHE = 4 };

typedef struct {
    int L, N;
    double Q, q, f;
    uint64_t rng;                     /* xorshift64* state, never 0 */
    uint8_t cell[2][BASE_MAX_L];      /* BASE_* flags */
    uint64_t mcs, flux, moves;        /* counts since the last base_reset */
    double s_sum, n_sum;              /* sums of S(t) and n(t) over the MCS */
} base_t;

/* Empty lattice, seeded generator, zero counts (L <= BASE_MAX_L). */
void base_init(base_t *b, int L, int N, double Q, double q, double f, uint64_t seed);

/* N particles on distinct random cells, each rightward with probability 1/2. */
void base_place_random(base_t *b);

/* Zero the counts; the lattice goes on. */
void base_reset(base_t *b);

/* One MCS: 2L elementary updates, then the scan for S(t) and n(t). */
void base_mcs(base_t *b);

#endif
