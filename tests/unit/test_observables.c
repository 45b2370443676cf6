/* test_observables.c - the counters behind docs/model.md section 2 (leaving
 * and joining events, flux, moves, S(t), n(t)) on hand-made lattices (the stats line and
 * the summary that print them are test_report.c's). Updates are steered as in
 * test_sca_rules.c: the stream is advanced until the next pick is the wanted
 * cell, and Q = q = 1, f = 0 make every move certain. The counters count the
 * chain's events, so the rejection-free engine, steered by conditioning on
 * the first change (tests/lib/steer.h), must count the same from the same lattice
 * where the build has it (not ANTJAM_NO_RFREE). No doubles, no big buffers. */
#include "base/aj_err.h"
#include "fixture.h"
#include "text/report.h"
#include "sca/sca.h"
#include "steer.h"
#include "unit.h"

#define ONE RNG_PROB_ONE
#define OL 16 /* the lane length of the hand-made lattices */

static sca_t s;

#ifndef ANTJAM_NO_RFREE
static rfree_t rf;                 /* the rejection-free engine, on the same parameters */
static lattice_t start;             /* where its next update starts from */
static sca_counts_t start_counts; /* the sequential engine's counters then */

/* The rejection-free engine's next update starts from the lattice as it is. */
static void rfree_start_here(void)
{
    start = s.lat;
    sca_counts_copy(&start_counts, &s.c);
}

/* Its update of (y, x) from `start` changes the state and leaves what the
 * sequential engine's update left: the lattice, the PBC, and the counts of
 * that update. */
static bool rfree_same_as_s(int y, int x)
{
    return steer_rfree_update_of(&rf, &start, y, x) && steer_same_lattice(&rf.s.lat, &s.lat) &&
           rf.s.c.moves == s.c.moves - start_counts.moves &&
           rf.s.c.flux_events == s.c.flux_events - start_counts.flux_events &&
           rf.s.c.leaving_events == s.c.leaving_events - start_counts.leaving_events &&
#ifndef ANTJAM_NO_RECORD
           rf.s.c.joining_events == s.c.joining_events - start_counts.joining_events &&
#endif
           rf.s.pbc.pbc.count == s.pbc.pbc.count && rf.s.pbc.pbc.start == s.pbc.pbc.start &&
           rf.s.pbc.pbc.end == s.pbc.pbc.end;
}

/* Its update of (y, x) from `start` never changes the state. */
static bool rfree_changes_nothing(int y, int x)
{
    return !steer_rfree_update_of(&rf, &start, y, x);
}

/* A check on the rejection-free engine, where the build has it. */
#define RFREE_CHECK(c) UT_CHECK(c)
#define RFREE_START_HERE() rfree_start_here()
#else
#define RFREE_CHECK(c) do { } while (0)
#define RFREE_START_HERE() do { } while (0)
#endif

/* An engine on OL cells per lane with the lattice lane0 and lane1 draw
 * (tests/lib/fixture.h: fixture_draw), the PBC tracker brought up to date. The
 * caller checks UT_RETURN_IF_FAILED. */
static void drawn(prob_t Q, prob_t q, const char *lane0, const char *lane1)
{
    fixture_empty(&s, OL, Q, q, 0, 777);
#ifndef ANTJAM_NO_RFREE
    fixture_rfree_like(&rf, &s);
#endif
    fixture_draw(&s.lat, lane0, lane1);
    cluster_pbc_rescan(&s.lat, &s.pbc);
    RFREE_START_HERE();
}

/* Make the next update pick (y, x), then do it. */
static void update_at(int y, int x)
{
    (void)fixture_aim(&s, y, x, 0, false);
    sca_update(&s);
}

/* Update (y, xa), then (y, xb), in both engines: each time the rejection-free
 * engine's update from where the last left off must leave what the
 * sequential engine's did, and the next starts from there. */
static void steps_both(int y, int xa, int xb)
{
    update_at(y, xa);
    RFREE_CHECK(rfree_same_as_s(y, xa));
    RFREE_START_HERE();
    update_at(y, xb);
    RFREE_CHECK(rfree_same_as_s(y, xb));
    RFREE_START_HERE();
}

