/* spellopt.h - the spells' thresholds as the command line gives them, --up
 * and --down (core/sca/spell.h's rule), for every command that cuts n(t) into
 * free-flow and jam spells or times them.
 *
 * Each is a fraction of N, a/b with whole a and b (b at most SPELL_DEN_MAX)
 * or a decimal of at most 4 places; 0 < down < up <= 1. Printed reduced:
 * 0.75 and 6/8 both print as 3/4.
 */
#ifndef SPELLOPT_H
#define SPELLOPT_H

#include "cli.h"
#include "sca/spell.h"
#include "text/fmt.h"

/* --up and --down, rows of a cli table (the LED's rule by default). */
#define SPELLOPT_FLAGS                                                                         \
    {"up", "a/b", "3/4", "a jam starts where n >= up N (a/b, or a decimal of 4 places)"},      \
    {"down", "a/b", "1/3", "free flow starts again where n < down N; 0 < down < up <= 1"}

/* --up and --down into *r (both parsed before the pair is checked). */
int spellopt_parse(const cli_args_t *a, spell_rule_t *r);

/* The fraction num/den reduced, "3/4" ("1" for 1). */
void spellopt_put(const aj_out_t *o, unsigned num, unsigned den);

#endif
