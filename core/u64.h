/* u64.h - a 64-bit unsigned integer times or divided by a small number, out
 * of line, for the one parser and the one formatter (parse.h, fmt.h).
 *
 * On an 8-bit core each inline 64-bit multiply, divide or compare is a long
 * run of instructions; the decimal digits of a number need only these two,
 * kept in one place. Owns nothing.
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

/* *q = *n / *d and *n = *n % *d (0 < *d < 2^63). */
void u64_divmod(uint64_t *q, uint64_t *n, const uint64_t *d);

/* *v = *v / d (1 <= d <= 255): the remainder. */
unsigned u64_div(uint64_t *v, unsigned d);
#endif
