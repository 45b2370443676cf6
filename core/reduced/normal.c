/* normal.c - the ziggurat's wedges and tail. */
#include <stddef.h>
#include "reduced/normal.h"
#include "reduced/normal_tables.h"

#ifdef ANTJAM_FX_SMALL
#define NEXT normal_u32
#else
#define NEXT rng_next
#endif

/* x_i as Q32. */
static uint64_t edge(unsigned i)
{
    return (uint64_t)ANTJAM_ROM_READ_U32(&normal_x[i]) << 4;
}

/* exp(-x^2 / 2) as Q32 of x in Q32, x < 16. */
static uint64_t density(uint64_t x)
{
    fx_u128_t sq;
    int e;
    uint64_t m;
    fx_umul128(x, x, &sq); /* x^2 in Q64 */
    /* x^2 / 2 in Q57: drop 8 bits (x^2 / 2 < 2^7 fits). */
    fx_u128_shr(&sq, &sq, 8);
    m = fx_exp_m(-(int64_t)sq.lo, &e);
    return (uint64_t)fx_mul_m((uint64_t)FX_ONE, m, e);
}

/* -ln((2u + 1) / 2^33) in Q57, for a uniform u: ln 2 - ln((2u + 1) / 2^32). */
static int64_t neg_ln_uniform(uint32_t u)
{
    static const int64_t ln2_q57 = INT64_C(99893036290645747); /* round(ln 2 * 2^57) */
    return ln2_q57 - fx_ln_q57(2u * (uint64_t)u + 1u);
}

/* Marsaglia's tail beyond r = x_1, as Q32. */
static uint64_t tail(rng_t *r)
{
    for (;;) {
        fx_u128_t n, b2;
        uint64_t a;
        /* a = l1 / 2^57 / (x1 / 2^28), in Q32: l1 * 8 / x1. */
        n.hi = 0;
        n.lo = (uint64_t)neg_ln_uniform(NEXT(r)); /* l1 */
        fx_u128_shl(&n, &n, 3);
        a = fx_udiv128(&n, ANTJAM_ROM_READ_U32(&normal_x[1]), NULL);
        b2.hi = 0; /* 2 b in Q64: l2 * 2 * 2^7 */
        b2.lo = (uint64_t)neg_ln_uniform(NEXT(r)); /* l2 */
        fx_u128_shl(&b2, &b2, 8);
        fx_umul128(a, a, &n); /* a^2 in Q64 */
        if (fx_u128_lt(&n, &b2))
            return edge(1) + a;
    }
}

/* The candidate x_i (2U + 1) / 2^25 of an output u, in Q32. */
static uint64_t candidate(uint32_t u)
{
    return ((uint64_t)((u >> 7) | 1u) * ANTJAM_ROM_READ_U32(&normal_x[u & 127u])) >> 21;
}

fx_t normal_slow(rng_t *r, uint32_t u, uint64_t x)
{
    for (;;) {
        unsigned i = u & 127u;
        if (x < edge(i + 1u))
            break;
        if (i == 0) {
            x = tail(r);
            break;
        }
        {
            uint64_t f0 = density(edge(i));
            uint64_t f1 = i == 127u ? (uint64_t)FX_ONE : density(edge(i + 1u));
            uint64_t y = f0 + (((f1 - f0) * NEXT(r)) >> 32);
            if (y < density(x))
                break;
        }
        u = NEXT(r);
        x = candidate(u);
    }
    return (u & 128u) ? -(fx_t)x : (fx_t)x;
}

#ifdef ANTJAM_FX_SMALL
uint32_t normal_u32(rng_t *r)
{
    return rng_next(r);
}

/* The inline version in normal.h, the same draws: normal_slow begins with
 * its fast path's test. */
fx_t normal_draw(rng_t *r)
{
    uint32_t u = normal_u32(r);
    return normal_slow(r, u, candidate(u));
}
#endif
