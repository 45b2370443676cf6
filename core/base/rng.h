/* rng.h - antjam's random numbers: xoshiro128** with unbiased bounded integers
 * and Bernoulli draws from fixed-point thresholds. Owns rng_t (16 bytes).
 *
 * Why xoshiro128** (Blackman and Vigna, 2018):
 * - Quality first. Plain xorshift32/xorshift128 fail linear-complexity and
 *   matrix-rank tests (BigCrush), their low bits are weak, and xorshift128+ has
 *   weak low bits too. xoshiro128** passes BigCrush and PractRand on all 32 output
 *   bits, and its 2^128 - 1 period is far beyond a paper-scale run (1e10 updates,
 *   a few draws each).
 * - Cost second. Its state update is shifts, xors and one 11-bit rotation of
 *   32-bit words; the ** scrambler multiplies by 5 and by 9, which compilers turn
 *   into shift-and-add: no hardware multiplier needed, so it is cheap on
 *   Cortex-M0 and on AVR (8-bit, no barrel shifter) alike. 64-bit generators
 *   (xoshiro256, xorshift64*) would double the work on every 8- and 32-bit target;
 *   xoroshiro64** saves 8 bytes of state but needs a full 32x32 multiply.
 *
 * Determinism: everything here is integer arithmetic on uint32_t/uint64_t, so
 * every target produces the same stream from the same seed.
 *
 * Probabilities (prob_t) are fixed point with resolution 2^-31: p is stored as
 * round(p * 2^31) in 0 .. 2^31 (RNG_PROB_ONE). A Bernoulli draw takes the top 31
 * bits of one output u and succeeds when (u >> 1) < p, which is exact: the
 * success probability is p / 2^31 with no bias. A draw with p == 0 or p == 1
 * consumes no output (it is certain), a rule every engine shares.
 */
#ifndef RNG_H
#define RNG_H

#include "base/aj_config.h"
#include "base/aj_util.h"
#include <stdbool.h>
#include <stdint.h>

typedef struct {
    uint32_t s[4];
} rng_t;

/* A probability in units of 2^-31: 0 .. RNG_PROB_ONE. */
typedef uint32_t prob_t;
#define RNG_PROB_ONE ((prob_t)1u << 31)
#define RNG_PROB_HALF ((prob_t)1u << 30)

/* Seed the state from a 64-bit seed by SplitMix64 (the seeding the xoshiro
 * authors recommend): distinct seeds give unrelated streams, and no seed gives
 * the all-zero state. */
void rng_seed(rng_t *r, uint64_t seed);

#if AJ_NO_BARREL_SHIFTER
/* AVR has no barrel shifter, and avr-gcc turns a 32-bit shift by k into a
 * k-step loop and a multiply into a library call (about 700 cycles a draw).
 * The same operations spelled as byte moves, short shifts and adds give the
 * same bits (the test vectors run on the uno too) at a fraction of that. */
static inline uint32_t rng_rotl8_(uint32_t x)
{
    return (x << 8) | (x >> 24);
}
static inline uint32_t rng_rotl7_(uint32_t x) /* rotl 8, then rotr 1 */
{
    uint32_t y = rng_rotl8_(x);
    return (y >> 1) | ((uint32_t)(-(int32_t)(y & 1u)) & 0x80000000u);
}
static inline uint32_t rng_rotl11_(uint32_t x) /* rotl 8, then rotl 3 */
{
    uint32_t y = rng_rotl8_(x);
    return (y << 3) | (uint8_t)((uint8_t)(y >> 24) >> 5);
}
#define RNG_ROTL7(x) rng_rotl7_(x)
#define RNG_ROTL11(x) rng_rotl11_(x)
#define RNG_TIMES5(x) ((x) + ((x) << 2))
#define RNG_TIMES9(x) ((x) + ((x) << 3))
#define RNG_SHL9(x) (((x) << 8) << 1)
#else
static inline uint32_t rng_rotl32_(uint32_t x, unsigned k)
{
    return (x << k) | (x >> (32u - k));
}
#define RNG_ROTL7(x) rng_rotl32_(x, 7)
#define RNG_ROTL11(x) rng_rotl32_(x, 11)
#define RNG_TIMES5(x) ((x) * 5u)
#define RNG_TIMES9(x) ((x) * 9u)
#define RNG_SHL9(x) ((x) << 9)
#endif

