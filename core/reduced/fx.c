/* fx.c - exact integer arithmetic behind antjam's real numbers: signed
 * products, quotients, the square root, log2, exp2 and pow, and printing;
 * the 128-bit integers under them are fx_u128.c's. */
#include <stddef.h>
#include "reduced/fx.h"
#include "reduced/fx_tables.h"
#include "base/aj_util.h"

#define Q62_ONE (UINT64_C(1) << 62)

#ifdef ANTJAM_FX_SMALL
/* The top nonzero byte, then its bits: on an 8-bit core the library's
 * count through 64-, 32- and 16-bit steps is twice the flash. */
unsigned fx_clz64(uint64_t x)
{
    const unsigned char *b = (const unsigned char *)(const void *)&x + 8;
    unsigned n = 0;
    while (n < 64u && !*--b)
        n += 8;
    if (n < 64u)
        for (unsigned char v = *b; !(v & 0x80u); v = (unsigned char)(v << 1))
            n++;
    return n;
}
#else
unsigned fx_clz64(uint64_t x)
{
    return aj_clz64(x);
}
#endif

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
#ifdef ANTJAM_FX_SMALL
    fx_u128_shr(&p, &p, k);
    q = p.lo;
#else
    q = (p.lo >> k) | (p.hi << (64u - k));
#endif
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

#ifdef ANTJAM_FX_SMALL
/* The same root digit by digit (base 4) in 128-bit words: floor(sqrt(X))
 * and the remainder X - root^2, then the same rounding. */
fx_t fx_sqrt(fx_t x)
{
    fx_u128_t rem, root, bit, t;
    unsigned i;
    if (x <= 0)
        return 0;
    rem.hi = 0;
    rem.lo = (uint64_t)x;
    fx_u128_shl(&rem, &rem, 32); /* X = x 2^32 */
    root.hi = root.lo = 0;
    bit.hi = UINT64_C(1) << 30; /* 4^47 = 2^94 > X / 2 (X < 2^95) */
    bit.lo = 0;
    for (i = 0; i < 48; i++) { /* bit = 4^47 .. 4^0 */
        fx_u128_add(&t, &root, &bit);
        fx_u128_shr(&root, &root, 1);
        if (!fx_u128_lt(&rem, &t)) {
            fx_u128_sub(&rem, &rem, &t);
            fx_u128_add(&root, &root, &bit);
        }
        fx_u128_shr(&bit, &bit, 2);
    }
    return (fx_t)(root.lo + fx_u128_lt(&root, &rem)); /* up when X - s^2 > s */
}
#else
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
#endif

/* ---- log2, exp2, pow ------------------------------------------------------------ */

static uint64_t rom_u64(const uint32_t *t, unsigned j)
{
#ifdef ANTJAM_FX_SMALL
    /* The low word's bytes, then the high word's, lowest first. */
    uint64_t v;
    unsigned char *b = (unsigned char *)(void *)&v;
    const char *lo = (const char *)&t[2u * j + 1u], *hi = (const char *)&t[2u * j];
    unsigned k;
    for (k = 0; k < 4u; k++) {
        b[k] = (unsigned char)ANTJAM_ROM_READ_U8(lo + k);
        b[k + 4u] = (unsigned char)ANTJAM_ROM_READ_U8(hi + k);
    }
    return v;
#else
    return ((uint64_t)ANTJAM_ROM_READ_U32(&t[2u * j]) << 32) | ANTJAM_ROM_READ_U32(&t[2u * j + 1u]);
#endif
}

/* floor(a * b / 2^62) of signed Q62 values. */
static int64_t mul62(int64_t a, int64_t b)
{
    return smul_shr(a, b, 62, false);
}

/* The series' coefficients (fx_tables.h) as words for rom_u64: the
 * log2 series' C1 .. C8, then the exp2 series' C1 .. C7 and a zero. */
