/* test_sca_rules.c - the update rules of docs/model.md section 1, one by one, on
 * lattices built by hand.
 *
 * How an update is steered: the engine is started on a small L, its lattice
 * is overwritten, and its random stream is advanced (by whole outputs) until
 * the next pick, computed on a copy of the stream, is the wanted cell. With
 * Q = q = 1 and f in {0, 1} no draw follows the pick, so every move is certain
 * and the stream after the update must equal the stream after the pick.
 *
 * The rules are the chain's, so where a test is about what an update does
 * (not about the sequential engine's draws) the rejection-free engine must
 * do the same from the same lattice: steered by conditioning on the first
 * change (tests/steer.h), its update of the cell must leave the same lattice
 * and counts, or never change anything where the sequential one does not.
 * Boards without that engine (ANTJAM_NO_RFREE) run the sequential checks.
 * No doubles, no big buffers: this suite runs on the smallest boards.
 */
#include "aj_err.h"
#include "fixture.h"
#include "sca.h"
#include "steer.h"
#include "unit.h"

#define ONE RNG_PROB_ONE
#define HALF RNG_PROB_HALF
#define RL 8 /* the lane length of the hand-made lattices */

static sca_t s;
static lat_t want; /* the lattice an update must leave */

#ifndef ANTJAM_NO_RFREE
static rf_t rf;      /* the rejection-free engine, on the same parameters */
static lat_t start;  /* the lattice as built (built()), before the update */

/* Its update of (y, x) from `start` leaves `want`, with `moves` moves and
 * `flux` flux events. */
static bool rf_update_gives(int y, int x, unsigned moves, unsigned flux)
{
    return steer_rf_update_of(&rf, &start, y, x) && steer_same_lattice(&rf.s.lat, &want) &&
           rf.s.c.moves == moves && rf.s.c.flux_events == flux;
}

/* Its update of (y, x) from `start` never changes the state. */
static bool rf_update_changes_nothing(int y, int x)
{
    return !steer_rf_update_of(&rf, &start, y, x);
}

/* A check on the rejection-free engine, where the build has it. */
#define RF_CHECK(c) UT_CHECK(c)
#else
#define RF_CHECK(c) do { } while (0)
#endif

/* An engine on L cells per lane with an empty lattice (tests/fixture.h). */
static void setup(uint16_t L, prob_t Q, prob_t q, prob_t f)
{
    fixture_empty(&s, L, Q, q, f, 12345);
#ifndef ANTJAM_NO_RFREE
    fixture_rf_like(&rf, &s);
#endif
}

/* A particle at (y, x) with direction d (+1 or -1). */
static void place(int y, int x, int d)
{
    fixture_place(&s.lat, y, x, d);
}

static void pheromone(int y, int x)
{
    lat_set(&s.lat, LAT_PHE, y, x);
}

/* The lattice is built: bring the PBC tracker up to date, remember it. */
static void built(void)
{
    clu_pbc_rescan(&s.lat, &s.pbc);
    want = s.lat;
#ifndef ANTJAM_NO_RFREE
    start = s.lat;
#endif
}

/* Advance the stream until the next update picks (y, x) (fixture_aim). */
static rng_t aim(int y, int x, prob_t p, bool outcome)
{
    return fixture_aim(&s, y, x, p, outcome);
}

static bool same_rng(const rng_t *a, const rng_t *b)
{
    return a->s[0] == b->s[0] && a->s[1] == b->s[1] && a->s[2] == b->s[2] && a->s[3] == b->s[3];
}

/* Occupancy and pheromone bit for bit, directions where particles are. */
#define same_lattice steer_same_lattice

#ifndef ANTJAM_NO_RFREE
/* rf_init on p starts where sca_init on p left s: the same lattice, PBC and
 * first snapshot, with nothing counted yet. */
static bool rf_starts_as_s(const sca_params_t *p)
{
    return rf_init(&rf, p) == AJ_OK && same_lattice(&rf.s.lat, &s.lat) &&
           rf.s.pbc.pbc.count == s.pbc.pbc.count && rf.s.pbc.pbc.start == s.pbc.pbc.start &&
           rf.s.pbc.pbc.end == s.pbc.pbc.end && rf.s.n_now == s.n_now &&
           rf.s.s_now == s.s_now && rf.s.t == 0 && rf.s.c.mcs == 0 && rf.s.c.moves == 0;
}
#endif

/* In `want`: the particle at (y, x) goes to (ty, tx) with final direction d
 * and deposits pheromone there. */
static void want_move(int y, int x, int ty, int tx, int d)
{
    lat_clr(&want, LAT_OCC, y, x);
    lat_clr(&want, LAT_DIR, y, x);
    lat_set(&want, LAT_OCC, ty, tx);
    lat_set(&want, LAT_PHE, ty, tx);
    if (d > 0)
        lat_set(&want, LAT_DIR, ty, tx);
    else
        lat_clr(&want, LAT_DIR, ty, tx);
}

