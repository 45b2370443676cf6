/* rng.c - xoshiro128** and the draws built on it. */
#include "rng.h"

uint64_t rng_splitmix64(uint64_t *state)
{
    uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

void rng_seed(rng_t *r, uint64_t seed)
{
    uint64_t sm = seed;
    uint64_t a = rng_splitmix64(&sm);
    uint64_t b = rng_splitmix64(&sm);
    r->s[0] = (uint32_t)a;
    r->s[1] = (uint32_t)(a >> 32);
    r->s[2] = (uint32_t)b;
    r->s[3] = (uint32_t)(b >> 32);
    if ((r->s[0] | r->s[1] | r->s[2] | r->s[3]) == 0)
        r->s[0] = 1; /* the one state xoshiro cannot leave */
}

uint32_t rng_mask_for(uint32_t n)
{
    uint32_t mask = n > 1 ? n - 1 : 0;
    mask |= mask >> 1;
    mask |= mask >> 2;
    mask |= mask >> 4;
    mask |= mask >> 8;
    mask |= mask >> 16;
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
