/* rfree_class.c - the rejection-free engine's classes: which cells can change
 * the state when picked (a particle with a target, with or without pheromone
 * there; an empty cell with pheromone when f > 0), kept as lists and bit
 * planes, and brought up to date after each event or rebuilt whole. */
#include "sca/rfree.h"
#include "sca/rfree_impl.h"

#ifndef ANTJAM_NO_RFREE

/* Move cell (y, x) from class a to class b, RFREE_NONE meaning no class: take
 * it out of a (the last member fills its place), put it at b's end. */
void rfree_reclass(rfree_t *rf, int y, int x, int a, int b)
{
    unsigned c = (unsigned)(y * rf->s.p.L + x), wi = LATTICE_WORD(x);
    lattice_word_t bit = LATTICE_BIT(x);
    if (a < RFREE_CLASSES) {
        uint16_t last = *slot(rf, a, rf->n[a] - 1u);
        unsigned j = rf->pos[c];
        *slot(rf, a, j) = last;
        rf->pos[last] = (uint16_t)j;
        rf->n[a]--;
        rf->cls[a][y][wi] &= (lattice_word_t)~bit;
    }
    if (b < RFREE_CLASSES) {
        *slot(rf, b, rf->n[b]) = (uint16_t)c;
        rf->pos[c] = rf->n[b];
        rf->n[b]++;
        rf->cls[b][y][wi] |= bit;
    }
    rf->klass[c] = (uint8_t)b;
}

/* Bits x0 .. x0 + 15 of a plane as bits 0 .. 15, for -1 <= x0 < L; columns
 * below 0 read as 0, like the always-empty columns at and above L. */
static inline uint32_t win(const lattice_word_t *p, int x0)
{
    unsigned wi, off;
    if (x0 < 0)
        return (win(p, 0) << 1) & 0xFFFFu;
    wi = LATTICE_WORD(x0);
    off = (unsigned)x0 % LATTICE_WBITS;
#if LATTICE_WBITS >= 32
    {
        /* The planes hold at least two columns past L, so a window that
         * starts below L reads its second word only when that word exists. */
        lattice_word_t v = p[wi] >> off;
        if (off > LATTICE_WBITS - 16u && wi + 1u < LATTICE_WORDS)
            v |= p[wi + 1u] << (LATTICE_WBITS - off);
        return (uint32_t)v & 0xFFFFu;
    }
#else
    {
        unsigned got = LATTICE_WBITS - off;
        uint32_t v = (uint32_t)(p[wi] >> off);
        while (got < 16u && wi + 1u < LATTICE_WORDS) {
            wi++;
            v |= (uint32_t)p[wi] << got;
            got += LATTICE_WBITS;
        }
        return v & 0xFFFFu;
    }
#endif
}

/* Step 2 for every particle of a window at once. In the window of lane
 * "own", bit i is column x0 + i; free_o and free_t are the free cells inside
 * the lattice of the own and the other lane, phe_o and phe_t their
 * pheromone; d = +1 looks forward to bit i + 1. Returns the particles with a
 * target, *phe the ones whose target holds pheromone. */
static inline uint32_t targets(uint32_t free_o, uint32_t free_t, uint32_t phe_o, uint32_t phe_t,
                               bool right, uint32_t *phe)
{
    uint32_t f1, f2, f3, f4, f5, p1, p2, p4, p5, left;
    if (right) {
        f1 = free_o >> 1, p1 = phe_o >> 1; /* forward */
        f2 = free_t >> 1, p2 = phe_t >> 1; /* diagonally forward */
        f4 = free_t << 1, p4 = phe_t << 1; /* diagonally backward */
        f5 = free_o << 1, p5 = phe_o << 1; /* backward */
    } else {
        f1 = free_o << 1, p1 = phe_o << 1;
        f2 = free_t << 1, p2 = phe_t << 1;
        f4 = free_t >> 1, p4 = phe_t >> 1;
        f5 = free_o >> 1, p5 = phe_o >> 1;
    }
    f3 = free_t; /* side */
    left = ~f1;
    *phe = (f1 & p1) | (left & f2 & p2);
    left &= ~f2;
    *phe |= left & f3 & phe_t;
    left &= ~f3;
    *phe |= left & f4 & p4;
    left &= ~f4;
    *phe |= left & f5 & p5;
    return f1 | f2 | f3 | f4 | f5;
}

/* The class of the particle at (y, x). */
static inline int particle_class(const rfree_t *rf, int y, int x)
{
    int ty = 0, tx = 0;
    if (!sca_target(&rf->s, y, x, &ty, &tx))
        return RFREE_NONE;
    return lattice_get(&rf->s.lat, LATTICE_PHE, ty, tx) ? RFREE_Q : RFREE_QB;
}

/* The class of the empty cell (y, x). */
static inline int empty_class(const rfree_t *rf, int y, int x)
{
    return rf->s.p.f && lattice_get(&rf->s.lat, LATTICE_PHE, y, x) ? RFREE_F : RFREE_NONE;
}

static inline void set_class(rfree_t *rf, int y, int x, int was, int now)
{
    if (now != was)
        rfree_reclass(rf, y, x, was, now);
}