/* Candidate k of step 2 for a particle at (y, x) with direction d. */
static void candidate(unsigned k, int y, int x, int d, int *cy, int *cx)
{
    static const int other_lane[5] = {0, 1, 1, 1, 0};
    static const int step[5] = {1, 1, 0, -1, -1}; /* in units of d */
    *cy = other_lane[k] ? 1 - y : y;
    *cx = x + step[k] * d;
}

/* With candidates 0 .. k-1 blocked, the particle takes candidate k (k < 5),
 * or stays (k = 5); for both lanes and both directions, nothing else changes
 * and no draw follows the pick (Q = q = 1, f = 0). */
static void priority_case(unsigned k)
{
    int y, di;
    for (y = 0; y < 2; y++)
        for (di = 0; di < 2; di++) {
            int d = di ? 1 : -1, x = 3, cy, cx;
            unsigned j;
            rng_t after_pick;
            setup(RL, ONE, ONE, 0);
            UT_RETURN_IF_FAILED();
            place(y, x, d);
            for (j = 0; j < k; j++) {
                candidate(j, y, x, d, &cy, &cx);
                place(cy, cx, (int)j % 2 ? 1 : -1);
            }
            built();
            after_pick = aim(y, x, 0, false);
            sca_update(&s);
            if (k < 5) {
                candidate(k, y, x, d, &cy, &cx);
                want_move(y, x, cy, cx, d);
            }
            UT_CHECK(same_lattice(&s.lat, &want));
            UT_CHECK(same_rng(&s.rng, &after_pick));
            UT_EQ(s.c.moves, k < 5 ? 1 : 0);
            UT_EQ(s.c.flux_events, 0);
            RF_CHECK(k < 5 ? rf_update_gives(y, x, 1, 0) : rf_update_changes_nothing(y, x));
        }
}

UT_TEST(forward_cell_is_taken_first_when_free)
{
    priority_case(0);
}

UT_TEST(diagonally_forward_cell_is_taken_when_forward_is_occupied)
{
    priority_case(1);
}

UT_TEST(side_cell_is_taken_when_both_forward_cells_are_occupied)
{
    priority_case(2);
}

UT_TEST(diagonally_backward_cell_is_taken_when_forward_and_side_are_occupied)
{
    priority_case(3);
}

UT_TEST(backward_cell_is_taken_when_it_is_the_only_free_candidate)
{
    priority_case(4);
}

UT_TEST(fully_blocked_particle_stays_and_nothing_is_drawn_after_the_pick)
{
    /* Uncertain Q, q and f, and pheromone under the particle: still no draw,
     * because there is no target and the picked cell stays occupied. */
    int j, cy, cx;
    rng_t after_pick;
    setup(RL, HALF, HALF, HALF);
    UT_RETURN_IF_FAILED();
    place(0, 3, 1);
    pheromone(0, 3);
    for (j = 0; j < 5; j++) {
        candidate((unsigned)j, 0, 3, 1, &cy, &cx);
        place(cy, cx, -1);
        pheromone(cy, cx);
    }
    built();
    after_pick = aim(0, 3, 0, false);
    sca_update(&s);
    UT_CHECK(same_lattice(&s.lat, &want));
    UT_CHECK(same_rng(&s.rng, &after_pick));
    UT_EQ(s.c.moves, 0);
    RF_CHECK(rf_update_changes_nothing(0, 3));
}

UT_TEST(the_target_is_the_first_free_candidate_even_if_a_later_one_has_pheromone)
{
    /* Q = 1, q = 0: forward is free but bare, diagonally forward has
     * pheromone. The target is forward, so the move (probability q) fails;
     * the particle is not drawn to the pheromone. */
    setup(RL, ONE, 0, 0);
    UT_RETURN_IF_FAILED();
    place(0, 3, 1);
    pheromone(1, 4);
    built();
    aim(0, 3, 0, false);
    sca_update(&s);
    UT_CHECK(same_lattice(&s.lat, &want));
    UT_EQ(s.c.moves, 0);
    RF_CHECK(rf_update_changes_nothing(0, 3));
}

UT_TEST(the_move_chance_is_the_target_s_even_when_a_later_free_candidate_differs)
{
    /* Forward and diagonally forward blocked: the side cell is the target,
     * and diagonally backward, also free, has the other pheromone. Q = 1,
     * q = 0 with pheromone on the side cell: the particle moves there; Q = 0,
     * q = 1 with it bare: the same. */
    unsigned k;
    for (k = 0; k < 2; k++) {
        setup(RL, k ? 0 : ONE, k ? ONE : 0, 0);
        UT_RETURN_IF_FAILED();
        place(0, 3, 1);
        place(0, 4, 1);
        place(1, 4, 1);
        if (k)
            pheromone(1, 2);
        else
            pheromone(1, 3);
        built();
        aim(0, 3, 0, false);
        sca_update(&s);
        want_move(0, 3, 1, 3, 1);
        UT_CHECK(same_lattice(&s.lat, &want));
        UT_EQ(s.c.moves, 1);
        RF_CHECK(rf_update_gives(0, 3, 1, 0));
    }
}

