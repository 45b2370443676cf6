/* parse.h - antjam's one number parser: decimal text to exact fixed point, no
 * libc, no floating point, so every target reads "0.95" as the same bits.
 *
 * Accepted: digits with an optional fraction and exponent: "500", "0.95", ".5",
 * "5.", "1e8", "2.5E-3". Refused with AJ_ERR_SYNTAX: empty text, signs other than
 * a leading '-', spaces, hexadecimal ("0x10"), "nan", "inf", trailing garbage.
 * A leading '-' on an otherwise valid number is AJ_ERR_RANGE (every antjam
 * parameter is non-negative), as is any value above the caller's maximum
 * ("1e999"); so is a whole part of 20 or more digits (>= 1e19). Digits past
 * the 19th significant one only round. On an error *out is left unchanged.
 */
#ifndef PARSE_H
#define PARSE_H

#include <stdbool.h>
#include <stdint.h>
#include "base/rng.h"

/* The unit of a 9-decimal fixed-point value: v stands for v / PARSE_E9. */
#define PARSE_E9 1000000000u

/* round(x * 10^scale) (half up) into *out. x itself, not the rounded value,
 * must not exceed max / 10^scale: "1.0000000004" at scale 9 is above a max
 * of 1e9, though it rounds to it. With whole = true the result must need no
 * rounding (AJ_ERR_NOT_INT otherwise). scale is at most 18. */
int parse_fixed(const char *s, unsigned scale, uint64_t max, bool whole, uint64_t *out);

/* A whole number in 0 .. max ("1e8" is fine, "1.5" is AJ_ERR_NOT_INT). */
int parse_u64(const char *s, uint64_t max, uint64_t *out);

/* A probability in [0, 1] as prob_t: the decimal rounded to 9 places, then to
 * the nearest multiple of 2^-31 (rng.h). */
int parse_prob(const char *s, prob_t *out);
/* The prob_t that parse_prob gives for a decimal of 9 places, v / 1e9 with
 * v <= 1e9 (what parse_fixed(s, 9, PARSE_E9, false, &v) accepts). */
prob_t parse_prob_of_e9(uint64_t v);

/* prob_t back to the probability it stands for, rounded to 9 decimals, as
 * round(p * 1e9): the inverse of parse_prob for up to 9 decimals. */
uint64_t parse_prob_e9(prob_t p);

#endif
