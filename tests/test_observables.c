/* test_observables.c - the counters behind docs/model.md section 2 (leaving
 * events, flux, moves, S(t), n(t)) on hand-made lattices (the stats line and
 * the summary that print them are test_report.c's). Updates are steered as in
 * test_sca_rules.c: the stream is advanced until the next pick is the wanted
 * cell, and Q = q = 1, f = 0 make every move certain. The counters count the
 * chain's events, so the rejection-free engine, steered by conditioning on
 * the first change (tests/steer.h), must count the same from the same lattice
 * where the build has it (not ANTJAM_NO_RFREE). No doubles, no big buffers. */
#include "aj_err.h"
#include "fixture.h"
#include "report.h"
#include "sca.h"
#include "steer.h"
#include "unit.h"

#define ONE RNG_PROB_ONE
#define OL 16 /* the lane length of the hand-made lattices */

static sca_t s;

#ifndef ANTJAM_NO_RFREE
static rf_t rf;                 /* the rejection-free engine, on the same parameters */
static lat_t start;             /* where its next update starts from */
static sca_counts_t start_counts; /* the sequential engine's counters then */

/* The rejection-free engine's next update starts from the lattice as it is. */
static void rf_start_here(void)
{
    start = s.lat;
    sca_counts_copy(&start_counts, &s.c);
}

/* Its update of (y, x) from `start` changes the state and leaves what the
 * sequential engine's update left: the lattice, the PBC, and the counts of
 * that update. */
static bool rf_same_as_s(int y, int x)
{
    return steer_rf_update_of(&rf, &start, y, x) && steer_same_lattice(&rf.s.lat, &s.lat) &&
           rf.s.c.moves == s.c.moves - start_counts.moves &&
           rf.s.c.flux_events == s.c.flux_events - start_counts.flux_events &&
           rf.s.c.leaving_events == s.c.leaving_events - start_counts.leaving_events &&
           rf.s.pbc.pbc.count == s.pbc.pbc.count && rf.s.pbc.pbc.start == s.pbc.pbc.start &&
           rf.s.pbc.pbc.end == s.pbc.pbc.end;
}

/* Its update of (y, x) from `start` never changes the state. */
static bool rf_changes_nothing(int y, int x)
{
    return !steer_rf_update_of(&rf, &start, y, x);
}

/* A check on the rejection-free engine, where the build has it. */
#define RF_CHECK(c) UT_CHECK(c)
#define RF_START_HERE() rf_start_here()
#else
#define RF_CHECK(c) do { } while (0)
#define RF_START_HERE() do { } while (0)
#endif

/* An engine on OL cells per lane with an empty lattice (tests/fixture.h). */
static void setup(prob_t Q, prob_t q)
{
    fixture_empty(&s, OL, Q, q, 0, 777);
#ifndef ANTJAM_NO_RFREE
    fixture_rf_like(&rf, &s);
#endif
}

static void place(int y, int x, int d)
{
    fixture_place(&s.lat, y, x, d);
}

/* Both cells of column x, directions away from each other. */
static void full(int x)
{
    place(0, x, 1);
    place(1, x, -1);
}

static void built(void)
{
    clu_pbc_rescan(&s.lat, &s.pbc);
    RF_START_HERE();
}

/* Make the next update pick (y, x), then do it. */
static void update_at(int y, int x)
{
    (void)fixture_aim(&s, y, x, 0, false);
    sca_update(&s);
}

UT_TEST(stepping_out_of_the_pbc_span_so_a_double_gap_opens_is_a_leaving_event)
{
    /* Columns 3, 4 full and one particle at 6: one cluster 3 .. 6. The
     * particle steps right to 7: columns 5, 6 are empty, the PBC is 3 .. 4,
     * and the particle is outside it. */
    setup(ONE, ONE);
    UT_RETURN_IF_FAILED();
    full(3);
    full(4);
    place(0, 6, 1);
    built();
    UT_EQ_INT(s.pbc.pbc.end, 6);
    update_at(0, 6);
    UT_CHECK(lat_get(&s.lat, LAT_OCC, 0, 7));
    UT_EQ_INT(s.pbc.pbc.end, 4);
    UT_EQ(s.c.leaving_events, 1);
    UT_EQ(s.c.moves, 1);
    RF_CHECK(rf_same_as_s(0, 6));
}

