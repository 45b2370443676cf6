/* rfree.c - the rejection-free engine: classes, the skip, the event. */
#include "rfree.h"
#include "aj_err.h"
#include "fixmath.h"

#ifndef ANTJAM_NO_RFREE

/* gap when no update can change anything (A = 0): the state is frozen. */
#define GAP_NEVER UINT64_MAX
/* The candidates' chance W / (2L 2^31) is kept at or above 2^-FLOOR_BITS, so
 * that -log2(1 - W / 2L 2^31) has at least 40 significant bits in Q57. When
 * A is smaller still, most candidates are refused, which costs next to
 * nothing at one candidate per 2^16 updates. */
#define FLOOR_BITS 16

static inline int lane_of(const rf_t *rf, unsigned c)
{
    return c >= rf->s.p.L;
}

static inline int class_at(const rf_t *rf, int y, int x)
{
    unsigned wi = LAT_WORD(x);
    lat_word_t b = LAT_BIT(x);
    return (rf->cls[RF_Q][y][wi] & b) ? RF_Q
           : (rf->cls[RF_QB][y][wi] & b) ? RF_QB
           : (rf->cls[RF_F][y][wi] & b) ? RF_F
                                         : RF_NONE;
}

/* The array and index of class k's j-th member (k < RF_CLASSES). */
static inline uint16_t *slot(rf_t *rf, int k, unsigned j)
{
    if (k == RF_Q)
        return &rf->part[j];
    if (k == RF_QB)
        return &rf->part[rf->s.cells - 1u - j];
    return &rf->empty[j];
}

/* Move cell (y, x) from class a to class b, RF_NONE meaning no class: take
 * it out of a (the last member fills its place), put it at b's end. */
static void reclass(rf_t *rf, int y, int x, int a, int b)
{
    unsigned c = (unsigned)(y * rf->s.p.L + x), wi = LAT_WORD(x);
    lat_word_t bit = LAT_BIT(x);
    if (a < RF_CLASSES) {
        uint16_t last = *slot(rf, a, rf->n[a] - 1u);
        unsigned j = rf->pos[c];
        *slot(rf, a, j) = last;
        rf->pos[last] = (uint16_t)j;
        rf->n[a]--;
        rf->cls[a][y][wi] &= (lat_word_t)~bit;
    }
    if (b < RF_CLASSES) {
        *slot(rf, b, rf->n[b]) = (uint16_t)c;
        rf->pos[c] = rf->n[b];
        rf->n[b]++;
        rf->cls[b][y][wi] |= bit;
    }
}

/* Bits x0 .. x0 + 15 of a plane as bits 0 .. 15, for -1 <= x0 < L; columns
 * below 0 read as 0, like the always-empty columns at and above L. */
