/* fixmath.c - exact integer arithmetic behind antjam's real numbers. */
#include <stddef.h>
#include "fixmath.h"
#include "fixmath_tables.h"
#include "aj_util.h"

#define LO32(x) ((x) & UINT64_C(0xffffffff))
#define Q62_ONE (UINT64_C(1) << 62)

/* ---- 128-bit integers ------------------------------------------------------ */

void fx_umul128_portable(uint64_t a, uint64_t b, fx_u128_t *p)
{
    uint64_t a0 = LO32(a), a1 = a >> 32, b0 = LO32(b), b1 = b >> 32;
    uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
    uint64_t mid = (p00 >> 32) + LO32(p01) + LO32(p10); /* < 3 * 2^32 */
    p->lo = (mid << 32) | LO32(p00);
    p->hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
}

unsigned fx_clz64(uint64_t x)
{
    return aj_clz64(x);
}

/* Long division in base 2^32 (Knuth's algorithm D for a two-digit divisor):
 * normalize d so its top bit is set, then find two 32-bit quotient digits,
 * each from an estimate by the divisor's top digit that is at most two too
 * big and is corrected down. */
uint64_t fx_udiv128_portable(const fx_u128_t *n, uint64_t d, uint64_t *rem)
{
    unsigned s = fx_clz64(d);
    uint64_t dn = d << s, d1 = dn >> 32, d0 = LO32(dn);
    uint64_t u1 = s ? (n->hi << s) | (n->lo >> (64u - s)) : n->hi; /* < dn */
    uint64_t u0 = n->lo << s, u0h = u0 >> 32, u0l = LO32(u0);
    uint64_t q1, q0, r, u21;

    q1 = u1 / d1;
    r = u1 - q1 * d1;
    while ((q1 >> 32) || q1 * d0 > ((r << 32) | u0h)) {
        q1--;
        r += d1;
        if (r >> 32)
            break;
    }
    /* The partial remainder is below dn, so arithmetic mod 2^64 is exact. */
    u21 = (u1 << 32) + u0h - q1 * dn;
    q0 = u21 / d1;
    r = u21 - q0 * d1;
    while ((q0 >> 32) || q0 * d0 > ((r << 32) | u0l)) {
        q0--;
        r += d1;
        if (r >> 32)
            break;
    }
    if (rem)
        *rem = ((u21 << 32) + u0l - q0 * dn) >> s;
    return (q1 << 32) | q0;
}

uint64_t fx_udiv128(const fx_u128_t *n, uint64_t d, uint64_t *rem)
{
#if FX_HAVE_INT128
    fx_u128n_ x = ((fx_u128n_)n->hi << 64) | n->lo;
    uint64_t q = (uint64_t)(x / d);
    if (rem)
        *rem = n->lo - q * d; /* x - q d < d, so mod 2^64 is exact */
    return q;
#else
    return fx_udiv128_portable(n, d, rem);
#endif
}

void fx_u128_add(fx_u128_t *r, const fx_u128_t *a, const fx_u128_t *b)
{
    uint64_t lo = a->lo + b->lo;
    r->hi = a->hi + b->hi + (lo < a->lo);
    r->lo = lo;
}

void fx_u128_sub(fx_u128_t *r, const fx_u128_t *a, const fx_u128_t *b)
{
    uint64_t lo = a->lo - b->lo;
    r->hi = a->hi - b->hi - (a->lo < b->lo);
    r->lo = lo;
}

void fx_u128_shr(fx_u128_t *r, const fx_u128_t *a, unsigned k)
{
    uint64_t hi = a->hi, lo = a->lo;
    if (k >= 64) {
        r->lo = hi >> (k - 64);
        r->hi = 0;
    } else if (k) {
        r->lo = (lo >> k) | (hi << (64u - k));
        r->hi = hi >> k;
    } else {
        r->lo = lo;
        r->hi = hi;
    }
}

void fx_u128_shl(fx_u128_t *r, const fx_u128_t *a, unsigned k)
{
    uint64_t hi = a->hi, lo = a->lo;
    if (k >= 64) {
        r->hi = lo << (k - 64);
        r->lo = 0;
    } else if (k) {
        r->hi = (hi << k) | (lo >> (64u - k));
        r->lo = lo << k;
    } else {
        r->hi = hi;
        r->lo = lo;
    }
}

