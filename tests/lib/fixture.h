/* fixture.h - what the SCA's tests set up: parameters (the paper's defaults
 * with the values a test names; the reduced model's too), and an engine on
 * an empty lattice that a test fills by hand and steers cell by cell
 * (tests/lib/fixture.c).
 *
 * A hand-made lattice: fixture_empty starts the sequential engine on lanes
 * of L cells with nothing on them (N = 1 only satisfies the validation), the
 * test places particles and pheromone with fixture_place and lattice_set, then
 * brings the PBC tracker up to date (cluster_pbc_rescan). fixture_aim then
 * advances the engine's stream until its next update picks the wanted cell.
 * The state is the caller's: these functions keep none.
 */
#ifndef FIXTURE_H
#define FIXTURE_H

#include <stdbool.h>
#include "reduced/reduced.h"
#include "sca/rfree.h"
#include "sca/sca.h"

/* The probabilities the tests use most, as parse_prob gives them (2^-31
 * units, rng.h). */
#define P_095 ((prob_t)2040109466u) /* round(0.95 * 2^31) */
#define P_025 ((prob_t)536870912u)  /* 0.25, exact */
#define P_030 ((prob_t)644245094u)  /* round(0.3 * 2^31) */
#define P_001 ((prob_t)21474836u)   /* round(0.01 * 2^31) */

static inline void fixture_params(sca_params_t *p, uint16_t L, uint16_t N, prob_t Q, prob_t q,
                                  prob_t f, uint64_t seed)
{
    sca_params_default(p);
    p->L = L;
    p->N = N;
    p->Q = Q;
    p->q = q;
    p->f = f;
    p->seed = seed;
}

/* m started on the reduced model's defaults with L, N and f (the tests
 * give values reduced_init takes). */
static inline void fixture_reduced(reduced_model_t *m, uint32_t L, fx_t N, prob_t f)
{
    reduced_params_t p;
    reduced_params_default(&p);
    p.L = L;
    p.N = N;
    p.f = f;
    (void)reduced_init(m, &p);
}

/* s started on L (2 .. ANTJAM_MAX_L) cells per lane, Q, q, f and seed, with
 * an empty lattice; a soft test failure if sca_init refuses. */
void fixture_empty(sca_t *s, uint16_t L, prob_t Q, prob_t q, prob_t f, uint64_t seed);

#ifndef ANTJAM_NO_RFREE
/* rf started on s's parameters (its lattice is the test's to write); a soft
 * test failure if rfree_init refuses. */
void fixture_rfree_like(rfree_t *rf, const sca_t *s);
#endif

/* A particle at (y, x) of lat with direction d (+1 right, -1 left). */
void fixture_place(lattice_t *lat, int y, int x, int d);

/* Particles placed on lat as lane0 and lane1 (y = 0, 1) draw them, left to
 * right from x = 0: '>' a rightward particle, '<' a leftward one, '.' an
 * empty cell; the rest of each lane, past its string, is left as it is. */
void fixture_draw(lattice_t *lat, const char *lane0, const char *lane1);

/* No bit of any plane, in either lane, is set at a column x0 or above (up
 * to the last of the words, LATTICE_WORDS * LATTICE_WBITS - 1): from x0 = L the
 * packed layout's promise of zero bits past the lattice, from 0 an empty
 * lattice. */
bool fixture_clear_from(const lattice_t *lat, int x0);

/* Advance s's stream (by whole outputs) until the next update picks (y, x)
 * and, when 0 < p < 1, the Bernoulli draw of p right after the pick comes
 * out as outcome. Returns the stream as it will be just after the pick. */
rng_t fixture_aim(sca_t *s, int y, int x, prob_t p, bool outcome);

/* The two streams are in the same state. */
static inline bool fixture_same_rng(const rng_t *a, const rng_t *b)
{
    return a->s[0] == b->s[0] && a->s[1] == b->s[1] && a->s[2] == b->s[2] && a->s[3] == b->s[3];
}

#endif
