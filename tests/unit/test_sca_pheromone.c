/* test_sca_pheromone.c - the pheromone rules of docs/model.md section 1 on
 * hand-made lattices: a move deposits on its target (step 3) and a picked
 * empty cell's pheromone evaporates with chance f (step 4), nowhere else.
 * Updates are steered as test_sca_rules.c says (tests/lib/sca_hand.h), and the
 * rejection-free engine must do the same where the build has it. No
 * doubles, no big buffers: this suite runs on the smallest boards.
 */
#include "sca_hand.h"

UT_TEST(a_move_deposits_pheromone_on_the_target_and_f_0_keeps_the_source_s)
{
    SETUP(RL, ONE, ONE, 0);
    place(0, 3, 1);
    pheromone(0, 3);
    built_update(0, 3);
    UT_CHECK(lattice_get(&hand_s.lat, LATTICE_PHE, 0, 4));
    UT_CHECK(lattice_get(&hand_s.lat, LATTICE_PHE, 0, 3)); /* f = 0: it never evaporates */
    want_move(0, 3, 0, 4, 1);
    RFREE_CHECK(rfree_update_gives(0, 3, 1, 0));
    /* A target that already holds pheromone still holds one unit. */
    built();
    aim(0, 4, 0, false);
    lattice_set(&hand_s.lat, LATTICE_PHE, 0, 5);
    built();
    sca_update(&hand_s);
    want_move(0, 4, 0, 5, 1);
    HAND_GIVES(0, 4, 1, 0);
}

UT_TEST(with_f_1_the_vacated_picked_cell_loses_its_pheromone)
{
    SETUP(RL, ONE, ONE, ONE);
    place(0, 3, 1);
    pheromone(0, 3);
    pheromone(1, 6); /* not picked: untouched */
    built_update(0, 3);
    want_move(0, 3, 0, 4, 1);
    lattice_clr(&hand_want, LATTICE_PHE, 0, 3);
    HAND_GIVES(0, 3, 1, 0);
}

UT_TEST(evaporation_acts_on_a_picked_empty_cell)
{
    rng_t after_pick;
    /* f = 1: certain, no draw. */
    SETUP(RL, ONE, ONE, ONE);
    pheromone(1, 2);
    pheromone(1, 3);
    built();
    after_pick = update_at(1, 2, 0, false);
    lattice_clr(&hand_want, LATTICE_PHE, 1, 2);
    UT_CHECK(same_lattice(&hand_s.lat, &hand_want));
    UT_CHECK(fixture_same_rng(&hand_s.rng, &after_pick));
    RFREE_CHECK(rfree_update_gives(1, 2, 0, 0));
    /* f = 1/2: one draw, and the cell is cleared exactly when it succeeds. */
    SETUP(RL, ONE, ONE, HALF);
    pheromone(1, 2);
    built();
    HAND_ONE_DRAW(1, 2, HALF, false);
    lattice_clr(&hand_want, LATTICE_PHE, 1, 2);
    HAND_ONE_DRAW(1, 2, HALF, true);
    RFREE_CHECK(rfree_update_gives(1, 2, 0, 0));
}

UT_TEST(no_evaporation_draw_is_made_for_a_picked_cell_without_pheromone)
{
    rng_t after_pick;
    SETUP(RL, HALF, HALF, HALF);
    pheromone(0, 2);
    built();
    after_pick = update_at(0, 3, 0, false);
    UT_CHECK(same_lattice(&hand_s.lat, &hand_want));
    UT_CHECK(fixture_same_rng(&hand_s.rng, &after_pick));
    RFREE_CHECK(rfree_update_changes_nothing(0, 3));
}

UT_TEST(pheromone_under_a_particle_that_stays_does_not_evaporate)
{
    /* f = 1, the particle is picked but its move fails (q = 0, bare target):
     * its cell is not empty, so its pheromone stays. */
    SETUP(RL, ONE, 0, ONE);
    place(0, 3, 1);
    pheromone(0, 3);
    HAND_STAYS(0, 3);
    /* ... and blocked (all five candidates occupied), too. */
    SETUP(RL, ONE, ONE, ONE);
    place(0, 3, 1);
    pheromone(0, 3);
    place(0, 4, 1);
    place(1, 4, 1);
    place(1, 3, 1);
    place(1, 2, 1);
    place(0, 2, 1);
    HAND_STAYS(0, 3);
}

static const ut_case_t cases[] = {
    UT_CASE(a_move_deposits_pheromone_on_the_target_and_f_0_keeps_the_source_s),
    UT_CASE(with_f_1_the_vacated_picked_cell_loses_its_pheromone),
    UT_CASE(evaporation_acts_on_a_picked_empty_cell),
    UT_CASE(no_evaporation_draw_is_made_for_a_picked_cell_without_pheromone),
    UT_CASE(pheromone_under_a_particle_that_stays_does_not_evaporate),
};
UT_SUITE(suite_sca_pheromone, "sca_pheromone", cases);
