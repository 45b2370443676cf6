/* u64.h - 64-bit unsigned words by pointer, out of line: times or divided
 * by a small number, a step of a long division, a copy, a sum and a
 * difference.
 *
 * On an 8-bit core each inline 64-bit multiply, divide, compare or copy is
 * a long run of instructions; the parser's and the formatter's digits
 * (parse.h, fmt.h), the copies between the console's and the models'
 * structures and the SCA's counters (sca.h) go through these instead. Owns nothing.
 */
#ifndef U64_H
#define U64_H
#include <stdbool.h>
#include <stdint.h>

/* *v = *v * m + a (m and a at most 255): the part above 64 bits, 0 when the
 * result fits. */
unsigned u64_mul_add(uint64_t *v, unsigned m, unsigned a);

/* The 64-bit word at src to dst (a uint64_t or int64_t each): one call
 * where an 8-bit core copies a word between two structures a byte and a
 * pointer swap at a time. */
void u64_copy(void *dst, const void *src);

/* *r -= *d when *r >= *d: whether it did (a step of a long division). */
bool u64_sub_if(uint64_t *r, const uint64_t *d);

/* *q = *n / *d and *n = *n % *d (*d > 0). */
void u64_divmod(uint64_t *q, uint64_t *n, const uint64_t *d);

/* *v = *v / d (1 <= d <= 255): the remainder. */
unsigned u64_div(uint64_t *v, unsigned d);

/* *total += *v; *total += v; *d = *a - *b (all modulo 2^64). */
void u64_add(uint64_t *total, const uint64_t *v);
void u64_add32(uint64_t *total, uint32_t v);
void u64_sub(uint64_t *d, const uint64_t *a, const uint64_t *b);
#endif
