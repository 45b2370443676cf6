/* fx_u128.c - the 128-bit unsigned integers (fx_u128_t, fx.h)
 * behind the fixed-point products, quotients and logarithms: word-wise, or
 * with ANTJAM_FX_SMALL as loops over the bytes (the same exact results). */
#include <stddef.h>
#include "reduced/fx.h"
#include "base/aj_util.h"

#define LO32(x) ((x) & UINT64_C(0xffffffff))

#ifdef ANTJAM_FX_SMALL
/* The helpers as loops over the numbers' bytes, lowest first: on an 8-bit
 * core every 64-bit operation is a long run of instructions, and these take a
 * fraction of the flash of the word-wise code below (and more time). The same
 * exact integer results. */
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "ANTJAM_FX_SMALL reads the bytes of a number lowest first: a little-endian target"
#endif

typedef unsigned char byte_t;

#define BYTES(p) ((byte_t *)(void *)(p))
#define CBYTES(p) ((const byte_t *)(const void *)(p))

/* r = a + b (sub: a - b) over n bytes; the carry out (sub: 1 when no borrow).
 * r may be a or b. */
static unsigned bsum(byte_t *r, const byte_t *a, const byte_t *b, unsigned n, unsigned sub)
{
    unsigned c = sub, i;
    byte_t m = (byte_t)(0u - sub);
    for (i = 0; i < n; i++) {
        c += (unsigned)a[i] + (byte_t)(b[i] ^ m);
        r[i] = (byte_t)c;
        c >>= 8;
    }
    return c;
}

/* n bytes from a to r. */
static void bcopy(byte_t *r, const byte_t *a, unsigned n)
{
    while (n--)
        *r++ = *a++;
}

void fx_umul128_portable(uint64_t a, uint64_t b, fx_u128_t *p)
{
    const byte_t *x = CBYTES(&a), *y = CBYTES(&b);
    byte_t *r = BYTES(p);
    unsigned i, j;
    for (i = 0; i < 16; i++)
        r[i] = 0;
    for (i = 0; i < 8; i++) {
        unsigned c = 0; /* x_i y_j + r + c < 2^16 */
        for (j = 0; j < 8; j++) {
            c += (unsigned)x[i] * y[j] + r[i + j];
            r[i + j] = (byte_t)c;
            c >>= 8;
        }
        r[i + 8] = (byte_t)c;
    }
}

/* Restoring division a bit at a time: the 128-bit n and a ninth high byte
 * shift left through the partial remainder (bytes 8 .. 16, below 2d), and
 * each quotient bit enters at the bottom. */
uint64_t fx_udiv128_portable(const fx_u128_t *n, uint64_t d, uint64_t *rem)
{
    byte_t x[17], t[8];
    uint64_t q;
    unsigned i, j;
    bcopy(x, CBYTES(n), 16);
    x[16] = 0;
    for (i = 0; i < 64; i++) {
        unsigned c = 0;
        for (j = 0; j < 17; j++) {
            c |= (unsigned)x[j] << 1;
            x[j] = (byte_t)c;
            c >>= 8;
        }
        c = bsum(t, x + 8, CBYTES(&d), 8, 1) + x[16] + 0xffu;
        if (c >> 8) { /* no borrow: the remainder is at least d */
            bcopy(x + 8, t, 8);
            x[16] = (byte_t)c;
            x[0] |= 1u;
        }
    }
    bcopy(BYTES(&q), x, 8);
    if (rem)
        bcopy(BYTES(rem), x + 8, 8);
    return q;
}

void fx_u128_add(fx_u128_t *r, const fx_u128_t *a, const fx_u128_t *b)
{
    bsum(BYTES(r), CBYTES(a), CBYTES(b), 16, 0);
}

void fx_u128_sub(fx_u128_t *r, const fx_u128_t *a, const fx_u128_t *b)
{
    bsum(BYTES(r), CBYTES(a), CBYTES(b), 16, 1);
}

void fx_u128_add64(fx_u128_t *r, uint64_t v)
{
    fx_u128_t w;
    w.lo = v;
    w.hi = 0;
    fx_u128_add(r, r, &w);
}