UT_TEST(move_probability_is_Q_onto_pheromone_and_q_onto_a_bare_cell)
{
    /* Q = 1, q = 0: moves only onto pheromone. */
    setup(RL, ONE, 0, 0);
    UT_RETURN_IF_FAILED();
    place(0, 3, 1);
    built();
    aim(0, 3, 0, false);
    sca_update(&s);
    UT_CHECK(same_lattice(&s.lat, &want));
    RF_CHECK(rf_update_changes_nothing(0, 3));
    pheromone(0, 4);
    built();
    aim(0, 3, 0, false);
    sca_update(&s);
    want_move(0, 3, 0, 4, 1);
    UT_CHECK(same_lattice(&s.lat, &want));
    UT_EQ(s.c.moves, 1);
    RF_CHECK(rf_update_gives(0, 3, 1, 0));

    /* Q = 0, q = 1: moves only onto bare cells. */
    setup(RL, 0, ONE, 0);
    UT_RETURN_IF_FAILED();
    place(0, 3, 1);
    pheromone(0, 4);
    built();
    aim(0, 3, 0, false);
    sca_update(&s);
    UT_CHECK(same_lattice(&s.lat, &want));
    RF_CHECK(rf_update_changes_nothing(0, 3));
    lat_clr(&s.lat, LAT_PHE, 0, 4);
    built();
    aim(0, 3, 0, false);
    sca_update(&s);
    want_move(0, 3, 0, 4, 1);
    UT_CHECK(same_lattice(&s.lat, &want));
    RF_CHECK(rf_update_gives(0, 3, 1, 0));
}

UT_TEST(a_failed_move_draw_changes_nothing_and_costs_one_draw)
{
    rng_t after_pick;
    setup(RL, HALF, HALF, ONE);
    UT_RETURN_IF_FAILED();
    place(1, 5, -1);
    pheromone(1, 5); /* stays under the particle: it did not leave */
    built();
    after_pick = aim(1, 5, HALF, false);
    (void)rng_next(&after_pick);
    sca_update(&s);
    UT_CHECK(same_lattice(&s.lat, &want));
    UT_CHECK(same_rng(&s.rng, &after_pick));
    UT_EQ(s.c.moves, 0);
    /* The same draw coming out true moves it. */
    built();
    after_pick = aim(1, 5, HALF, true);
    (void)rng_next(&after_pick);
    sca_update(&s);
    want_move(1, 5, 1, 4, -1);
    lat_clr(&want, LAT_PHE, 1, 5); /* f = 1 at the vacated picked cell */
    UT_CHECK(same_lattice(&s.lat, &want));
    UT_CHECK(same_rng(&s.rng, &after_pick));
}

UT_TEST(right_edge_particle_skips_outside_candidates_and_takes_the_side)
{
    /* d = +1 at x = L-1: forward and diagonally forward lie outside. The side
     * cell is at x = L-1, so arriving there reverses the particle. */
    setup(RL, ONE, ONE, 0);
    UT_RETURN_IF_FAILED();
    place(0, RL - 1, 1);
    built();
    aim(0, RL - 1, 0, false);
    sca_update(&s);
    want_move(0, RL - 1, 1, RL - 1, -1);
    UT_CHECK(same_lattice(&s.lat, &want));
    UT_EQ(s.c.flux_events, 0);
    RF_CHECK(rf_update_gives(0, RL - 1, 1, 0));
    /* Side blocked too: diagonally backward, at x = L-2, keeps d = +1. */
    setup(RL, ONE, ONE, 0);
    UT_RETURN_IF_FAILED();
    place(0, RL - 1, 1);
    place(1, RL - 1, 1);
    built();
    aim(0, RL - 1, 0, false);
    sca_update(&s);
    want_move(0, RL - 1, 1, RL - 2, 1);
    UT_CHECK(same_lattice(&s.lat, &want));
    RF_CHECK(rf_update_gives(0, RL - 1, 1, 0));
}

