/* sca_avr.c - the sequential engine's MCS with 8-bit lattice words (AVR,
 * the uno): sca_mcs_updates8, which drives the assembly of sca_avr_scan.c,
 * the C it calls for the particles picked (sca_scan_hit_: occupied8,
 * move8), the PBC tracker's shortcut after a move (sca_quiet8), and the
 * same loop in C where AJ_AVR_ASM is 0. The same chain, draws and bytes as
 * sca.c's update(); sca_mcs_updates (sca.c) calls it. */
#include "sca/sca.h"
#include "sca/sca_impl.h"

#if LATTICE_WBITS == 8
/* Word and bit of column x in a plane. */
#define WORD(x) LATTICE_WORD(x)
#define BIT(x) LATTICE_BIT(x)

/* Whether the tracker is left as it is by a move between columns lo and
 * lo + 1 that changed which columns are occupied, as cluster_pbc_update would
 * leave it (false: not known, call it). With 8-bit words (AVR), where that
 * call costs over a thousand cycles: the columns lo - 4 .. lo + 5 after the
 * move, as bits 0 .. 9. The mover alone in lo - 2 .. lo + 3 (its run is
 * itself before and after: no cluster changed), or double gaps at lo - 4
 * and lo + 4 keeping every run that can have changed inside lo - 2 ..
 * lo + 3 with too few particles to matter (cluster_pbc_few): quiet. Near the
 * lattice's ends the call is made. */
bool sca_quiet8(const sca_t *s, int lo)
{
    const uint8_t *a = s->lat.w[LATTICE_OCC][0], *b = s->lat.w[LATTICE_OCC][1];
    unsigned base = (unsigned)(lo - 4), wb = base / 8u, j = base % 8u;
    uint16_t col, both;
    uint8_t win, two;
    if (lo < 4 || (base + 9u) / 8u >= LATTICE_WORDS)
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
           cluster_pbc_few(&s->pbc, lo - 2, lo + 3, lattice_popcount(win) + lattice_popcount(two));
}

/* Steps 3 and 4 of the move of the particle at (y, x) to (ty, tx), with
 * 8-bit words (AVR): 1 + its events. Apart from occupied8, so that the
 * picks that do not move (most, in a jam) do not pay for its registers. */
AJ_NOINLINE static unsigned move8(sca_t *s, int y, int x, int ty, int tx, bool right)
{
    unsigned ev = sca_move_events(s, y, x, ty, tx, right);
    if (s->p.f) { /* step 4 for the cell the particle just left */
        lattice_word_t *phe = &s->lat.w[LATTICE_PHE][y][WORD(x)];
        if ((*phe & BIT(x)) && rng_bernoulli(&s->rng, s->p.f))
            *phe &= (lattice_word_t)~BIT(x);
    }
    return 1u + ev;
}

/* Steps 2-4 for the picked cell (y, x), which holds a particle, with 8-bit
 * words (AVR): 1 + its events when the particle moved, else 0. */
AJ_NOINLINE static unsigned occupied8(sca_t *s, int y, int x)
{
    lattice_t *lat = &s->lat;
    int ty, tx;
    bool right = (lat->w[LATTICE_DIR][y][WORD(x)] & BIT(x)) != 0;
    if (!sca_pick_target(lat->w[LATTICE_OCC][y], lat->w[LATTICE_OCC][1 - y], y, x, right ? 1 : -1,
                         s->p.L, &ty, &tx))
        return 0;
    if (!rng_bernoulli(&s->rng, (lat->w[LATTICE_PHE][ty][WORD(tx)] & BIT(tx)) ? s->p.Q : s->p.q))
        return 0;
    return move8(s, y, x, ty, tx, right);
}

#if AJ_AVR_ASM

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

/* An MCS's updates with 8-bit words on AVR: the assembly (sca_avr_scan.c), calling
 * sca_scan_hit_ for each particle picked; the moves and events added to
 * the 64-bit totals at the end. */
void sca_mcs_updates8(sca_t *s)
{
    lattice_t *lat = &s->lat;
    sca_scan_t sc;
    sc.k = s->cells;
    sc.cells = s->cells;
    sc.mask = s->cell_mask;
    sc.L = s->p.L;
    sc.occ0 = lat->w[LATTICE_OCC][0];
    sc.lane1 = (uint16_t)(lat->w[LATTICE_OCC][1] - lat->w[LATTICE_OCC][0]);
    sc.to_phe = (uint16_t)(lat->w[LATTICE_PHE][0] - lat->w[LATTICE_OCC][0]);
    sc.f = s->p.f;
    sc.fmode = (uint8_t)(s->p.f == 0 ? 0 : s->p.f >= RNG_PROB_ONE ? 2 : 1);
    sc.rng = &s->rng;
    sc.Q = s->p.Q;
    sc.q = s->p.q;
    sc.to_dir = (uint16_t)(lat->w[LATTICE_DIR][0] - lat->w[LATTICE_OCC][0]);
    sc.L1 = (uint16_t)(s->p.L - 1u);
    sc.fast = (uint8_t)(s->p.Q && s->p.q && s->p.Q < RNG_PROB_ONE && s->p.q < RNG_PROB_ONE);
    sc.s = s;
    sc.moves = sc.flux = sc.leaving = 0;
    sca_scan_avr_(&sc);
    u64_add32(&s->c.moves, sc.moves);
    u64_add32(&s->c.flux_events, sc.flux);
    u64_add32(&s->c.leaving_events, sc.leaving);
}
#else
/* An MCS's updates with 8-bit words (AVR), as update() makes them: the
 * pick spelled in bytes, and the moves and events counted in 16 bits
 * (2L <= 65534 updates) and added to the 64-bit totals at the end. */
void sca_mcs_updates8(sca_t *s)
{
    lattice_t *lat = &s->lat;
    const uint16_t cells = s->cells, mask = s->cell_mask, L = s->p.L;
    const bool with_f = s->p.f != 0;
    uint16_t k, moves = 0, flux = 0, leaving = 0;
    for (k = cells; k; k--) {
        uint16_t c;
        uint8_t y = 0, b, wi;
        const uint8_t *occ = lat->w[LATTICE_OCC][0];
        do
            c = (uint16_t)rng_next(&s->rng) & mask;
        while (c >= cells);
        if (c >= L) {
            c -= L;
            y = 1;
            occ = lat->w[LATTICE_OCC][1];
        }
        wi = LATTICE_WORD(c);
        b = lattice_bit_mask[c & 7u];
        if (AJ_UNLIKELY(occ[wi] & b)) {
            unsigned ev = occupied8(s, y, (int)c);
            if (ev) {
                moves++;
                flux += (ev - 1u) & EV_FLUX;
                leaving += (ev - 1u) >> 1;
            }
        } else if (with_f) {
            uint8_t *phe = &lat->w[LATTICE_PHE][y][wi];
            if ((*phe & b) && rng_bernoulli(&s->rng, s->p.f))
                *phe &= (uint8_t)~b;
        }
    }
    u64_add32(&s->c.moves, moves);
    u64_add32(&s->c.flux_events, flux);
    u64_add32(&s->c.leaving_events, leaving);
}
#endif
#endif
