/* sca.c - the SCA's rules, update by update, and the MCS loops that inline
 * them (the host's fast paths among them): everything on the hot path, in one
 * translation unit. Parameters, placement, counts and the snapshot are in
 * sca_state.c; the host's byte-per-cell mirror is made in sca_cells.c. */
#include "sca.h"
#include "sca_impl.h"
#include <stddef.h>

/* Word and bit of column x in a plane. */
#define WORD(x) LAT_WORD(x)
#define BIT(x) LAT_BIT(x)

/* The events of a move, for callers that count them themselves. */
#define EV_FLUX 1u  /* a flux event */
#define EV_LEAVE 2u /* a leaving event */

#if LAT_WBITS == 8
/* Whether the tracker is left as it is by a move between columns lo and
 * lo + 1 that changed which columns are occupied, as clu_pbc_update would
 * leave it (false: not known, call it). With 8-bit words (AVR), where that
 * call costs over a thousand cycles: the columns lo - 4 .. lo + 5 after the
 * move, as bits 0 .. 9. The mover alone in lo - 2 .. lo + 3 (its run is
 * itself before and after: no cluster changed), or double gaps at lo - 4
 * and lo + 4 keeping every run that can have changed inside lo - 2 ..
 * lo + 3 with too few particles to matter (clu_pbc_few): quiet. Near the
 * lattice's ends the call is made. */
static bool quiet8(const sca_t *s, int lo)
{
    const uint8_t *a = s->lat.w[LAT_OCC][0], *b = s->lat.w[LAT_OCC][1];
    unsigned base = (unsigned)(lo - 4), wb = base / 8u, j = base % 8u;
    uint16_t col, both;
    uint8_t win, two;
    if (lo < 4 || (base + 9u) / 8u >= LAT_WORDS)
        return false;
    if (j == 7u) { /* column base is bit 7 of its word, lo + 5 in the third */
        col = (uint16_t)(((uint16_t)(a[wb + 1u] | b[wb + 1u]) << 1) |
                         ((uint16_t)(a[wb + 2u] | b[wb + 2u]) << 9) | ((a[wb] | b[wb]) >> 7));
        both = (uint16_t)(((uint16_t)(a[wb + 1u] & b[wb + 1u]) << 1) |
                          ((uint16_t)(a[wb + 2u] & b[wb + 2u]) << 9) | ((a[wb] & b[wb]) >> 7));
    } else {
        col = (uint16_t)((uint16_t)(a[wb] | b[wb]) |
                         ((uint16_t)(a[wb + 1u] | b[wb + 1u]) << 8)) >> j;
        both = (uint16_t)((uint16_t)(a[wb] & b[wb]) |
                          ((uint16_t)(a[wb + 1u] & b[wb + 1u]) << 8)) >> j;
    }
    win = (uint8_t)((col >> 2) & 63u);
    two = (uint8_t)((both >> 2) & 63u);
    if (!(win & (win - 1u)) && !two)
        return true;
    return !(col & 0x303u) &&
           clu_pbc_few(&s->pbc, lo - 2, lo + 3, lat_popcount(win) + lat_popcount(two));
}
#endif

/* Step 3 of a move that happens: (y, x) to (ty, tx); its events. The
 * moves and the events are the caller's to count. */
AJ_HOT_INLINE unsigned move_events(sca_t *s, int y, int x, int ty, int tx, bool right)
{
    lat_t *lat = &s->lat;
    unsigned wi = WORD(x), twi = WORD(tx), ev = 0;
    lat_word_t b = BIT(x), tb = BIT(tx);
    int L = s->p.L;
    /* The move changes which columns are occupied (and so the clusters) only
     * if it empties the source column or fills the target column. */
    bool column_change = tx != x && (!(lat->w[LAT_OCC][1 - y][wi] & b) ||
                                     !(lat->w[LAT_OCC][1 - ty][twi] & tb));
    bool inside = column_change && clu_pbc_contains(&s->pbc, x);

    lat->w[LAT_OCC][y][wi] &= (lat_word_t)~b;
    lat->w[LAT_DIR][y][wi] &= (lat_word_t)~b; /* direction bits only under particles */
    lat->w[LAT_OCC][ty][twi] |= tb;
    lat->w[LAT_PHE][ty][twi] |= tb;
    if (right && tx == L - 1) {
        right = false;
    } else if (!right && tx == 0) {
        right = true;
        ev = EV_FLUX;
    }
    if (right)
        lat->w[LAT_DIR][ty][twi] |= tb;
    else
        lat->w[LAT_DIR][ty][twi] &= (lat_word_t)~tb;

    if (column_change) {
        int lo = x < tx ? x : tx, hi = x < tx ? tx : x;
#if LAT_WBITS == 8
        if (quiet8(s, lo)) /* hi = lo + 1: a column change needs tx != x */
            return ev;
#endif
        clu_pbc_update(lat, &s->pbc, lo, hi);
        if (inside && !clu_pbc_contains(&s->pbc, tx))
            ev |= EV_LEAVE;
    }
    return ev;
}

/* The same, counted in s->c. Kept out of line: most updates do not move,
 * and the common path stays small. */
static void move(sca_t *s, int y, int x, int ty, int tx, bool right)
{
    unsigned ev = move_events(s, y, x, ty, tx, right);
    s->c.moves++;
    if (ev & EV_FLUX)
        s->c.flux_events++;
    if (ev & EV_LEAVE)
        s->c.leaving_events++;
}

/* Lane 0 or 1 of a plane, chosen by a mask (0 or all ones): an offset, not
 * a branch, which would be mispredicted on half of the updates. */
static inline lat_word_t *lane_of(lat_t *lat, int plane, unsigned lane1)
{
    return (lat_word_t *)(void *)((char *)lat->w[plane] +
                                  (lane1 & (unsigned)sizeof lat->w[plane][0]));
}