/* The PBC's span and particles (count 0: no PBC, its span unchecked). */
typedef struct {
    int8_t start, end;
    uint8_t count;
} span_t;

/* One certain move (Q = q = 1) on a drawn lattice, and whether it is a
 * leaving event or a joining event: a row of the tests below. */
typedef struct {
    const char *lane0, *lane1;
    int8_t y, x;       /* the updated cell */
    int8_t to_y, to_x; /* where its particle moves */
    span_t before;     /* the PBC before the update */
    span_t after;      /* and after it */
    uint8_t leaving;   /* leaving events it counts (0 or 1) */
    uint8_t joining;   /* joining events it counts (0 or 1) */
} leave_row_t;

static void check_span(const span_t *want)
{
    UT_EQ(s.pbc.pbc.count, want->count);
    if (want->count == 0)
        return;
    UT_EQ_INT(s.pbc.pbc.start, want->start);
    UT_EQ_INT(s.pbc.pbc.end, want->end);
}

/* Draw r's lattice, check its PBC, move the particle at (r->y, r->x) and check
 * the move, the PBC and the counters after it; the rejection-free engine's
 * update of the same cell must leave the same. */
static void leave_case(const leave_row_t *r)
{
    drawn(ONE, ONE, r->lane0, r->lane1);
    UT_RETURN_IF_FAILED();
    check_span(&r->before);
    UT_RETURN_IF_FAILED();
    update_at(r->y, r->x);
    UT_CHECK(lattice_get(&s.lat, LATTICE_OCC, r->to_y, r->to_x));
    UT_CHECK(!lattice_get(&s.lat, LATTICE_OCC, r->y, r->x));
    check_span(&r->after);
    UT_RETURN_IF_FAILED();
    UT_EQ(s.c.leaving_events, r->leaving);
#ifndef ANTJAM_NO_RECORD
    UT_EQ(s.c.joining_events, r->joining);
#endif
    UT_EQ(s.c.moves, 1);
    RFREE_CHECK(rfree_same_as_s(r->y, r->x));
}

/* The rows of the leaving- and joining-event tests, in the order of the tests. */
enum {
    OUT_PAST_A_DOUBLE_GAP,
    OUT_BY_ONE_COLUMN,
    WITH_THE_SMALLER_PART,
    WITH_THE_LARGER_PART,
    DISSOLVING_THE_ONLY_CLUSTER,
    REJOINING,
    WITHOUT_A_PBC,
    TO_THE_SIDE,
    LONE_TO_LONE,
    MERGING,
};

static const leave_row_t leave_rows[] = {
    /* Columns 3, 4 full and one particle at 6: one cluster 3 .. 6. The particle
     * steps right to 7: columns 5, 6 are empty, the PBC is 3 .. 4, and the
     * particle is outside it. */
    {"...>>.>", "...<<", 0, 6, 0, 7, {3, 6, 5}, {3, 4, 4}, 1, 0},
    /* Columns 3, 4 full and one particle at 5 stepping to 6: a gap of one column
     * keeps it in the cluster, whose span grows to 3 .. 6. */
    {"...>>>", "...<<", 0, 5, 0, 6, {3, 5, 5}, {3, 6, 5}, 0, 0},
    /* 2 3 . 5 . 7 8 9: one cluster of 11 held together by the particle at 5.
     * It steps left to 4: the cluster splits into 2 .. 4 (5 particles) and
     * 7 .. 9 (6 particles); the PBC is now 7 .. 9 and 4 lies outside it. */
    {"..>>.<.>>>", "..<<...<<<", 0, 5, 0, 4, {2, 9, 11}, {7, 9, 6}, 1, 0},
    /* The same cluster; the particle at 5 steps right to 6 and joins 6 .. 9,
     * now the PBC: it was inside the PBC's span before and is after, so it
     * neither leaves nor joins. */
    {"..>>.>.>>>", "..<<...<<<", 0, 5, 0, 6, {2, 9, 11}, {6, 9, 7}, 0, 0},
    /* Two particles at 3 and 5 form the only cluster; 5 steps to 6 and no
     * cluster is left, so its target lies outside every PBC span. */
    {"...<.>", "", 0, 5, 0, 6, {3, 5, 2}, {0, 0, 0}, 1, 0},
    /* Columns 3, 4 full; a lone particle at 7 steps left to 6 and joins. */
    {"...>>", "...<<..<", 1, 7, 1, 6, {3, 4, 4}, {3, 6, 5}, 0, 1},
    /* Lone particles at 3 and 6; 6 steps to 5 and a cluster forms: the mover
     * came from outside every PBC and is inside the new one, a joining event. */
    {"...>..<", "", 0, 6, 0, 5, {0, 0, 0}, {3, 5, 2}, 0, 1},
    /* A leftward particle at the PBC's right end, column 6, with column 5 full:
     * forward and diagonally forward are taken, so it moves to the side cell
     * (1, 6). Its column is the same before and after: inside. */
    {"....>><", "....<<", 0, 6, 1, 6, {4, 6, 5}, {4, 6, 5}, 0, 0},
    /* A PBC at 3 .. 4 and a lone particle at 10 moving to 11. */
    {"...>>.....>", "...<<", 0, 10, 0, 11, {3, 4, 4}, {3, 4, 4}, 0, 0},
    /* Columns 2, 3 full (the PBC), a cluster of three at 6 .. 7. The
     * particle at (1, 6) steps left to 5, column 6 keeping (0, 6): one empty
     * column is left at 4, so both clusters are one, 2 .. 7 with 7
     * particles. One joining event for the mover, though the PBC gained
     * three. */
    {"..>>..<<", "..<<..<", 1, 6, 1, 5, {2, 3, 4}, {2, 7, 7}, 0, 1},
};