#define ROM_W(c) (uint32_t)((uint64_t)(c) >> 32), (uint32_t)(uint64_t)(c)
static const uint32_t series_c[32] ANTJAM_ROM = {
    ROM_W(FX_LOG2_C1), ROM_W(FX_LOG2_C2), ROM_W(FX_LOG2_C3), ROM_W(FX_LOG2_C4),
    ROM_W(FX_LOG2_C5), ROM_W(FX_LOG2_C6), ROM_W(FX_LOG2_C7), ROM_W(FX_LOG2_C8),
    ROM_W(FX_EXP2_C1), ROM_W(FX_EXP2_C2), ROM_W(FX_EXP2_C3), ROM_W(FX_EXP2_C4),
    ROM_W(FX_EXP2_C5), ROM_W(FX_EXP2_C6), ROM_W(FX_EXP2_C7), ROM_W(0)};

/* c_0 + z c_1 + z2 (c_2 + z c_3) for the coefficients c_j = series_c's
 * words j0 + j, each product floored to Q62 (mul62): one half of Estrin's
 * scheme. The exp2 series' values are all positive, where mul62 is the
 * unsigned floor too. */
static int64_t estrin4(int64_t z, int64_t z2, unsigned j0)
{
    const uint32_t *c = series_c + 2u * j0;
    int64_t h = mul62(z2, (int64_t)rom_u64(c, 2) + mul62(z, (int64_t)rom_u64(c, 3)));
    h += mul62(z, (int64_t)rom_u64(c, 1));
    return h + (int64_t)rom_u64(c, 0);
}

/* z (q0 + z^4 q1) in Q62, with q0 and q1 the halves of Estrin's scheme
 * from series_c's words j0 and j0 + 4: both series' last steps. */
static int64_t series(int64_t z, unsigned j0)
{
    int64_t z2 = mul62(z, z);
    int64_t h = mul62(mul62(z2, z2), estrin4(z, z2, j0 + 4u));
    return mul62(z, estrin4(z, z2, j0) + h);
}

/* x = 2^e * m / 2^63 with m in [2^63, 2^64); m lies in the interval j of
 * [1, 2) split in 32, and r_j ~ 1 / (middle of that interval), so
 * m r_j = 1 + z with |z| < 0.0154. Then log2(m) = log2(1 + z) - log2(r_j),
 * and the series of log2(1 + z) to z^8 leaves an error below 8e-18. The
 * series is evaluated by Estrin's scheme (pairs, then z^2 and z^4), which
 * takes half the sequential multiplications of Horner's rule. */
/* z for m in the interval j: m r_j / 2^32 in Q63 is 1 + z; z in Q62
 * (m r_j < 2^96). Apart, so that the product's words are not on the stack
 * while the series is summed. */
static int64_t log2_z(uint64_t m, unsigned j)
{
    fx_u128_t p;
    fx_umul128(m, ANTJAM_ROM_READ_U32(&fx_log2_r[j]), &p);
    fx_u128_shr(&p, &p, 33);
    return (int64_t)p.lo - (int64_t)Q62_ONE;
}

int64_t fx_log2_q57(uint64_t x)
{
    unsigned k, j;
    uint64_t m;
    int64_t z, h, e;
    if (!x)
        return INT64_MIN;
    k = fx_clz64(x);
    m = x << k;
    e = (31 - (int64_t)k) * ((int64_t)1 << 57);
    if (m == UINT64_C(1) << 63)
        return e; /* a power of two: exact */
    j = (unsigned)(m >> 58) & 31u;
    z = log2_z(m, j);
    /* z (q0 + z^4 q1) with q0 = C1 + z C2 + z^2 (C3 + z C4) and
     * q1 = C5 + z C6 + z^2 (C7 + z C8) */
    h = series(z, 0) + (int64_t)rom_u64(fx_log2_t, j); /* log2(m/2^63), Q62 */
    return e + asr(h + 16, 5);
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
    /* j and g are bits 52 .. 56 and 0 .. 51 of y - i 2^57, which are y's. */
    unsigned j = (unsigned)((uint64_t)y >> 52) & 31u;
    int64_t g = (int64_t)(((uint64_t)y & ((UINT64_C(1) << 52) - 1u)) << 5), h; /* Q62 */
    fx_u128_t p;
    *e = (int)asr(y, 57); /* i */
    /* 1 + g (q0 + g^4 q1) with q0 = C1 + g C2 + g^2 (C3 + g C4), q1 = C5 + g C6 + g^2 C7 */
    h = (int64_t)Q62_ONE + series(g, 8); /* 2^g in Q62 */
    fx_umul128(rom_u64(fx_exp2_t, j), (uint64_t)h, &p);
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
