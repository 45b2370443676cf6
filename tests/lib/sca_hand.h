/* sca_hand.h - the harness of the rule tests on hand-made lattices
 * (test_sca_rules.c, test_sca_pheromone.c): an engine on an empty lattice of
 * RL cells per lane (tests/lib/fixture.h), the lattice `want` an update must
 * leave, and the rejection-free engine's update of the same cell from the
 * lattice as built, where the build has that engine (not ANTJAM_NO_RFREE).
 * The engines are one set (tests/lib/sca_hand.c) that every suite on hand-made
 * or whole runs shares (test_sca_rules.c, test_sca_pheromone.c,
 * test_sca_runs.c, test_report.c): one copy of the state in a board image
 * that holds all suites, and only what a suite uses in one that holds one.
 */
#ifndef SCA_HAND_H
#define SCA_HAND_H

#include "base/aj_err.h"
#include "fixture.h"
#include "sca/sca.h"
#include "steer.h"
#include "unit.h"

#define ONE RNG_PROB_ONE
#define HALF RNG_PROB_HALF
#define RL 8 /* the lane length of the hand-made lattices */

extern sca_t hand_s;
extern lattice_t hand_want; /* the lattice an update must leave */

#ifndef ANTJAM_NO_RFREE
extern rfree_t hand_rf;     /* the rejection-free engine, on the same parameters */
extern lattice_t hand_start; /* the lattice as built (built()), before the update */

/* Its update of (y, x) from `start` leaves `want`, with `moves` moves and
 * `flux` flux events. */
static inline bool rfree_update_gives(int y, int x, unsigned moves, unsigned flux)
{
    return steer_rfree_update_of(&hand_rf, &hand_start, y, x) && steer_same_lattice(&hand_rf.s.lat, &hand_want) &&
           hand_rf.s.c.moves == moves && hand_rf.s.c.flux_events == flux;
}

/* Its update of (y, x) from `start` never changes the state. */
static inline bool rfree_update_changes_nothing(int y, int x)
{
    return !steer_rfree_update_of(&hand_rf, &hand_start, y, x);
}

/* A check on the rejection-free engine, where the build has it. */
#define RFREE_CHECK(c) UT_CHECK(c)
#else
#define RFREE_CHECK(c) do { } while (0)
#endif

/* An engine on L cells per lane with an empty lattice (tests/lib/fixture.h);
 * SETUP ends the test (or helper) there if either engine refused. */
static inline void hand_setup(uint16_t L, prob_t Q, prob_t q, prob_t f)
{
    fixture_empty(&hand_s, L, Q, q, f, 12345);
#ifndef ANTJAM_NO_RFREE
    fixture_rfree_like(&hand_rf, &hand_s);
#endif
}
#define SETUP(L, Q, q, f)                \
    do {                                 \
        hand_setup(L, Q, q, f);          \
        UT_RETURN_IF_FAILED();           \
    } while (0)

/* A particle at (y, x) with direction d (+1 or -1). */
static inline void place(int y, int x, int d)
{
    fixture_place(&hand_s.lat, y, x, d);
}

static inline void pheromone(int y, int x)
{
    lattice_set(&hand_s.lat, LATTICE_PHE, y, x);
}

/* The lattice is built: bring the PBC tracker up to date, remember it. */
static inline void built(void)
{
    cluster_pbc_rescan(&hand_s.lat, &hand_s.pbc);
    hand_want = hand_s.lat;
#ifndef ANTJAM_NO_RFREE
    hand_start = hand_s.lat;
#endif
}

/* Advance the stream until the next update picks (y, x) (fixture_aim). */
static inline rng_t aim(int y, int x, prob_t p, bool outcome)
{
    return fixture_aim(&hand_s, y, x, p, outcome);
}

/* Make the next update pick (y, x) (aim), then do it: returns the stream
 * as it was just after the pick. */
static inline rng_t update_at(int y, int x, prob_t p, bool outcome)
{
    rng_t after_pick = aim(y, x, p, outcome);
    sca_update(&hand_s);
    return after_pick;
}

/* The lattice is built (built()), then the next update picks (y, x), no
 * draw steered: the certain cases, Q, q and f each 0 or 1. */
static inline void built_update(int y, int x)
{
    built();
    (void)update_at(y, x, 0, false);
}

/* Occupancy and pheromone bit for bit, directions where particles are. */
#define same_lattice steer_same_lattice

/* The next update picks (y, x) and its draw of p right after the pick comes
 * out as outcome (aim): it must leave `want` and have used that one draw. */
#define HAND_ONE_DRAW(y, x, p, outcome)                                   \
    do {                                                                  \
        rng_t after_draw_ = aim(y, x, p, outcome);                        \
        (void)rng_next(&after_draw_);                                     \
        sca_update(&hand_s);                                              \
        UT_CHECK(same_lattice(&hand_s.lat, &hand_want));                  \
        UT_CHECK(fixture_same_rng(&hand_s.rng, &after_draw_));            \
    } while (0)

/* The update of (y, x) left `want`, and so does the rejection-free
 * engine's, with `moves` moves and `flux` flux events (rfree_update_gives). */
#define HAND_GIVES(y, x, moves, flux)                          \
    do {                                                       \
        UT_CHECK(same_lattice(&hand_s.lat, &hand_want));       \
        RFREE_CHECK(rfree_update_gives(y, x, moves, flux));          \
    } while (0)

/* The update of (y, x) left the lattice as built (`want`), and the
 * rejection-free engine's update of that cell changes nothing. */
#define HAND_UNCHANGED(y, x)                                \
    do {                                                    \
        UT_CHECK(same_lattice(&hand_s.lat, &hand_want));    \
        RFREE_CHECK(rfree_update_changes_nothing(y, x));          \
    } while (0)

/* In `want`: the particle at (y, x) goes to (ty, tx) with final direction d
 * and deposits pheromone there. */
static inline void want_move(int y, int x, int ty, int tx, int d)
{
    lattice_clr(&hand_want, LATTICE_OCC, y, x);
    lattice_clr(&hand_want, LATTICE_DIR, y, x);
    lattice_set(&hand_want, LATTICE_OCC, ty, tx);
    lattice_set(&hand_want, LATTICE_PHE, ty, tx);
    if (d > 0)
        lattice_set(&hand_want, LATTICE_DIR, ty, tx);
    else
        lattice_clr(&hand_want, LATTICE_DIR, ty, tx);
}

/* The certain update of (y, x) from the lattice as built (built_update)
 * leaves it as it was, with no move since SETUP, and the rejection-free
 * engine's update of the cell changes nothing (HAND_UNCHANGED). */
#define HAND_STAYS(y, x)              \
    do {                              \
        built_update(y, x);           \
        UT_EQ(hand_s.c.moves, 0);     \
        HAND_UNCHANGED(y, x);         \
    } while (0)

/* The certain update of (y, x) from the lattice as built (built_update)
 * moves its particle to (ty, tx) with final direction d (want_move), the
 * first move since SETUP, with `flux` flux events; the rejection-free
 * engine's update of the cell does the same (HAND_GIVES). */
#define HAND_MOVES(y, x, ty, tx, d, flux)                 \
    do {                                                  \
        built_update(y, x);                               \
        want_move(y, x, ty, tx, d);                       \
        UT_EQ(hand_s.c.moves, 1);                         \
        UT_EQ(hand_s.c.flux_events, flux);                \
        HAND_GIVES(y, x, 1, flux);                        \
    } while (0)

#endif
