/* multispin.h - the multispin engine: up to MULTISPIN_SLOTS systems of the SCA
 * (docs/model.md, section 1) at one lane length L, one system per bit slot
 * of a word, updated together with word operations. Owns multispin_t.
 *
 * Slots and lanes: slot s is bit s % MULTISPIN_LANE_BITS of lane s /
 * MULTISPIN_LANE_BITS of every word. Each slot has its own N, Q, q, f,
 * initial condition and initial-condition seed (an sca_params_t whose L is
 * the word's), its own particles, directions and pheromone, its own
 * Bernoulli draws and its own counters. The slots of a lane share the cell
 * pick: every elementary update picks, in each lane, one cell c uniformly
 * among the 2L from the lane's own xoshiro128** stream (rng.h,
 * rng_below), the same c for every slot of the lane, which for each slot
 * alone is exactly the model's step 1. The lanes are at different cells:
 * the words of each lane's cell and its neighbours are gathered (each
 * lane's row segments loaded whole and transposed into words:
 * multispin_segment.h), steps 2-4 evaluated for all slots at once on them (rightward and
 * leftward particles by masks; the first free candidate of each slot
 * peeled off in the candidate order), and written back. So a word of k
 * lanes is k independent systems of MULTISPIN_LANE_BITS slots, and a lane
 * gives the same bytes at every width (multispin_init_lanes).
 *
 * Bernoulli draws, bit-sliced: probabilities are prob_t (rng.h), resolution
 * 2^-31. A draw compares a 31-bit uniform u against the slot's threshold
 * p and succeeds when u < p (p = 2^31: always), for all slots at once,
 * plane by plane, most significant first, each slot settled at the first
 * plane where its bits of u and p differ: plane b of u for the slots of
 * lane l is output number MULTISPIN_CTR_DRAW (2 update + draw) + b of a
 * counter-based generator keyed by lane l's key (draw 0 is the move, draw
 * 1 the evaporation; a 32-bit lane keeps the low 32 bits): SplitMix64's
 * output function of the Weyl sequence key + (number + 1) G, which vector
 * units compute for every lane at once (multispin_plane_bits). The first
 * MULTISPIN_FIRST planes are compared always, the rest while a slot is
 * tied; every output is a fixed function of its number, so which were
 * made (that depends on the other slots) never changes the bits a slot
 * sees. So each slot's chance is exactly p / 2^31, and a slot's trajectory
 * depends only on its own parameters and initial condition and its lane's
 * seed: changing the other slots changes nothing in it
 * (tests/host/test_multispin_stats.c checks this).
 *
 * Slots that share a lane share its pick stream, so they are not
 * independent of one another: error bars come from independent lanes
 * (different seeds: sweep's replicas, one lane each) or batch means, never
 * from the spread of the slots of one lane.
 *
 * Measured per slot: moves, flux events, and once per MCS the census of
 * sca_mcs (n(t), round(S(t) 2^16), clusters, their summed size), computed
 * for all slots at once on the occupancy words, into an sca_counts_t, so
 * that report.h's sca_J, sca_v, sca_S and sca_n_bar apply; n(t) of the
 * last census also in n_now, slot by slot, for rules on the series n(t)
 * (spell.h's free flow and jam). Leaving events
 * (T_leaving) are not measured: they need the PBC tracked slot by slot at
 * every move, which would cost more than the rest of the engine;
 * `leaving_events` stays 0, and T_leaving comes from the scalar engines
 * (sca.h, rfree.h).
 *
 * Memory: multispin_t holds 3 planes x 2 lanes x (ANTJAM_MAX_L + 2) words of
 * MULTISPIN_SLOTS bits, 3 x 31 threshold planes, masks and bit-sliced
 * counters, and per slot an sca_counts_t (64 bytes), an N and an n_now:
 * about (6 ANTJAM_MAX_L + 150) MULTISPIN_SLOTS / 8 + 68 MULTISPIN_SLOTS
 * bytes: 30 KB with 64 slots at ANTJAM_MAX_L = 500, 1.6 MB with 512 on the
 * host (ANTJAM_MAX_L = 4096): place it static. The census needs some 4
 * MULTISPIN_CBITS words of stack.
 *
 * Options: ANTJAM_MS_BITS, the word width and so the slot count: 64 (one
 * lane; the default where lattice words are 64 bits, the host), 32 (one
 * lane of 32; the default elsewhere), or 128, 256 or 512 (2, 4 or 8 lanes
 * of 64 in a GCC/Clang vector; the host's antjam builds all three beside
 * its own, with MULTISPIN_PREFIX, and chooses at run time).
 */
#ifndef MULTISPIN_H
#define MULTISPIN_H

#include <stdbool.h>
#include <stdint.h>
#include "sca/lattice.h"
#include "base/rng.h"
#include "sca/sca.h"

