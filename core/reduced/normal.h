/* normal.h - standard normal deviates from the project's random stream
 * (rng.h), as Q32.32 fixed point. Owns the ziggurat's table (normal_tables.h).
 *
 * Method: Marsaglia and Tsang's ziggurat with 128 layers of equal area under
 * exp(-x^2 / 2), done in integers so every target draws the same numbers:
 * - One 32-bit output u gives the layer i (bits 0-6), the sign (bit 7) and a
 *   24-bit uniform U (bits 8-31); the candidate is x = x_i (2U + 1) / 2^25,
 *   computed exactly as ((2U + 1) * round(x_i 2^28)) >> 21 in Q32.
 * - x < x_{i+1} (97.2% of draws) is accepted at once: one output per draw.
 * - Otherwise, in layer i >= 1 (the wedge), one more output V gives
 *   y = f(x_i) + V (f(x_{i+1}) - f(x_i)) / 2^32, and x is accepted when
 *   y < f(x) = exp(-x^2 / 2), all in Q32 through fx's exp.
 * - In layer 0 beyond r = x_1 = 3.4426 (the tail), Marsaglia's method draws
 *   pairs of outputs u1, u2 until 2 b > a^2 for a = -ln(U1) / r and
 *   b = -ln(U2), U = (u + 1/2) / 2^32, and returns r + a.
 * - A rejected candidate starts a new draw from a new output.
 * The distribution is the normal one up to the resolution of the numbers
 * involved: the 24-bit U (x steps of at most 2.2e-7), the table's 2^-28, and
 * the Q32 wedge test; tests/unit/test_normal.c checks moments, the tail and a
 * Kolmogorov-Smirnov distance over 10^6 draws.
 */
#ifndef NORMAL_H
#define NORMAL_H

#include <stdint.h>
#include "base/aj_config.h"
#include "base/aj_util.h"
#include "reduced/fx.h"
#include "base/rng.h"

/* round(x_i * 2^28), i = 0 .. 128: the layer edges (normal_tables.h). */
extern const uint32_t normal_x[129];

/* The wedge, the tail and rejections: the rare part of normal_draw, given the
 * first output u and its candidate x (Q32). */
fx_t normal_slow(rng_t *r, uint32_t u, uint64_t x);

/* A standard normal deviate in Q32.32 (inline: it is on the Langevin's hot
 * path; with ANTJAM_FX_SMALL a call, and the stream's outputs too, through
 * normal_u32: one copy of each in the flash). Consumes one output 97% of the
 * time. */
#ifdef ANTJAM_FX_SMALL
uint32_t normal_u32(rng_t *r); /* rng_next */
fx_t normal_draw(rng_t *r);
#else
AJ_HOT_INLINE fx_t normal_draw(rng_t *r)
{
    uint32_t u = rng_next(r);
    unsigned i = u & 127u;
    /* (u >> 7) | 1 is 2U + 1: the sign bit below U is replaced by the 1. */
    uint64_t x = ((uint64_t)((u >> 7) | 1u) * ANTJAM_ROM_READ_U32(&normal_x[i])) >> 21;
    if (x < ((uint64_t)ANTJAM_ROM_READ_U32(&normal_x[i + 1u]) << 4)) {
        /* The sign without a branch: it is a coin flip, never predicted. */
        fx_t s = -(fx_t)((u >> 7) & 1u);
        return ((fx_t)x ^ s) - s;
    }
    {
        /* Through a copy, so that a caller's generator that lives in
         * registers does not have its address taken on the hot path. */
        rng_t t;
        fx_t g;
        t.s[0] = r->s[0];
        t.s[1] = r->s[1];
        t.s[2] = r->s[2];
        t.s[3] = r->s[3];
        g = normal_slow(&t, u, x);
        r->s[0] = t.s[0];
        r->s[1] = t.s[1];
        r->s[2] = t.s[2];
        r->s[3] = t.s[3];
        return g;
    }
}
#endif

#endif
