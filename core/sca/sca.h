/* sca.h - the stochastic cellular automaton of counter-flowing particles with
 * pheromone (docs/model.md, section 1) and its observables (section 2).
 * Owns sca_params_t, sca_counts_t and sca_t.
 *
 * Usage: fill sca_params_t (sca_params_default gives the paper's values), call
 * sca_init on an sca_t you place (static or on the stack; it holds the whole
 * state, about 6 * (ANTJAM_MAX_L + 2) / 8 + 120 bytes), then sca_mcs as often as
 * you like. Counters accumulate from sca_init or the last sca_reset_counts; the
 * observables are derived from them at the end (sca_J and friends below).
 */
#ifndef SCA_H
#define SCA_H

#include <stdbool.h>
#include <stdint.h>
#include "sca/cluster.h"
#include "sca/lattice.h"
#include "base/rng.h"

typedef enum {
    SCA_INIT_RANDOM = 0, /* N distinct cells uniformly at random, random directions */
    SCA_INIT_PBC = 1     /* a full block in the middle, right half leftward */
} sca_init_t;

/* Fixed-point scale of S(t): S(t) is accumulated as round(S(t) * 2^16). */
#define SCA_S_FRAC_BITS 16

typedef struct {
    /* Lane length, 2 .. ANTJAM_MAX_L. */
    uint16_t L;
    /* Number of particles, 1 .. 2L-1 (init pbc: even, with L = (N + 20) / 2). */
    uint16_t N;
    /* Move probability onto a cell with pheromone (default 0.95). */
    prob_t Q;
    /* Move probability onto a cell without pheromone (default 0.25). */
    prob_t q;
    /* Evaporation probability of the pheromone of a picked empty cell (default 0). */
    prob_t f;
    /* Seed of the random stream. */
    uint64_t seed;
    /* Initial condition. */
    sca_init_t init;
} sca_params_t;

/* What an sca_t keeps of its parameters: all of them, or with
 * ANTJAM_NO_RECORD (aj_config.h) the ones the model's update reads (the
 * same fields but the seed and the initial condition). */
#ifdef ANTJAM_NO_RECORD
typedef struct {
    uint16_t L, N;
    prob_t Q, q, f;
} sca_kept_params_t;
#else
typedef sca_params_t sca_kept_params_t;
#endif

/* Exact integer accumulations over the measurement window. */
typedef struct {
    uint64_t mcs;            /* Monte Carlo steps in the window */
    uint64_t moves;          /* successful moves */
    uint64_t flux_events;    /* leftward arrivals at x = 0 */
    uint64_t leaving_events; /* moves out of the PBC's span */
    uint64_t n_sum;          /* sum over MCS of n(t), particles in the PBC */
    uint64_t s_sum;          /* sum over MCS of round(S(t) * 2^16) */
#ifndef ANTJAM_NO_RECORD /* aj_config.h */
    uint64_t cluster_sum;    /* sum over MCS of the number of clusters */
    uint64_t size_sum;       /* sum over MCS of the summed cluster sizes */
    uint64_t joining_events; /* moves into the PBC's span from outside it */
#endif
} sca_counts_t;

typedef struct {
    sca_kept_params_t p; /* the parameters it was started with */
    lattice_t lat;        /* the lattice */
    rng_t rng;        /* the random stream */
    cluster_pbc_t pbc;    /* the PBC, kept current after every move */
    sca_counts_t c;   /* the counters of the window */
    uint64_t t;       /* MCS done since sca_init */
    uint16_t cells;   /* 2L */
    uint16_t cell_mask; /* rng_mask_for(2L), for the cell pick */
    uint16_t n_now;   /* n(t) at the last snapshot */
    uint32_t s_now;   /* round(S(t) * 2^16) at the last snapshot */
#if LATTICE_WBITS == 64
    /* With 64-bit words (the host; 2 ANTJAM_MAX_L + 32 LATTICE_WORDS + 1 bytes
     * more): a byte per cell, cell index lane * L + x, for the first tests of
     * sca_mcs's update: bit 0 set where LATTICE_OCC has a particle, bit 1 where
     * LATTICE_PHE has pheromone, bit 2 where the cell's update can draw or change
     * something (kept only while cell_act is true); and the words it was
     * made from. sca_mcs remakes it when the lattice's words differ from
     * these (other code changed the lattice). */
    uint8_t cell_byte[2 * ANTJAM_MAX_L];
    lattice_word_t seen[2][2][LATTICE_WORDS];
    bool cell_act;
#endif
} sca_t;

/* The paper's defaults: L = 500, N = 75, Q = 0.95, q = 0.25, f = 0, seed 1,
 * random initial condition (L is clamped to ANTJAM_MAX_L and N to rho = 0.075). */
void sca_params_default(sca_params_t *p);

/* AJ_OK, or the first rule the parameters break (aj_err.h). */
int sca_validate(const sca_params_t *p);