/* A leaving-event test: its row of leave_rows, checked by leave_case. */
#define LEAVE_TEST(name, row)              \
    UT_TEST(name)                          \
    {                                      \
        leave_case(&leave_rows[row]);      \
    }

LEAVE_TEST(stepping_out_of_the_pbc_span_so_a_double_gap_opens_is_a_leaving_event, OUT_PAST_A_DOUBLE_GAP)
LEAVE_TEST(stepping_within_one_empty_column_of_the_pbc_is_no_leaving_event, OUT_BY_ONE_COLUMN)

UT_TEST(stepping_out_one_column_then_a_second_is_one_leaving_event_on_the_second)
{
    /* First 5 -> 6 as above (one empty column, still in the PBC, no event),
     * then 6 -> 7 (two empty columns open behind it: the event). */
    leave_case(&leave_rows[OUT_BY_ONE_COLUMN]);
    UT_RETURN_IF_FAILED();
    RFREE_START_HERE();
    update_at(0, 6);
    UT_CHECK(lattice_get(&s.lat, LATTICE_OCC, 0, 7));
    UT_EQ_INT(s.pbc.pbc.end, 4);
    UT_EQ(s.c.leaving_events, 1);
    UT_EQ(s.c.moves, 2);
    RFREE_CHECK(rfree_same_as_s(0, 6));
}

LEAVE_TEST(leaving_with_the_smaller_part_of_a_split_cluster_is_a_leaving_event, WITH_THE_SMALLER_PART)
LEAVE_TEST(staying_with_the_larger_part_of_a_split_cluster_is_no_leaving_event, WITH_THE_LARGER_PART)
LEAVE_TEST(a_move_that_dissolves_the_only_cluster_is_a_leaving_event, DISSOLVING_THE_ONLY_CLUSTER)
LEAVE_TEST(a_particle_rejoining_the_pbc_is_no_leaving_event, REJOINING)
LEAVE_TEST(a_move_without_a_pbc_before_it_is_no_leaving_event, WITHOUT_A_PBC)
LEAVE_TEST(a_side_move_is_never_a_leaving_event, TO_THE_SIDE)
LEAVE_TEST(a_move_from_one_lone_cell_to_another_is_no_leaving_event, LONE_TO_LONE)
LEAVE_TEST(a_move_that_merges_a_cluster_into_the_pbc_is_one_joining_event, MERGING)