UT_TEST(left_edge_particle_skips_outside_candidates_and_takes_the_side)
{
    /* d = -1 at x = 0: the side cell is at x = 0, so the particle reverses
     * and, arriving leftward at x = 0, counts one flux event. */
    setup(RL, ONE, ONE, 0);
    UT_RETURN_IF_FAILED();
    place(1, 0, -1);
    built();
    aim(1, 0, 0, false);
    sca_update(&s);
    want_move(1, 0, 0, 0, 1);
    UT_CHECK(same_lattice(&s.lat, &want));
    UT_EQ(s.c.flux_events, 1);
    RF_CHECK(rf_update_gives(1, 0, 1, 1));
    /* Side blocked: backward lies outside too, diagonally backward is taken. */
    setup(RL, ONE, ONE, 0);
    UT_RETURN_IF_FAILED();
    place(1, 0, -1);
    place(0, 0, 1);
    built();
    aim(1, 0, 0, false);
    sca_update(&s);
    want_move(1, 0, 0, 1, -1);
    UT_CHECK(same_lattice(&s.lat, &want));
    UT_EQ(s.c.flux_events, 0);
    RF_CHECK(rf_update_gives(1, 0, 1, 0));
}

UT_TEST(particles_on_the_smallest_lattice_never_leave_it)
{
    /* L = 2 with three particles, every move certain: 10^4 updates, every
     * bit beyond column 1 stays clear and the count stays 3. */
    sca_params_t p;
    unsigned i;
    int pl, y, x;
    sca_params_default(&p);
    p.L = 2;
    p.N = 3;
    p.Q = p.q = ONE;
    p.f = HALF;
    UT_EQ_INT(sca_init(&s, &p), AJ_OK);
    for (i = 0; i < 10000u; i++) {
        sca_update(&s);
        UT_EQ(lat_particles(&s.lat), 3);
        for (pl = 0; pl < LAT_PLANES; pl++)
            for (y = 0; y < 2; y++)
                for (x = 2; x < LAT_WORDS * LAT_WBITS; x++)
                    UT_CHECK(!lat_get(&s.lat, pl, y, x));
    }
    UT_CHECK(s.c.moves > 0);
#ifndef ANTJAM_NO_RFREE
    UT_EQ_INT(rf_init(&rf, &p), AJ_OK);
    for (i = 0; i < 10000u; i++) {
        rf_updates(&rf, 1);
        UT_EQ(lat_particles(&rf.s.lat), 3);
        for (pl = 0; pl < LAT_PLANES; pl++)
            for (y = 0; y < 2; y++)
                for (x = 2; x < LAT_WORDS * LAT_WBITS; x++)
                    UT_CHECK(!lat_get(&rf.s.lat, pl, y, x));
    }
    UT_CHECK(rf.s.c.moves > 0);
#endif
}

UT_TEST(rightward_particle_reverses_on_arriving_at_x_L_minus_1)
{
    setup(RL, ONE, ONE, 0);
    UT_RETURN_IF_FAILED();
    place(0, RL - 2, 1);
    built();
    aim(0, RL - 2, 0, false);
    sca_update(&s);
    want_move(0, RL - 2, 0, RL - 1, -1);
    UT_CHECK(same_lattice(&s.lat, &want));
    UT_EQ(s.c.flux_events, 0); /* arrivals at L-1 are no flux */
    RF_CHECK(rf_update_gives(0, RL - 2, 1, 0));
}

UT_TEST(leftward_particle_reverses_on_arriving_at_x_0_and_counts_one_flux_event)
{
    setup(RL, ONE, ONE, 0);
    UT_RETURN_IF_FAILED();
    place(0, 1, -1);
    built();
    aim(0, 1, 0, false);
    sca_update(&s);
    want_move(0, 1, 0, 0, 1);
    UT_CHECK(same_lattice(&s.lat, &want));
    UT_EQ(s.c.flux_events, 1);
    UT_EQ(s.c.moves, 1);
    RF_CHECK(rf_update_gives(0, 1, 1, 1));
}

UT_TEST(rightward_particle_arriving_at_x_0_counts_no_flux_and_keeps_its_direction)
{
    /* d = +1 at x = 1 with forward, diagonally forward, side and diagonally
     * backward blocked: it steps backward onto x = 0. */
    int j, cy, cx;
    setup(RL, ONE, ONE, 0);
    UT_RETURN_IF_FAILED();
    place(0, 1, 1);
    for (j = 0; j < 4; j++) {
        candidate((unsigned)j, 0, 1, 1, &cy, &cx);
        place(cy, cx, 1);
    }
    built();
    aim(0, 1, 0, false);
    sca_update(&s);
    want_move(0, 1, 0, 0, 1);
    UT_CHECK(same_lattice(&s.lat, &want));
    UT_EQ(s.c.flux_events, 0);
    RF_CHECK(rf_update_gives(0, 1, 1, 0));
}

