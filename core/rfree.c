/* rfree.c - the rejection-free engine: classes, the skip, the event. */
#include "rfree.h"
#include "aj_err.h"
#include "fixmath.h"

#ifndef ANTJAM_NO_RFREE

/* A uniform integer in 0 .. n-1, 1 <= n < 2^32, by the high word of
 * n times one output (Lemire's method): the low word decides the rare
 * redraw that removes the bias exactly, so no mispredicted loop on the hot
 * path. */
static inline uint32_t below(rng_t *r, uint32_t n)
{
    uint64_t p = (uint64_t)rng_next(r) * n;
    if (AJ_UNLIKELY((uint32_t)p < n)) {
        uint32_t floor = (uint32_t)(0u - n) % n; /* 2^32 mod n */
        while ((uint32_t)p < floor)
            p = (uint64_t)rng_next(r) * n;
    }
    return (uint32_t)(p >> 32);
}

/* gap when no update can change anything (A = 0): the state is frozen. */
#define GAP_NEVER UINT64_MAX
/* The candidates' chance W / (2L 2^31) is kept at or above 2^-FLOOR_BITS, so
 * that -log2(1 - W / 2L 2^31) has at least 40 significant bits in Q57. When
 * A is smaller still, most candidates are refused, which costs next to
 * nothing at one candidate per 2^16 updates. */
#define FLOOR_BITS 16

static inline int class_at(const rf_t *rf, int y, int x)
{
    return rf->klass[y * rf->s.p.L + x];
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
    rf->klass[c] = (uint8_t)b;
}

/* Bits x0 .. x0 + 15 of a plane as bits 0 .. 15, for -1 <= x0 < L; columns
 * below 0 read as 0, like the always-empty columns at and above L. */