/* Step 4 for the cell (lane mask lane1, column x), now empty. */
AJ_HOT_INLINE void evaporate(lat_t *lat, rng_t *r, unsigned lane1, unsigned x, prob_t f)
{
    lat_word_t *phe = lane_of(lat, LAT_PHE, lane1);
    if (((phe[WORD(x)] >> (x % LAT_WBITS)) & 1u) && rng_bernoulli(r, f))
        phe[WORD(x)] &= (lat_word_t)~BIT(x);
}


/* Steps 2-4 for the picked cell (lane mask lane1, column x), which holds a
 * particle. */
AJ_HOT_INLINE int occupied(sca_t *s, rng_t *r, unsigned lane1, unsigned x, unsigned L)
{
    lat_t *lat = &s->lat;
    int y = (int)(lane1 & 1u), ty, tx;
    bool right = (lat->w[LAT_DIR][y][WORD(x)] & BIT(x)) != 0;
    if (!sca_pick_target(lat->w[LAT_OCC][y], lat->w[LAT_OCC][1 - y], y, (int)x, right ? 1 : -1,
                     (int)L, &ty, &tx))
        return -1;
    if (!rng_bernoulli(r, (lat->w[LAT_PHE][ty][WORD(tx)] & BIT(tx)) ? s->p.Q : s->p.q))
        return -1;
    move(s, y, (int)x, ty, tx, right);
    if (s->p.f)
        evaporate(lat, r, lane1, x, s->p.f); /* the cell the particle just left */
    return ty * (int)L + tx; /* the cell it moved to */
}

/* One update drawing from r, which is s->rng or the MCS loop's copy of it
 * (a local copy lets the compiler keep the generator in registers). cells,
 * mask, L and f are s's, passed in so that the loop keeps them in registers
 * too. The path of a picked empty cell is the short one; the occupied cell's
 * is laid out apart. */
AJ_HOT_INLINE void update(sca_t *s, rng_t *r, unsigned cells, unsigned mask, unsigned L, prob_t f)
{
    lat_t *lat = &s->lat;
    unsigned c = rng_below_masked(r, cells, mask);
    unsigned lane1 = 0u - (unsigned)(c >= L); /* all ones for lane 1 */
    unsigned x = c - (L & lane1);

    if (AJ_UNLIKELY((lane_of(lat, LAT_OCC, lane1)[WORD(x)] >> (x % LAT_WBITS)) & 1u))
        (void)occupied(s, r, lane1, x, L);
    else if (f)
        evaporate(lat, r, lane1, x, f); /* a picked empty cell */
}

void sca_update(sca_t *s)
{
    update(s, &s->rng, s->cells, s->cell_mask, s->p.L, s->p.f);
}

void sca_move(sca_t *s, int y, int x, int ty, int tx)
{
    move(s, y, x, ty, tx, (s->lat.w[LAT_DIR][y][WORD(x)] & BIT(x)) != 0);
}

#if LAT_WBITS == 64
/* Word i of a plane's two lanes seen as one array (lane 1's column x is
 * bit LAT_WORDS * 64 + x): the lane costs an add, not a select. */
static inline lat_word_t *flat_at(lat_t *lat, int plane, unsigned i)
{
    return (lat_word_t *)(void *)((char *)lat->w[plane] + i * sizeof(lat_word_t));
}

static inline lat_word_t flat_word(lat_t *lat, int plane, unsigned bi)
{
    return *flat_at(lat, plane, bi / 64u);
}

/* The number of set bits of a 6-bit value. */
static const uint8_t pop6[64] = {
    0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4, 1, 2, 2, 3, 2, 3, 3, 4, 2, 3, 3, 4, 3, 4, 4, 5,
    1, 2, 2, 3, 2, 3, 3, 4, 2, 3, 3, 4, 3, 4, 4, 5, 2, 3, 3, 4, 3, 4, 4, 5, 3, 4, 4, 5, 4, 5, 5, 6,
};

/* Steps 2-4 for a picked cell c that holds a particle, on a sparse lattice.
 * Most such particles are away from the lattice's ends and from word
 * boundaries and find their forward cell free: that move is done here, on
 * the one word it touches, and when the particle is alone within two
 * columns of where it was and where it goes (no cluster changes), without
 * calling the PBC tracker. Everything else takes the general path. */
AJ_HOT_INLINE int occupied_sparse(sca_t *s, rng_t *r, unsigned c, unsigned bi, lat_word_t ow,
                                  bool with_f)
{
    lat_t *lat = &s->lat;
    unsigned L = s->p.L, lane1 = 0u - (unsigned)(c >= L), x = c - (L & lane1);
    unsigned fi = bi / 64u, j = bi % 64u; /* the word in the flat view, the bit */
    lat_word_t *own = flat_at(lat, LAT_OCC, fi), *dir = flat_at(lat, LAT_DIR, fi);
    /* Bits j - 1 .. j + 1 in the word; the target neither column 0 nor L-1. */
    if (AJ_LIKELY(j - 1u <= 61u && x >= 2u && x + 3u <= L)) {
        lat_word_t dw = *dir;
        unsigned right = (unsigned)(dw >> j) & 1u, fj = right ? j + 1u : j - 1u;
        if (AJ_LIKELY(!((ow >> fj) & 1u))) {
            lat_word_t *phe = flat_at(lat, LAT_PHE, fi);
            lat_word_t tw = *flat_at(lat, LAT_OCC, lane1 ? fi - LAT_WORDS : fi + LAT_WORDS);
            lat_word_t xb = (lat_word_t)1 << j, fb = (lat_word_t)1 << fj;
            unsigned lo = right ? j : fj; /* the bit of the lower of the two columns */
            int x0 = (int)x, fx = (int)(x - j + fj), base = x0 - (int)j;
            if (!rng_bernoulli(r, ((*phe >> fj) & 1u) ? s->p.Q : s->p.q))
                return -1;
            /* Step 3 within the word. */
            ow ^= xb | fb;
            *own = ow;
            *phe |= fb;
            *dir = (dw & ~(fb | xb)) | (right ? fb : 0u);
            s->c.moves++;
            /* The columns change if x empties or fx fills. When the columns
             * lo - 4 .. lo + 5 lie in the word, the tracker is left as it is
             * if the mover is alone in lo - 2 .. lo + 3, or if double gaps
             * at lo - 4 and lo + 4 keep every run there inside those six
             * columns, which hold too few particles to matter (as
             * clu_pbc_quiet says). All without branches: each would be
             * mispredicted often. */
            {
                unsigned near = (unsigned)(lo - 4u <= 54u), at = near ? lo : 4u;
                lat_word_t occ = ow | tw;
                lat_word_t win = (occ >> (at - 2u)) & 63u, both = ((ow & tw) >> (at - 2u)) & 63u;
                unsigned lone = (unsigned)!(win & (win - 1u)) & (unsigned)!both;
                unsigned walled = (unsigned)!((occ >> (at - 4u)) & 0x303u);
                unsigned n = pop6[win] + pop6[both];
                unsigned quiet = lone | (walled & clu_pbc_few(&s->pbc, base + (int)at - 2,
                                                             base + (int)at + 3, n));
                unsigned change = (unsigned)!(tw & xb) | (unsigned)!(tw & fb);
                if (change & ((near & quiet) ^ 1u)) {
                    bool inside = clu_pbc_contains(&s->pbc, x0);
                    clu_pbc_update(lat, &s->pbc, x0 < fx ? x0 : fx, x0 < fx ? fx : x0);
                    if (inside && !clu_pbc_contains(&s->pbc, fx))
                        s->c.leaving_events++;
                }
            }
            if (with_f)
                evaporate(lat, r, lane1, x, s->p.f); /* the cell just left */
            return (int)c - (int)j + (int)fj;
        }
    }
    return occupied(s, r, lane1, x, L);
}