static inline uint32_t win(const lat_word_t *p, int x0)
{
    unsigned wi, off, got;
    uint64_t v;
    if (x0 < 0)
        return (win(p, 0) << 1) & 0xFFFFu;
    wi = LAT_WORD(x0);
    off = (unsigned)x0 % LAT_WBITS;
    v = (uint64_t)p[wi] >> off;
    got = LAT_WBITS - off;
    while (got < 16u && wi + 1u < LAT_WORDS) {
        wi++;
        v |= (uint64_t)p[wi] << got;
        got += LAT_WBITS;
    }
    return (uint32_t)v & 0xFFFFu;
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

/* Bring the classes of both lanes' cells in columns lo .. hi (at most 8
 * columns) up to date, all cells of a lane at once. */
static void refresh(rf_t *rf, int lo, int hi)
{
    const lat_t *lat = &rf->s.lat;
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
        occ[y] = win(lat->w[LAT_OCC][y], x0);
        dir[y] = win(lat->w[LAT_DIR][y], x0);
        phe[y] = win(lat->w[LAT_PHE][y], x0);
        fre[y] = ~occ[y] & in;
    }
    for (y = 0; y < 2; y++) {
        uint32_t pr, pl, hr, hl, q, b, f, changed, right = occ[y] & dir[y], lft = occ[y] & ~dir[y];
        hr = targets(fre[y], fre[1 - y], phe[y], phe[1 - y], true, &pr) & right;
        hl = targets(fre[y], fre[1 - y], phe[y], phe[1 - y], false, &pl) & lft;
        q = ((hr & pr) | (hl & pl)) & span;
        b = ((hr & ~pr) | (hl & ~pl)) & span;
        f = rf->s.p.f ? fre[y] & phe[y] & span : 0u;
        changed = (q ^ win(rf->cls[RF_Q][y], x0)) | (b ^ win(rf->cls[RF_QB][y], x0)) |
                  (f ^ win(rf->cls[RF_F][y], x0));
        changed &= span;
        while (changed) {
            unsigned i = 0;
            uint32_t bit;
            int now;
            while (!(changed & (1u << i)))
                i++;
            bit = 1u << i;
            changed &= ~bit;
            now = (q & bit) ? RF_Q : (b & bit) ? RF_QB : (f & bit) ? RF_F : RF_NONE;
            reclass(rf, y, x0 + (int)i, class_at(rf, y, x0 + (int)i), now);
        }
    }
}

void rf_rebuild(rf_t *rf)
{
    unsigned k;
    int x;
    for (k = 0; k < RF_CLASSES; k++) {
        unsigned y, i;
        rf->n[k] = 0;
        for (y = 0; y < 2; y++)
            for (i = 0; i < LAT_WORDS; i++)
                rf->cls[k][y][i] = 0;
    }
    rf->have_gap = false;
    for (k = 0; k < RF_CACHE; k++)
        rf->cache_w[k] = 0;
    for (x = 0; x < rf->s.p.L; x += 8)
        refresh(rf, x, x + 7);
}

int rf_init(rf_t *rf, const sca_params_t *p)
{
    int err = sca_init(&rf->s, p);
    if (!err)
        rf_rebuild(rf);
    return err;
}

int rf_class_of(const rf_t *rf, int y, int x)
{
    return class_at(rf, y, x);
}

/* A: the chance, times 2L 2^31, that an update changes the state. */
static uint64_t weight(const rf_t *rf)
{
    const sca_params_t *p = &rf->s.p;
    return (uint64_t)rf->n[RF_Q] * p->Q + (uint64_t)rf->n[RF_QB] * p->q +
           (uint64_t)rf->n[RF_F] * p->f;
}

static inline uint32_t s_cells(const rf_t *rf)
{
    return rf->s.cells;
}

static unsigned bitlen64(uint64_t x)
{
    return x ? 64u - fx_clz64(x) : 0u;
}

/* -log2(1 - W / M) in Q57 for 0 < W < M, through a small cache by W. */
static int64_t neg_log2_miss(rf_t *rf, uint64_t w, uint64_t m)
{
    unsigned k = (unsigned)(w ^ (w >> 7) ^ (w >> 19) ^ (w >> 31)) % RF_CACHE;
    if (rf->cache_w[k] != w) {
        rf->cache_w[k] = w;
        rf->cache_inv[k] = (uint64_t)(fx_log2_q57(m) - fx_log2_q57(m - w));
    }
    return (int64_t)rf->cache_inv[k];
}

/* Draw the no-op updates before the next candidate. W >= A is A rounded up
 * to m 2^e with 8 <= m <= 16 (A itself below 16), at least M / 2^16 and at
 * most M = 2L 2^31; the gap is geometric with chance W / M, by inversion of
 * one 32-bit uniform U: floor(log2(U) / log2(1 - W / M)). */
