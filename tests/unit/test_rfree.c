/* test_rfree.c - the rejection-free engine's own bookkeeping (core/sca/rfree.h):
 * its classes always equal a cell-by-cell recount from the rules of
 * docs/model.md, its time unit is the elementary update, and it gives the
 * same bytes everywhere. That it runs the same chain as the sequential engine
 * is proved in test_exact_rfree.c and test_engine_equiv.c.
 */
#include "base/aj_err.h"
#include "sca/rfree.h"
#include "fixture.h"
#include "text/fmt.h"
#include "invariant.h"
#include "unit.h"

#define ONE RNG_PROB_ONE

static rfree_t rf;
static sca_t seq;

/* The counts of a_run_gives_the_same_counts_on_every_target, from the host. */
#define RFREE_GOLD_MOVES 3712u
#define RFREE_GOLD_FLUX 12u
#define RFREE_GOLD_LEAVING 14u
#define RFREE_GOLD_NSUM 7458u
#define RFREE_GOLD_SSUM 182761729u

/* Every cell's class, the class sizes and the member lists agree with a
 * recount (invariant.h). */
static bool classes_hold(const rfree_t *r)
{
    const char *e = inv_rfree_classes(r);
    if (e) {
        fmt_str(ut_out(), "  ");
        fmt_str(ut_out(), e);
        fmt_char(ut_out(), '\n');
        UT_FAIL_SOFT("the classes equal a cell-by-cell recount");
    }
    return !e;
}

UT_TEST(the_initial_lattice_is_the_sequential_engines_for_the_same_seed)
{
    sca_params_t p;
    int y, w;
    fixture_params(&p, 40, 23, P_095, P_025, P_030, 77);
    UT_EQ_INT(rfree_init(&rf, &p), AJ_OK);
    UT_EQ_INT(sca_init(&seq, &p), AJ_OK);
    for (y = 0; y < 2; y++)
        for (w = 0; w < (int)LATTICE_WORDS; w++) {
            UT_EQ(rf.s.lat.w[LATTICE_OCC][y][w], seq.lat.w[LATTICE_OCC][y][w]);
            UT_EQ(rf.s.lat.w[LATTICE_OCC][y][w] & rf.s.lat.w[LATTICE_DIR][y][w],
                  seq.lat.w[LATTICE_OCC][y][w] & seq.lat.w[LATTICE_DIR][y][w]);
        }
}

UT_TEST(init_refuses_what_the_sequential_engine_refuses_and_changes_nothing)
{
    sca_params_t p;
    fixture_params(&p, 40, 23, P_095, P_025, P_030, 77);
    UT_EQ_INT(rfree_init(&rf, &p), AJ_OK);
    p.N = 80;
    UT_EQ_INT(rfree_init(&rf, &p), AJ_ERR_N);
    UT_EQ(rf.s.p.N, 23u);
    UT_CHECK(classes_hold(&rf));
}

/* Corners: the smallest lattice, word edges, f = 0 and 1, q = 0, Q = 0. */
static const struct {
    uint16_t L, N;
    prob_t Q, q, f;
    sca_init_t init;
} cfgs[] = {
    {2, 1, P_095, P_025, 0, SCA_INIT_RANDOM},
    {2, 3, P_095, P_025, P_030, SCA_INIT_RANDOM},
    {3, 4, P_095, P_025, ONE, SCA_INIT_RANDOM},
    {7, 9, ONE, ONE, ONE, SCA_INIT_RANDOM},
    {31, 20, P_095, P_025, P_001, SCA_INIT_RANDOM},
    {32, 40, P_095, 0, P_030, SCA_INIT_RANDOM},
    {33, 50, 0, P_095, P_030, SCA_INIT_RANDOM},
    {40, 60, P_095, P_025, 0, SCA_INIT_PBC},
    {50, 80, P_095, P_025, P_030, SCA_INIT_PBC},
    {64, 30, P_095, P_025, P_030, SCA_INIT_RANDOM},
};

