/* fx.h - antjam's real-number arithmetic without floating point: Q32.32
 * fixed point, 128-bit integer helpers, square root, log2, exp2 and powers.
 * Owns fx_t, fx_u128_t and the constant tables of fx_tables.h.
 *
 * Why fixed point, and not IEEE float or double:
 * - The reduced model must give the same bytes on the host, on Cortex-M0/M3
 *   (no FPU: soft-float from libgcc or newlib) and on AVR, where avr-gcc's
 *   double is a 32-bit float. Soft-float libraries differ in rounding corners,
 *   and a float on AVR is not a double on the host, so only integer arithmetic
 *   is bit-identical everywhere: C defines uint64_t arithmetic exactly, and
 *   every compiler implements it exactly (on 8- and 32-bit targets in
 *   software, but with the same bits).
 * - So every operation here is defined as an exact integer computation with
 *   one stated rounding. Where the compiler offers unsigned __int128 (64-bit
 *   hosts) the two primitives fx_umul128 and fx_udiv128 use it; otherwise, or
 *   with ANTJAM_NO_INT128, they work in 32-bit pieces. Everything else is built
 *   on those two, and the two ways give identical results (tested on millions
 *   of operands, and by `make check-langevin-identity`).
 *
 * Formats:
 *   fx_t  Q32.32 in an int64_t: x / 2^32. Covers +-2^31 with resolution
 *         2^-32 = 2.3e-10. The model's n, N, Gamma, dt, drift are all fx_t.
 *   Q57   an int64_t with 57 fraction bits, for logarithms and exponents
 *         (|value| < 64, resolution 6.9e-18).
 *   mantissa + exponent: a uint64_t m in [2^63, 2^64) and an int e standing
 *         for m * 2^(e - 63), for results with a wide range (powers).
 *
 * Accuracy (tests/unit/test_fx.c asserts each bound against the host's libm):
 *   fx_log2_q57: |error| < 2e-17 (truncation of an 8-term series after a
 *     32-entry table; roundings of 2^-62 per step).
 *   fx_exp2_m: relative error < 1e-17 (7-term series after a 32-entry table).
 *   fx_pow_m(x, y): relative error < 1e-16 for |y log2 x| < 40; over
 *     x in [1e-3, 1e4] and y = -1.85 the test measures it, see test_fx.c.
 *   fx_sqrt, fx_mul, fx_div, fx_from_e9: correctly rounded to the nearest
 *     2^-32 (ties upward), so exact to 1.2e-10 absolute.
 */
#ifndef FIXMATH_H
#define FIXMATH_H

#include <stdbool.h>
#include <stdint.h>
#include "base/aj_config.h"
#include "text/fmt.h"

typedef int64_t fx_t;
#define FX_FRAC 32
#define FX_ONE ((fx_t)1 << FX_FRAC)
/* n as fx_t, for a whole number n (|n| < 2^31). */
#define FX_INT(n) ((fx_t)(n) * FX_ONE)

/* Q57 constants: round(p / q * 2^57) for small whole p, q (|p / q| < 64). */
#define FX_Q57_FRAC 57
#define FX_Q57(p, q) \
    ((int64_t)(((p) < 0 ? -1 : 1) * (((((p) < 0 ? -(p) : (p)) * (INT64_C(1) << 57)) + (q) / 2) / (q))))

/* An unsigned 128-bit integer as two words, the low one first (so that on a
 * little-endian target its 16 bytes are the number's, lowest first, which the
 * byte loops of ANTJAM_FX_SMALL rely on). */
typedef struct {
    uint64_t lo, hi;
} fx_u128_t;

#if defined(__SIZEOF_INT128__) && !defined(ANTJAM_NO_INT128)
#define FX_HAVE_INT128 1
__extension__ typedef unsigned __int128 fx_u128n_;
__extension__ typedef __int128 fx_i128n_;
#else
#define FX_HAVE_INT128 0
#endif

/* The two primitives in 32-bit pieces, always compiled (the tests compare
 * them with the __int128 versions): the exact product a * b, and floor(n / d)
 * with the remainder in *rem (if rem is not NULL) for n->hi < d, so that the
 * quotient fits in 64 bits. */
void fx_umul128_portable(uint64_t a, uint64_t b, fx_u128_t *p);
uint64_t fx_udiv128_portable(const fx_u128_t *n, uint64_t d, uint64_t *rem);

/* The exact product a * b (inline: it is in every hot path). */
static inline void fx_umul128(uint64_t a, uint64_t b, fx_u128_t *p)
{
#if FX_HAVE_INT128
    fx_u128n_ r = (fx_u128n_)a * b;
    p->hi = (uint64_t)(r >> 64);
    p->lo = (uint64_t)r;
#else
    fx_umul128_portable(a, b, p);
#endif
}

/* floor(n / d) and its remainder, for n->hi < d. */
uint64_t fx_udiv128(const fx_u128_t *n, uint64_t d, uint64_t *rem);

/* On x86-64 one divq does exactly that (n->hi < d: the quotient fits, so it
 * never traps); elsewhere, or with ANTJAM_NO_INTRINSICS, fx_udiv128. The
 * same exact quotient and remainder either way. */
#if FX_HAVE_INT128 && defined(__x86_64__) && !defined(ANTJAM_NO_INTRINSICS)
#define FX_HAVE_DIVQ 1
#else
#define FX_HAVE_DIVQ 0
#endif
static inline uint64_t fx_udiv128_fast(uint64_t hi, uint64_t lo, uint64_t d, uint64_t *rem)
{
#if FX_HAVE_DIVQ
    uint64_t q, r;
    __asm__("divq %4" : "=a"(q), "=d"(r) : "a"(lo), "d"(hi), "rm"(d) : "cc");
    *rem = r;
    return q;
#else
    fx_u128_t n;
    n.hi = hi;
    n.lo = lo;
    return fx_udiv128(&n, d, rem);
#endif
}