UT_TEST(moves_and_flux_count_successful_moves_and_leftward_arrivals_at_x_0)
{
    /* A leftward particle at 2 walks to 0 (one flux event, two moves),
     * reverses, and walks right; a blocked or failed update counts nothing. */
    drawn(ONE, ONE, "..<", "");
    UT_RETURN_IF_FAILED();
    steps_both(0, 2, 1);
    UT_RETURN_IF_FAILED();
    UT_EQ(s.c.moves, 2);
    UT_EQ(s.c.flux_events, 1);
    UT_CHECK(lattice_get(&s.lat, LATTICE_DIR, 0, 0));
    steps_both(0, 0, 1);
    UT_RETURN_IF_FAILED();
    UT_EQ(s.c.moves, 4);
    UT_EQ(s.c.flux_events, 1);
    update_at(1, 5); /* an empty cell */
    UT_EQ(s.c.moves, 4);
    RFREE_CHECK(rfree_changes_nothing(1, 5));
    /* q = 0: a bare target, no move. */
    drawn(ONE, 0, ".<", "");
    UT_RETURN_IF_FAILED();
    update_at(0, 1);
    UT_EQ(s.c.moves, 0);
    UT_EQ(s.c.flux_events, 0);
    RFREE_CHECK(rfree_changes_nothing(0, 1));
    /* sca_reset_counts zeroes the counters, not the lattice. */
    drawn(ONE, ONE, ".<", "");
    UT_RETURN_IF_FAILED();
    update_at(0, 1);
    sca_reset_counts(&s);
    UT_EQ(s.c.moves, 0);
    UT_EQ(s.c.flux_events, 0);
    UT_CHECK(lattice_get(&s.lat, LATTICE_OCC, 0, 0));
}

/* Lane 0 of clusters 0 .. 0, 3 .. 4 and 7 .. 8, with "<......<" in lane 1. */
#define THREE_CLUSTERS ">..>>..>>"

UT_TEST(snapshot_gives_n_as_pbc_particles_and_S_in_16_bit_fixed_point)
{
    cluster_census_t c;
    /* Clusters 0 .. 0 (2 particles), 3 .. 4 (2), 7 .. 8 (3), a lone 13:
     * S = 5/3 columns: 5 * 2^16 / 3 = 109226.67 rounds up to 109227;
     * n = 3 (the most particles). */
    drawn(0, 0, THREE_CLUSTERS, "<......<.....>");
    UT_RETURN_IF_FAILED();
    sca_snapshot(&s, &c);
    UT_EQ(c.clusters, 3);
    UT_EQ(c.size_sum, 5);
    UT_EQ(s.s_now, 109227u);
    UT_EQ(s.n_now, 3);
    /* Sizes 1, 1, 2: S = 4/3, 87381.33 rounds down to 87381. */
    lattice_clr(&s.lat, LATTICE_OCC, 0, 4);
    lattice_set(&s.lat, LATTICE_OCC, 1, 3);
    sca_snapshot(&s, &c);
    UT_EQ(c.size_sum, 4);
    UT_EQ(s.s_now, 87381u);
    UT_EQ(s.n_now, 3);
    /* No cluster: S(t) = 0 and n(t) = 0. */
    lattice_clear(&s.lat, OL);
    fixture_place(&s.lat, 0, 5, 1);
    sca_snapshot(&s, &c);
    UT_EQ(s.s_now, 0);
    UT_EQ(s.n_now, 0);
}

UT_TEST(each_mcs_adds_its_snapshot_to_the_sums)
{
    /* Q = q = 0 and f = 0: nothing changes, so k MCS add k times the same
     * snapshot: n = 3, S = 5/3, 3 clusters of 5 columns in all. */
    unsigned k;
    drawn(0, 0, THREE_CLUSTERS, "<......<");
    UT_RETURN_IF_FAILED();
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
    steer_rfree_load(&rf, &start);
    for (k = 0; k < 4; k++)
        rfree_mcs(&rf);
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
    UT_CASE(a_move_that_merges_a_cluster_into_the_pbc_is_one_joining_event),
    UT_CASE(moves_and_flux_count_successful_moves_and_leftward_arrivals_at_x_0),
    UT_CASE(snapshot_gives_n_as_pbc_particles_and_S_in_16_bit_fixed_point),
    UT_CASE(each_mcs_adds_its_snapshot_to_the_sums),
};
UT_SUITE(suite_observables, "observables", cases);