UT_TEST(classes_equal_a_cell_by_cell_recount_after_every_update)
{
    unsigned i, k;
    for (i = 0; i < sizeof cfgs / sizeof cfgs[0]; i++) {
        sca_params_t p;
        fixture_params(&p, cfgs[i].L, cfgs[i].N, cfgs[i].Q, cfgs[i].q, cfgs[i].f, 100u + i);
        p.init = cfgs[i].init;
        UT_EQ_INT(rfree_init(&rf, &p), AJ_OK);
        UT_CHECK(classes_hold(&rf));
        for (k = 0; k < 3000u; k++) {
            uint64_t moves = rf.s.c.moves;
            rfree_updates(&rf, 1);
            if (rf.s.c.moves != moves || (k & 63u) == 0u) {
                if (!classes_hold(&rf)) {
                    UT_EQ(i, 999u); /* names the configuration */
                    return;
                }
            }
        }
        UT_CHECK(rf.s.c.moves > 0 || !p.Q || !p.q);
    }
}

UT_TEST(no_cell_is_in_the_evaporation_class_when_f_is_zero)
{
    sca_params_t p;
    unsigned k;
    fixture_params(&p, 30, 12, P_095, P_025, 0, 9);
    UT_EQ_INT(rfree_init(&rf, &p), AJ_OK);
    for (k = 0; k < 50u; k++) {
        rfree_mcs(&rf);
        UT_EQ(rf.n[RFREE_F], 0u);
    }
}

UT_TEST(a_frozen_lattice_still_records_every_mcs)
{
    /* Q = q = 0 and f = 0: no update can change anything (A = 0). */
    sca_params_t p;
    unsigned k;
    uint64_t n0;
    fixture_params(&p, 20, 15, 0, 0, 0, 3);
    UT_EQ_INT(rfree_init(&rf, &p), AJ_OK);
    n0 = rf.s.n_now;
    for (k = 0; k < 25u; k++)
        rfree_mcs(&rf);
    UT_EQ(rf.s.c.mcs, 25u);
    UT_EQ(rf.s.t, 25u);
    UT_EQ(rf.s.c.moves, 0u);
    UT_EQ(rf.s.c.n_sum, 25u * n0);
}

UT_TEST(a_long_skip_records_the_unchanged_state_at_every_mcs_it_crosses)
{
    /* One particle moving with chance 2^-31 per pick: skips of many MCS. */
    sca_params_t p;
    unsigned k;
    fixture_params(&p, 10, 1, 1, 1, 0, 5);
    UT_EQ_INT(rfree_init(&rf, &p), AJ_OK);
    for (k = 0; k < 1000u; k++)
        rfree_mcs(&rf);
    UT_EQ(rf.s.c.mcs, 1000u);
    UT_EQ(rf.s.c.n_sum, 0u); /* one particle is never a cluster */
    UT_EQ(rf.s.c.moves, 0u); /* 20000 picks at 2^-31: a move is a 1e-5 event */
}

UT_TEST(updates_split_into_pieces_give_the_same_run_as_in_one_piece)
{
    /* One engine at a time (two do not fit a small board's RAM): the run in
     * one piece is kept as counts and lattice words, then replayed. */
    static lattice_word_t occ[2][LATTICE_WORDS], phe[2][LATTICE_WORDS];
    sca_params_t p;
    uint64_t moves, flux, leaving;
    int y, w;
    fixture_params(&p, 45, 30, P_095, P_025, P_030, 21);
    UT_EQ_INT(rfree_init(&rf, &p), AJ_OK);
    rfree_updates(&rf, 9000);
    moves = rf.s.c.moves;
    flux = rf.s.c.flux_events;
    leaving = rf.s.c.leaving_events;
    for (y = 0; y < 2; y++)
        for (w = 0; w < (int)LATTICE_WORDS; w++) {
            occ[y][w] = rf.s.lat.w[LATTICE_OCC][y][w];
            phe[y][w] = rf.s.lat.w[LATTICE_PHE][y][w];
        }
    UT_EQ_INT(rfree_init(&rf, &p), AJ_OK);
    rfree_updates(&rf, 1);
    rfree_updates(&rf, 4499);
    rfree_updates(&rf, 3);
    rfree_updates(&rf, 4497);
    UT_EQ(rf.s.c.moves, moves);
    UT_EQ(rf.s.c.flux_events, flux);
    UT_EQ(rf.s.c.leaving_events, leaving);
    for (y = 0; y < 2; y++)
        for (w = 0; w < (int)LATTICE_WORDS; w++) {
            UT_EQ(rf.s.lat.w[LATTICE_OCC][y][w], occ[y][w]);
            UT_EQ(rf.s.lat.w[LATTICE_PHE][y][w], phe[y][w]);
        }
}