UT_TEST(stepping_within_one_empty_column_of_the_pbc_is_no_leaving_event)
{
    /* Columns 3, 4 full and one particle at 5 stepping to 6: a gap of one
     * column keeps it in the cluster, whose span grows to 3 .. 6. */
    setup(ONE, ONE);
    UT_RETURN_IF_FAILED();
    full(3);
    full(4);
    place(0, 5, 1);
    built();
    update_at(0, 5);
    UT_EQ_INT(s.pbc.pbc.end, 6);
    UT_EQ(s.c.leaving_events, 0);
    UT_EQ(s.c.moves, 1);
    RF_CHECK(rf_same_as_s(0, 5));
}

UT_TEST(stepping_out_one_column_then_a_second_is_one_leaving_event_on_the_second)
{
    /* Columns 3, 4 full and a particle at 5: first 5 -> 6 (one empty column, still in the PBC, no event), then
     * 6 -> 7 (two empty columns open behind it: the event). */
    setup(ONE, ONE);
    UT_RETURN_IF_FAILED();
    full(3);
    full(4);
    place(0, 5, 1);
    built();
    update_at(0, 5);
    UT_EQ(s.c.leaving_events, 0);
    UT_EQ_INT(s.pbc.pbc.end, 6);
    RF_CHECK(rf_same_as_s(0, 5));
    RF_START_HERE();
    update_at(0, 6);
    UT_CHECK(lat_get(&s.lat, LAT_OCC, 0, 7));
    UT_EQ_INT(s.pbc.pbc.end, 4);
    UT_EQ(s.c.leaving_events, 1);
    UT_EQ(s.c.moves, 2);
    RF_CHECK(rf_same_as_s(0, 6));
}

UT_TEST(leaving_with_the_smaller_part_of_a_split_cluster_is_a_leaving_event)
{
    /* 2 3 . 5 . 7 8 9: one cluster of 11 held together by the particle at 5.
     * It steps left to 4: the cluster splits into 2 .. 4 (5 particles) and
     * 7 .. 9 (6 particles); the PBC is now 7 .. 9 and 4 lies outside it. */
    setup(ONE, ONE);
    UT_RETURN_IF_FAILED();
    full(2);
    full(3);
    place(0, 5, -1);
    full(7);
    full(8);
    full(9);
    built();
    UT_EQ(s.pbc.pbc.count, 11);
    update_at(0, 5);
    UT_CHECK(lat_get(&s.lat, LAT_OCC, 0, 4));
    UT_EQ_INT(s.pbc.pbc.start, 7);
    UT_EQ(s.pbc.pbc.count, 6);
    UT_EQ(s.c.leaving_events, 1);
    RF_CHECK(rf_same_as_s(0, 5));
}

UT_TEST(staying_with_the_larger_part_of_a_split_cluster_is_no_leaving_event)
{
    /* The same cluster; the particle at 5 steps right to 6 and joins 6 .. 9. */
    setup(ONE, ONE);
    UT_RETURN_IF_FAILED();
    full(2);
    full(3);
    place(0, 5, 1);
    full(7);
    full(8);
    full(9);
    built();
    update_at(0, 5);
    UT_EQ_INT(s.pbc.pbc.start, 6);
    UT_EQ(s.pbc.pbc.count, 7);
    UT_EQ(s.c.leaving_events, 0);
    RF_CHECK(rf_same_as_s(0, 5));
}

UT_TEST(a_move_that_dissolves_the_only_cluster_is_a_leaving_event)
{
    /* Two particles at 3 and 5 form the only cluster; 5 steps to 6 and no
     * cluster is left, so its target lies outside every PBC span. */
    setup(ONE, ONE);
    UT_RETURN_IF_FAILED();
    place(0, 3, -1);
    place(0, 5, 1);
    built();
    UT_EQ(s.pbc.pbc.count, 2);
    update_at(0, 5);
    UT_EQ(s.pbc.pbc.count, 0);
    UT_EQ(s.c.leaving_events, 1);
    RF_CHECK(rf_same_as_s(0, 5));
}

UT_TEST(a_particle_rejoining_the_pbc_is_no_leaving_event)
{
    /* Columns 3, 4 full; a lone particle at 7 steps left to 6 and joins. */
    setup(ONE, ONE);
    UT_RETURN_IF_FAILED();
    full(3);
    full(4);
    place(1, 7, -1);
    built();
    update_at(1, 7);
    UT_EQ_INT(s.pbc.pbc.end, 6);
    UT_EQ(s.pbc.pbc.count, 5);
    UT_EQ(s.c.leaving_events, 0);
    RF_CHECK(rf_same_as_s(1, 7));
}