static void draw_gap(rf_t *rf)
{
    uint64_t a = weight(rf), m = (uint64_t)rf->s.cells << 31, w, floor_w;
    unsigned e;
    rf->have_gap = true;
    if (!a) {
        rf->gap = GAP_NEVER;
        return;
    }
    e = bitlen64(a) > 4u ? bitlen64(a) - 4u : 0u;
    rf->w_m = (uint32_t)((a + ((uint64_t)1 << e) - 1u) >> e);
    rf->w_e = (uint8_t)e;
    w = (uint64_t)rf->w_m << e;
    floor_w = m >> FLOOR_BITS;
    if (w < floor_w) {
        w = floor_w;
        rf->w_m = s_cells(rf);
        rf->w_e = 31 - FLOOR_BITS;
    }
    if (w >= m) {
        rf->w_m = s_cells(rf);
        rf->w_e = 31;
        rf->gap = 0;
        return;
    }
    {
        uint64_t u1 = (uint64_t)rng_next(&rf->s.rng) + 1u; /* U = u1 / 2^32 in (0, 1] */
        int64_t e2 = -fx_log2_q57(u1);                      /* -log2(U) in Q57, >= 0 */
        rf->gap = (uint64_t)e2 / (uint64_t)neg_log2_miss(rf, w, m);
    }
}

/* A uniform integer in 0 .. m 2^e - 1, m < 2^32. */
static uint64_t below_w(rng_t *r, uint32_t m, unsigned e)
{
    uint64_t hi = rng_below(r, m), lo = 0;
    if (e) {
        lo = rng_next(r);
        if (e > 32u)
            lo = (lo << 32) | rng_next(r);
        lo &= ((uint64_t)1 << e) - 1u;
    }
    return (hi << e) | lo;
}

/* The candidate update: real when u < A, and u names the class; then the
 * cell, uniformly in the class; then the event. */
static void candidate(rf_t *rf)
{
    sca_t *s = &rf->s;
    uint64_t wq = (uint64_t)rf->n[RF_Q] * s->p.Q, wb = (uint64_t)rf->n[RF_QB] * s->p.q;
    uint64_t wf = (uint64_t)rf->n[RF_F] * s->p.f;
    uint64_t u = below_w(&s->rng, rf->w_m, rf->w_e);
    unsigned k, c;
    int L = s->p.L, y, x;
    if (u < wq)
        k = RF_Q;
    else if (u < wq + wb)
        k = RF_QB;
    else if (u < wq + wb + wf)
        k = RF_F;
    else
        return; /* a no-op update */
    c = *slot(rf, (int)k, rng_below(&s->rng, rf->n[k]));
    y = lane_of(rf, c);
    x = (int)c - (y ? L : 0);
    if (k == RF_F) {
        lat_clr(&s->lat, LAT_PHE, y, x);
        refresh(rf, x - 1, x + 1);
    } else {
        int ty, tx;
        sca_target(s, y, x, &ty, &tx);
        sca_move(s, y, x, ty, tx);
        /* Step 4 for the cell the particle left. */
        if (lat_get(&s->lat, LAT_PHE, y, x) && rng_bernoulli(&s->rng, s->p.f))
            lat_clr(&s->lat, LAT_PHE, y, x);
        refresh(rf, (x < tx ? x : tx) - 1, (x < tx ? tx : x) + 1);
    }
}

void rf_updates(rf_t *rf, uint64_t k)
{
    while (k) {
        if (!rf->have_gap)
            draw_gap(rf);
        if (rf->gap >= k) {
            if (rf->gap != GAP_NEVER)
                rf->gap -= k;
            return;
        }
        k -= rf->gap + 1u;
        rf->have_gap = false;
        candidate(rf);
    }
}

void rf_mcs(rf_t *rf)
{
    sca_t *s = &rf->s;
    clu_census_t cen;
    rf_updates(rf, s->cells);
    s->t++;
    sca_snapshot(s, &cen);
    s->c.mcs++;
    s->c.n_sum += s->n_now;
    s->c.s_sum += s->s_now;
    s->c.cluster_sum += cen.clusters;
    s->c.size_sum += cen.size_sum;
}

#endif /* ANTJAM_NO_RFREE */