UT_TEST(leftward_particle_arriving_at_x_L_minus_1_keeps_its_direction)
{
    /* d = -1 at x = L-2, only backward free: onto x = L-1, still leftward. */
    int j, cy, cx;
    setup(RL, ONE, ONE, 0);
    UT_RETURN_IF_FAILED();
    place(1, RL - 2, -1);
    for (j = 0; j < 4; j++) {
        candidate((unsigned)j, 1, RL - 2, -1, &cy, &cx);
        place(cy, cx, -1);
    }
    built();
    aim(1, RL - 2, 0, false);
    sca_update(&s);
    want_move(1, RL - 2, 1, RL - 1, -1);
    UT_CHECK(same_lattice(&s.lat, &want));
    UT_EQ(s.c.flux_events, 0);
    RF_CHECK(rf_update_gives(1, RL - 2, 1, 0));
}

UT_TEST(a_move_deposits_pheromone_on_the_target_and_f_0_keeps_the_source_s)
{
    setup(RL, ONE, ONE, 0);
    UT_RETURN_IF_FAILED();
    place(0, 3, 1);
    pheromone(0, 3);
    built();
    aim(0, 3, 0, false);
    sca_update(&s);
    UT_CHECK(lat_get(&s.lat, LAT_PHE, 0, 4));
    UT_CHECK(lat_get(&s.lat, LAT_PHE, 0, 3)); /* f = 0: it never evaporates */
    want_move(0, 3, 0, 4, 1);
    RF_CHECK(rf_update_gives(0, 3, 1, 0));
    /* A target that already holds pheromone still holds one unit. */
    built();
    aim(0, 4, 0, false);
    lat_set(&s.lat, LAT_PHE, 0, 5);
    built();
    sca_update(&s);
    want_move(0, 4, 0, 5, 1);
    UT_CHECK(same_lattice(&s.lat, &want));
    RF_CHECK(rf_update_gives(0, 4, 1, 0));
}

UT_TEST(with_f_1_the_vacated_picked_cell_loses_its_pheromone)
{
    setup(RL, ONE, ONE, ONE);
    UT_RETURN_IF_FAILED();
    place(0, 3, 1);
    pheromone(0, 3);
    pheromone(1, 6); /* not picked: untouched */
    built();
    aim(0, 3, 0, false);
    sca_update(&s);
    want_move(0, 3, 0, 4, 1);
    lat_clr(&want, LAT_PHE, 0, 3);
    UT_CHECK(same_lattice(&s.lat, &want));
    RF_CHECK(rf_update_gives(0, 3, 1, 0));
}

UT_TEST(evaporation_acts_on_a_picked_empty_cell)
{
    rng_t after_pick;
    /* f = 1: certain, no draw. */
    setup(RL, ONE, ONE, ONE);
    UT_RETURN_IF_FAILED();
    pheromone(1, 2);
    pheromone(1, 3);
    built();
    after_pick = aim(1, 2, 0, false);
    sca_update(&s);
    lat_clr(&want, LAT_PHE, 1, 2);
    UT_CHECK(same_lattice(&s.lat, &want));
    UT_CHECK(same_rng(&s.rng, &after_pick));
    RF_CHECK(rf_update_gives(1, 2, 0, 0));
    /* f = 1/2: one draw, and the cell is cleared exactly when it succeeds. */
    setup(RL, ONE, ONE, HALF);
    UT_RETURN_IF_FAILED();
    pheromone(1, 2);
    built();
    after_pick = aim(1, 2, HALF, false);
    (void)rng_next(&after_pick);
    sca_update(&s);
    UT_CHECK(same_lattice(&s.lat, &want));
    UT_CHECK(same_rng(&s.rng, &after_pick));
    after_pick = aim(1, 2, HALF, true);
    (void)rng_next(&after_pick);
    sca_update(&s);
    lat_clr(&want, LAT_PHE, 1, 2);
    UT_CHECK(same_lattice(&s.lat, &want));
    UT_CHECK(same_rng(&s.rng, &after_pick));
    RF_CHECK(rf_update_gives(1, 2, 0, 0));
}

UT_TEST(no_evaporation_draw_is_made_for_a_picked_cell_without_pheromone)
{
    rng_t after_pick;
    setup(RL, HALF, HALF, HALF);
    UT_RETURN_IF_FAILED();
    pheromone(0, 2);
    built();
    after_pick = aim(0, 3, 0, false);
    sca_update(&s);
    UT_CHECK(same_lattice(&s.lat, &want));
    UT_CHECK(same_rng(&s.rng, &after_pick));
    RF_CHECK(rf_update_changes_nothing(0, 3));
}

UT_TEST(pheromone_under_a_particle_that_stays_does_not_evaporate)
{
    /* f = 1, the particle is picked but its move fails (q = 0, bare target):
     * its cell is not empty, so its pheromone stays. */
    setup(RL, ONE, 0, ONE);
    UT_RETURN_IF_FAILED();
    place(0, 3, 1);
    pheromone(0, 3);
    built();
    aim(0, 3, 0, false);
    sca_update(&s);
    UT_CHECK(same_lattice(&s.lat, &want));
    RF_CHECK(rf_update_changes_nothing(0, 3));
    /* ... and blocked (all five candidates occupied), too. */
    setup(RL, ONE, ONE, ONE);
    UT_RETURN_IF_FAILED();
    place(0, 3, 1);
    pheromone(0, 3);
    place(0, 4, 1);
    place(1, 4, 1);
    place(1, 3, 1);
    place(1, 2, 1);
    place(0, 2, 1);
    built();
    aim(0, 3, 0, false);
    sca_update(&s);
    UT_CHECK(same_lattice(&s.lat, &want));
    RF_CHECK(rf_update_changes_nothing(0, 3));
}