/* Byte i of a 128-bit a, 0 outside 0 .. 15. */
static unsigned byte_at(const byte_t *a, int i)
{
    return i >= 0 && i < 16 ? a[i] : 0u;
}

void fx_u128_shr(fx_u128_t *r, const fx_u128_t *a, unsigned k)
{
    const byte_t *x = CBYTES(a);
    byte_t t[16];
    int i, j = (int)(k >> 3);
    for (i = 0; i < 16; i++)
        t[i] = (byte_t)((byte_at(x, i + j) | byte_at(x, i + j + 1) << 8) >> (k & 7u));
    bcopy(BYTES(r), t, 16);
}

void fx_u128_shl(fx_u128_t *r, const fx_u128_t *a, unsigned k)
{
    const byte_t *x = CBYTES(a);
    byte_t t[16];
    int i, j = (int)(k >> 3);
    for (i = 0; i < 16; i++)
        t[i] = (byte_t)(((byte_at(x, i - j) << 8 | byte_at(x, i - j - 1)) << (k & 7u)) >> 8);
    bcopy(BYTES(r), t, 16);
}

bool fx_u128_lt(const fx_u128_t *a, const fx_u128_t *b)
{
    fx_u128_t t;
    return !bsum(BYTES(&t), CBYTES(a), CBYTES(b), 16, 1); /* a - b borrows */
}

/* The low word of (a + 2^(k-1)) / 2^k (mod 2^128), which is what the
 * word-wise version computes for every 1 <= k <= 127. */
uint64_t fx_u128_round_shr(const fx_u128_t *a, unsigned k)
{
    fx_u128_t t, h;
    h.lo = 1;
    h.hi = 0;
    fx_u128_shl(&h, &h, k - 1u);
    fx_u128_add(&t, a, &h);
    fx_u128_shr(&t, &t, k);
    return t.lo;
}
#else
void fx_umul128_portable(uint64_t a, uint64_t b, fx_u128_t *p)
{
    uint64_t a0 = LO32(a), a1 = a >> 32, b0 = LO32(b), b1 = b >> 32;
    uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
    uint64_t mid = (p00 >> 32) + LO32(p01) + LO32(p10); /* < 3 * 2^32 */
    p->lo = (mid << 32) | LO32(p00);
    p->hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
}
/* One quotient digit of the long division below: the estimate u / d1 of
 * the digit of u 2^32 + next by dn = d1 2^32 + d0, corrected down while it
 * is too big (at most twice). */
static uint64_t qdigit(uint64_t u, uint64_t next, uint64_t d1, uint64_t d0)
{
    uint64_t q = u / d1, r = u - q * d1;
    while ((q >> 32) || q * d0 > ((r << 32) | next)) {
        q--;
        r += d1;
        if (r >> 32)
            break;
    }
    return q;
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
    uint64_t q1 = qdigit(u1, u0h, d1, d0), q0, u21;
    /* The partial remainder is below dn, so arithmetic mod 2^64 is exact. */
    u21 = (u1 << 32) + u0h - q1 * dn;
    q0 = qdigit(u21, u0l, d1, d0);
    if (rem)
        *rem = ((u21 << 32) + u0l - q0 * dn) >> s;
    return (q1 << 32) | q0;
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
#endif

uint64_t fx_udiv128(const fx_u128_t *n, uint64_t d, uint64_t *rem)
{
#if FX_HAVE_DIVQ
    uint64_t r, q = fx_udiv128_fast(n->hi, n->lo, d, &r);
    if (rem)
        *rem = r;
    return q;
#elif FX_HAVE_INT128
    fx_u128n_ x = ((fx_u128n_)n->hi << 64) | n->lo;
    uint64_t q = (uint64_t)(x / d);
    if (rem)
        *rem = n->lo - q * d; /* x - q d < d, so mod 2^64 is exact */
    return q;
#else
    return fx_udiv128_portable(n, d, rem);
#endif
}

uint64_t fx_udiv128_round(const fx_u128_t *n, uint64_t d)
{
    uint64_t r, q = fx_udiv128(n, d, &r);
    return q + (r >= d - r);
}