UT_TEST(a_move_without_a_pbc_before_it_is_no_leaving_event)
{
    /* Lone particles at 3 and 6; 6 steps to 5 and a cluster forms. */
    setup(ONE, ONE);
    UT_RETURN_IF_FAILED();
    place(0, 3, 1);
    place(0, 6, -1);
    built();
    UT_EQ(s.pbc.pbc.count, 0);
    update_at(0, 6);
    UT_EQ(s.pbc.pbc.count, 2);
    UT_EQ(s.c.leaving_events, 0);
    RF_CHECK(rf_same_as_s(0, 6));
}

UT_TEST(a_side_move_is_never_a_leaving_event)
{
    /* A leftward particle at the PBC's right end, column 6, with column 5
     * full: forward and diagonally forward are taken, so it moves to the side
     * cell (1, 6). Its column is the same before and after: inside. */
    setup(ONE, ONE);
    UT_RETURN_IF_FAILED();
    full(4);
    full(5);
    place(0, 6, -1);
    built();
    update_at(0, 6);
    UT_CHECK(lat_get(&s.lat, LAT_OCC, 1, 6));
    UT_CHECK(!lat_get(&s.lat, LAT_OCC, 0, 6));
    UT_EQ(s.c.moves, 1);
    UT_EQ(s.c.leaving_events, 0);
    RF_CHECK(rf_same_as_s(0, 6));
}

UT_TEST(a_move_from_one_lone_cell_to_another_is_no_leaving_event)
{
    /* A PBC at 3 .. 4 and a lone particle at 10 moving to 11. */
    setup(ONE, ONE);
    UT_RETURN_IF_FAILED();
    full(3);
    full(4);
    place(0, 10, 1);
    built();
    update_at(0, 10);
    UT_EQ(s.c.moves, 1);
    UT_EQ(s.c.leaving_events, 0);
    RF_CHECK(rf_same_as_s(0, 10));
}

UT_TEST(moves_and_flux_count_successful_moves_and_leftward_arrivals_at_x_0)
{
    /* A leftward particle at 2 walks to 0 (one flux event, two moves),
     * reverses, and walks right; a blocked or failed update counts nothing. */
    setup(ONE, ONE);
    UT_RETURN_IF_FAILED();
    place(0, 2, -1);
    built();
    update_at(0, 2);
    RF_CHECK(rf_same_as_s(0, 2));
    RF_START_HERE();
    update_at(0, 1);
    RF_CHECK(rf_same_as_s(0, 1));
    RF_START_HERE();
    UT_EQ(s.c.moves, 2);
    UT_EQ(s.c.flux_events, 1);
    UT_CHECK(lat_get(&s.lat, LAT_DIR, 0, 0));
    update_at(0, 0);
    RF_CHECK(rf_same_as_s(0, 0));
    RF_START_HERE();
    update_at(0, 1);
    RF_CHECK(rf_same_as_s(0, 1));
    RF_START_HERE();
    UT_EQ(s.c.moves, 4);
    UT_EQ(s.c.flux_events, 1);
    update_at(1, 5); /* an empty cell */
    UT_EQ(s.c.moves, 4);
    RF_CHECK(rf_changes_nothing(1, 5));
    /* q = 0: a bare target, no move. */
    setup(ONE, 0);
    UT_RETURN_IF_FAILED();
    place(0, 1, -1);
    built();
    update_at(0, 1);
    UT_EQ(s.c.moves, 0);
    UT_EQ(s.c.flux_events, 0);
    RF_CHECK(rf_changes_nothing(0, 1));
    /* sca_reset_counts zeroes the counters, not the lattice. */
    setup(ONE, ONE);
    UT_RETURN_IF_FAILED();
    place(0, 1, -1);
    built();
    update_at(0, 1);
    sca_reset_counts(&s);
    UT_EQ(s.c.moves, 0);
    UT_EQ(s.c.flux_events, 0);
    UT_CHECK(lat_get(&s.lat, LAT_OCC, 0, 0));
}