/* `mcs` MCS of single updates by `step` on the engine whose state is es,
 * checking after every update: N is conserved, and with f = 1 pheromone only
 * under particles, with f = 0 pheromone never disappears. */
static void checked_updates(sca_t *es, void (*step)(void), uint16_t N, prob_t f, unsigned mcs)
{
    unsigned m, k;
    int i;
    for (m = 0; m < mcs; m++)
        for (k = 0; k < es->cells; k++) {
            lat_t before;
            if (f == 0)
                before = es->lat;
            step();
            UT_EQ(lat_particles(&es->lat), N);
            for (i = 0; i < LAT_WORDS; i++) {
                if (f >= ONE) {
                    UT_EQ(es->lat.w[LAT_PHE][0][i] & ~es->lat.w[LAT_OCC][0][i], 0);
                    UT_EQ(es->lat.w[LAT_PHE][1][i] & ~es->lat.w[LAT_OCC][1][i], 0);
                }
                if (f == 0) {
                    UT_EQ(before.w[LAT_PHE][0][i] & ~es->lat.w[LAT_PHE][0][i], 0);
                    UT_EQ(before.w[LAT_PHE][1][i] & ~es->lat.w[LAT_PHE][1][i], 0);
                }
            }
        }
}

static void sequential_update(void)
{
    sca_update(&s);
}

#ifndef ANTJAM_NO_RFREE
static void rejection_free_update(void)
{
    rf_updates(&rf, 1);
}
#endif

/* A random run of L, N with Q, q, f for `mcs` MCS with those checks: the
 * sequential engine, then the rejection-free one where the build has it. */
static void run_checked(uint16_t L, uint16_t N, prob_t Q, prob_t q, prob_t f, unsigned mcs)
{
    sca_params_t p;
    sca_params_default(&p);
    p.L = L;
    p.N = N;
    p.Q = Q;
    p.q = q;
    p.f = f;
    p.seed = 1000u + N;
    UT_EQ_INT(sca_init(&s, &p), AJ_OK);
    checked_updates(&s, sequential_update, N, f, mcs);
#ifndef ANTJAM_NO_RFREE
    UT_RETURN_IF_FAILED();
    UT_EQ_INT(rf_init(&rf, &p), AJ_OK);
    checked_updates(&rf.s, rejection_free_update, N, f, mcs);
#endif
}

#define SMALL_L (ANTJAM_MAX_L < 40 ? ANTJAM_MAX_L : 40)

UT_TEST(particle_number_is_conserved_over_long_runs)
{
    run_checked(SMALL_L, 1, HALF, HALF, HALF, 300);
    UT_RETURN_IF_FAILED();
    run_checked(SMALL_L, SMALL_L / 4, 2040109466u, 536870912u, 644245094u, 300);
    UT_RETURN_IF_FAILED();
    run_checked(SMALL_L, (uint16_t)(2 * SMALL_L - 1), ONE, ONE, HALF, 300);
}

UT_TEST(with_f_1_pheromone_only_ever_sits_under_particles)
{
    run_checked(SMALL_L, SMALL_L / 2, 2040109466u, 536870912u, ONE, 300);
    UT_RETURN_IF_FAILED();
    run_checked(SMALL_L, (uint16_t)(3 * SMALL_L / 2), ONE, ONE, ONE, 200);
}

UT_TEST(with_f_0_pheromone_is_never_removed)
{
    run_checked(SMALL_L, SMALL_L / 3, 2040109466u, 536870912u, 0, 300);
}

