/* sca.c - the SCA's rules, update by update, and the MCS loops that inline
 * them (the host's fast paths among them). With 8-bit words (AVR) the MCS's
 * loop is sca_avr.c's (its assembly in sca_avr_scan.c); step 3 of a move,
 * which both use, is sca_impl.h's sca_move_events. Parameters, placement,
 * counts and the snapshot are in sca_state.c; the host's byte-per-cell
 * mirror is made in sca_cells.c. */
#include "sca/sca.h"
#include "sca/sca_impl.h"

/* Word and bit of column x in a plane. */
#define WORD(x) LATTICE_WORD(x)
#define BIT(x) LATTICE_BIT(x)

/* Step 3 of a move that happens, its events counted in s->c. Kept out of
 * line: most updates do not move, and the common path stays small. */
static void move(sca_t *s, int y, int x, int ty, int tx, bool right)
{
    unsigned ev = sca_move_events(s, y, x, ty, tx, right);
    s->c.moves++;
    if (ev & EV_FLUX)
        s->c.flux_events++;
    if (ev & EV_LEAVE)
        s->c.leaving_events++;
#ifdef EV_JOIN
    if (ev & EV_JOIN)
        s->c.joining_events++;
#endif
}

/* Lane 0 or 1 of a plane, chosen by a mask (0 or all ones): an offset, not
 * a branch, which would be mispredicted on half of the updates. */
static inline lattice_word_t *lane_of(lattice_t *lat, int plane, unsigned lane1)
{
    return (lattice_word_t *)(void *)((char *)lat->w[plane] +
                                  (lane1 & (unsigned)sizeof lat->w[plane][0]));
}

/* Step 4 for the cell (lane mask lane1, column x), now empty. */
AJ_HOT_INLINE void evaporate(lattice_t *lat, rng_t *r, unsigned lane1, unsigned x, prob_t f)
{
    lattice_word_t *phe = lane_of(lat, LATTICE_PHE, lane1);
    if (((phe[WORD(x)] >> (x % LATTICE_WBITS)) & 1u) && rng_bernoulli(r, f))
        phe[WORD(x)] &= (lattice_word_t)~BIT(x);
}


/* Steps 2-4 for the picked cell (lane mask lane1, column x), which holds a
 * particle. */
AJ_HOT_INLINE int occupied(sca_t *s, rng_t *r, unsigned lane1, unsigned x, unsigned L)
{
    lattice_t *lat = &s->lat;
    int y = (int)(lane1 & 1u), ty, tx;
    bool right = (lat->w[LATTICE_DIR][y][WORD(x)] & BIT(x)) != 0;
    if (!sca_pick_target(lat->w[LATTICE_OCC][y], lat->w[LATTICE_OCC][1 - y], y, (int)x, right ? 1 : -1,
                     (int)L, &ty, &tx))
        return -1;
    if (!rng_bernoulli(r, (lat->w[LATTICE_PHE][ty][WORD(tx)] & BIT(tx)) ? s->p.Q : s->p.q))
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
    lattice_t *lat = &s->lat;
    unsigned c = rng_below_masked(r, cells, mask);
    unsigned lane1 = 0u - (unsigned)(c >= L); /* all ones for lane 1 */
    unsigned x = c - (L & lane1);

    if (AJ_UNLIKELY((lane_of(lat, LATTICE_OCC, lane1)[WORD(x)] >> (x % LATTICE_WBITS)) & 1u))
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
    move(s, y, x, ty, tx, (s->lat.w[LATTICE_DIR][y][WORD(x)] & BIT(x)) != 0);
}

#if LATTICE_WBITS == 64
/* Word i of a plane's two lanes seen as one array (lane 1's column x is
 * bit LATTICE_WORDS * 64 + x): the lane costs an add, not a select. */
static inline lattice_word_t *flat_at(lattice_t *lat, int plane, unsigned i)
{
    return (lattice_word_t *)(void *)((char *)lat->w[plane] + i * sizeof(lattice_word_t));
}

