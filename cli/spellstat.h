/* spellstat.h - the complete spells of one state (core/sca/spell.h) summed:
 * their number, mean length and the standard error of that mean from the
 * spell-to-spell spread. The sums are exact integers, so runs pool by adding
 * them. Owns spellstat_t.
 */
#ifndef SPELLSTAT_H
#define SPELLSTAT_H

#include <stdint.h>
#include "reduced/fx.h"

typedef struct {
    uint64_t count; /* spells */
    uint64_t sum;   /* their lengths, summed */
    fx_u128_t sum2; /* the lengths' squares, summed */
} spellstat_t;

void spellstat_clear(spellstat_t *s);

/* One spell of length len. */
void spellstat_add(spellstat_t *s, uint64_t len);

/* s += t: the spells of another run. */
void spellstat_merge(spellstat_t *s, const spellstat_t *t);

/* The mean length times unit (a step's length in time), NAN with no spell. */
double spellstat_mean(const spellstat_t *s, double unit);

/* The standard error of the mean, sd / sqrt(count) with the sample standard
 * deviation (count - 1), times unit; NAN below 2 spells. The variance comes
 * from the exact sums while they total less than 2^42 steps (past that,
 * from their doubles). */
double spellstat_err(const spellstat_t *s, double unit);

#endif