UT_TEST(a_run_gives_the_same_counts_on_every_target)
{
    /* Integer arithmetic only: these counts are the host's, and every board
     * that has the engine must reproduce them. */
    sca_params_t p;
    unsigned k;
    fixture_params(&p, 60, 40, P_095, P_025, P_030, 1234);
    UT_EQ_INT(rfree_init(&rf, &p), AJ_OK);
    for (k = 0; k < 300u; k++)
        rfree_mcs(&rf);
    UT_EQ(rf.s.c.moves, RFREE_GOLD_MOVES);
    UT_EQ(rf.s.c.flux_events, RFREE_GOLD_FLUX);
    UT_EQ(rf.s.c.leaving_events, RFREE_GOLD_LEAVING);
    UT_EQ(rf.s.c.n_sum, RFREE_GOLD_NSUM);
    UT_EQ(rf.s.c.s_sum, RFREE_GOLD_SSUM);
}

UT_TEST(the_default_policy_sweeps_in_free_flow_and_goes_by_events_at_f_0_01)
{
    /* The cost rule of rfree.c: at L = 500, rho = 0.075, f = 0 some 70 of
     * the 1000 updates of an MCS move, and sweeping is cheaper; at f = 0.01
     * fewer move, and sweeping would pay a Bernoulli draw on each of the
     * hundreds of empty cells with pheromone: events win. */
    sca_params_t p;
    unsigned k;
    uint16_t L = ANTJAM_MAX_L < 500 ? ANTJAM_MAX_L : 500;
    fixture_params(&p, L, (uint16_t)(L * 15u / 100u), P_095, P_025, 0, 2);
    UT_EQ_INT(rfree_init(&rf, &p), AJ_OK);
    for (k = 0; k < 300u; k++)
        rfree_mcs(&rf);
    UT_CHECK(rf.sweeping);
    fixture_params(&p, L, (uint16_t)(L * 15u / 100u), P_095, P_025, P_001, 2);
    UT_EQ_INT(rfree_init(&rf, &p), AJ_OK);
    for (k = 0; k < 300u; k++)
        rfree_mcs(&rf);
    UT_CHECK(!rf.sweeping);
}

UT_TEST(switching_to_events_rebuilds_classes_that_equal_a_recount)
{
    sca_params_t p;
    unsigned k;
    fixture_params(&p, 50, 30, P_095, P_025, P_030, 8);
    UT_EQ_INT(rfree_init(&rf, &p), AJ_OK);
    rfree_set_policy(&rf, RFREE_FLIP);
    for (k = 0; k < 40u; k++) {
        rfree_mcs(&rf);
        if (!rf.sweeping)
            UT_CHECK(classes_hold(&rf));
    }
    UT_EQ(rf.s.c.mcs, 40u);
}

static const ut_case_t cases[] = {
    UT_CASE(the_initial_lattice_is_the_sequential_engines_for_the_same_seed),
    UT_CASE(init_refuses_what_the_sequential_engine_refuses_and_changes_nothing),
    UT_CASE(classes_equal_a_cell_by_cell_recount_after_every_update),
    UT_CASE(no_cell_is_in_the_evaporation_class_when_f_is_zero),
    UT_CASE(a_frozen_lattice_still_records_every_mcs),
    UT_CASE(a_long_skip_records_the_unchanged_state_at_every_mcs_it_crosses),
    UT_CASE(updates_split_into_pieces_give_the_same_run_as_in_one_piece),
    UT_CASE(a_run_gives_the_same_counts_on_every_target),
    UT_CASE(the_default_policy_sweeps_in_free_flow_and_goes_by_events_at_f_0_01),
    UT_CASE(switching_to_events_rebuilds_classes_that_equal_a_recount),
};
UT_SUITE(suite_rfree, "rfree", cases);