/* MULTISPIN_PREFIX: with it, the functions below are named with that
 * prefix (multispin_init is <prefix>init, ...), so that a program can link
 * the engine built at several widths and choose one at run time (the host's
 * antjam: cli/sweep/widths.h). */
#ifdef MULTISPIN_PREFIX
#define MULTISPIN_CAT2(a, b) a##b
#define MULTISPIN_CAT(a, b) MULTISPIN_CAT2(a, b)
#define multispin_init_lanes MULTISPIN_CAT(MULTISPIN_PREFIX, init_lanes)
#define multispin_init MULTISPIN_CAT(MULTISPIN_PREFIX, init)
#define multispin_lane_seed MULTISPIN_CAT(MULTISPIN_PREFIX, lane_seed)
#define multispin_update MULTISPIN_CAT(MULTISPIN_PREFIX, update)
#define multispin_mcs MULTISPIN_CAT(MULTISPIN_PREFIX, mcs)
#define multispin_counts MULTISPIN_CAT(MULTISPIN_PREFIX, counts)
#define multispin_reset_counts MULTISPIN_CAT(MULTISPIN_PREFIX, reset_counts)
#define multispin_lattice MULTISPIN_CAT(MULTISPIN_PREFIX, lattice)
#define multispin_census MULTISPIN_CAT(MULTISPIN_PREFIX, census)
#define multispin_plane_bits MULTISPIN_CAT(MULTISPIN_PREFIX, plane_bits)
#define multispin_lane_key MULTISPIN_CAT(MULTISPIN_PREFIX, lane_key)
#endif

#ifndef ANTJAM_MS_BITS
#if ANTJAM_WORD_BITS == 64
#define ANTJAM_MS_BITS 64
#else
#define ANTJAM_MS_BITS 32
#endif
#endif

/* A word is MULTISPIN_LANES lanes of MULTISPIN_LANE_BITS slots: slot s is bit s %
 * MULTISPIN_LANE_BITS of lane s / MULTISPIN_LANE_BITS. A word of 128, 256 or 512
 * bits is a vector of 64-bit lanes (the GCC and Clang vector extension: one
 * SIMD register where the machine has one that wide, several where not);
 * MULTISPIN_LANE(w, i) is lane i of w, as a value or to assign. */
#if ANTJAM_MS_BITS == 128 || ANTJAM_MS_BITS == 256 || ANTJAM_MS_BITS == 512
typedef uint64_t multispin_lane_t;
typedef uint64_t multispin_word_t __attribute__((vector_size(ANTJAM_MS_BITS / 8)));
#define MULTISPIN_LANES (ANTJAM_MS_BITS / 64)
#define MULTISPIN_LANE_BITS 64
#define MULTISPIN_LANE(w, i) ((w)[i])
#elif ANTJAM_MS_BITS == 64
typedef uint64_t multispin_lane_t;
typedef uint64_t multispin_word_t;
#define MULTISPIN_LANES 1
#define MULTISPIN_LANE_BITS 64
#define MULTISPIN_LANE(w, i) (*((void)(i), &(w)))
#elif ANTJAM_MS_BITS == 32
typedef uint32_t multispin_lane_t;
typedef uint32_t multispin_word_t;
#define MULTISPIN_LANES 1
#define MULTISPIN_LANE_BITS 32
#define MULTISPIN_LANE(w, i) (*((void)(i), &(w)))
#else
#error "ANTJAM_MS_BITS must be 32, 64, 128, 256 or 512"
#endif

/* Slots per word. */
#define MULTISPIN_SLOTS ANTJAM_MS_BITS
/* The word with no slot set, and with every slot set. */
#define MULTISPIN_ZERO ((multispin_word_t){0})
#define MULTISPIN_ONES (~(multispin_word_t){0})

/* Bit s of w, 0 or 1. */
static inline unsigned multispin_bit(multispin_word_t w, unsigned s)
{
    return (unsigned)(MULTISPIN_LANE(w, s / MULTISPIN_LANE_BITS) >> (s % MULTISPIN_LANE_BITS)) & 1u;
}

/* true when some slot of w is set. */
static inline bool multispin_any(multispin_word_t w)
{
#if MULTISPIN_LANES > 1
    multispin_lane_t a = 0;
    unsigned i;
    for (i = 0; i < MULTISPIN_LANES; i++)
        a |= MULTISPIN_LANE(w, i);
    return a != 0;
#else
    return w != 0;
#endif
}

/* Columns per lane in the words: L plus a full (never free) column either side. */
#define MULTISPIN_COLS (ANTJAM_MAX_L + 2)
/* Planes of a probability's threshold: bit s of plane b is bit 30 - b of
 * slot s's probability. A draw compares the first MULTISPIN_FIRST planes
 * always, the others while a slot is tied. Each stream counter of a draw
 * (update i, draw k) is MULTISPIN_CTR_DRAW (2 i + k) + b for plane b.
 * Which planes are compared never changes a result, only the time: a
 * slot is tied after b planes with chance 2^-b, and the more slots a word
 * has, the likelier some slot is, and the test that goes on to the next
 * plane is mispredicted; so wider words compare more planes always (the
 * fastest measured on an x86-64 at each width: make bench). */