UT_TEST(validation_names_the_first_broken_rule)
{
    sca_params_t p;
    sca_params_default(&p);
    p.L = 10;
    p.N = 5;
    UT_EQ_INT(sca_validate(&p), AJ_OK);
    p.L = 1;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_L);
    p.L = ANTJAM_MAX_L + 1;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_L);
    p.L = ANTJAM_MAX_L;
    UT_EQ_INT(sca_validate(&p), AJ_OK);
    p.L = 10;
    p.N = 0;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_N);
    p.N = 20; /* 2L */
    UT_EQ_INT(sca_validate(&p), AJ_ERR_N);
    p.N = 19; /* 2L - 1 */
    UT_EQ_INT(sca_validate(&p), AJ_OK);
    p.Q = ONE + 1u;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_PROB);
    p.Q = ONE;
    UT_EQ_INT(sca_validate(&p), AJ_OK);
    p.q = ONE + 1u;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_PROB);
    p.q = 0;
    p.f = 0xFFFFFFFFu;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_PROB);
    p.f = ONE;
    UT_EQ_INT(sca_validate(&p), AJ_OK);
    p.init = (sca_init_t)7;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_INIT);
    p.init = SCA_INIT_PBC;
    p.N = 5;
    p.L = 12;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_PBC_N);
    p.N = 4; /* L = (4 + 20) / 2 = 12 */
    UT_EQ_INT(sca_validate(&p), AJ_OK);
    p.L = 13;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_PBC_L);
    p.L = 11;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_PBC_L);
    p.N = 6; /* L = 13 */
    p.L = 13;
    UT_EQ_INT(sca_validate(&p), AJ_OK);
}

UT_TEST(sca_init_leaves_the_state_untouched_on_an_error)
{
    static const uint16_t bad_L[] = {1, 10, 10, 10, 12};
    static const uint16_t bad_N[] = {1, 0, 20, 5, 5};
    sca_params_t p;
    unsigned k, i;
    for (k = 0; k < 6; k++) {
        unsigned char *b = (unsigned char *)&s;
        sca_params_default(&p);
        if (k < 5) {
            p.L = bad_L[k];
            p.N = bad_N[k];
            if (k == 3)
                p.f = ONE + 1u;
            if (k == 4)
                p.init = SCA_INIT_PBC;
        } else {
            p.L = 10;
            p.N = 5;
            p.init = (sca_init_t)2;
        }
        for (i = 0; i < sizeof s; i++)
            b[i] = (unsigned char)(i * 7u + 1u);
        UT_CHECK(sca_init(&s, &p) != AJ_OK);
        for (i = 0; i < sizeof s; i++)
            UT_EQ(b[i], (unsigned char)(i * 7u + 1u));
#ifndef ANTJAM_NO_RFREE
        /* rf_init refuses the same and leaves the whole rf_t as it was. */
        b = (unsigned char *)&rf;
        for (i = 0; i < sizeof rf; i++)
            b[i] = (unsigned char)(i * 5u + 3u);
        UT_CHECK(rf_init(&rf, &p) != AJ_OK);
        for (i = 0; i < sizeof rf; i++)
            UT_EQ(b[i], (unsigned char)(i * 5u + 3u));
#endif
    }
}

UT_TEST(pbc_start_fills_m_middle_columns_with_the_left_half_rightward)
{
    /* N = 6: L = 13, m = 3, x0 = 5: columns 5, 6, 7 full; i < 1 rightward.
     * N = 20: L = 20, m = 10, x0 = 5: columns 5 .. 14; i < 5 rightward. */
    static const uint16_t Ns[] = {6, 20};
    sca_params_t p;
    unsigned k;
    int x, y;
    for (k = 0; k < 2; k++) {
        int m = Ns[k] / 2, L = (Ns[k] + 20) / 2, x0 = (L - m) / 2;
        rng_t fresh;
        if (L > ANTJAM_MAX_L)
            continue;
        sca_params_default(&p);
        p.init = SCA_INIT_PBC;
        p.N = Ns[k];
        p.L = (uint16_t)L;
        UT_EQ_INT(sca_init(&s, &p), AJ_OK);
        for (x = 0; x < L; x++)
            for (y = 0; y < 2; y++) {
                bool in = x >= x0 && x < x0 + m;
                UT_EQ(lat_get(&s.lat, LAT_OCC, y, x), in);
                UT_CHECK(!lat_get(&s.lat, LAT_PHE, y, x));
                if (in)
                    UT_EQ(lat_get(&s.lat, LAT_DIR, y, x), x - x0 < m / 2);
            }
        /* No draw: the stream is as seeded. */
        rng_seed(&fresh, p.seed);
        UT_CHECK(same_rng(&s.rng, &fresh));
        /* The tracker starts on the block. */
        UT_EQ(s.pbc.pbc.count, Ns[k]);
        UT_EQ_INT(s.pbc.pbc.start, x0);
        UT_EQ(s.n_now, Ns[k]);
        RF_CHECK(rf_starts_as_s(&p));
    }
}

UT_TEST(random_start_places_N_particles_on_distinct_cells_without_pheromone)
{
    sca_params_t p;
    int i;
    sca_params_default(&p);
    p.L = SMALL_L;
    p.N = (uint16_t)(2 * SMALL_L - 1);
    p.seed = 8;
    UT_EQ_INT(sca_init(&s, &p), AJ_OK);
    UT_EQ(lat_particles(&s.lat), p.N);
    for (i = 0; i < LAT_WORDS; i++)
        UT_CHECK(!s.lat.w[LAT_PHE][0][i] && !s.lat.w[LAT_PHE][1][i]);
    UT_EQ(s.c.moves, 0);
    UT_EQ(s.c.mcs, 0);
    UT_EQ(s.t, 0);
    RF_CHECK(rf_starts_as_s(&p));
}