/* The updates of one MCS on a sparse lattice, as update() does them; with_f
 * (a constant where this is inlined) leaves out every pheromone test when
 * f = 0, where nothing evaporates and nothing is drawn for it. The first
 * tests, for a particle or pheromone in the picked cell, read
 * s->cell_byte: a byte at the cell's index, where the planes' word needs the
 * lane's offset, a shift and a bit test first, all on the chain that a
 * mispredicted branch waits for. */
/* The update of a picked cell c that holds a particle, on a sparse lattice,
 * drawing from s->rng, with the cell bytes kept. Out of line: the loop below
 * copies its generator to s->rng and back around the call, so that both
 * the loop and this keep what they need in registers. */
AJ_NOINLINE static void occupied_out(sca_t *s, unsigned c, bool with_f)
{
    lat_t *lat = &s->lat;
    unsigned L = s->p.L, bi = c >= L ? c + LAT_WORDS * 64u - L : c;
    int to = occupied_sparse(s, &s->rng, c, bi, flat_word(lat, LAT_OCC, bi), with_f);
    if (to >= 0) {
        /* The cell left keeps its pheromone unless it evaporated. */
        s->cell_byte[c] = (uint8_t)(((flat_word(lat, LAT_PHE, bi) >> (bi % 64u)) & 1u) << 1);
        s->cell_byte[to] = (uint8_t)(CB_OCC | CB_PHE);
    }
}

/* The same, inline, drawing from r (with f > 0). */
AJ_HOT_INLINE void occupied_in(sca_t *s, rng_t *r, unsigned c)
{
    lat_t *lat = &s->lat;
    unsigned L = s->p.L, bi = c >= L ? c + LAT_WORDS * 64u - L : c;
    int to = occupied_sparse(s, r, c, bi, flat_word(lat, LAT_OCC, bi), true);
    if (to >= 0) {
        s->cell_byte[c] = (uint8_t)(((flat_word(lat, LAT_PHE, bi) >> (bi % 64u)) & 1u) << 1);
        s->cell_byte[to] = (uint8_t)(CB_OCC | CB_PHE);
    }
}

AJ_HOT_INLINE void mcs_sparse(sca_t *s, rng_t *rp, bool with_f)
{
    lat_t *lat = &s->lat;
    const uint8_t *cb = s->cell_byte;
    unsigned k, i, cells = s->cells, mask = s->cell_mask, L = s->p.L;
    prob_t f = s->p.f;
    rng_t r;
    sca_cells_check(s);
    s->cell_act = false; /* CB_ACT is not kept here */
    for (i = 0; i < 4; i++)
        r.s[i] = rp->s[i];
    for (k = cells; k; k--) {
        unsigned c = rng_below_masked(&r, cells, mask), here = cb[c];
        if (AJ_UNLIKELY(here & CB_OCC)) {
            if (with_f) {
                occupied_in(s, &r, c);
            } else {
                for (i = 0; i < 4; i++)
                    s->rng.s[i] = r.s[i];
                occupied_out(s, c, false);
                for (i = 0; i < 4; i++)
                    r.s[i] = s->rng.s[i];
            }
        } else if (with_f && (here & CB_PHE) && rng_bernoulli(&r, f)) {
            unsigned bi = c >= L ? c + LAT_WORDS * 64u - L : c;
            *flat_at(lat, LAT_PHE, bi / 64u) &= ~((lat_word_t)1 << (bi % 64u));
            s->cell_byte[c] = 0;
        }
    }
    for (i = 0; i < 4; i++)
        rp->s[i] = r.s[i];
    sca_cells_seen(s, (L + 63u) / 64u);
}

/* CB_ACT of the cells of columns x0 .. x1 (clipped to the lattice), both
 * lanes, made anew from the bytes' CB_OCC and CB_PHE after a move between
 * two of them: whether a particle has a free candidate changes only within
 * a column of a cell that filled or emptied. */
static void cell_acts_around(sca_t *s, int x0, int x1)
{
    uint8_t *cb = s->cell_byte;
    unsigned y, x, L = s->p.L, fnz = s->p.f != 0;
    if (x0 < 0)
        x0 = 0;
    if (x1 >= (int)L)
        x1 = (int)L - 1;
    for (y = 0; y < 2; y++) {
        const uint8_t *own = cb + y * L, *oth = cb + (1u - y) * L;
        for (x = (unsigned)x0; x <= (unsigned)x1; x++) {
            unsigned here = own[x], act;
            /* Step 2's candidates: the other five cells of columns
             * x-1 .. x+1, whatever the direction; outside counts as full. */
            unsigned full = oth[x] & 1u;
            full &= x > 0 ? own[x - 1u] & oth[x - 1u] : 1u;
            full &= x + 1u < L ? own[x + 1u] & oth[x + 1u] : 1u;
            act = (here & CB_OCC) ? (full & 1u) ^ 1u : ((here >> 1) & fnz);
            cb[y * L + x] = (uint8_t)((here & (CB_OCC | CB_PHE)) | (act << 2));
        }
    }
}

