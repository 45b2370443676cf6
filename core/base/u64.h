/* u64.h - 64-bit unsigned words by pointer: times or divided
 * by a small number, a step of a long division, a copy, a sum and a
 * difference.
 *
 * On an 8-bit core each inline 64-bit multiply, divide, compare or copy is
 * a long run of instructions; the parser's and the formatter's digits
 * (parse.h, fmt.h), the copies between the console's and the models'
 * structures and the SCA's counters (sca.h) go through these instead.
 * Owns nothing.
 */
#ifndef U64_H
#define U64_H
#include <stdbool.h>
#include <stdint.h>
#include "base/aj_config.h"

/* With ANTJAM_FX_SMALL (the uno) these are out of line, as loops over the
 * bytes (u64.c); elsewhere they are the compiler's own 64-bit arithmetic,
 * inline, so that a division by a constant stays a product on the host's
 * printing path. The results are the same. */

/* *q = *n / *d and *n = *n % *d (*d > 0): out of line on every target (the
 * library's 64-bit division is linked anyway). */
void u64_divmod(uint64_t *q, uint64_t *n, const uint64_t *d);

#ifdef ANTJAM_FX_SMALL
/* *v = *v * m + a (m and a at most 255): the part above 64 bits, 0 when the
 * result fits. */
unsigned u64_mul_add(uint64_t *v, unsigned m, unsigned a);

/* The 64-bit word at src to dst (a uint64_t or int64_t each): one call
 * where an 8-bit core copies a word between two structures a byte and a
 * pointer swap at a time. */
void u64_copy(void *dst, const void *src);

/* *r -= *d when *r >= *d: whether it did (a step of a long division). */
bool u64_sub_if(uint64_t *r, const uint64_t *d);

/* *v = *v / d (1 <= d <= 255): the remainder. */
unsigned u64_div(uint64_t *v, unsigned d);

/* *total += *v; *total += v; *d = *a - *b (all modulo 2^64). */
void u64_add(uint64_t *total, const uint64_t *v);
void u64_add32(uint64_t *total, uint32_t v);
void u64_sub(uint64_t *d, const uint64_t *a, const uint64_t *b);
#else
static inline unsigned u64_mul_add(uint64_t *v, unsigned m, unsigned a)
{
    uint64_t lo = (*v & 0xffffffffu) * m + a, hi = (*v >> 32) * m + (lo >> 32);
    *v = hi << 32 | (lo & 0xffffffffu);
    return (unsigned)(hi >> 32);
}

static inline void u64_copy(void *dst, const void *src)
{
    *(uint64_t *)dst = *(const uint64_t *)src;
}

static inline bool u64_sub_if(uint64_t *r, const uint64_t *d)
{
    if (*r < *d)
        return false;
    *r -= *d;
    return true;
}

static inline unsigned u64_div(uint64_t *v, unsigned d)
{
    unsigned r = (unsigned)(*v % d);
    *v /= d;
    return r;
}

static inline void u64_add(uint64_t *total, const uint64_t *v)
{
    *total += *v;
}

static inline void u64_add32(uint64_t *total, uint32_t v)
{
    *total += v;
}

static inline void u64_sub(uint64_t *d, const uint64_t *a, const uint64_t *b)
{
    *d = *a - *b;
}
#endif
#endif
