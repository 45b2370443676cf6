/* u64.c - 64-bit unsigned words by pointer (u64.h), out of line: with
 * ANTJAM_FX_SMALL as loops over their bytes (elsewhere u64.h has them
 * inline), and the division on every target. */
#include "base/u64.h"
#include "base/aj_config.h"

#ifdef ANTJAM_FX_SMALL
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "ANTJAM_FX_SMALL reads the bytes of a number lowest first: a little-endian target"
#endif

unsigned u64_mul_add(uint64_t *v, unsigned m, unsigned a)
{
    unsigned char *b = (unsigned char *)v;
    unsigned i, c = a; /* below 2^16: 255 * 255 + 255 + 255 */
    for (i = 0; i < 8; i++) {
        c += b[i] * m;
        b[i] = (unsigned char)c;
        c >>= 8;
    }
    return c;
}

void u64_copy(void *dst, const void *src)
{
    unsigned char *d = dst;
    const unsigned char *s = src;
    unsigned i;
    for (i = 0; i < 8u; i++)
        d[i] = s[i];
}

bool u64_sub_if(uint64_t *r, const uint64_t *d)
{
    unsigned char *b = (unsigned char *)r, t[8];
    const unsigned char *e = (const unsigned char *)d;
    unsigned i, c = 1; /* 1 - the borrow */
    for (i = 0; i < 8; i++) {
        c += b[i] + (unsigned char)~e[i];
        t[i] = (unsigned char)c;
        c >>= 8;
    }
    if (c)
        for (i = 0; i < 8; i++)
            b[i] = t[i];
    return c != 0;
}

unsigned u64_div(uint64_t *v, unsigned d)
{
    unsigned char *b = (unsigned char *)v;
    unsigned i = 8, r = 0; /* below d */
    while (i--) {
        r = r << 8 | b[i]; /* below 256 d, at most 65535 */
        if (r < d) { /* this byte of the quotient is 0: no division */
            b[i] = 0;
            continue;
        }
        b[i] = (unsigned char)(r / d);
        r %= d;
    }
    return r;
}

/* The compiler's addition and subtraction, out of line: a call each instead
 * of the inline 64-bit operation. */
void u64_add(uint64_t *total, const uint64_t *v)
{
    *total += *v;
}

void u64_add32(uint64_t *total, uint32_t v)
{
    *total += v;
}

void u64_sub(uint64_t *d, const uint64_t *a, const uint64_t *b)
{
    *d = *a - *b;
}
#endif

void u64_divmod(uint64_t *q, uint64_t *n, const uint64_t *d)
{
    *q = *n / *d;
    *n %= *d;
}
