/* spell_law.h - the exact expectations of the spell counter of antjam
 * lifetimes (core/sca/spell.h's rule on n(t) after every MCS) over a window
 * of the SCA's Markov chain from the `random` start, on lattices of 2L <= 8
 * cells (tests/host/lib/spell_law.c; host only: doubles). Owns the reachable
 * state space and its one-update transition (one model at a time).
 *
 * The joint law of (lattice state, hysteresis state, whether the current
 * spell began at a change of state) is propagated together with the mass
 * times the current spell's age; at every MCS boundary the rule is applied
 * as spell_feed applies it, and a counted spell that ends there adds its
 * mass to the expected count and its first moment to the expected sum of
 * lengths.
 */
#ifndef SPELL_LAW_H
#define SPELL_LAW_H

#include <stdbool.h>
#include <stdint.h>
#include "exact_chain.h"
#include "sca/spell.h"

/* The most reachable states of one model (L = 4, N = 3 reaches 43440). */
#define SL_STATES_MAX 50000u

/* What a window of W MCS gives, free flow [0] and the jam [1]. */
typedef struct {
    double count[2]; /* E[complete spells counted] */
    double sum[2];   /* E[their lengths summed], in MCS */
    double jam_mcs;  /* E[MCS of the window that ended in a jam] */
    double mass;     /* the law's total at the end: 1 up to rounding */
} sl_expect_t;

/* Enumerate the states model m with N particles reaches from the `random`
 * start, and their one-update transition (each update picks one of the 2L
 * cells with chance 1/(2L)). Returns the number of states, 0 when there
 * are more than SL_STATES_MAX. */
uint32_t sl_space(const ch_model_t *m, int N);

/* The expectations over a window of W MCS of the space sl_space built last,
 * cut into spells by rule r for N particles. first_counted: the first spell,
 * from the initial state, is counted too when it ends (spell_feed leaves it
 * out; this is the rule without that exclusion). */
void sl_window(const spell_rule_t *r, int N, unsigned W, bool first_counted, sl_expect_t *out);

#endif