static inline uint32_t win(const lat_word_t *p, int x0)
{
    unsigned wi, off;
    if (x0 < 0)
        return (win(p, 0) << 1) & 0xFFFFu;
    wi = LAT_WORD(x0);
    off = (unsigned)x0 % LAT_WBITS;
#if LAT_WBITS >= 32
    {
        /* The planes hold at least two columns past L, so a window that
         * starts below L reads its second word only when that word exists. */
        lat_word_t v = p[wi] >> off;
        if (off > LAT_WBITS - 16u && wi + 1u < LAT_WORDS)
            v |= p[wi + 1u] << (LAT_WBITS - off);
        return (uint32_t)v & 0xFFFFu;
    }
#else
    {
        unsigned got = LAT_WBITS - off;
        uint32_t v = (uint32_t)(p[wi] >> off);
        while (got < 16u && wi + 1u < LAT_WORDS) {
            wi++;
            v |= (uint32_t)p[wi] << got;
            got += LAT_WBITS;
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
static inline int particle_class(const rf_t *rf, int y, int x)
{
    int ty = 0, tx = 0;
    if (!sca_target(&rf->s, y, x, &ty, &tx))
        return RF_NONE;
    return lat_get(&rf->s.lat, LAT_PHE, ty, tx) ? RF_Q : RF_QB;
}

/* The class of the empty cell (y, x). */
static inline int empty_class(const rf_t *rf, int y, int x)
{
    return rf->s.p.f && lat_get(&rf->s.lat, LAT_PHE, y, x) ? RF_F : RF_NONE;
}

static inline void set_class(rf_t *rf, int y, int x, int was, int now)
{
    if (now != was)
        reclass(rf, y, x, was, now);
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
            unsigned i = (unsigned)lat_ctz(changed);
            uint32_t bit = 1u << i;
            int now;
            changed &= ~bit;
            now = (q & bit) ? RF_Q : (b & bit) ? RF_QB : (f & bit) ? RF_F : RF_NONE;
            reclass(rf, y, x0 + (int)i, class_at(rf, y, x0 + (int)i), now);
        }
    }
}

/* After an event that changed cells only in columns a and b (|a - b| <= 1):
 * cell a, now empty, its class was ka; cell b (the same cell for an
 * evaporation), its class was kb, holds the mover unless b == a. The
 * particles that have one of them among their candidates are all in columns
 * min - 1 .. max + 1. An empty cell's class depends on that cell alone, so
 * the other empty cells there are left be. */
static void refresh_event(rf_t *rf, int ya, int xa, int ka, int yb, int xb, int kb)
{
    int L = rf->s.p.L, lo = (xa < xb ? xa : xb) - 1, hi = (xa < xb ? xb : xa) + 1, y;
    uint32_t span, occ[2];
    unsigned many;
    if (lo < 0)
        lo = 0;
    if (hi > L - 1)
        hi = L - 1;
    span = (1u << (hi - lo + 1)) - 1u;
    occ[0] = win(rf->s.lat.w[LAT_OCC][0], lo) & span;
    occ[1] = win(rf->s.lat.w[LAT_OCC][1], lo) & span;
    many = lat_popcount(occ[0]) + lat_popcount(occ[1]);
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
            int x = lo + lat_ctz(occ[y]);
            occ[y] &= occ[y] - 1u;
            set_class(rf, y, x, class_at(rf, y, x), particle_class(rf, y, x));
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
    for (k = 0; k < rf->s.cells; k++)
        rf->klass[k] = RF_NONE;
    rf->sweeping = false;
    rf->have_gap = false;
    for (k = 0; k < RF_CACHE; k++)
        rf->cache_w[k] = 0;
    for (x = 0; x < rf->s.p.L; x += 8)
        refresh(rf, x, x + 7);
}

int rf_init(rf_t *rf, const sca_params_t *p)
{
    int err = sca_init(&rf->s, p);
    if (!err) {
        rf->policy = RF_AUTO;
        rf->wait = RF_RECHECK_MCS;
        rf_rebuild(rf);
    }
    return err;
}

void rf_set_policy(rf_t *rf, rf_policy_t policy)
{
    rf->policy = (uint8_t)policy;
    if (rf->sweeping)
        rf_rebuild(rf);
}

int rf_class_of(const rf_t *rf, int y, int x)
{
    return class_at(rf, y, x);
}

/* The classes' weights, summed in class order: t[0] = n_Q Q, t[1] = t[0] +
 * n_q q, t[2] = t[1] + n_f f = A, the chance times 2L 2^31 that an update
 * changes the state. */
static inline void weights(const rf_t *rf, uint64_t t[3])
{
    const sca_params_t *p = &rf->s.p;
    t[0] = (uint64_t)rf->n[RF_Q] * p->Q;
    t[1] = t[0] + (uint64_t)rf->n[RF_QB] * p->q;
    t[2] = t[1] + (uint64_t)rf->n[RF_F] * p->f;
}

static unsigned bitlen64(uint64_t x)
{
    return x ? 64u - fx_clz64(x) : 0u;
}

/* For the gap floor(x / l) of x = -log2(U) in Q57, with l = -log2(1 - W / M)
 * in Q57 for 0 < W < M: l = ln 2^-sh with ln in [2^63, 2^64), and
 * inv = floor(2^127 / ln), so that x / l = (x inv) / 2^(127 - sh). Kept in a
 * small cache by W: W changes only when A crosses a rung of the ladder. */
static const uint64_t *recip(rf_t *rf, uint64_t w, uint64_t m)
{
    unsigned k = (unsigned)(w ^ (w >> 7) ^ (w >> 19) ^ (w >> 31)) % RF_CACHE;
    if (rf->cache_w[k] != w) {
        uint64_t l = (uint64_t)(fx_log2_q57(m) - fx_log2_q57(m - w)), rem;
        unsigned sh = fx_clz64(l);
        fx_u128_t n;
        l <<= sh;
        n.hi = (uint64_t)1 << 63;
        n.lo = 0;
        rf->cache_w[k] = w;
        rf->cache_inv[k][0] = l == n.hi ? UINT64_MAX : fx_udiv128(&n, l, &rem);
        rf->cache_inv[k][1] = sh;
    }
    return rf->cache_inv[k];
}

/* Draw the no-op updates before the next candidate. W >= A is A rounded up
 * to m 2^e with 8 <= m <= 16 (A itself below 16), at least M / 2^16 and at
 * most M = 2L 2^31; the gap is geometric with chance W / M, by inversion of
 * one 32-bit uniform U: floor(log2(U) / log2(1 - W / M)). */
static void draw_gap(rf_t *rf)
{
    uint64_t t[3], a, m = (uint64_t)rf->s.cells << 31, w, floor_w;
    unsigned e;
    weights(rf, t);
    a = t[2];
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
        rf->w_m = rf->s.cells;
        rf->w_e = 31 - FLOOR_BITS;
    }
    if (w >= m) {
        rf->w_m = rf->s.cells;
        rf->w_e = 31;
        rf->gap = 0;
        return;
    }
    {
        uint64_t u1 = (uint64_t)rng_next(&rf->s.rng) + 1u; /* U = u1 / 2^32 in (0, 1] */
        uint64_t x = (uint64_t)-fx_log2_q57(u1);            /* -log2(U) in Q57, < 2^62 */
        const uint64_t *inv = recip(rf, w, m);
        fx_u128_t pr;
        fx_umul128(x, inv[0], &pr);
        rf->gap = pr.hi >> (63u - (unsigned)inv[1]);
    }
}

/* Which of the thresholds t[0] < t[1] < t[2] a uniform u in [0, m 2^e) lies
 * below first (3: none). u = hi 2^e + lo; hi is drawn first, and the e low
 * bits only when hi alone cannot decide (a threshold's top part equals hi). */
static unsigned first_above(rng_t *r, uint32_t m, unsigned e, const uint64_t t[3])
{
    uint64_t hi = below(r, m), lo = 0, mask = e ? (((uint64_t)1 << e) - 1u) : 0u;
    bool have_lo = false;
    unsigned j;
    for (j = 0; j < 3u; j++) {
        uint64_t th = t[j] >> e;
        if (hi < th)
            return j;
        if (hi == th && mask) {
            if (!have_lo) {
                lo = rng_next(r);
                if (e > 32u)
                    lo = (lo << 32) | rng_next(r);
                lo &= mask;
                have_lo = true;
            }
            if (lo < (t[j] & mask))
                return j;
        }
    }
    return 3u;
}