/* N for a density given as rho_e9 = round(rho 1e9) (parse.h, PARSE_E9):
 * N = round(rho 2L), half up. rho_e9 <= PARSE_E9 and L <= 32767 cannot
 * overflow; rho < 1 keeps N below 2L (sca_validate still checks N >= 1). */
uint16_t sca_N_of_rho(uint32_t rho_e9, uint16_t L);

/* Validate, then place the particles and zero the counters. On an error the
 * state is left untouched. */
int sca_init(sca_t *s, const sca_params_t *p);

/* One elementary update (model section 1, steps 1-4). */
void sca_update(sca_t *s);

/* The rules an update applies once its cell is chosen, for engines that
 * choose cells another way (rfree.h). sca_target: the target of the particle
 * at (y, x) by step 2's candidate order; false when it has none. sca_move:
 * step 3 for the particle at (y, x) moving to (ty, tx), which must be that
 * target: deposit, reversal, flux, moves, the PBC and leaving events. */
/* Step 2's candidate order: forward, diagonally forward, side, diagonally
 * backward, backward; the first inside the lattice and free of particles.
 * own/other are the occupancy planes of the particle's lane and the other. */
AJ_HOT_INLINE bool sca_pick_target(const lattice_word_t *own, const lattice_word_t *other, int y, int x,
                                   int d, int L, int *ty, int *tx)
{
    int xf = x + d, xb = x - d;
    if ((unsigned)xf < (unsigned)L) {
        if (!(own[LATTICE_WORD(xf)] & LATTICE_BIT(xf))) {
            *ty = y;
            *tx = xf;
            return true;
        }
        if (!(other[LATTICE_WORD(xf)] & LATTICE_BIT(xf))) {
            *ty = 1 - y;
            *tx = xf;
            return true;
        }
    }
    if (!(other[LATTICE_WORD(x)] & LATTICE_BIT(x))) {
        *ty = 1 - y;
        *tx = x;
        return true;
    }
    if ((unsigned)xb < (unsigned)L) {
        if (!(other[LATTICE_WORD(xb)] & LATTICE_BIT(xb))) {
            *ty = 1 - y;
            *tx = xb;
            return true;
        }
        if (!(own[LATTICE_WORD(xb)] & LATTICE_BIT(xb))) {
            *ty = y;
            *tx = xb;
            return true;
        }
    }
    return false;
}

static inline bool sca_target(const sca_t *s, int y, int x, int *ty, int *tx)
{
    const lattice_t *lat = &s->lat;
    bool right = (lat->w[LATTICE_DIR][y][LATTICE_WORD(x)] & LATTICE_BIT(x)) != 0;
    return sca_pick_target(lat->w[LATTICE_OCC][y], lat->w[LATTICE_OCC][1 - y], y, x, right ? 1 : -1,
                           s->p.L, ty, tx);
}
void sca_move(sca_t *s, int y, int x, int ty, int tx);

/* The end of an MCS, after its 2L updates however they were made: t, the
 * snapshot that feeds n(t) and S(t), and the window's MCS sums. */
void sca_mcs_end(sca_t *s);

/* One MCS: 2L updates, then the snapshot that feeds n(t) and S(t). */
void sca_mcs(sca_t *s);

/* sca_mcs's 2L updates alone, without the snapshot: sca_mcs is
 * sca_mcs_updates then sca_mcs_end (a test looks at the state between). */
void sca_mcs_updates(sca_t *s);

/* Every counter 0. */
void sca_counts_zero(sca_counts_t *c);

/* Start a new measurement window: the state's counters zeroed by
 * sca_counts_zero, the one place that knows them (the lattice goes on). */
static inline void sca_reset_counts(sca_t *s)
{
    sca_counts_zero(&s->c);
}

/* Copy counters field by field (no memcpy in a freestanding core). */
void sca_counts_copy(sca_counts_t *dst, const sca_counts_t *src);

/* d = now - then, counter by counter: the counts of an interval. */
void sca_counts_diff(sca_counts_t *d, const sca_counts_t *now, const sca_counts_t *then);

/* total += c, counter by counter: the counts of windows pooled. */
void sca_counts_add(sca_counts_t *total, const sca_counts_t *c);

/* The observables of a window's counters as exact ratios num / den (den 0:
 * undefined, as for T_leaving without leaving events). Defined with their
 * names and decimals in observables.c. */
typedef struct {
    uint64_t num, den;
} aj_ratio_t;

void sca_J(const sca_counts_t *c, aj_ratio_t *r);             /* flux events / MCS */
void sca_v(const sca_counts_t *c, unsigned N, aj_ratio_t *r); /* moves / (N MCS) */
void sca_S(const sca_counts_t *c, aj_ratio_t *r);             /* mean of S(t) */
void sca_n_bar(const sca_counts_t *c, aj_ratio_t *r);         /* mean of n(t) */
void sca_T_leaving(const sca_counts_t *c, aj_ratio_t *r);     /* MCS / leaving events */

/* Snapshot now: the census behind S(t) and n(t), also refreshing the PBC. */
void sca_snapshot(sca_t *s, cluster_census_t *out);

#endif