bool fx_u128_lt(const fx_u128_t *a, const fx_u128_t *b)
{
    return a->hi < b->hi || (a->hi == b->hi && a->lo < b->lo);
}

#if !FX_HAVE_INT128
uint64_t fx_u128_round_shr(const fx_u128_t *a, unsigned k)
{
    return fx_u128_round_shr_(a, k);
}
#endif

uint64_t fx_udiv128_round(const fx_u128_t *n, uint64_t d)
{
    uint64_t r, q = fx_udiv128(n, d, &r);
    return q + (r >= d - r);
}

/* ---- signed products -------------------------------------------------------- */

static uint64_t mag(int64_t x)
{
    return x < 0 ? (uint64_t)0 - (uint64_t)x : (uint64_t)x;
}

/* floor(x / 2^k) of a signed x, without relying on how >> treats negatives. */
static int64_t asr(int64_t x, unsigned k)
{
    return x >= 0 ? x >> k : -1 - ((-1 - x) >> k);
}


int64_t fx_smul_portable(int64_t a, int64_t b, unsigned k, bool round)
{
    fx_u128_t p;
    bool neg = (a < 0) != (b < 0);
    uint64_t bias, q;
    fx_umul128_portable(mag(a), mag(b), &p);
    /* For P = |a b| that is floor((P + h) / 2^k) with h = 2^(k-1) or 0; for
     * -P it is -ceil((P - h) / 2^k) = -floor((P + 2^k - 1 - h) / 2^k). */
    if (neg)
        bias = (UINT64_C(1) << (round ? k - 1u : k)) - 1u;
    else
        bias = round ? UINT64_C(1) << (k - 1u) : 0u;
    fx_u128_add64(&p, bias);
    q = (p.lo >> k) | (p.hi << (64u - k));
    return neg ? -(int64_t)q : (int64_t)q;
}

/* The same on a compiler with __int128, without branches (the signs in the
 * series alternate, and a branch on them would be mispredicted): GCC and
 * Clang shift negative numbers arithmetically, which is the floor. */
static inline int64_t smul_shr(int64_t a, int64_t b, unsigned k, bool round)
{
#if FX_HAVE_INT128
    fx_i128n_ p = (fx_i128n_)a * b;
    if (round)
        p += (fx_i128n_)1 << (k - 1u);
    return (int64_t)(p >> k);
#else
    return fx_smul_portable(a, b, k, round);
#endif
}

int64_t fx_smul(int64_t a, int64_t b, unsigned k, bool round)
{
    return smul_shr(a, b, k, round);
}

fx_t fx_mul(fx_t a, fx_t b)
{
    return smul_shr(a, b, FX_FRAC, true);
}

int64_t fx_mul_q57(int64_t a, int64_t b)
{
    return smul_shr(a, b, FX_Q57_FRAC, true);
}

fx_t fx_div(fx_t a, fx_t b)
{
    fx_u128_t n;
    if (a <= 0 || b <= 0)
        return 0;
    n.hi = (uint64_t)a >> 32;
    n.lo = (uint64_t)a << 32;
    if (n.hi >= (uint64_t)b / 2u)
        return INT64_MAX;
    return (fx_t)fx_udiv128_round(&n, (uint64_t)b);
}

uint64_t fx_muldiv(uint64_t a, uint64_t b, uint64_t c)
{
    fx_u128_t p;
    fx_umul128(a, b, &p);
    if (c == 0 || p.hi >= c / 2u)
        return UINT64_MAX;
    return fx_udiv128_round(&p, c);
}

fx_t fx_from_e9(uint64_t v)
{
    return (fx_t)fx_muldiv(v, (uint64_t)FX_ONE, 1000000000u);
}

/* ---- square root ------------------------------------------------------------- */

