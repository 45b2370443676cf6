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
 * change (tests/lib/steer.h), its update of the cell must leave the same lattice
 * and counts, or never change anything where the sequential one does not.
 * Boards without that engine (ANTJAM_NO_RFREE) run the sequential checks.
 * No doubles, no big buffers: this suite runs on the smallest boards.
 */
#include "plain_moves.h"
#include "sca_hand.h"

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
            SETUP(RL, ONE, ONE, 0);
            place(y, x, d);
            for (j = 0; j < k; j++) {
                plain_candidate(j, y, x, d, &cy, &cx);
                place(cy, cx, (int)j % 2 ? 1 : -1);
            }
            built();
            after_pick = update_at(y, x, 0, false);
            if (k < 5) {
                plain_candidate(k, y, x, d, &cy, &cx);
                want_move(y, x, cy, cx, d);
            }
            UT_CHECK(same_lattice(&hand_s.lat, &hand_want));
            UT_CHECK(fixture_same_rng(&hand_s.rng, &after_pick));
            UT_EQ(hand_s.c.moves, k < 5 ? 1 : 0);
            UT_EQ(hand_s.c.flux_events, 0);
            RFREE_CHECK(k < 5 ? rfree_update_gives(y, x, 1, 0) : rfree_update_changes_nothing(y, x));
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
    SETUP(RL, HALF, HALF, HALF);
    place(0, 3, 1);
    pheromone(0, 3);
    for (j = 0; j < 5; j++) {
        plain_candidate((unsigned)j, 0, 3, 1, &cy, &cx);
        place(cy, cx, -1);
        pheromone(cy, cx);
    }
    built();
    after_pick = update_at(0, 3, 0, false);
    UT_CHECK(same_lattice(&hand_s.lat, &hand_want));
    UT_CHECK(fixture_same_rng(&hand_s.rng, &after_pick));
    UT_EQ(hand_s.c.moves, 0);
    RFREE_CHECK(rfree_update_changes_nothing(0, 3));
}

UT_TEST(the_target_is_the_first_free_candidate_even_if_a_later_one_has_pheromone)
{
    /* Q = 1, q = 0: forward is free but bare, diagonally forward has
     * pheromone. The target is forward, so the move (probability q) fails;
     * the particle is not drawn to the pheromone. */
    SETUP(RL, ONE, 0, 0);
    place(0, 3, 1);
    pheromone(1, 4);
    HAND_STAYS(0, 3);
}

UT_TEST(the_move_chance_is_the_target_s_even_when_a_later_free_candidate_differs)
{
    /* Forward and diagonally forward blocked: the side cell is the target,
     * and diagonally backward, also free, has the other pheromone. Q = 1,
     * q = 0 with pheromone on the side cell: the particle moves there; Q = 0,
     * q = 1 with it bare: the same. */
    unsigned k;
    for (k = 0; k < 2; k++) {
        SETUP(RL, k ? 0 : ONE, k ? ONE : 0, 0);
        place(0, 3, 1);
        place(0, 4, 1);
        place(1, 4, 1);
        if (k)
            pheromone(1, 2);
        else
            pheromone(1, 3);
        HAND_MOVES(0, 3, 1, 3, 1, 0);
    }
}

UT_TEST(move_probability_is_Q_onto_pheromone_and_q_onto_a_bare_cell)
{
    /* Q = 1, q = 0: moves only onto pheromone. */
    SETUP(RL, ONE, 0, 0);
    place(0, 3, 1);
    HAND_STAYS(0, 3);
    pheromone(0, 4);
    HAND_MOVES(0, 3, 0, 4, 1, 0);

    /* Q = 0, q = 1: moves only onto bare cells. */
    SETUP(RL, 0, ONE, 0);
    place(0, 3, 1);
    pheromone(0, 4);
    HAND_STAYS(0, 3);
    lattice_clr(&hand_s.lat, LATTICE_PHE, 0, 4);
    HAND_MOVES(0, 3, 0, 4, 1, 0);
}

