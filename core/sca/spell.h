/* spell.h - free flow and the jam: the hysteresis rule on the path-blocking
 * cluster's size n, and the spells of each state it cuts a series n(t) into.
 * Owns spell_rule_t and spell_t.
 *
 * The rule, with two fractions 0 < down < up <= 1 of the particle number N:
 * a jam starts at an observation with n >= up N and ends at one with
 * n < down N; in between the state stays as it was, so that a cluster forming
 * or melting does not make the state flicker. The LED's rule (console_jam) is
 * up = 3/4, down = 1/3. n and N are in any one unit (particles, or Q32.32
 * fixed point), each below 2^48.
 *
 * A spell is the time from the observation at which a state began to the one
 * at which the other began. Only spells that began at a change of state are
 * complete: the first spell, from the initial state, and the one still going
 * at the end are not reported. Usage (state in the caller's spell_t, no
 * allocation):
 *
 *   spell_t s;  uint64_t len;
 *   spell_init(&s, &rule);
 *   for each observation (t, n):
 *       switch (spell_feed(&s, t, n, N, &len)) {
 *       case SPELL_FREE: a free-flow spell of len ended at t; break;
 *       case SPELL_JAM:  a jam of len ended at t; break;
 *       default: break;
 *       }
 */
#ifndef SPELL_H
#define SPELL_H

#include <stdbool.h>
#include <stdint.h>

/* The largest denominator of up and down: n * den stays below 2^62. */
#define SPELL_DEN_MAX 10000u

/* up = up_num / up_den and down = down_num / down_den. */
typedef struct {
    uint16_t up_num, up_den, down_num, down_den;
} spell_rule_t;

/* The LED's rule: a jam from 4n >= 3N, free flow again from 3n < N. */
#define SPELL_RULE_LED {3u, 4u, 1u, 3u}

/* What spell_feed saw end. */
typedef enum {
    SPELL_NONE = 0, /* no complete spell ended at this observation */
    SPELL_FREE = 1, /* a free-flow spell ended: a jam began */
    SPELL_JAM = 2   /* a jam ended: free flow began */
} spell_kind_t;

typedef struct {
    spell_rule_t rule;
    uint64_t start; /* when the current spell began */
    bool jam;       /* the state now */
    bool begun;     /* whether there has been an observation */
    bool counted;   /* whether the current spell began at a change of state */
} spell_t;

/* Whether the rule is one: denominators 1 .. SPELL_DEN_MAX, 0 < down < up <= 1. */
bool spell_rule_ok(const spell_rule_t *r);

/* The state after an observation of n, from the state jam before it. */
bool spell_next(const spell_rule_t *r, bool jam, uint64_t n, uint64_t N);

/* Start before any observation (r must be spell_rule_ok): the first one
 * sets the initial state, free flow unless n >= up N, and begins the first
 * spell, which is never complete. */
void spell_init(spell_t *s, const spell_rule_t *r);

/* One observation n at time t (never less than the previous one's): which
 * complete spell ended here, and then its length t - start in *len. */
spell_kind_t spell_feed(spell_t *s, uint64_t t, uint64_t n, uint64_t N, uint64_t *len);

#endif