fx_t fx_sqrt(fx_t x)
{
    fx_u128_t X, sq;
    uint64_t s, t, q;
    unsigned bits;
    if (x <= 0)
        return 0;
    /* sqrt(x / 2^32) * 2^32 = sqrt(x * 2^32): the integer root of X. */
    X.hi = (uint64_t)x >> 32;
    X.lo = (uint64_t)x << 32;
    bits = 128u - (X.hi ? fx_clz64(X.hi) : 64u + fx_clz64(X.lo));
    s = UINT64_C(1) << ((bits + 1u) / 2u); /* >= sqrt(X) */
    /* Newton's iteration from above decreases to floor(sqrt(X)). */
    for (;;) {
        q = fx_udiv128(&X, s, NULL);
        t = (s + q) / 2u;
        if (t >= s)
            break;
        s = t;
    }
    /* Round: up when X - s^2 > s, i.e. X >= (s + 1/2)^2. */
    fx_umul128(s, s, &sq);
    fx_u128_sub(&sq, &X, &sq);
    return (fx_t)(s + (sq.hi || sq.lo > s));
}

/* ---- log2, exp2, pow ------------------------------------------------------------ */

static uint64_t rom_u64(const uint32_t *t, unsigned j)
{
    return ((uint64_t)ANTJAM_ROM_READ_U32(&t[2u * j]) << 32) | ANTJAM_ROM_READ_U32(&t[2u * j + 1u]);
}

/* floor(a * b / 2^62) of signed Q62 values. */
static int64_t mul62(int64_t a, int64_t b)
{
    return smul_shr(a, b, 62, false);
}

/* floor(a * b / 2^62) of unsigned values (the result must fit). */
static uint64_t mul62u(uint64_t a, uint64_t b)
{
    fx_u128_t p;
    fx_umul128(a, b, &p);
    return (p.hi << 2) | (p.lo >> 62);
}

/* x = 2^e * m / 2^63 with m in [2^63, 2^64); m lies in the interval j of
 * [1, 2) split in 32, and r_j ~ 1 / (middle of that interval), so
 * m r_j = 1 + z with |z| < 0.0154. Then log2(m) = log2(1 + z) - log2(r_j),
 * and the series of log2(1 + z) to z^8 leaves an error below 8e-18. The
 * series is evaluated by Estrin's scheme (pairs, then z^2 and z^4), which
 * takes half the sequential multiplications of Horner's rule. */
int64_t fx_log2_q57(uint64_t x)
{
    unsigned k, j;
    uint64_t m, r;
    int64_t z, z2, z4, q0, q1, h, e;
    fx_u128_t p;
    if (!x)
        return INT64_MIN;
    k = fx_clz64(x);
    m = x << k;
    e = 31 - (int64_t)k;
    if (m == UINT64_C(1) << 63)
        return e * ((int64_t)1 << 57); /* a power of two: exact */
    j = (unsigned)(m >> 58) & 31u;
    r = ANTJAM_ROM_READ_U32(&fx_log2_r[j]);
    fx_umul128(m, r, &p);
    /* m r / 2^32 in Q63 is 1 + z; z in Q62. */
    z = (int64_t)(((p.hi << 32) | (p.lo >> 32)) >> 1) - (int64_t)Q62_ONE;
    z2 = mul62(z, z);
    z4 = mul62(z2, z2);
    q0 = FX_LOG2_C1 + mul62(z, FX_LOG2_C2) + mul62(z2, FX_LOG2_C3 + mul62(z, FX_LOG2_C4));
    q1 = FX_LOG2_C5 + mul62(z, FX_LOG2_C6) + mul62(z2, FX_LOG2_C7 + mul62(z, FX_LOG2_C8));
    h = mul62(z, q0 + mul62(z4, q1)) + (int64_t)rom_u64(fx_log2_t, j); /* log2(m/2^63), Q62 */
    return e * ((int64_t)1 << 57) + asr(h + 16, 5);
}

fx_t fx_log2(uint64_t x)
{
    int64_t l = fx_log2_q57(x);
    return l == INT64_MIN ? INT64_MIN : asr(l + ((int64_t)1 << 24), 25);
}

/* y = i + j/32 + g with whole i, j in 0 .. 31 and g in [0, 1/32): 2^y =
 * 2^i 2^(j/32) 2^g, the middle factor from the table, the last from the
 * series of e^(g ln 2) to the 7th power (error below 3e-19), by Estrin's
 * scheme like fx_log2_q57. */