#define MULTISPIN_PLANES 31
#if MULTISPIN_LANES == 8
#define MULTISPIN_FIRST 10
#elif MULTISPIN_LANES == 4
#define MULTISPIN_FIRST 9
#elif MULTISPIN_LANES == 2
#define MULTISPIN_FIRST 8
#else
#define MULTISPIN_FIRST 6
#endif
#define MULTISPIN_CTR_DRAW 32u
/* Planes of the bit-sliced counters of moves and flux events: they are
 * folded into the 64-bit totals before 2^16 - 1 updates have passed. */
#define MULTISPIN_VBITS 16
/* Planes of the small counter of moves, added into the 16-bit one before
 * it can overflow (every 2^MULTISPIN_SBITS - 1 updates): one plane-wide add per
 * update costs MULTISPIN_SBITS word operations instead of MULTISPIN_VBITS. */
#define MULTISPIN_SBITS 4
/* Planes of the census's bit-sliced counts (particles of a run, up to
 * 2 ANTJAM_MAX_L < 2^16), and of the small counters it adds into them
 * every 2^MULTISPIN_CSMALL - 1 columns. */
#define MULTISPIN_CBITS 16
#define MULTISPIN_CSMALL 4

/* The lanes' pick states: a vector of one 32-bit word of each lane's. */
#if MULTISPIN_LANES > 1
typedef uint32_t multispin_pick_t __attribute__((vector_size(MULTISPIN_LANES * 4)));
#endif

/* The keys of the lanes' bit streams: a vector of 64-bit keys, or one. */
#if MULTISPIN_LANES > 1
typedef multispin_word_t multispin_key_t;
#else
typedef uint64_t multispin_key_t;
#endif

enum { MULTISPIN_Q = 0, MULTISPIN_QB = 1, MULTISPIN_F = 2, MULTISPIN_PROBS = 3 };

typedef struct {
    /* The lattice words, read and written through multispin_get and
     * multispin_put: the word of plane k (lattice.h's LATTICE_OCC,
     * LATTICE_DIR, LATTICE_PHE), row y and padded column x + 1 has bit s
     * for slot s's cell (y, x). Columns 0 and L + 1 are always occupied in
     * every slot (no candidate there is ever free), and the direction bit
     * of an empty cell is always 0. One lane: w[k][y][x + 1]. Several:
     * lane-major, lw[i][y][x + 1][k] is lane i of that word, so that one
     * lane's three planes of three adjacent columns are 9 adjacent lane
     * words (multispin_segment.h loads them with vector loads). */
#if MULTISPIN_LANES > 1
    multispin_lane_t lw[MULTISPIN_LANES][2][MULTISPIN_COLS][LATTICE_PLANES];
#else
    multispin_word_t w[LATTICE_PLANES][2][MULTISPIN_COLS];
#endif
    /* thr[k][b]: bit s is bit 30 - b of slot s's probability k (Q, q, f)
     * when it is below 1; one[k]: the slots whose probability k is 1 (2^31). */
    multispin_word_t thr[MULTISPIN_PROBS][MULTISPIN_PLANES];
    multispin_word_t one[MULTISPIN_PROBS];
    /* The slots in use (the others stay empty and count nothing). */
    multispin_word_t used;
    /* Bit-sliced counters of moves and flux events since the last fold:
     * slot s's count is sum over i of bit s of v[i] times 2^i. */
    multispin_word_t v_moves[MULTISPIN_VBITS];
    multispin_word_t v_flux[MULTISPIN_VBITS];
    multispin_word_t v_small[MULTISPIN_SBITS];
    /* Updates since the last fold (at most 2^16 - 1) and since the small
     * counter was added in (at most 2^MULTISPIN_SBITS - 1). */
    uint32_t pending;
    uint32_t small;
    /* The counters of each slot (leaving_events is always 0), moves and
     * flux events as of the last fold. */
    sca_counts_t c[MULTISPIN_SLOTS];
    /* N of each slot (0 for an unused slot). */
    uint16_t N[MULTISPIN_SLOTS];
    /* n(t) of each slot at the last census (multispin_init's, then each
     * MCS's): the path-blocking cluster's size, as sca_t's n_now. */
    uint16_t n_now[MULTISPIN_SLOTS];
    /* The cell pick stream of each lane, shared by the lane's slots: a
     * xoshiro128** state per lane (rng.h), in a word of several lanes kept
     * as four vectors, word k of every lane's state in pickv[k]. */
#if MULTISPIN_LANES > 1
    multispin_pick_t pickv[4];
#else
    rng_t pick[1];
#endif
    /* The keys of the counter-based bit streams of the Bernoulli draws,
     * one per lane (lane i's in lane i of key). */
    multispin_key_t key;
    /* Elementary updates since multispin_init (the draws' counter). */
    uint64_t upd;
    /* MCS done since multispin_init. */
    uint64_t t;
    uint16_t L;
    uint16_t cells;     /* 2L */
    uint16_t cell_mask; /* rng_mask_for(2L) */
    uint16_t nslots;    /* one past the last slot in use (slot s is when N[s] != 0) */
    uint16_t n_most;    /* the largest N of any slot */
    /* The slots whose probability k is not 0 (the others need no draw). */
    multispin_word_t nz[MULTISPIN_PROBS];
} multispin_t;