UT_TEST(a_failed_move_draw_changes_nothing_and_costs_one_draw)
{
    SETUP(RL, HALF, HALF, ONE);
    place(1, 5, -1);
    pheromone(1, 5); /* stays under the particle: it did not leave */
    built();
    HAND_ONE_DRAW(1, 5, HALF, false);
    UT_EQ(hand_s.c.moves, 0);
    /* The same draw coming out true moves it. */
    built();
    want_move(1, 5, 1, 4, -1);
    lattice_clr(&hand_want, LATTICE_PHE, 1, 5); /* f = 1 at the vacated picked cell */
    HAND_ONE_DRAW(1, 5, HALF, true);
}

/* One certain move (Q = q = 1, f = 0) of the particle at (y, x) with
 * direction d, its candidates 0 .. blocked-1 that lie inside the lattice
 * occupied by particles of direction bd: it goes to (ty, tx) with direction
 * td, deposits pheromone there, and counts one move and `flux` flux events;
 * the rejection-free engine's update of the cell does the same. */
static void certain_move(int y, int x, int d, unsigned blocked, int bd, int ty, int tx, int td,
                         unsigned flux)
{
    unsigned j;
    int cy, cx;
    SETUP(RL, ONE, ONE, 0);
    place(y, x, d);
    for (j = 0; j < blocked; j++) {
        plain_candidate(j, y, x, d, &cy, &cx);
        if (cx >= 0 && cx < RL)
            place(cy, cx, bd);
    }
    HAND_MOVES(y, x, ty, tx, td, flux);
}

UT_TEST(right_edge_particle_skips_outside_candidates_and_takes_the_side)
{
    /* d = +1 at x = L-1: forward and diagonally forward lie outside. The side
     * cell is at x = L-1, so arriving there reverses the particle. */
    certain_move(0, RL - 1, 1, 0, 0, 1, RL - 1, -1, 0);
    UT_RETURN_IF_FAILED();
    /* Side blocked too: diagonally backward, at x = L-2, keeps d = +1. */
    certain_move(0, RL - 1, 1, 3, 1, 1, RL - 2, 1, 0);
}

UT_TEST(left_edge_particle_skips_outside_candidates_and_takes_the_side)
{
    /* d = -1 at x = 0: the side cell is at x = 0, so the particle reverses
     * and, arriving leftward at x = 0, counts one flux event. */
    certain_move(1, 0, -1, 0, 0, 0, 0, 1, 1);
    UT_RETURN_IF_FAILED();
    /* Side blocked: backward lies outside too, diagonally backward is taken. */
    certain_move(1, 0, -1, 3, 1, 0, 1, -1, 0);
}

UT_TEST(rightward_particle_reverses_on_arriving_at_x_L_minus_1)
{
    certain_move(0, RL - 2, 1, 0, 0, 0, RL - 1, -1, 0); /* arrivals at L-1 are no flux */
}

UT_TEST(leftward_particle_reverses_on_arriving_at_x_0_and_counts_one_flux_event)
{
    certain_move(0, 1, -1, 0, 0, 0, 0, 1, 1);
}

UT_TEST(rightward_particle_arriving_at_x_0_counts_no_flux_and_keeps_its_direction)
{
    /* d = +1 at x = 1 with forward, diagonally forward, side and diagonally
     * backward blocked: it steps backward onto x = 0. */
    certain_move(0, 1, 1, 4, 1, 0, 0, 1, 0);
}

UT_TEST(leftward_particle_arriving_at_x_L_minus_1_keeps_its_direction)
{
    /* d = -1 at x = L-2, only backward free: onto x = L-1, still leftward. */
    certain_move(1, RL - 2, -1, 4, -1, 1, RL - 1, -1, 0);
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
    UT_CASE(rightward_particle_reverses_on_arriving_at_x_L_minus_1),
    UT_CASE(leftward_particle_reverses_on_arriving_at_x_0_and_counts_one_flux_event),
    UT_CASE(rightward_particle_arriving_at_x_0_counts_no_flux_and_keeps_its_direction),
    UT_CASE(leftward_particle_arriving_at_x_L_minus_1_keeps_its_direction),
};
UT_SUITE(suite_sca_rules, "sca_rules", cases);