UT_TEST(snapshot_gives_n_as_pbc_particles_and_S_in_16_bit_fixed_point)
{
    clu_census_t c;
    /* Clusters 0 .. 0 (2 particles), 3 .. 4 (2), 7 .. 8 (3), a lone 13:
     * S = 5/3 columns: 5 * 2^16 / 3 = 109226.67 rounds up to 109227;
     * n = 3 (the most particles). */
    setup(0, 0);
    UT_RETURN_IF_FAILED();
    full(0);
    place(0, 3, 1);
    place(0, 4, 1);
    full(7);
    place(0, 8, 1);
    place(1, 13, 1);
    built();
    sca_snapshot(&s, &c);
    UT_EQ(c.clusters, 3);
    UT_EQ(c.size_sum, 5);
    UT_EQ(s.s_now, 109227u);
    UT_EQ(s.n_now, 3);
    /* Sizes 1, 1, 2: S = 4/3, 87381.33 rounds down to 87381. */
    lat_clr(&s.lat, LAT_OCC, 0, 4);
    lat_set(&s.lat, LAT_OCC, 1, 3);
    sca_snapshot(&s, &c);
    UT_EQ(c.size_sum, 4);
    UT_EQ(s.s_now, 87381u);
    UT_EQ(s.n_now, 3);
    /* No cluster: S(t) = 0 and n(t) = 0. */
    lat_clear(&s.lat, OL);
    place(0, 5, 1);
    sca_snapshot(&s, &c);
    UT_EQ(s.s_now, 0);
    UT_EQ(s.n_now, 0);
}

UT_TEST(each_mcs_adds_its_snapshot_to_the_sums)
{
    /* Q = q = 0 and f = 0: nothing changes, so k MCS add k times the same
     * snapshot: n = 3, S = 5/3, 3 clusters of 5 columns in all. */
    unsigned k;
    setup(0, 0);
    UT_RETURN_IF_FAILED();
    full(0);
    place(0, 3, 1);
    place(0, 4, 1);
    full(7);
    place(0, 8, 1);
    built();
    for (k = 0; k < 4; k++)
        sca_mcs(&s);
    UT_EQ(s.c.mcs, 4);
    UT_EQ(s.t, 4);
    UT_EQ(s.c.n_sum, 12);
    UT_EQ(s.c.s_sum, 4u * 109227u);
#ifndef ANTJAM_NO_RECORD
    UT_EQ(s.c.cluster_sum, 12);
    UT_EQ(s.c.size_sum, 20);
#endif
    UT_EQ(s.c.moves, 0);
#ifndef ANTJAM_NO_RFREE
    /* The rejection-free engine has nothing to do, and still takes the
     * snapshot at every MCS boundary. */
    steer_rf_load(&rf, &start);
    for (k = 0; k < 4; k++)
        rf_mcs(&rf);
    UT_EQ(rf.s.c.mcs, 4);
    UT_EQ(rf.s.c.n_sum, 12);
    UT_EQ(rf.s.c.s_sum, 4u * 109227u);
#ifndef ANTJAM_NO_RECORD
    UT_EQ(rf.s.c.cluster_sum, 12);
    UT_EQ(rf.s.c.size_sum, 20);
#endif
    UT_EQ(rf.s.c.moves, 0);
#endif
}

static const ut_case_t cases[] = {
    UT_CASE(stepping_out_of_the_pbc_span_so_a_double_gap_opens_is_a_leaving_event),
    UT_CASE(stepping_within_one_empty_column_of_the_pbc_is_no_leaving_event),
    UT_CASE(stepping_out_one_column_then_a_second_is_one_leaving_event_on_the_second),
    UT_CASE(leaving_with_the_smaller_part_of_a_split_cluster_is_a_leaving_event),
    UT_CASE(staying_with_the_larger_part_of_a_split_cluster_is_no_leaving_event),
    UT_CASE(a_move_that_dissolves_the_only_cluster_is_a_leaving_event),
    UT_CASE(a_particle_rejoining_the_pbc_is_no_leaving_event),
    UT_CASE(a_move_without_a_pbc_before_it_is_no_leaving_event),
    UT_CASE(a_side_move_is_never_a_leaving_event),
    UT_CASE(a_move_from_one_lone_cell_to_another_is_no_leaving_event),
    UT_CASE(moves_and_flux_count_successful_moves_and_leftward_arrivals_at_x_0),
    UT_CASE(snapshot_gives_n_as_pbc_particles_and_S_in_16_bit_fixed_point),
    UT_CASE(each_mcs_adds_its_snapshot_to_the_sums),
};
UT_SUITE(suite_observables, "observables", cases);