/* The word of plane k, row y (0, 1) and padded column col (0 .. L + 1;
 * cell x is column x + 1) of m, and setting it. */
static inline multispin_word_t multispin_get(const multispin_t *m, int k, unsigned y, unsigned col)
{
#if MULTISPIN_LANES > 1
    multispin_word_t v;
    unsigned i;
    for (i = 0; i < MULTISPIN_LANES; i++)
        v[i] = m->lw[i][y][col][k];
    return v;
#else
    return m->w[k][y][col];
#endif
}

static inline void multispin_put(multispin_t *m, int k, unsigned y, unsigned col, multispin_word_t v)
{
#if MULTISPIN_LANES > 1
    unsigned i;
    for (i = 0; i < MULTISPIN_LANES; i++)
        m->lw[i][y][col][k] = v[i];
#else
    m->w[k][y][col] = v;
#endif
}

/* Start a word at lane length L (2 .. ANTJAM_MAX_L) whose lane i holds ns[i]
 * (0 .. MULTISPIN_LANE_BITS, not all 0) slots: slot j of lane i runs
 * p[i][j], whose L must be L (sca_validate's rules apply; its seed seeds
 * that slot's initial condition exactly as sca_init does, so its initial
 * lattice is sca_init's). seed[i] gives lane i's pick stream
 * (rng_seed(seed[i])) and its bit key (rng_derive(seed[i], MULTISPIN_KEY_A,
 * MULTISPIN_KEY_B)); a lane's trajectory depends on nothing else, so lane
 * i of any width, seeded and filled alike, gives the same bytes as lane 0
 * of a 64-bit word. The other slots are unused. AJ_OK, or the first error
 * (aj_err.h) of the first slot that has one, AJ_ERR_L, or AJ_ERR_ARG (no
 * slot, or too many in a lane); on an error the word is not usable. */
#define MULTISPIN_KEY_A 0x6d756c7469737069u /* "multispi" */
#define MULTISPIN_KEY_B 1u
int multispin_init_lanes(multispin_t *m, uint16_t L, const uint64_t *seed, const sca_params_t *const *p,
                         const unsigned *ns);

/* multispin_init_lanes with nslots (1 .. MULTISPIN_SLOTS) slots in lane
 * order, slot s running p[s] (lane s / MULTISPIN_LANE_BITS), and lane i's
 * seed multispin_lane_seed(seed, i): lane 0's is seed itself. */
int multispin_init(multispin_t *m, uint16_t L, uint64_t seed, const sca_params_t *p, unsigned nslots);

/* The seed multispin_init gives lane i of a word seeded seed. */
#define MULTISPIN_LANE_A 0x6c616e6573656564u /* "laneseed" */
uint64_t multispin_lane_seed(uint64_t seed, unsigned i);

/* The key of the bit-plane stream of a lane seeded seed: rng_derive(seed,
 * MULTISPIN_KEY_A, MULTISPIN_KEY_B). */
uint64_t multispin_lane_key(uint64_t seed);

/* Output number ctr of the bit-plane stream keyed key (multispin_lane_key):
 * the generator the draws' planes are taken from, for testing it (antjam
 * rng --stream planes). */
uint64_t multispin_plane_bits(uint64_t key, uint64_t ctr);

/* One elementary update of every slot (model section 1, steps 1-4). */
void multispin_update(multispin_t *m);

/* One MCS: 2L updates, then each slot's census (sca_mcs's snapshot) into
 * its counters. */
void multispin_mcs(multispin_t *m);

/* Slot s's counters now (moves and flux events exact, with the bit-sliced
 * part added). */
void multispin_counts(const multispin_t *m, unsigned s, sca_counts_t *out);

/* Start a new measurement window in every slot (the lattices go on). */
void multispin_reset_counts(multispin_t *m);

/* Slot s's lattice as a lattice_t (direction bits only on occupied cells). */
void multispin_lattice(const multispin_t *m, unsigned s, lattice_t *out);

#endif
