/* multispin_pick.h - the cells an update of the multispin engine picks:
 * each lane's from its own xoshiro128** stream (multispin.h), as where
 * its words are and masks of the lanes at the ends. Only multispin.c
 * includes it. */
#ifndef MULTISPIN_PICK_H
#define MULTISPIN_PICK_H

#include "sca/multispin.h"
#include "sca/multispin_impl.h"

#if MULTISPIN_LANES > 1
/* The next output of every lane's pick stream (rng.h's rng_next, lane by
 * lane); lanes not in adv keep their state and get garbage. */
static inline multispin_pick_t pick_next(multispin_pick_t *s, multispin_pick_t adv)
{
    multispin_pick_t s0 = s[0], s1 = s[1], s2 = s[2], s3 = s[3], t = s1 << 9, r;
    r = s1 * 5u;
    r = ((r << 7) | (r >> 25)) * 9u;
    s2 ^= s0;
    s3 ^= s1;
    s1 ^= s2;
    s0 ^= s3;
    s2 ^= t;
    s3 = (s3 << 11) | (s3 >> 21);
    s[0] = (s0 & adv) | (s[0] & ~adv);
    s[1] = (s1 & adv) | (s[1] & ~adv);
    s[2] = (s2 & adv) | (s[2] & ~adv);
    s[3] = (s3 & adv) | (s[3] & ~adv);
    return r;
}

static inline bool pick_any(multispin_pick_t v)
{
    uint32_t a = 0;
    unsigned i;
    for (i = 0; i < MULTISPIN_LANES; i++)
        a |= v[i];
    return a != 0;
}

/* A 32-bit lane mask (0 or all ones) widened to the word's 64-bit lanes. */
typedef int32_t multispin_spick_t __attribute__((vector_size(MULTISPIN_LANES * 4)));
typedef int64_t multispin_sword_t __attribute__((vector_size(MULTISPIN_LANES * 8)));
static inline multispin_word_t widen(multispin_pick_t v)
{
    return (multispin_word_t)__builtin_convertvector((multispin_spick_t)v, multispin_sword_t);
}

/* Each lane's cell (rng_below_masked on its own stream, all lanes at once:
 * a lane that draws past 2L draws again, the others wait) as where its
 * row segments start (multispin_segment.h) in its row (by) and the other
 * row (bz), and the lanes at padded column 1, 2, L - 1 and L. */
#define MULTISPIN_ROW_WORDS (MULTISPIN_COLS * LATTICE_PLANES)
static inline void pick_cells(multispin_t *m, multispin_lane_t **by, multispin_lane_t **bz, multispin_word_t *x1,
                              multispin_word_t *x2, multispin_word_t *xl1, multispin_word_t *xl)
{
    multispin_lane_t *const W = &m->lw[0][0][0][0];
    const multispin_pick_t all = ~(multispin_pick_t){0};
    multispin_pick_t c = pick_next(m->pickv, all) & m->cell_mask, bad, row2, x, lane, oyv, ozv;
    unsigned i;
    bad = (multispin_pick_t)(c >= m->cells);
    while (pick_any(bad)) {
        multispin_pick_t d = pick_next(m->pickv, bad) & m->cell_mask;
        c = (d & bad) | (c & ~bad);
        bad = (multispin_pick_t)(c >= m->cells);
    }
    row2 = (multispin_pick_t)(c >= m->L); /* all ones in the second row */
    x = c - (row2 & m->L) + 1u;
    for (i = 0; i < MULTISPIN_LANES; i++)
        lane[i] = i * 2u * MULTISPIN_ROW_WORDS;
    oyv = (row2 & MULTISPIN_ROW_WORDS) + (x - 1u) * LATTICE_PLANES + lane;
    ozv = (~row2 & MULTISPIN_ROW_WORDS) + (x - 1u) * LATTICE_PLANES + lane;
    for (i = 0; i < MULTISPIN_LANES; i++) {
        by[i] = W + oyv[i];
        bz[i] = W + ozv[i];
    }
    *x1 = widen((multispin_pick_t)(x == 1u));
    *x2 = widen((multispin_pick_t)(x == 2u));
    *xl1 = widen((multispin_pick_t)(x + 1u == m->L));
    *xl = widen((multispin_pick_t)(x == m->L));
}
#else
/* The cell as word offsets of its row (oy) and the other row (oz), and
 * whether it is at padded column 1, 2, L - 1 and L. */
static inline void pick_cells(multispin_t *m, unsigned *oy, unsigned *oz, multispin_word_t *x1,
                              multispin_word_t *x2, multispin_word_t *xl1, multispin_word_t *xl)
{
    unsigned c = rng_below_masked(&m->pick[0], m->cells, m->cell_mask);
    unsigned y = c >= m->L, x = (y ? c - m->L : c) + 1u;
    *oy = y * MULTISPIN_COLS + x;
    *oz = (1u - y) * MULTISPIN_COLS + x;
    *x1 = x == 1u ? ONES : ZERO;
    *x2 = x == 2u ? ONES : ZERO;
    *xl1 = x + 1u == m->L ? ONES : ZERO;
    *xl = x == m->L ? ONES : ZERO;
}
#endif

#endif
