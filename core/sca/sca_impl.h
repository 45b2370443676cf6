/* sca_impl.h - private to the sequential engine's files (sca.c, sca_avr.c,
 * sca_avr_scan.c, sca_state.c, sca_cells.c): what they share and no caller
 * of sca.h needs.
 *
 * On the host (LATTICE_WBITS == 64) sca_t mirrors the lattice in cell_byte[], one
 * byte per cell at the cell's index c = y L + x, 0 .. 2L-1, with the bits
 * below; seen[][][] holds the words of the occupancy and pheromone planes it
 * was made from, so that a change made behind its back (sca_move, lattice_set,
 * a test) is found at the next MCS and the bytes made anew. cell_act says
 * whether CB_ACT is kept (the crowded loop keeps it, the sparse one not).
 */
#ifndef SCA_IMPL_H
#define SCA_IMPL_H

#include "sca/sca.h"
/* The counters' 64-bit sums (sca_state.c, sca_avr.c) are u64.h's: out of line
 * on an 8-bit core, where one spelled out is some 40 instructions. */
#include "base/u64.h"
#include <stddef.h>

#if LATTICE_WBITS == 64
/* The bits of s->cell_byte: a particle, pheromone, and "this cell's update
 * can draw or change something" (a particle with a free candidate cell, or
 * an empty cell with pheromone and f > 0). */
#define CB_OCC 1u
#define CB_PHE 2u
#define CB_ACT 4u

/* Note the words s->cell_byte now mirrors: the first nw (1 .. LATTICE_WORDS) of
 * each lane of the occupancy and pheromone planes. */
void sca_cells_seen(sca_t *s, unsigned nw);
/* s->cell_byte made anew from the lattice, CB_ACT included (cell_act set). */
void sca_cells_make(sca_t *s);
/* s->cell_byte made anew if the lattice's words are not the ones it mirrors. */
void sca_cells_check(sca_t *s);
#endif

#if LATTICE_WBITS == 8
/* With 8-bit words (AVR), sca_avr.c: whether the PBC tracker is left as it
 * is by a move between columns lo and lo + 1 that changed which columns are
 * occupied (false: not known, call cluster_pbc_update); and an MCS's updates. */
bool sca_quiet8(const sca_t *s, int lo);
void sca_mcs_updates8(sca_t *s);
#endif

#if LATTICE_WBITS == 8 && AJ_AVR_ASM
/* What sca_scan_avr_ reads and keeps (the offsets are the assembly's). */
typedef struct {
    uint16_t k;             /* 0: updates left in the MCS */
    uint16_t cells;         /* 2: 2L */
    uint16_t mask;          /* 4: the pick's mask */
    uint16_t L;             /* 6 */
    const uint8_t *occ0;    /* 8: lane 0's occupancy */
    uint16_t lane1;         /* 10: bytes from lane 0's words to lane 1's */
    uint16_t to_phe;        /* 12: bytes from a plane's word to LATTICE_PHE's */
    prob_t f;               /* 14 */
    uint8_t fmode;          /* 18: 0 f = 0, 1 draw for it, 2 f >= 1 (no draw) */
    rng_t *rng;             /* 19: the generator (s->rng) */
    prob_t Q, q;            /* 21, 25 */
    uint16_t to_dir;        /* 29: bytes from LATTICE_OCC's word to LATTICE_DIR's */
    uint16_t L1;            /* 31: L - 1 */
    uint16_t c;             /* 33: the cell of the particle picked */
    uint8_t drawn;          /* 35: its move drawn for, 1 + its target's place in
                             * step 2's order; 0: not drawn, all in C */
    uint8_t fast;           /* 36: 0 < q, Q < 1: the target and draw in assembly */
    uint8_t right;          /* 37: not 0: the particle picked moves rightward */
    sca_t *s;               /* the state, for sca_scan_hit_ */
    uint16_t moves, flux, leaving; /* what it counted */
} sca_scan_t;
typedef char sca_scan_layout_[offsetof(sca_scan_t, right) == 37 ? 1 : -1];
/* The assembly (sca_avr_scan.c) and the C it calls for each particle picked
 * (sca_avr.c). */
void sca_scan_avr_(sca_scan_t *ctx);
void sca_scan_hit_(sca_scan_t *sc, uint16_t c);
#endif

/* The events of a move, for callers that count them themselves. */
#define EV_FLUX 1u  /* a flux event */
#define EV_LEAVE 2u /* a leaving event */
#ifndef ANTJAM_NO_RECORD
#define EV_JOIN 4u /* a joining event (sca_counts_t.joining_events) */
#endif
#if LATTICE_WBITS == 8 && !defined(ANTJAM_NO_RECORD)
/* sca_avr.c counts moves, flux and leaving events alone (the uno's flash). */
#error "8-bit lattice words count no joining events: build them with ANTJAM_NO_RECORD"
#endif

/* Step 3 of a move that happens: (y, x) to (ty, tx); its events. The
 * moves and the events are the caller's to count. */
AJ_HOT_INLINE unsigned sca_move_events(sca_t *s, int y, int x, int ty, int tx, bool right)
{
    lattice_t *lat = &s->lat;
    unsigned wi = LATTICE_WORD(x), twi = LATTICE_WORD(tx), ev = 0;
    lattice_word_t b = LATTICE_BIT(x), tb = LATTICE_BIT(tx);
    int L = s->p.L;
    /* The move changes which columns are occupied (and so the clusters) only
     * if it empties the source column or fills the target column. */
    bool column_change = tx != x && (!(lat->w[LATTICE_OCC][1 - y][wi] & b) ||
                                     !(lat->w[LATTICE_OCC][1 - ty][twi] & tb));
    bool inside = column_change && cluster_pbc_contains(&s->pbc, x);

    lat->w[LATTICE_OCC][y][wi] &= (lattice_word_t)~b;
    lat->w[LATTICE_DIR][y][wi] &= (lattice_word_t)~b; /* direction bits only under particles */
    lat->w[LATTICE_OCC][ty][twi] |= tb;
    lat->w[LATTICE_PHE][ty][twi] |= tb;
    if (right && tx == L - 1) {
        right = false;
    } else if (!right && tx == 0) {
        right = true;
        ev = EV_FLUX;
    }
    if (right)
        lat->w[LATTICE_DIR][ty][twi] |= tb;
    else
        lat->w[LATTICE_DIR][ty][twi] &= (lattice_word_t)~tb;

    if (column_change) {
        int lo = x < tx ? x : tx, hi = x < tx ? tx : x;
#if LATTICE_WBITS == 8
        if (sca_quiet8(s, lo)) /* hi = lo + 1: a column change needs tx != x */
            return ev;
#endif
        cluster_pbc_update(lat, &s->pbc, lo, hi);
        if (inside && !cluster_pbc_contains(&s->pbc, tx))
            ev |= EV_LEAVE;
#ifdef EV_JOIN
        else if (!inside && cluster_pbc_contains(&s->pbc, tx))
            ev |= EV_JOIN;
#endif
    }
    return ev;
}

#endif