static inline lattice_word_t flat_word(lattice_t *lat, int plane, unsigned bi)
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
AJ_HOT_INLINE int occupied_sparse(sca_t *s, rng_t *r, unsigned c, unsigned bi, lattice_word_t ow,
                                  bool with_f)
{
    lattice_t *lat = &s->lat;
    unsigned L = s->p.L, lane1 = 0u - (unsigned)(c >= L), x = c - (L & lane1);
    unsigned fi = bi / 64u, j = bi % 64u; /* the word in the flat view, the bit */
    lattice_word_t *own = flat_at(lat, LATTICE_OCC, fi), *dir = flat_at(lat, LATTICE_DIR, fi);
    /* Bits j - 1 .. j + 1 in the word; the target neither column 0 nor L-1. */
    if (AJ_LIKELY(j - 1u <= 61u && x >= 2u && x + 3u <= L)) {
        lattice_word_t dw = *dir;
        unsigned right = (unsigned)(dw >> j) & 1u, fj = right ? j + 1u : j - 1u;
        if (AJ_LIKELY(!((ow >> fj) & 1u))) {
            lattice_word_t *phe = flat_at(lat, LATTICE_PHE, fi);
            lattice_word_t tw = *flat_at(lat, LATTICE_OCC, lane1 ? fi - LATTICE_WORDS : fi + LATTICE_WORDS);
            lattice_word_t xb = (lattice_word_t)1 << j, fb = (lattice_word_t)1 << fj;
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
             * cluster_pbc_quiet says). All without branches: each would be
             * mispredicted often. */
            {
                unsigned near = (unsigned)(lo - 4u <= 54u), at = near ? lo : 4u;
                lattice_word_t occ = ow | tw;
                lattice_word_t win = (occ >> (at - 2u)) & 63u, both = ((ow & tw) >> (at - 2u)) & 63u;
                unsigned lone = (unsigned)!(win & (win - 1u)) & (unsigned)!both;
                unsigned walled = (unsigned)!((occ >> (at - 4u)) & 0x303u);
                unsigned n = pop6[win] + pop6[both];
                unsigned quiet = lone | (walled & cluster_pbc_few(&s->pbc, base + (int)at - 2,
                                                             base + (int)at + 3, n));
                unsigned change = (unsigned)!(tw & xb) | (unsigned)!(tw & fb);
                if (change & ((near & quiet) ^ 1u)) {
                    bool inside = cluster_pbc_contains(&s->pbc, x0);
                    cluster_pbc_update(lat, &s->pbc, x0 < fx ? x0 : fx, x0 < fx ? fx : x0);
                    if (inside && !cluster_pbc_contains(&s->pbc, fx))
                        s->c.leaving_events++;
#ifdef EV_JOIN
                    else if (!inside && cluster_pbc_contains(&s->pbc, fx))
                        s->c.joining_events++;
#endif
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
    lattice_t *lat = &s->lat;
    unsigned L = s->p.L, bi = c >= L ? c + LATTICE_WORDS * 64u - L : c;
    int to = occupied_sparse(s, &s->rng, c, bi, flat_word(lat, LATTICE_OCC, bi), with_f);
    if (to >= 0) {
        /* The cell left keeps its pheromone unless it evaporated. */
        s->cell_byte[c] = (uint8_t)(((flat_word(lat, LATTICE_PHE, bi) >> (bi % 64u)) & 1u) << 1);
        s->cell_byte[to] = (uint8_t)(CB_OCC | CB_PHE);
    }
}

/* The same, inline, drawing from r (with f > 0). */
AJ_HOT_INLINE void occupied_in(sca_t *s, rng_t *r, unsigned c)
{
    lattice_t *lat = &s->lat;
    unsigned L = s->p.L, bi = c >= L ? c + LATTICE_WORDS * 64u - L : c;
    int to = occupied_sparse(s, r, c, bi, flat_word(lat, LATTICE_OCC, bi), true);
    if (to >= 0) {
        s->cell_byte[c] = (uint8_t)(((flat_word(lat, LATTICE_PHE, bi) >> (bi % 64u)) & 1u) << 1);
        s->cell_byte[to] = (uint8_t)(CB_OCC | CB_PHE);
    }
}

AJ_HOT_INLINE void mcs_sparse(sca_t *s, rng_t *rp, bool with_f)
{
    lattice_t *lat = &s->lat;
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
            unsigned bi = c >= L ? c + LATTICE_WORDS * 64u - L : c;
            *flat_at(lat, LATTICE_PHE, bi / 64u) &= ~((lattice_word_t)1 << (bi % 64u));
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
    uint8_t *c0 = s->cell_byte, *c1 = s->cell_byte + s->p.L;
    unsigned x, L = s->p.L, fnz = s->p.f != 0, full_prev, full_here;
    if (x0 < 0)
        x0 = 0;
    if (x1 >= (int)L)
        x1 = (int)L - 1;
    /* full_prev, full_here: whether columns x - 1 and x hold two particles
     * (outside counts as full); the bytes' CB_ACT bits, the only ones
     * written, are not read. */
    full_prev = x0 > 0 ? c0[x0 - 1] & c1[x0 - 1] & CB_OCC : 1u;
    full_here = c0[x0] & c1[x0] & CB_OCC;
    for (x = (unsigned)x0; x <= (unsigned)x1; x++) {
        unsigned a = c0[x], b = c1[x], o0 = a & CB_OCC, o1 = b & CB_OCC;
        unsigned full_next = x + 1u < L ? c0[x + 1u] & c1[x + 1u] & CB_OCC : 1u;
        unsigned sides = full_prev & full_next;
        /* Step 2's candidates: the other five cells of columns x-1 .. x+1,
         * whatever the direction; an empty cell acts when f can take its
         * pheromone. */
        unsigned act0 = (o0 & ((o1 & sides) ^ 1u)) | ((o0 ^ 1u) & (a >> 1) & fnz);
        unsigned act1 = (o1 & ((o0 & sides) ^ 1u)) | ((o1 ^ 1u) & (b >> 1) & fnz);
        c0[x] = (uint8_t)((a & (CB_OCC | CB_PHE)) | (act0 << 2));
        c1[x] = (uint8_t)((b & (CB_OCC | CB_PHE)) | (act1 << 2));
        full_prev = full_here;
        full_here = full_next;
    }
}

/* The update of a picked cell c whose CB_ACT is set, drawing from s->rng,
 * with the cell bytes kept. Out of line (the loop below copies its
 * generator to s->rng and back around the call, so that its own copy stays
 * in registers). */
AJ_NOINLINE static void acting(sca_t *s, unsigned c)
{
    lattice_t *lat = &s->lat;
    unsigned L = s->p.L, bi = c >= L ? c + LATTICE_WORDS * 64u - L : c;
    if (s->cell_byte[c] & CB_OCC) {
        int to = occupied_sparse(s, &s->rng, c, bi, flat_word(lat, LATTICE_OCC, bi), s->p.f != 0);
        if (to >= 0) {
            int x = (int)(c >= L ? c - L : c), tx = to >= (int)L ? to - (int)L : to;
            /* The cell left keeps its pheromone unless it evaporated. */
            s->cell_byte[c] = (uint8_t)(((flat_word(lat, LATTICE_PHE, bi) >> (bi % 64u)) & 1u) << 1);
            s->cell_byte[to] = (uint8_t)(CB_OCC | CB_PHE);
            cell_acts_around(s, (x < tx ? x : tx) - 1, (x < tx ? tx : x) + 1);
        }
    } else if (rng_bernoulli(&s->rng, s->p.f)) {
        *flat_at(lat, LATTICE_PHE, bi / 64u) &= ~((lattice_word_t)1 << (bi % 64u));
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

void sca_mcs_updates(sca_t *s)
{
#if LATTICE_WBITS == 8
    sca_mcs_updates8(s); /* sca_avr.c: from s->rng itself, the generator a call there */
#else
    rng_t r;
    unsigned k;
    for (k = 0; k < 4; k++)
        r.s[k] = s->rng.s[k];
#if LATTICE_WBITS == 64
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