/* Bring the classes of both lanes' cells in columns lo .. hi (at most 8
 * columns) up to date, all cells of a lane at once. */
static void refresh(rfree_t *rf, int lo, int hi)
{
    const lattice_t *lat = &rf->s.lat;
    int L = rf->s.p.L, x0, y;
    uint32_t in, span, occ[2], dir[2], phe[2], fre[2];
    if (lo < 0)
        lo = 0;
    if (hi > L - 1)
        hi = L - 1;
    x0 = lo - 1;
    /* Columns inside the lattice, and the columns to refresh. */
    in = (x0 < 0 ? 0xFFFEu : 0xFFFFu) & (L - x0 >= 16 ? 0xFFFFu : ((1u << (L - x0)) - 1u));
    span = ((1u << (hi - lo + 1)) - 1u) << 1;
    for (y = 0; y < 2; y++) {
        occ[y] = win(lat->w[LATTICE_OCC][y], x0);
        dir[y] = win(lat->w[LATTICE_DIR][y], x0);
        phe[y] = win(lat->w[LATTICE_PHE][y], x0);
        fre[y] = ~occ[y] & in;
    }
    for (y = 0; y < 2; y++) {
        uint32_t pr, pl, hr, hl, q, b, f, changed, right = occ[y] & dir[y], lft = occ[y] & ~dir[y];
        hr = targets(fre[y], fre[1 - y], phe[y], phe[1 - y], true, &pr) & right;
        hl = targets(fre[y], fre[1 - y], phe[y], phe[1 - y], false, &pl) & lft;
        q = ((hr & pr) | (hl & pl)) & span;
        b = ((hr & ~pr) | (hl & ~pl)) & span;
        f = rf->s.p.f ? fre[y] & phe[y] & span : 0u;
        changed = (q ^ win(rf->cls[RFREE_Q][y], x0)) | (b ^ win(rf->cls[RFREE_QB][y], x0)) |
                  (f ^ win(rf->cls[RFREE_F][y], x0));
        changed &= span;
        while (changed) {
            unsigned i = (unsigned)lattice_ctz(changed);
            uint32_t bit = 1u << i;
            int now;
            changed &= ~bit;
            now = (q & bit) ? RFREE_Q : (b & bit) ? RFREE_QB : (f & bit) ? RFREE_F : RFREE_NONE;
            rfree_reclass(rf, y, x0 + (int)i, class_at(rf, y, x0 + (int)i), now);
        }
    }
}

/* After an event that changed cells only in columns a and b (|a - b| <= 1):
 * cell a, now empty, its class was ka; cell b (the same cell for an
 * evaporation), its class was kb, holds the mover unless b == a. The
 * particles that have one of them among their candidates are all in columns
 * min - 1 .. max + 1. An empty cell's class depends on that cell alone, so
 * the other empty cells there are left be. */
void rfree_refresh_event(rfree_t *rf, int ya, int xa, int ka, int yb, int xb, int kb)
{
    int L = rf->s.p.L, lo = (xa < xb ? xa : xb) - 1, hi = (xa < xb ? xb : xa) + 1, y;
    uint32_t span, occ[2];
    unsigned many;
    if (lo < 0)
        lo = 0;
    if (hi > L - 1)
        hi = L - 1;
    span = (1u << (hi - lo + 1)) - 1u;
    occ[0] = win(rf->s.lat.w[LATTICE_OCC][0], lo) & span;
    occ[1] = win(rf->s.lat.w[LATTICE_OCC][1], lo) & span;
    many = lattice_popcount(occ[0]) + lattice_popcount(occ[1]);
    if (many >= 4u) {
        /* A crowd (a jam): one pass of word operations beats a target
         * search per particle. */
        refresh(rf, lo, hi);
        return;
    }
    set_class(rf, ya, xa, ka, empty_class(rf, ya, xa));
    if (yb != ya || xb != xa) {
        set_class(rf, yb, xb, kb, particle_class(rf, yb, xb));
        occ[yb] &= ~(1u << (xb - lo));
    }
    for (y = 0; y < 2; y++)
        while (occ[y]) {
            int x = lo + lattice_ctz(occ[y]);
            occ[y] &= occ[y] - 1u;
            set_class(rf, y, x, class_at(rf, y, x), particle_class(rf, y, x));
        }
}

void rfree_rebuild(rfree_t *rf)
{
    unsigned k;
    int x;
    for (k = 0; k < RFREE_CLASSES; k++) {
        unsigned y, i;
        rf->n[k] = 0;
        for (y = 0; y < 2; y++)
            for (i = 0; i < LATTICE_WORDS; i++)
                rf->cls[k][y][i] = 0;
    }
    for (k = 0; k < rf->s.cells; k++)
        rf->klass[k] = RFREE_NONE;
    rf->sweeping = false;
    rf->have_gap = false;
    for (k = 0; k < RFREE_CACHE; k++)
        rf->cache_w[k] = 0;
    for (x = 0; x < rf->s.p.L; x += 8)
        refresh(rf, x, x + 7);
}

int rfree_class_of(const rfree_t *rf, int y, int x)
{
    return class_at(rf, y, x);
}

#endif /* ANTJAM_NO_RFREE */