#if AJ_AVR_ASM
/* The next 32-bit output, as below, in AVR assembly (rng.c): about 165
 * cycles a draw where avr-gcc makes some 320 of the C spelling. */
uint32_t rng_next_avr_(rng_t *r);
static inline uint32_t rng_next(rng_t *r)
{
    return rng_next_avr_(r);
}
#else
/* The next 32-bit output (inline: it is on every hot path). */
static inline uint32_t rng_next(rng_t *r)
{
    uint32_t *s = r->s;
    uint32_t s1 = s[1];
    uint32_t m = RNG_TIMES5(s1);
    uint32_t q = RNG_ROTL7(m);
    uint32_t result = RNG_TIMES9(q);
    uint32_t t = RNG_SHL9(s1);
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = RNG_ROTL11(s[3]);
    return result;
}
#endif

/* A uniform integer in 0 .. n-1 (n >= 1; n == 0 is treated as 1). Unbiased:
 * masks the output to the smallest power of two covering n and redraws values
 * >= n, so it costs less than two outputs on average and no division. */
uint32_t rng_below(rng_t *r, uint32_t n);

/* The mask rng_below(n) uses: the smallest 2^k - 1 >= n - 1. */
uint32_t rng_mask_for(uint32_t n);

/* rng_below(r, n) with its mask computed once by the caller: the same draws. */
static inline uint32_t rng_below_masked(rng_t *r, uint32_t n, uint32_t mask)
{
    uint32_t x;
    do {
        x = rng_next(r) & mask;
    } while (x >= n);
    return x;
}

/* rng_below_masked(r, n, mask) two outputs at a time: it keeps the first
 * below n, with the state as if the outputs after it had not been made, so
 * the same values and the same state as rng_below_masked. The loop's branch
 * is taken only when both are refused (a chance of (1 - n/2^k)^2 instead of
 * 1 - n/2^k, 2^k = mask + 1), so it is mispredicted far less often; it
 * costs a second output at every call, which pays only where many values
 * are refused (rng_ahead_pays). */
static inline uint32_t rng_below_ahead(rng_t *r, uint32_t n, uint32_t mask)
{
    for (;;) {
        uint32_t x1 = rng_next(r) & mask;
        uint32_t t0 = r->s[0], t1 = r->s[1], t2 = r->s[2], t3 = r->s[3];
        uint32_t x2 = rng_next(r) & mask;
        if (AJ_LIKELY((x1 < n) | (x2 < n))) {
            uint32_t k = 0u - (uint32_t)(x1 < n); /* all ones: keep x1 */
            r->s[0] = (t0 & k) | (r->s[0] & ~k);
            r->s[1] = (t1 & k) | (r->s[1] & ~k);
            r->s[2] = (t2 & k) | (r->s[2] & ~k);
            r->s[3] = (t3 & k) | (r->s[3] & ~k);
            return (x1 & k) | (x2 & ~k);
        }
    }
}

/* Whether rng_below_ahead beats rng_below_masked on a host: when more than
 * 1/8 of the masked values are refused (measured: 13% faster at 2L = 80 and
 * 260, 57% slower at 2L = 1000, where 2.3% are refused). */
static inline bool rng_ahead_pays(uint32_t n, uint32_t mask)
{
    return mask - n + 1u > (mask >> 3);
}

/* true with probability p / 2^31; consumes one output unless p is 0 or >= 1
 * (always inline: out of line on AVR, its call cost more than its work). */
AJ_HOT_INLINE bool rng_bernoulli(rng_t *r, prob_t p)
{
    if (p == 0)
        return false;
    if (p >= RNG_PROB_ONE)
        return true;
    return (rng_next(r) >> 1) < p;
}

/* A seed for one point of a sweep, from the run's seed and two values that name
 * the point: the same (seed, a, b) always gives the same result, and different
 * points give unrelated streams. */
uint64_t rng_derive(uint64_t seed, uint64_t a, uint64_t b);

/* SplitMix64's output function (a 64-bit bijective mixer), exposed because it
 * is part of the seeding contract and tested against its definition. */
uint64_t rng_splitmix64(uint64_t *state);

#endif
