/* rfree.c - the rejection-free engine's event loop: the skip over the no-op
 * updates (a geometric draw), the candidate and its event, all in one
 * translation unit. The classes are kept in rfree_class.c; the choice between
 * events and sweeping is made in rfree_policy.c. */
#include "sca/rfree.h"
#include "sca/rfree_impl.h"
#include "base/aj_err.h"
#include "reduced/fx.h"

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

static unsigned bitlen64(uint64_t x)
{
    return x ? 64u - fx_clz64(x) : 0u;
}

/* For the gap floor(x / l) of x = -log2(U) in Q57, with l = -log2(1 - W / M)
 * in Q57 for 0 < W < M: l = ln 2^-sh with ln in [2^63, 2^64), and
 * inv = floor(2^127 / ln), so that x / l = (x inv) / 2^(127 - sh). Kept in a
 * small cache by W: W changes only when A crosses a rung of the ladder. */
static const uint64_t *recip(rfree_t *rf, uint64_t w, uint64_t m)
{
    unsigned k = (unsigned)(w ^ (w >> 7) ^ (w >> 19) ^ (w >> 31)) % RFREE_CACHE;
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
static void draw_gap(rfree_t *rf)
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
static void candidate(rfree_t *rf)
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
    if (k == RFREE_F) {
        lattice_clr(&s->lat, LATTICE_PHE, y, x);
        rfree_refresh_event(rf, y, x, RFREE_F, y, x, RFREE_F);
    } else {
        int ty = 0, tx = 0, kt;
        if (AJ_UNLIKELY(!sca_target(s, y, x, &ty, &tx))) {
            /* Cannot happen while the classes hold (the tests check they
             * do); a broken invariant then costs an idle update, not the
             * lattice. */
            rfree_reclass(rf, y, x, (int)k, RFREE_NONE);
            return;
        }
        kt = class_at(rf, ty, tx);
        sca_move(s, y, x, ty, tx);
        /* Step 4 for the cell the particle left. */
        if (lattice_get(&s->lat, LATTICE_PHE, y, x) && rng_bernoulli(&s->rng, s->p.f))
            lattice_clr(&s->lat, LATTICE_PHE, y, x);
        rfree_refresh_event(rf, y, x, (int)k, ty, tx, kt);
    }
}

void rfree_updates(rfree_t *rf, uint64_t k)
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

#endif /* ANTJAM_NO_RFREE */