/* The update of a picked cell c whose CB_ACT is set, drawing from s->rng,
 * with the cell bytes kept. Out of line (the loop below copies its
 * generator to s->rng and back around the call, so that its own copy stays
 * in registers). */
AJ_NOINLINE static void acting(sca_t *s, unsigned c)
{
    lat_t *lat = &s->lat;
    unsigned L = s->p.L, bi = c >= L ? c + LAT_WORDS * 64u - L : c;
    if (s->cell_byte[c] & CB_OCC) {
        int to = occupied_sparse(s, &s->rng, c, bi, flat_word(lat, LAT_OCC, bi), s->p.f != 0);
        if (to >= 0) {
            int x = (int)(c >= L ? c - L : c), tx = to >= (int)L ? to - (int)L : to;
            /* The cell left keeps its pheromone unless it evaporated. */
            s->cell_byte[c] = (uint8_t)(((flat_word(lat, LAT_PHE, bi) >> (bi % 64u)) & 1u) << 1);
            s->cell_byte[to] = (uint8_t)(CB_OCC | CB_PHE);
            cell_acts_around(s, (x < tx ? x : tx) - 1, (x < tx ? tx : x) + 1);
        }
    } else if (rng_bernoulli(&s->rng, s->p.f)) {
        *flat_at(lat, LAT_PHE, bi / 64u) &= ~((lat_word_t)1 << (bi % 64u));
        s->cell_byte[c] = 0;
    }
}

/* The updates of one MCS on a crowded lattice, as update() does them. Most
 * cells there cannot do anything when picked: particles with no free
 * candidate and empty cells without pheromone (or f = 0). The one test of
 * the common path is CB_ACT of the picked cell's byte, kept exact as the
 * lattice changes, so that the branch is mispredicted only about as often
 * as an update does something. */
AJ_HOT_INLINE void mcs_acting(sca_t *s, rng_t *rp, bool ahead)
{
    const uint8_t *cb = s->cell_byte;
    unsigned k, i, cells = s->cells, mask = s->cell_mask, L = s->p.L;
    rng_t r;
    if (!s->cell_act)
        sca_cells_make(s);
    sca_cells_check(s);
    for (i = 0; i < 4; i++)
        r.s[i] = rp->s[i];
    for (k = cells; k; k--) {
        unsigned c = ahead ? rng_below_ahead(&r, cells, mask) : rng_below_masked(&r, cells, mask);
        if (AJ_UNLIKELY(cb[c] & CB_ACT)) {
            for (i = 0; i < 4; i++)
                s->rng.s[i] = r.s[i];
            acting(s, c);
            for (i = 0; i < 4; i++)
                r.s[i] = s->rng.s[i];
        }
    }
    for (i = 0; i < 4; i++)
        rp->s[i] = r.s[i];
    sca_cells_seen(s, (L + 63u) / 64u);
}
#endif

#if LAT_WBITS == 8
/* Steps 3 and 4 of the move of the particle at (y, x) to (ty, tx), with
 * 8-bit words (AVR): 1 + its events. Apart from occupied8, so that the
 * picks that do not move (most, in a jam) do not pay for its registers. */
AJ_NOINLINE static unsigned move8(sca_t *s, int y, int x, int ty, int tx, bool right)
{
    unsigned ev = move_events(s, y, x, ty, tx, right);
    if (s->p.f) { /* step 4 for the cell the particle just left */
        lat_word_t *phe = &s->lat.w[LAT_PHE][y][WORD(x)];
        if ((*phe & BIT(x)) && rng_bernoulli(&s->rng, s->p.f))
            *phe &= (lat_word_t)~BIT(x);
    }
    return 1u + ev;
}

/* Steps 2-4 for the picked cell (y, x), which holds a particle, with 8-bit
 * words (AVR): 1 + its events when the particle moved, else 0. */
AJ_NOINLINE static unsigned occupied8(sca_t *s, int y, int x)
{
    lat_t *lat = &s->lat;
    int ty, tx;
    bool right = (lat->w[LAT_DIR][y][WORD(x)] & BIT(x)) != 0;
    if (!sca_pick_target(lat->w[LAT_OCC][y], lat->w[LAT_OCC][1 - y], y, x, right ? 1 : -1,
                         s->p.L, &ty, &tx))
        return 0;
    if (!rng_bernoulli(&s->rng, (lat->w[LAT_PHE][ty][WORD(tx)] & BIT(tx)) ? s->p.Q : s->p.q))
        return 0;
    return move8(s, y, x, ty, tx, right);
}

