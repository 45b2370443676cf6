/* rng.c - xoshiro128** and the draws built on it. */
#include "base/rng.h"

#if AJ_AVR_ASM
/* rng_next on AVR: xoshiro128** a byte at a time. The argument comes in
 * r24:r25 and goes to Z; the result goes out in r22..r25. Only registers a
 * call may clobber are used (r0, r18..r27, r30, r31), and r1, which every
 * interrupt handler avr-gcc makes saves and clears for itself, is a
 * temporary here and 0 again at the end.
 *   result = rotl(5 s1, 7) 9: rotl 7 is a byte move (rotl 8) and a rotr 1;
 *   5 x = x + (x << 2), 9 x = x + (x << 3).
 *   The state, byte j of each word at a time: c = s2 ^ s0, d = s3 ^ s1,
 *   s0 = s0 ^ d, s1 = s1 ^ c, s2 = c ^ (byte j of s1 << 9, made by a
 *   rol chain through the old s1's bytes, carried in r1), and s3 = rotl(d,
 *   11), a byte move and three rotl 1 once d is whole (r18..r21). */
__attribute__((naked, used)) uint32_t rng_next_avr_(rng_t *r __attribute__((unused)))
{
    __asm__ volatile(
        "movw r30, r24\n\t"
        "ldd r18, Z+4\n\t"
        "ldd r19, Z+5\n\t"
        "ldd r20, Z+6\n\t"
        "ldd r21, Z+7\n\t"
        /* m = 5 s1 in r22..r25 */
        "movw r22, r18\n\t"
        "movw r24, r20\n\t"
        "lsl r22\n\trol r23\n\trol r24\n\trol r25\n\t"
        "lsl r22\n\trol r23\n\trol r24\n\trol r25\n\t"
        "add r22, r18\n\tadc r23, r19\n\tadc r24, r20\n\tadc r25, r21\n\t"
        /* q = rotl(m, 7) in r18..r21: rotl 8, then rotr 1 */
        "mov r18, r25\n\tmov r19, r22\n\tmov r20, r23\n\tmov r21, r24\n\t"
        "bst r18, 0\n\t"
        "lsr r21\n\tror r20\n\tror r19\n\tror r18\n\t"
        "bld r21, 7\n\t"
        /* result = 9 q in r22..r25 */
        "movw r22, r18\n\t"
        "movw r24, r20\n\t"
        "lsl r22\n\trol r23\n\trol r24\n\trol r25\n\t"
        "lsl r22\n\trol r23\n\trol r24\n\trol r25\n\t"
        "lsl r22\n\trol r23\n\trol r24\n\trol r25\n\t"
        "add r22, r18\n\tadc r23, r19\n\tadc r24, r20\n\tadc r25, r21\n\t"
        /* byte 0 (that of s1 << 9 is 0) */
        "ldd r26, Z+0\n\tldd r27, Z+4\n\tldd r0, Z+8\n\tldd r18, Z+12\n\t"
        "eor r0, r26\n\teor r18, r27\n\teor r26, r18\n\tstd Z+0, r26\n\t"
        "mov r1, r27\n\tlsl r1\n\t"
        "eor r27, r0\n\tstd Z+4, r27\n\t"
        "std Z+8, r0\n\t"
        /* byte 1 */
        "ldd r26, Z+1\n\tldd r27, Z+5\n\tldd r0, Z+9\n\tldd r19, Z+13\n\t"
        "eor r0, r26\n\teor r19, r27\n\teor r26, r19\n\tstd Z+1, r26\n\t"
        "mov r26, r27\n\trol r26\n\t"
        "eor r27, r0\n\tstd Z+5, r27\n\t"
        "eor r0, r1\n\tstd Z+9, r0\n\t"
        "mov r1, r26\n\t"
        /* byte 2 */
        "ldd r26, Z+2\n\tldd r27, Z+6\n\tldd r0, Z+10\n\tldd r20, Z+14\n\t"
        "eor r0, r26\n\teor r20, r27\n\teor r26, r20\n\tstd Z+2, r26\n\t"
        "mov r26, r27\n\trol r26\n\t"
        "eor r27, r0\n\tstd Z+6, r27\n\t"
        "eor r0, r1\n\tstd Z+10, r0\n\t"
        "mov r1, r26\n\t"
        /* byte 3 */
        "ldd r26, Z+3\n\tldd r27, Z+7\n\tldd r0, Z+11\n\tldd r21, Z+15\n\t"
        "eor r0, r26\n\teor r21, r27\n\teor r26, r21\n\tstd Z+3, r26\n\t"
        "eor r27, r0\n\tstd Z+7, r27\n\t"
        "eor r0, r1\n\tstd Z+11, r0\n\t"
        "clr r1\n\t"
        /* s3 = rotl(d, 11): d's bytes r21 r18 r19 r20 (rotl 8), then rotl 3 */
        "lsl r21\n\trol r18\n\trol r19\n\trol r20\n\tadc r21, r1\n\t"
        "lsl r21\n\trol r18\n\trol r19\n\trol r20\n\tadc r21, r1\n\t"
        "lsl r21\n\trol r18\n\trol r19\n\trol r20\n\tadc r21, r1\n\t"
        "std Z+12, r21\n\tstd Z+13, r18\n\tstd Z+14, r19\n\tstd Z+15, r20\n\t"
        "ret\n\t");
}
#endif

/* One of splitmix64's mixing steps: (z ^ (z >> s)) k. Apart, so that an
 * 8-bit core has one copy of the 64-bit shift and product (seeding is off
 * every hot path). */
static uint64_t mix(uint64_t z, unsigned s, uint64_t k)
{
    return (z ^ (z >> s)) * k;
}

uint64_t rng_splitmix64(uint64_t *state)
{
    uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
    z = mix(z, 30, 0xBF58476D1CE4E5B9ull);
    z = mix(z, 27, 0x94D049BB133111EBull);
    return mix(z, 31, 1);
}

void rng_seed(rng_t *r, uint64_t seed)
{
    uint64_t sm = seed;
    uint32_t any = 0;
    unsigned i;
    for (i = 0; i < 4u; i += 2u) {
        uint64_t a = rng_splitmix64(&sm);
        r->s[i] = (uint32_t)a;
        r->s[i + 1u] = (uint32_t)(a >> 32);
        any |= r->s[i] | r->s[i + 1u];
    }
    if (any == 0)
        r->s[0] = 1; /* the one state xoshiro cannot leave */
}

uint32_t rng_mask_for(uint32_t n)
{
    uint32_t mask = n > 1 ? n - 1 : 0;
    unsigned k;
    for (k = 1; k < 32u; k <<= 1)
        mask |= mask >> k;
    return mask;
}

uint32_t rng_below(rng_t *r, uint32_t n)
{
    if (n <= 1)
        return 0;
    return rng_below_masked(r, n, rng_mask_for(n));
}

uint64_t rng_derive(uint64_t seed, uint64_t a, uint64_t b)
{
    uint64_t st = seed;
    uint64_t h = rng_splitmix64(&st);
    st = h ^ a;
    h = rng_splitmix64(&st);
    st = h ^ b;
    return rng_splitmix64(&st);
}