uint64_t fx_exp2_m(int64_t y, int *e)
{
    int64_t i = asr(y, 57);
    uint64_t f = (uint64_t)(y - i * ((int64_t)1 << 57)); /* [0, 2^57) */
    unsigned j = (unsigned)(f >> 52);
    uint64_t g = (f & ((UINT64_C(1) << 52) - 1u)) << 5; /* Q62, < 2^57 */
    uint64_t g2 = mul62u(g, g), g4 = mul62u(g2, g2), q0, q1, h;
    fx_u128_t p;
    q0 = FX_EXP2_C1 + mul62u(g, FX_EXP2_C2) + mul62u(g2, FX_EXP2_C3 + mul62u(g, FX_EXP2_C4));
    q1 = FX_EXP2_C5 + mul62u(g, FX_EXP2_C6) + mul62u(g2, FX_EXP2_C7);
    h = Q62_ONE + mul62u(g, q0 + mul62u(g4, q1)); /* 2^g in Q62 */
    fx_umul128(rom_u64(fx_exp2_t, j), h, &p);
    *e = (int)i;
    return fx_u128_round_shr(&p, 62); /* in [2^63, 2^64): 2^(j/32 + g) < 2 */
}

int64_t fx_ln_q57(uint64_t x)
{
    int64_t l = fx_log2_q57(x);
    return l == INT64_MIN ? INT64_MIN : smul_shr(l, (int64_t)FX_LN2_Q62, 62, true);
}

uint64_t fx_exp_m(int64_t y, int *e)
{
    const int64_t lim = 44 * ((int64_t)1 << 57); /* 44 log2(e) < 64 */
    if (y > lim)
        y = lim;
    if (y < -lim)
        y = -lim;
    return fx_exp2_m(smul_shr(y, (int64_t)FX_LOG2E_Q62, 62, true), e);
}

uint64_t fx_pow_m(uint64_t x, int64_t y, int *e)
{
    const int64_t lim = 63 * ((int64_t)1 << 57);
    int64_t t = fx_mul_q57(fx_log2_q57(x), y);
    if (t > lim)
        t = lim;
    if (t < -lim)
        t = -lim;
    return fx_exp2_m(t, e);
}

fx_t fx_mul_m(uint64_t a, uint64_t m, int e)
{
    fx_u128_t p, t;
    int s = 63 - e;
    uint64_t r;
    fx_umul128(a, m, &p);
    if (s <= 0) {
        unsigned ls = (unsigned)-s;
        if (p.hi || (p.lo && (ls >= 63u || (p.lo >> (63u - ls)) != 0)))
            return INT64_MAX;
        return (fx_t)(p.lo << ls);
    }
    if (s > 128)
        return 0;
    if (s == 128)
        return (fx_t)(p.hi >> 63);
    fx_u128_shr(&t, &p, (unsigned)s);
    if (t.hi)
        return INT64_MAX;
    r = fx_u128_round_shr(&p, (unsigned)s);
    return r > (uint64_t)INT64_MAX ? INT64_MAX : (fx_t)r;
}

uint64_t fx_m_to_fixed(uint64_t m, int e, unsigned frac)
{
    int s = 63 - e - (int)frac; /* the value is m / 2^s */
    fx_u128_t t;
    if (s <= 0)
        return (s < -63 || (s < 0 && (m >> (64 + s)) != 0)) ? UINT64_MAX : m << -s;
    if (s > 64)
        return 0;
    if (s == 64)
        return m >> 63;
    t.hi = 0;
    t.lo = m;
    return fx_u128_round_shr(&t, (unsigned)s);
}

void fx_fmt(const aj_out_t *o, fx_t x, unsigned decimals)
{
    fmt_ratio(o, (uint64_t)(x < 0 ? 0 : x), (uint64_t)FX_ONE, decimals);
}

void fx_fmt_trim(const aj_out_t *o, fx_t x, unsigned decimals)
{
    fmt_ratio_trim(o, (uint64_t)(x < 0 ? 0 : x), (uint64_t)FX_ONE, decimals);
}