#if AJ_AVR_ASM
/* What sca_scan_avr_ reads and keeps (the offsets are the assembly's). */
typedef struct {
    uint16_t k;             /* 0: updates left in the MCS */
    uint16_t cells;         /* 2: 2L */
    uint16_t mask;          /* 4: the pick's mask */
    uint16_t L;             /* 6 */
    const uint8_t *occ0;    /* 8: lane 0's occupancy */
    uint16_t lane1;         /* 10: bytes from lane 0's words to lane 1's */
    uint16_t to_phe;        /* 12: bytes from a plane's word to LAT_PHE's */
    prob_t f;               /* 14 */
    uint8_t fmode;          /* 18: 0 f = 0, 1 draw for it, 2 f >= 1 (no draw) */
    rng_t *rng;             /* 19: the generator (s->rng) */
    prob_t Q, q;            /* 21, 25 */
    uint16_t to_dir;        /* 29: bytes from LAT_OCC's word to LAT_DIR's */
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

/* The updates of an MCS, ctx->k of them, in AVR assembly with the
 * generator's state in r2..r17 throughout. It picks cells as update() does
 * (rng_below_masked) and makes these updates itself: an empty cell's (step
 * 4: the draw and the pheromone's removal when f > 0), and a particle's
 * away from its word's edges and from x = L - 1 (step 2's candidates, and
 * the move's draw with Q or q). It calls sca_scan_hit_ (C) for each move
 * to make (drawn = 1) and for the particles it leaves to the C (drawn =
 * 0), with the state stored in ctx->rng around the call, so the C draws
 * from it. Its draws are xoshiro128** as in rng.c: a pick needs the
 * output's low 16 bits alone (rotl(5 s1, 7) 9 mod 2^16, from bytes m3, m0
 * and a bit of m1 of m = 5 s1), a Bernoulli draw (the subroutine at 50)
 * all 32, (u >> 1) < p; the state's step is the subroutine at 7, and a
 * copy of it in the pick. The column's word is x / 8 spelled in bytes
 * (x < 2048) and its bit 1 << (x % 8) made by three skips. Registers: Y
 * the context (kept by the C called), X k, Z the lattice's word, r22 the
 * bit; r1 is 0 throughout (the rotations' carry adds it). */
/* The state's step, in the pick and in the subroutine at 7: xoshiro128**'s
 * update of s0..s3 in r2..r17, t = s1 << 9 in r19..r21, s3's rotl 11 as a
 * byte move and three rotl 1. */
#define SCA_AVR_STATE_STEP \
    "mov r19, r6\n\t" \
    "mov r20, r7\n\t" \
    "mov r21, r8\n\t" \
    "lsl r19\n\t" \
    "rol r20\n\t" \
    "rol r21\n\t" \
    "eor r10, r2\n\t" \
    "eor r11, r3\n\t" \
    "eor r12, r4\n\t" \
    "eor r13, r5\n\t" \
    "eor r14, r6\n\t" \
    "eor r15, r7\n\t" \
    "eor r16, r8\n\t" \
    "eor r17, r9\n\t" \
    "eor r6, r10\n\t" \
    "eor r7, r11\n\t" \
    "eor r8, r12\n\t" \
    "eor r9, r13\n\t" \
    "eor r2, r14\n\t" \
    "eor r3, r15\n\t" \
    "eor r4, r16\n\t" \
    "eor r5, r17\n\t" \
    "eor r11, r19\n\t" \
    "eor r12, r20\n\t" \
    "eor r13, r21\n\t" \
    "mov r0, r17\n\t" \
    "mov r17, r16\n\t" \
    "mov r16, r15\n\t" \
    "mov r15, r14\n\t" \
    "mov r14, r0\n\t" \
    "lsl r14\n\t" \
    "rol r15\n\t" \
    "rol r16\n\t" \
    "rol r17\n\t" \
    "adc r14, r1\n\t" \
    "lsl r14\n\t" \
    "rol r15\n\t" \
    "rol r16\n\t" \
    "rol r17\n\t" \
    "adc r14, r1\n\t" \
    "lsl r14\n\t" \
    "rol r15\n\t" \
    "rol r16\n\t" \
    "rol r17\n\t" \
    "adc r14, r1\n\t"
void sca_scan_hit_(sca_scan_t *sc, uint16_t c);
void sca_scan_avr_(sca_scan_t *ctx);
__attribute__((naked, used)) void sca_scan_avr_(sca_scan_t *ctx __attribute__((unused)))
{
    __asm__ volatile(
        /* save the registers the C keeps, Y = ctx, the state in (20), X = k */
        "push r2\n\t"
        "push r3\n\t"
        "push r4\n\t"
        "push r5\n\t"
        "push r6\n\t"
        "push r7\n\t"
        "push r8\n\t"
        "push r9\n\t"
        "push r10\n\t"
        "push r11\n\t"
        "push r12\n\t"
        "push r13\n\t"
        "push r14\n\t"
        "push r15\n\t"
        "push r16\n\t"
        "push r17\n\t"
        "push r28\n\t"
        "push r29\n\t"
        "movw r28, r24\n\t"
        "rcall 20f\n\t"
        "ldd r26, Y+0\n\t"
        "ldd r27, Y+1\n\t"
        /* 1: an update, while k > 0; 2: the pick's draw, low 16 bits in r24:r25, and the
         * state's step (as at 7) */
        "1:\n\t"
        "mov r0, r26\n\t"
        "or r0, r27\n\t"
        "brne 2f\n\t"
        "rjmp 9f\n\t"
        "2:\n\t"
        "movw r18, r6\n\t"
        "movw r20, r8\n\t"
        "lsl r18\n\t"
        "rol r19\n\t"
        "rol r20\n\t"
        "rol r21\n\t"
        "lsl r18\n\t"
        "rol r19\n\t"
        "rol r20\n\t"
        "rol r21\n\t"
        "add r18, r6\n\t"
        "adc r19, r7\n\t"
        "adc r20, r8\n\t"
        "adc r21, r9\n\t"
        "mov r24, r21\n\t"
        "mov r25, r18\n\t"
        "bst r19, 0\n\t"
        "lsr r25\n\t"
        "ror r24\n\t"
        "bld r25, 7\n\t"
        "movw r22, r24\n\t"
        "lsl r22\n\t"
        "rol r23\n\t"
        "lsl r22\n\t"
        "rol r23\n\t"
        "lsl r22\n\t"
        "rol r23\n\t"
        "add r24, r22\n\t"
        "adc r25, r23\n\t"
        SCA_AVR_STATE_STEP
        /* c = draw & mask, redrawn while >= 2L; then lane and column x (r20:r21), Z = the
         * occupancy word, r22 = the bit */
        "ldd r18, Y+4\n\t"
        "ldd r19, Y+5\n\t"
        "and r24, r18\n\t"
        "and r25, r19\n\t"
        "ldd r18, Y+2\n\t"
        "ldd r19, Y+3\n\t"
        "cp r24, r18\n\t"
        "cpc r25, r19\n\t"
        "brlo 14f\n\t"
        "rjmp 2b\n\t"
        "14:\n\t"
        "sbiw r26, 1\n\t"
        "ldd r18, Y+6\n\t"
        "ldd r19, Y+7\n\t"
        "ldd r30, Y+8\n\t"
        "ldd r31, Y+9\n\t"
        "movw r20, r24\n\t"
        "cp r24, r18\n\t"
        "cpc r25, r19\n\t"
        "brlo 3f\n\t"
        "sub r20, r18\n\t"
        "sbc r21, r19\n\t"
        "ldd r18, Y+10\n\t"
        "ldd r19, Y+11\n\t"
        "add r30, r18\n\t"
        "adc r31, r19\n\t"
        "3:\n\t"
        "mov r22, r20\n\t"
        "lsr r22\n\t"
        "lsr r22\n\t"
        "lsr r22\n\t"
        "mov r23, r21\n\t"
        "swap r23\n\t"
        "lsl r23\n\t"
        "andi r23, 0xE0\n\t"
        "or r22, r23\n\t"
        "add r30, r22\n\t"
        "adc r31, r1\n\t"
        "ldi r22, 1\n\t"
        "sbrc r20, 1\n\t"
        "ldi r22, 4\n\t"
        "sbrc r20, 0\n\t"
        "lsl r22\n\t"
        "sbrc r20, 2\n\t"
        "swap r22\n\t"
        "ld r23, Z\n\t"
        "and r23, r22\n\t"
        "breq 11f\n\t"
        "rjmp 10f\n\t"
        "11:\n\t"
        /* an empty cell: step 4 when f > 0 and it holds pheromone (fmode 2: f >= 1, no draw) */
        "ldd r23, Y+18\n\t"
        "tst r23\n\t"
        "brne 12f\n\t"
        "rjmp 1b\n\t"
        "12:\n\t"
        "ldd r18, Y+12\n\t"
        "ldd r19, Y+13\n\t"
        "add r30, r18\n\t"
        "adc r31, r19\n\t"
        "ld r18, Z\n\t"
        "and r18, r22\n\t"
        "brne 13f\n\t"
        "rjmp 1b\n\t"
        "13:\n\t"
        "cpi r23, 2\n\t"
        "breq 5f\n\t"
        "std Y+0, r26\n\t"
        "std Y+1, r27\n\t"
        "movw r26, r28\n\t"
        "adiw r26, 14\n\t"
        "rcall 50f\n\t"
        "ldd r26, Y+0\n\t"
        "ldd r27, Y+1\n\t"
        "brts 5f\n\t"
        "rjmp 1b\n\t"
        "5:\n\t"
        "ld r18, Z\n\t"
        "com r22\n\t"
        "and r18, r22\n\t"
        "st Z, r18\n\t"
        "rjmp 1b\n\t"
        /* 10: a particle. At a word's edge, at x = L - 1, or with Q or q 0 or 1 (fast = 0):
         * all of it in C (sca_scan_hit_, drawn = 0) */
        "10:\n\t"
        "std Y+0, r26\n\t"
        "std Y+1, r27\n\t"
        "std Y+33, r24\n\t"
        "std Y+34, r25\n\t"
        "ldd r18, Y+36\n\t"
        "tst r18\n\t"
        "breq 30f\n\t"
        "cpi r22, 1\n\t"
        "breq 30f\n\t"
        "cpi r22, 0x80\n\t"
        "breq 30f\n\t"
        "ldd r18, Y+31\n\t"
        "ldd r19, Y+32\n\t"
        "cp r20, r18\n\t"
        "cpc r21, r19\n\t"
        "brne 34f\n\t"
        "30:\n\t"
        "std Y+35, r1\n\t"
        "rcall 21f\n\t"
        "movw r22, r24\n\t"
        "movw r24, r28\n\t"
        "call sca_scan_hit_\n\t"
        "rcall 20f\n\t"
        "ldd r26, Y+0\n\t"
        "ldd r27, Y+1\n\t"
        "rjmp 1b\n\t"
        "34:\n\t"
        /* r23 = its lane's word, X = the other lane's word and r21 its byte, r0 = the
         * direction word */
        "ld r23, Z\n\t"
        "movw r26, r30\n\t"
        "ldd r18, Y+10\n\t"
        "ldd r19, Y+11\n\t"
        "ldd r20, Y+6\n\t"
        "ldd r21, Y+7\n\t"
        "cp r24, r20\n\t"
        "cpc r25, r21\n\t"
        "brsh 31f\n\t"
        "add r26, r18\n\t"
        "adc r27, r19\n\t"
        "rjmp 32f\n\t"
        "31:\n\t"
        "sub r26, r18\n\t"
        "sbc r27, r19\n\t"
        "32:\n\t"
        "ld r21, X\n\t"
        "ldd r18, Y+29\n\t"
        "ldd r19, Y+30\n\t"
        "add r30, r18\n\t"
        "adc r31, r19\n\t"
        "ld r0, Z\n\t"
        "sub r30, r18\n\t"
        "sbc r31, r19\n\t"
        /* r19 = the forward column's bit, r20 = the backward one's (x + d, x - d); ctx->right */
        "mov r19, r22\n\t"
        "lsl r19\n\t"
        "mov r20, r22\n\t"
        "lsr r20\n\t"
        "and r0, r22\n\t"
        "std Y+37, r0\n\t"
        "brne 33f\n\t"
        "mov r18, r19\n\t"
        "mov r19, r20\n\t"
        "mov r20, r18\n\t"
        "33:\n\t"
        /* step 2's candidates in order: the first free one is the target (r18 = 1 + its place
         * in the order), Z its word, r19 its bit */
        "ldi r18, 1\n\t"
        "mov r0, r23\n\t"
        "and r0, r19\n\t"
        "breq 45f\n\t"
        "ldi r18, 2\n\t"
        "mov r0, r21\n\t"
        "and r0, r19\n\t"
        "breq 41f\n\t"
        "ldi r18, 3\n\t"
        "mov r0, r21\n\t"
        "and r0, r22\n\t"
        "breq 42f\n\t"
        "ldi r18, 4\n\t"
        "mov r0, r21\n\t"
        "and r0, r20\n\t"
        "breq 43f\n\t"
        "ldi r18, 5\n\t"
        "mov r0, r23\n\t"
        "and r0, r20\n\t"
        "breq 44f\n\t"
        "rjmp 39f\n\t"
        "41:\n\t"
        "movw r30, r26\n\t"
        "rjmp 45f\n\t"
        "42:\n\t"
        "movw r30, r26\n\t"
        "mov r19, r22\n\t"
        "rjmp 45f\n\t"
        "43:\n\t"
        "movw r30, r26\n\t"
        "44:\n\t"
        "mov r19, r20\n\t"
        /* 45: the move's draw, with Q if the target holds pheromone, else q; the move in C
         * (sca_scan_hit_, drawn = 1 + the target's place) */
        "45:\n\t"
        "std Y+35, r18\n\t"
        "ldd r20, Y+12\n\t"
        "ldd r21, Y+13\n\t"
        "add r30, r20\n\t"
        "adc r31, r21\n\t"
        "ld r0, Z\n\t"
        "movw r26, r28\n\t"
        "adiw r26, 21\n\t"
        "and r0, r19\n\t"
        "brne 46f\n\t"
        "adiw r26, 4\n\t"
        "46:\n\t"
        "rcall 50f\n\t"
        "brtc 39f\n\t"
        "rcall 21f\n\t"
        "ldd r22, Y+33\n\t"
        "ldd r23, Y+34\n\t"
        "movw r24, r28\n\t"
        "call sca_scan_hit_\n\t"
        "rcall 20f\n\t"
        "39:\n\t"
        "ldd r26, Y+0\n\t"
        "ldd r27, Y+1\n\t"
        "rjmp 1b\n\t"
        /* 50: a Bernoulli draw, p at X: T = (u >> 1) < p, then the state's step */
        "50:\n\t"
        "movw r18, r6\n\t"
        "movw r20, r8\n\t"
        "lsl r18\n\t"
        "rol r19\n\t"
        "rol r20\n\t"
        "rol r21\n\t"
        "lsl r18\n\t"
        "rol r19\n\t"
        "rol r20\n\t"
        "rol r21\n\t"
        "add r18, r6\n\t"
        "adc r19, r7\n\t"
        "adc r20, r8\n\t"
        "adc r21, r9\n\t"
        "mov r24, r21\n\t"
        "mov r25, r18\n\t"
        "mov r23, r19\n\t"
        "mov r0, r20\n\t"
        "bst r24, 0\n\t"
        "lsr r0\n\t"
        "ror r23\n\t"
        "ror r25\n\t"
        "ror r24\n\t"
        "bld r0, 7\n\t"
        "movw r18, r24\n\t"
        "mov r20, r23\n\t"
        "mov r21, r0\n\t"
        "lsl r18\n\t"
        "rol r19\n\t"
        "rol r20\n\t"
        "rol r21\n\t"
        "lsl r18\n\t"
        "rol r19\n\t"
        "rol r20\n\t"
        "rol r21\n\t"
        "lsl r18\n\t"
        "rol r19\n\t"
        "rol r20\n\t"
        "rol r21\n\t"
        "add r18, r24\n\t"
        "adc r19, r25\n\t"
        "adc r20, r23\n\t"
        "adc r21, r0\n\t"
        "lsr r21\n\t"
        "ror r20\n\t"
        "ror r19\n\t"
        "ror r18\n\t"
        "ld r24, X+\n\t"
        "ld r25, X+\n\t"
        "ld r23, X+\n\t"
        "ld r0, X\n\t"
        "clt\n\t"
        "cp r18, r24\n\t"
        "cpc r19, r25\n\t"
        "cpc r20, r23\n\t"
        "cpc r21, r0\n\t"
        "brsh 7f\n\t"
        "set\n\t"
        /* 7: xoshiro128**'s state update, t = s1 << 9 in r19..r21, s3's rotl 11 as a byte move
         * and three rotl 1 */
        "7:\n\t"
        SCA_AVR_STATE_STEP
        "ret\n\t"
        /* 9: k = 0: the state out, the registers back */
        "9:\n\t"
        "std Y+0, r26\n\t"
        "std Y+1, r27\n\t"
        "rcall 21f\n\t"
        "clr r1\n\t"
        "pop r29\n\t"
        "pop r28\n\t"
        "pop r17\n\t"
        "pop r16\n\t"
        "pop r15\n\t"
        "pop r14\n\t"
        "pop r13\n\t"
        "pop r12\n\t"
        "pop r11\n\t"
        "pop r10\n\t"
        "pop r9\n\t"
        "pop r8\n\t"
        "pop r7\n\t"
        "pop r6\n\t"
        "pop r5\n\t"
        "pop r4\n\t"
        "pop r3\n\t"
        "pop r2\n\t"
        "ret\n\t"
        /* 20: the state in from ctx->rng; 21: out to it */
        "20:\n\t"
        "ldd r30, Y+19\n\t"
        "ldd r31, Y+20\n\t"
        "ld r2, Z+\n\t"
        "ld r3, Z+\n\t"
        "ld r4, Z+\n\t"
        "ld r5, Z+\n\t"
        "ld r6, Z+\n\t"
        "ld r7, Z+\n\t"
        "ld r8, Z+\n\t"
        "ld r9, Z+\n\t"
        "ld r10, Z+\n\t"
        "ld r11, Z+\n\t"
        "ld r12, Z+\n\t"
        "ld r13, Z+\n\t"
        "ld r14, Z+\n\t"
        "ld r15, Z+\n\t"
        "ld r16, Z+\n\t"
        "ld r17, Z+\n\t"
        "ret\n\t"
        "21:\n\t"
        "ldd r30, Y+19\n\t"
        "ldd r31, Y+20\n\t"
        "st Z+, r2\n\t"
        "st Z+, r3\n\t"
        "st Z+, r4\n\t"
        "st Z+, r5\n\t"
        "st Z+, r6\n\t"
        "st Z+, r7\n\t"
        "st Z+, r8\n\t"
        "st Z+, r9\n\t"
        "st Z+, r10\n\t"
        "st Z+, r11\n\t"
        "st Z+, r12\n\t"
        "st Z+, r13\n\t"
        "st Z+, r14\n\t"
        "st Z+, r15\n\t"
        "st Z+, r16\n\t"
        "st Z+, r17\n\t"
        "ret\n\t"
    );
}

/* The update of a picked cell c that holds a particle, called from
 * sca_scan_avr_ (the generator's state in s->rng meanwhile): occupied8, its
 * move and events counted in 16 bits (2L <= 65534 updates). */
__attribute__((used)) void sca_scan_hit_(sca_scan_t *sc, uint16_t c)
{
    sca_t *s = sc->s;
    uint16_t L = s->p.L;
    int y = c >= L, x = (int)(y ? c - L : c);
    unsigned ev;
    if (sc->drawn) { /* the target (all inside: x is not 0 or L - 1), its draw made */
        uint8_t k = (uint8_t)(sc->drawn - 1u); /* forward, diagonally, side, ..., backward */
        bool right = sc->right != 0;
        int step = (k < 2u) - (k > 2u);
        ev = move8(s, y, x, y ^ ((k & 3u) != 0), right ? x + step : x - step, right);
    } else {
        ev = occupied8(s, y, x);
    }
    if (ev) {
        sc->moves++;
        sc->flux += (ev - 1u) & EV_FLUX;
        sc->leaving += (ev - 1u) >> 1;
    }
}

/* An MCS's updates with 8-bit words on AVR: the assembly above, calling
 * sca_scan_hit_ for each particle picked; the moves and events added to
 * the 64-bit totals at the end. */
static void mcs_updates8(sca_t *s)
{
    lat_t *lat = &s->lat;
    sca_scan_t sc;
    sc.k = s->cells;
    sc.cells = s->cells;
    sc.mask = s->cell_mask;
    sc.L = s->p.L;
    sc.occ0 = lat->w[LAT_OCC][0];
    sc.lane1 = (uint16_t)(lat->w[LAT_OCC][1] - lat->w[LAT_OCC][0]);
    sc.to_phe = (uint16_t)(lat->w[LAT_PHE][0] - lat->w[LAT_OCC][0]);
    sc.f = s->p.f;
    sc.fmode = (uint8_t)(s->p.f == 0 ? 0 : s->p.f >= RNG_PROB_ONE ? 2 : 1);
    sc.rng = &s->rng;
    sc.Q = s->p.Q;
    sc.q = s->p.q;
    sc.to_dir = (uint16_t)(lat->w[LAT_DIR][0] - lat->w[LAT_OCC][0]);
    sc.L1 = (uint16_t)(s->p.L - 1u);
    sc.fast = (uint8_t)(s->p.Q && s->p.q && s->p.Q < RNG_PROB_ONE && s->p.q < RNG_PROB_ONE);
    sc.s = s;
    sc.moves = sc.flux = sc.leaving = 0;
    sca_scan_avr_(&sc);
    sca_u64_add(&s->c.moves, sc.moves);
    sca_u64_add(&s->c.flux_events, sc.flux);
    sca_u64_add(&s->c.leaving_events, sc.leaving);
}
#else
/* An MCS's updates with 8-bit words (AVR), as update() makes them: the
 * pick spelled in bytes, and the moves and events counted in 16 bits
 * (2L <= 65534 updates) and added to the 64-bit totals at the end. */
static void mcs_updates8(sca_t *s)
{
    lat_t *lat = &s->lat;
    const uint16_t cells = s->cells, mask = s->cell_mask, L = s->p.L;
    const bool with_f = s->p.f != 0;
    uint16_t k, moves = 0, flux = 0, leaving = 0;
    for (k = cells; k; k--) {
        uint16_t c;
        uint8_t y = 0, b, wi;
        const uint8_t *occ = lat->w[LAT_OCC][0];
        do
            c = (uint16_t)rng_next(&s->rng) & mask;
        while (c >= cells);
        if (c >= L) {
            c -= L;
            y = 1;
            occ = lat->w[LAT_OCC][1];
        }
        wi = LAT_WORD(c);
        b = lat_bit_mask[c & 7u];
        if (AJ_UNLIKELY(occ[wi] & b)) {
            unsigned ev = occupied8(s, y, (int)c);
            if (ev) {
                moves++;
                flux += (ev - 1u) & EV_FLUX;
                leaving += (ev - 1u) >> 1;
            }
        } else if (with_f) {
            uint8_t *phe = &lat->w[LAT_PHE][y][wi];
            if ((*phe & b) && rng_bernoulli(&s->rng, s->p.f))
                *phe &= (uint8_t)~b;
        }
    }
    sca_u64_add(&s->c.moves, moves);
    sca_u64_add(&s->c.flux_events, flux);
    sca_u64_add(&s->c.leaving_events, leaving);
}
#endif
#endif

void sca_mcs_updates(sca_t *s)
{
#if LAT_WBITS == 8
    mcs_updates8(s); /* from s->rng itself: the generator is a call there */
#else
    rng_t r;
    unsigned k;
    for (k = 0; k < 4; k++)
        r.s[k] = s->rng.s[k];
#if LAT_WBITS == 64
    /* The crowded loop is made twice, for either way of picking (rng.h: the
     * same draws), so that the choice is not made per update; it is the loop
     * of the small pbc lattices, where many picks are refused. The sparse
     * loops keep the plain pick: a second copy of them made the common
     * L = 500 loop 11% slower (code layout; instructions +0.5%). */
    if (s->p.N * 4u >= s->cells)
        mcs_acting(s, &r, rng_ahead_pays(s->cells, s->cell_mask));
    else if (s->p.f)
        mcs_sparse(s, &r, true);
    else
        mcs_sparse(s, &r, false);
#else
    for (k = 0; k < s->cells; k++)
        update(s, &r, s->cells, s->cell_mask, s->p.L, s->p.f);
#endif
    for (k = 0; k < 4; k++)
        s->rng.s[k] = r.s[k];
#endif
}

void sca_mcs(sca_t *s)
{
    sca_mcs_updates(s);
    sca_mcs_end(s);
}