/* 128-bit helpers: r = a + b (mod 2^128); r = a - b; r = a >> k and
 * r = a << k for 0 <= k < 128; a < b; the number of leading zero bits. */
void fx_u128_add(fx_u128_t *r, const fx_u128_t *a, const fx_u128_t *b);
void fx_u128_sub(fx_u128_t *r, const fx_u128_t *a, const fx_u128_t *b);
void fx_u128_shr(fx_u128_t *r, const fx_u128_t *a, unsigned k);
void fx_u128_shl(fx_u128_t *r, const fx_u128_t *a, unsigned k);
bool fx_u128_lt(const fx_u128_t *a, const fx_u128_t *b);
unsigned fx_clz64(uint64_t x); /* 64 for x == 0 */

/* r += v, the accumulator of exact sums (a call with ANTJAM_FX_SMALL). */
#ifdef ANTJAM_FX_SMALL
void fx_u128_add64(fx_u128_t *r, uint64_t v);
#else
static inline void fx_u128_add64(fx_u128_t *r, uint64_t v)
{
    r->lo += v;
    r->hi += r->lo < v;
}
#endif

/* round(a / 2^k) of a 128-bit a (ties upward), for 1 <= k <= 127, when the
 * result fits in 64 bits (and a + 2^(k-1) does not wrap). Inline where
 * 64-bit words are native; a call on small cores, where it is long. */
static inline uint64_t fx_u128_round_shr_(const fx_u128_t *a, unsigned k)
{
    uint64_t lo, hi;
    if (k < 64u) {
        lo = a->lo + (UINT64_C(1) << (k - 1u));
        hi = a->hi + (lo < a->lo);
        return (lo >> k) | (hi << (64u - k));
    }
    if (k == 64u)
        return a->hi + (a->lo >> 63);
    return (a->hi + (UINT64_C(1) << (k - 65u))) >> (k - 64u);
}
#if FX_HAVE_INT128 && !defined(ANTJAM_FX_SMALL)
#define fx_u128_round_shr fx_u128_round_shr_
#else
uint64_t fx_u128_round_shr(const fx_u128_t *a, unsigned k);
#endif

/* round(n / d) (ties upward) for n->hi < d / 2, so the result fits. */
uint64_t fx_udiv128_round(const fx_u128_t *n, uint64_t d);

/* Q32.32 products and quotients, rounded to nearest with ties toward +inf;
 * the result must fit in an fx_t. */
fx_t fx_mul(fx_t a, fx_t b);
/* a / b for a >= 0, b > 0. */
fx_t fx_div(fx_t a, fx_t b);
/* round(a * b / c) for a, b >= 0, c > 0, with one rounding (the exact
 * product a * b has up to 128 bits). */
uint64_t fx_muldiv(uint64_t a, uint64_t b, uint64_t c);

/* A decimal in units of 1e-9 (parse_fixed with scale 9) as fx_t, rounded. */
fx_t fx_from_e9(uint64_t v);

/* sqrt(x) of x >= 0, correctly rounded (ties upward). */
fx_t fx_sqrt(fx_t x);

/* log2(x) in Q57 of x > 0 given as Q32.32 (so -32 <= result < 32). x <= 0
 * gives INT64_MIN. */
int64_t fx_log2_q57(uint64_t x);

/* log2(x) as fx_t, rounded from fx_log2_q57. */
fx_t fx_log2(uint64_t x);

/* 2^y for y in Q57 as a mantissa in [2^63, 2^64), *e set so that the value
 * is m * 2^(*e - 63). */
uint64_t fx_exp2_m(int64_t y, int *e);

/* The natural logarithm and exponential in the same formats: ln(x) in Q57
 * of x > 0 as Q32.32, and e^y of y in Q57 (clamped to |y| <= 44) as
 * mantissa and exponent. */
int64_t fx_ln_q57(uint64_t x);
uint64_t fx_exp_m(int64_t y, int *e);

/* x^y for x > 0 as Q32.32 and y in Q57, as mantissa and exponent like
 * fx_exp2_m. |y log2 x| must stay below 63; it is clamped there. */
uint64_t fx_pow_m(uint64_t x, int64_t y, int *e);

/* round(a * m * 2^(e - 63)) of a >= 0 and a mantissa-exponent pair: scale
 * Q32.32 a by a power's value; saturates at INT64_MAX. */
fx_t fx_mul_m(uint64_t a, uint64_t m, int e);

/* Q57 product round(a * b / 2^57), for |a * b| < 2^120. */
int64_t fx_mul_q57(int64_t a, int64_t b);

/* a * b / 2^k of signed a, b for 1 <= k <= 63: rounded to nearest with ties
 * upward when round is true, else floored. The result must fit in an
 * int64_t. The portable version is what the others do without __int128. */
int64_t fx_smul(int64_t a, int64_t b, unsigned k, bool round);
int64_t fx_smul_portable(int64_t a, int64_t b, unsigned k, bool round);

/* round(m * 2^(e - 63 + frac)) of a mantissa-exponent pair: the value in a
 * fixed-point format with frac fraction bits, saturating at UINT64_MAX. */
uint64_t fx_m_to_fixed(uint64_t m, int e, unsigned frac);

/* The one printer of fixed-point values: x (Q32; a negative x prints as 0)
 * rounded half up to `decimals` digits (fmt.h's fmt_ratio, exact); fx_fmt_trim
 * drops trailing zeros and a bare point (fmt_ratio_trim). */
void fx_fmt(const aj_out_t *o, fx_t x, unsigned decimals);
void fx_fmt_trim(const aj_out_t *o, fx_t x, unsigned decimals);

#endif