/* The candidate update: real when u < A, and u names the class; then the
 * cell, uniformly in the class; then the event. */
static void candidate(rf_t *rf)
{
    sca_t *s = &rf->s;
    uint64_t t[3];
    unsigned k, c;
    int L = s->p.L, y, x;
    weights(rf, t);
    k = first_above(&s->rng, rf->w_m, rf->w_e, t);
    if (k == 3u)
        return; /* a no-op update */
    c = *slot(rf, (int)k, below(&s->rng, rf->n[k]));
    y = c >= (unsigned)L;
    x = (int)c - (y ? L : 0);
    if (k == RF_F) {
        lat_clr(&s->lat, LAT_PHE, y, x);
        refresh_event(rf, y, x, RF_F, y, x, RF_F);
    } else {
        int ty = 0, tx = 0, kt;
        if (AJ_UNLIKELY(!sca_target(s, y, x, &ty, &tx))) {
            /* Cannot happen while the classes hold (the tests check they
             * do); a broken invariant then costs an idle update, not the
             * lattice. */
            set_class(rf, y, x, (int)k, RF_NONE);
            return;
        }
        kt = class_at(rf, ty, tx);
        sca_move(s, y, x, ty, tx);
        /* Step 4 for the cell the particle left. */
        if (lat_get(&s->lat, LAT_PHE, y, x) && rng_bernoulli(&s->rng, s->p.f))
            lat_clr(&s->lat, LAT_PHE, y, x);
        refresh_event(rf, y, x, (int)k, ty, tx, kt);
    }
}

/* Whether events beat sweeping, by a cost model of the host's (fitted to
 * make bench's points; the boards take the same decisions, so that their
 * bytes stay the host's). Sweeping costs per MCS 2L C0 for the picks, N C1
 * for the particles picked, and, when 0 < f < 1, n_F C2 for the Bernoulli
 * draws on the empty cells with pheromone; events cost CM per move and CV
 * per evaporation, times their mean numbers per MCS (weights / 2^31).
 * Costs in tenths of a nanosecond. Events are taken while their cost is
 * below 4/5 of sweeping's (an event in a crowd costs more than the model
 * says, so the margin keeps the engine from going by events where they do
 * not pay). */
#define RF_COST_C0 30u
#define RF_COST_C1 155u
#define RF_COST_C2 110u
#define RF_COST_CM 1000u
#define RF_COST_CV 600u
/* On a crowded lattice (N >= 2L / 4) the sequential engine tests one byte
 * that says whether the cell's update can act at all: about CROWD per pick,
 * whatever N and f (measured at N = 300, L = 500). Events there cost more
 * than the model's CM (a crowd to re-class), so the rule counts no
 * pheromone draws for sweeping: a crowded lattice is swept. */
#define RF_COST_CROWD 37u
static bool rf_pays(const rf_t *rf, unsigned num, unsigned den)
{
    const sca_params_t *p = &rf->s.p;
    uint64_t sweep = (uint64_t)rf->s.cells * RF_COST_C0 + (uint64_t)p->N * RF_COST_C1, t[3], events;
    weights(rf, t);
    events = (t[1] >> 31) * RF_COST_CM + ((t[2] - t[1]) >> 31) * RF_COST_CV;
    if (4u * p->N >= rf->s.cells)
        sweep = (uint64_t)rf->s.cells * RF_COST_CROWD; /* sca.c's crowded update */
    else if (p->f && p->f < RNG_PROB_ONE)
        sweep += (uint64_t)rf->n[RF_F] * RF_COST_C2;
    return events * num < sweep * den;
}

void rf_updates(rf_t *rf, uint64_t k)
{
    if (rf->sweeping) {
        while (k--)
            sca_update(&rf->s);
        return;
    }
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

/* At an MCS boundary: go on by events or by sweeping. */
static void decide(rf_t *rf)
{
    if (rf->policy == RF_EVENTS_ONLY)
        return;
    if (rf->policy == RF_FLIP) {
        if (rf->sweeping)
            rf_rebuild(rf);
        else
            rf->sweeping = true;
        return;
    }
    if (rf->sweeping) {
        if (--rf->recheck)
            return;
        rf_rebuild(rf);
        if (rf_pays(rf, 5u, 4u)) {
            rf->wait = RF_RECHECK_MCS;
            return;
        }
        if (rf->wait < RF_RECHECK_MAX)
            rf->wait = (uint16_t)(rf->wait * 2u);
    } else if (rf_pays(rf, 5u, 4u)) {
        return;
    }
    rf->sweeping = true;
    rf->recheck = rf->wait;
}

void rf_mcs_updates(rf_t *rf)
{
    if (rf->sweeping)
        sca_mcs_updates(&rf->s);
    else
        rf_updates(rf, rf->s.cells);
}

void rf_mcs_end(rf_t *rf)
{
    sca_mcs_end(&rf->s);
    decide(rf);
}

void rf_mcs(rf_t *rf)
{
    rf_mcs_updates(rf);
    rf_mcs_end(rf);
}

#endif /* ANTJAM_NO_RFREE */