UT_TEST(an_mcs_is_2L_updates_then_one_snapshot)
{
    sca_params_t p;
    sca_t *a = &s;
    static sca_t b;
    unsigned k;
    sca_params_default(&p);
    p.L = SMALL_L;
    p.N = SMALL_L / 2;
    UT_EQ_INT(sca_init(a, &p), AJ_OK);
    UT_EQ_INT(sca_init(&b, &p), AJ_OK);
    sca_mcs(a);
    for (k = 0; k < 2u * SMALL_L; k++)
        sca_update(&b);
    UT_CHECK(same_rng(&a->rng, &b.rng));
    UT_CHECK(same_lattice(&a->lat, &b.lat));
    UT_EQ(a->t, 1);
    UT_EQ(a->c.mcs, 1);
    UT_EQ(b.c.mcs, 0);
#ifndef ANTJAM_NO_RFREE
    {
        /* rf_mcs is rf_updates(rf, 2L), then the snapshot (by events: the
         * default policy may switch to sweeping at the boundary). */
        lat_t after;
        rng_t r;
        UT_EQ_INT(rf_init(&rf, &p), AJ_OK);
        rf_set_policy(&rf, RF_EVENTS_ONLY);
        rf_mcs(&rf);
        UT_EQ(rf.s.t, 1);
        UT_EQ(rf.s.c.mcs, 1);
        after = rf.s.lat;
        r = rf.s.rng;
        UT_EQ_INT(rf_init(&rf, &p), AJ_OK);
        rf_updates(&rf, 2u * SMALL_L);
        UT_CHECK(same_rng(&rf.s.rng, &r));
        UT_CHECK(same_lattice(&rf.s.lat, &after));
        UT_EQ(rf.s.c.mcs, 0);
    }
#endif
}

static const ut_case_t cases[] = {
    UT_CASE(forward_cell_is_taken_first_when_free),
    UT_CASE(diagonally_forward_cell_is_taken_when_forward_is_occupied),
    UT_CASE(side_cell_is_taken_when_both_forward_cells_are_occupied),
    UT_CASE(diagonally_backward_cell_is_taken_when_forward_and_side_are_occupied),
    UT_CASE(backward_cell_is_taken_when_it_is_the_only_free_candidate),
    UT_CASE(fully_blocked_particle_stays_and_nothing_is_drawn_after_the_pick),
    UT_CASE(the_target_is_the_first_free_candidate_even_if_a_later_one_has_pheromone),
    UT_CASE(the_move_chance_is_the_target_s_even_when_a_later_free_candidate_differs),
    UT_CASE(move_probability_is_Q_onto_pheromone_and_q_onto_a_bare_cell),
    UT_CASE(a_failed_move_draw_changes_nothing_and_costs_one_draw),
    UT_CASE(right_edge_particle_skips_outside_candidates_and_takes_the_side),
    UT_CASE(left_edge_particle_skips_outside_candidates_and_takes_the_side),
    UT_CASE(particles_on_the_smallest_lattice_never_leave_it),
    UT_CASE(rightward_particle_reverses_on_arriving_at_x_L_minus_1),
    UT_CASE(leftward_particle_reverses_on_arriving_at_x_0_and_counts_one_flux_event),
    UT_CASE(rightward_particle_arriving_at_x_0_counts_no_flux_and_keeps_its_direction),
    UT_CASE(leftward_particle_arriving_at_x_L_minus_1_keeps_its_direction),
    UT_CASE(a_move_deposits_pheromone_on_the_target_and_f_0_keeps_the_source_s),
    UT_CASE(with_f_1_the_vacated_picked_cell_loses_its_pheromone),
    UT_CASE(evaporation_acts_on_a_picked_empty_cell),
    UT_CASE(no_evaporation_draw_is_made_for_a_picked_cell_without_pheromone),
    UT_CASE(pheromone_under_a_particle_that_stays_does_not_evaporate),
    UT_CASE(particle_number_is_conserved_over_long_runs),
    UT_CASE(with_f_1_pheromone_only_ever_sits_under_particles),
    UT_CASE(with_f_0_pheromone_is_never_removed),
    UT_CASE(validation_names_the_first_broken_rule),
    UT_CASE(sca_init_leaves_the_state_untouched_on_an_error),
    UT_CASE(pbc_start_fills_m_middle_columns_with_the_left_half_rightward),
    UT_CASE(random_start_places_N_particles_on_distinct_cells_without_pheromone),
    UT_CASE(an_mcs_is_2L_updates_then_one_snapshot),
};
UT_SUITE(suite_sca_rules, "sca_rules", cases, false);
