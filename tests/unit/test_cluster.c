/* test_cluster.c - the cluster rules of docs/model.md section 2 on hand-made
 * lattices, the census against a column-by-column scan, and the incremental
 * PBC tracker against a full rescan after random moves. No doubles, no big
 * buffers: this suite runs on the smallest boards. */
#include "sca/cluster.h"
#include "fixture.h"
#include "plain_census.h"
#include "base/rng.h"
#include "unit.h"

#define WANT_L (3 * LATTICE_WBITS + 5)
#define TL (ANTJAM_MAX_L < WANT_L ? ANTJAM_MAX_L : WANT_L)

static lattice_t lat;

/* Put particles in lane 0 (and lane 1 too when both) at the given columns. */
static void put(int x, bool both)
{
    lattice_set(&lat, LATTICE_OCC, 0, x);
    if (both)
        lattice_set(&lat, LATTICE_OCC, 1, x);
}

/* Column x's particles, for the census written the plain way. */
static unsigned lattice_column_particles(const void *ctx, int x)
{
    const lattice_t *l = (const lattice_t *)ctx;
    return (unsigned)lattice_get(l, LATTICE_OCC, 0, x) + lattice_get(l, LATTICE_OCC, 1, x);
}

/* The census written the plain way (tests/lib/plain_census.h). */
static void bf_census(const lattice_t *l, cluster_census_t *out)
{
    plain_census(lattice_column_particles, l, l->L, out);
}

static bool same_run(const cluster_t *a, const cluster_t *b)
{
    return a->count == b->count && (a->count == 0 || (a->start == b->start && a->end == b->end));
}

/* r is the run start .. end of count particles. */
static void check_run(const cluster_t *r, int start, int end, unsigned count)
{
    UT_EQ_INT(r->start, start);
    UT_EQ_INT(r->end, end);
    UT_EQ(r->count, count);
}

/* A drawn lattice (tests/lib/fixture.h: fixture_draw; a particle's direction
 * does not matter here) and its census: a row of the tests below. */
typedef struct {
    const char *lane0, *lane1;
    uint8_t clusters, size_sum;
    cluster_t pbc; /* count 0: no PBC, its span unchecked */
    uint8_t second;
} census_row_t;

/* lat as r draws it has r's census, every field. */
static void census_case(const census_row_t *r)
{
    cluster_census_t c;
    lattice_clear(&lat, TL);
    fixture_draw(&lat, r->lane0, r->lane1);
    cluster_census(&lat, &c);
    UT_EQ(c.clusters, r->clusters);
    UT_EQ(c.size_sum, r->size_sum);
    UT_EQ(c.second, r->second);
    if (r->pbc.count == 0)
        UT_EQ(c.pbc.count, 0);
    else
        check_run(&c.pbc, r->pbc.start, r->pbc.end, r->pbc.count);
}

/* The rows, in the order of the tests. */
enum { NEIGHBOURS, ONE_GAP, TWO_GAPS, TWO_GAPS_LONE, FULL_COLUMN, SPAN, MOST_NOT_LONGEST };

static const census_row_t census_rows[] = {
    {".....>>", "", 1, 2, {5, 6, 2}, 0},
    /* 7 in the other lane: still a column. */
    {".....>", ".......<", 1, 3, {5, 7, 2}, 0},
    /* A tie of 2 and 2: the leftmost. */
    {".....>..>", ".....<..<", 2, 2, {5, 5, 2}, 2},
    /* Two particles 2 columns apart are two lone particles. */
    {".....>..>", "", 0, 0, {0, 0, 0}, 0},
    {">", "<", 1, 1, {0, 0, 2}, 0},
    /* 3 . 5 . 7 . 9: every gap one column, so one cluster of 7 columns. */
    {"...>.>.>", ".....<...<", 1, 7, {3, 9, 5}, 0},
    /* Left: 4 particles over 7 columns. Right: 6 particles over 3 columns. */
    {">.>.>.>...>>>", "..........<<<", 2, 10, {10, 12, 6}, 4},
};

UT_TEST(neighbouring_columns_belong_to_one_cluster)
{
    census_case(&census_rows[NEIGHBOURS]);
}

UT_TEST(a_gap_of_one_empty_column_joins_clusters)
{
    census_case(&census_rows[ONE_GAP]);
}

UT_TEST(a_gap_of_two_empty_columns_separates_clusters)
{
    census_case(&census_rows[TWO_GAPS]);
    UT_RETURN_IF_FAILED();
    census_case(&census_rows[TWO_GAPS_LONE]);
}

UT_TEST(a_group_of_one_particle_is_a_run_but_not_a_cluster)
{
    cluster_census_t c;
    cluster_t r;
    lattice_clear(&lat, TL);
    put(3, false);
    UT_CHECK(cluster_next(&lat, 0, &r));
    UT_EQ_INT(r.start, 3);
    UT_EQ_INT(r.end, 3);
    UT_EQ(r.count, 1);
    UT_CHECK(!cluster_next(&lat, 4, &r));
    cluster_census(&lat, &c);
    UT_EQ(c.clusters, 0);
    UT_EQ(c.size_sum, 0);
    UT_EQ(c.pbc.count, 0);
}

UT_TEST(one_full_column_is_a_cluster_of_size_one)
{
    census_case(&census_rows[FULL_COLUMN]);
}

UT_TEST(size_is_last_column_minus_first_plus_one)
{
    census_case(&census_rows[SPAN]);
}

UT_TEST(clusters_at_both_edges_of_the_lattice_are_found)
{
    cluster_census_t c;
    lattice_clear(&lat, TL);
    put(0, false);
    put(1, false);
    put(TL - 2, false);
    put(TL - 1, true);
    cluster_census(&lat, &c);
    UT_EQ(c.clusters, 2);
    UT_EQ_INT(c.pbc.start, TL - 2);
    UT_EQ_INT(c.pbc.end, TL - 1);
    UT_EQ(c.pbc.count, 3);
    UT_EQ(c.second, 2);
    UT_EQ(c.size_sum, 4);
}

UT_TEST(pbc_is_the_cluster_with_most_particles_not_the_longest)
{
    census_case(&census_rows[MOST_NOT_LONGEST]);
}

UT_TEST(pbc_ties_go_to_the_leftmost_cluster)
{
    cluster_census_t c;
    cluster_pbc_t t;
    lattice_clear(&lat, TL);
    put(12, true); /* 2 particles */
    put(2, false); /* 2 particles, left of it */
    put(3, false);
    put(7, false);
    put(8, false);
    cluster_census(&lat, &c);
    UT_EQ(c.clusters, 3);
    UT_EQ_INT(c.pbc.start, 2);
    UT_EQ_INT(c.pbc.end, 3);
    cluster_pbc_rescan(&lat, &t);
    UT_EQ_INT(t.pbc.start, 2);
    /* Shrinking it to one column keeps it the leftmost of the equals. */
    lattice_clr(&lat, LATTICE_OCC, 0, 3);
    lattice_set(&lat, LATTICE_OCC, 1, 2);
    cluster_pbc_update(&lat, &t, 2, 3);
    check_run(&t.pbc, 2, 2, 2);
    UT_RETURN_IF_FAILED();
    /* Breaking it up (one particle jumps far right, alone) hands the PBC to
     * the leftmost of the remaining equals. */
    lattice_clr(&lat, LATTICE_OCC, 0, 2);
    lattice_set(&lat, LATTICE_OCC, 0, 15);
    cluster_pbc_update(&lat, &t, 2, 15);
    check_run(&t.pbc, 7, 8, 2);
}

UT_TEST(no_cluster_gives_a_pbc_count_of_zero)
{
    cluster_census_t c;
    cluster_pbc_t t;
    int x;
    lattice_clear(&lat, TL);
    cluster_census(&lat, &c);
    UT_EQ(c.clusters, 0);
    UT_EQ(c.pbc.count, 0);
    UT_EQ(c.second, 0);
    cluster_pbc_rescan(&lat, &t);
    UT_EQ(t.pbc.count, 0);
    UT_CHECK(!cluster_pbc_contains(&t, 0));
    for (x = 0; x < TL; x += 3)
        put(x, false); /* lone particles only */
    cluster_census(&lat, &c);
    UT_EQ(c.pbc.count, 0);
    UT_EQ(c.clusters, 0);
}

UT_TEST(contains_is_true_exactly_on_the_pbc_span)
{
    cluster_pbc_t t;
    int x;
    lattice_clear(&lat, TL);
    put(4, false);
    put(6, false);
    cluster_pbc_rescan(&lat, &t);
    for (x = 0; x < TL; x++)
        UT_EQ(cluster_pbc_contains(&t, x), x >= 4 && x <= 6);
}

/* A random lattice, each cell occupied with probability k/8. */
static void random_lattice(rng_t *r, uint16_t L, unsigned k)
{
    int y, x;
    lattice_clear(&lat, L);
    for (y = 0; y < 2; y++)
        for (x = 0; x < (int)L; x++)
            if (rng_below(r, 8) < k)
                lattice_set(&lat, LATTICE_OCC, y, x);
}

UT_TEST(census_equals_a_column_by_column_scan_on_random_lattices)
{
    rng_t r;
    unsigned k, rep;
    cluster_census_t got, want;
    rng_seed(&r, 31337);
    for (k = 0; k <= 8; k++)
        for (rep = 0; rep < 20; rep++) {
            random_lattice(&r, (uint16_t)(2u + rng_below(&r, TL - 1u)), k);
            cluster_census(&lat, &got);
            bf_census(&lat, &want);
            UT_EQ(got.clusters, want.clusters);
            UT_EQ(got.size_sum, want.size_sum);
            UT_CHECK(same_run(&got.pbc, &want.pbc));
            UT_EQ(got.second, want.second);
        }
}

/* Move a random particle to an empty cell: near (within one column, as the
 * SCA moves) or anywhere; lo .. hi are the columns touched. false when no
 * move was found. */
static bool random_move(rng_t *r, bool near, int *lo, int *hi)
{
    int L = lat.L, y, x, ty, tx, tries;
    for (tries = 0; tries < 100; tries++) {
        y = (int)rng_below(r, 2);
        x = (int)rng_below(r, (uint32_t)L);
        if (!lattice_get(&lat, LATTICE_OCC, y, x))
            continue;
        ty = (int)rng_below(r, 2);
        tx = near ? x - 1 + (int)rng_below(r, 3) : (int)rng_below(r, (uint32_t)L);
        if (tx < 0 || tx >= L || lattice_get(&lat, LATTICE_OCC, ty, tx))
            continue;
        lattice_clr(&lat, LATTICE_OCC, y, x);
        lattice_set(&lat, LATTICE_OCC, ty, tx);
        *lo = x < tx ? x : tx;
        *hi = x < tx ? tx : x;
        return true;
    }
    return false;
}

/* The PBC tracker, started on lat by a rescan, through up to `moves` random
 * moves (random_move): after each, the tracked PBC must be the full scan's
 * and the bound must cover every other cluster. */
static void tracker_follows(rng_t *r, bool near, unsigned moves)
{
    unsigned i;
    int lo, hi;
    cluster_pbc_t t;
    cluster_census_t want;
    cluster_pbc_rescan(&lat, &t);
    for (i = 0; i < moves; i++) {
        if (!random_move(r, near, &lo, &hi))
            break;
        cluster_pbc_update(&lat, &t, lo, hi);
        bf_census(&lat, &want);
        UT_CHECK(same_run(&t.pbc, &want.pbc));
        UT_CHECK(t.bound >= want.second);
    }
}

UT_TEST(pbc_update_equals_a_rescan_after_random_moves)
{
    /* Every density, near moves (the SCA's) and far jumps (which the tracker's
     * contract also covers). */
    rng_t r;
    unsigned k, far;
    rng_seed(&r, 2718);
    for (far = 0; far < 2; far++)
        for (k = 1; k <= 7; k++) {
            random_lattice(&r, TL, k);
            tracker_follows(&r, !far, 1500u);
            UT_RETURN_IF_FAILED();
        }
}

UT_TEST(pbc_update_equals_a_rescan_when_equal_clusters_compete)
{
    /* Many clusters of 2 to 4 particles: ties everywhere, and the PBC changes
     * hands often, including by a move far from it. */
    rng_t r;
    int x;
    rng_seed(&r, 99);
    lattice_clear(&lat, TL);
    for (x = 0; x + 1 < TL; x += 4)
        put(x, true);
    tracker_follows(&r, true, 4000u);
}

UT_TEST(from_census_takes_the_pbc_and_the_runner_up_as_bound)
{
    cluster_census_t c;
    cluster_pbc_t t;
    lattice_clear(&lat, TL);
    put(1, true);
    put(2, true);
    put(6, true);
    put(10, false);
    put(11, false);
    cluster_census(&lat, &c);
    cluster_pbc_from_census(&t, &c);
    UT_EQ_INT(t.pbc.start, 1);
    UT_EQ(t.pbc.count, 4);
    UT_EQ(t.bound, 2);
}

static const ut_case_t cases[] = {
    UT_CASE(neighbouring_columns_belong_to_one_cluster),
    UT_CASE(a_gap_of_one_empty_column_joins_clusters),
    UT_CASE(a_gap_of_two_empty_columns_separates_clusters),
    UT_CASE(a_group_of_one_particle_is_a_run_but_not_a_cluster),
    UT_CASE(one_full_column_is_a_cluster_of_size_one),
    UT_CASE(size_is_last_column_minus_first_plus_one),
    UT_CASE(clusters_at_both_edges_of_the_lattice_are_found),
    UT_CASE(pbc_is_the_cluster_with_most_particles_not_the_longest),
    UT_CASE(pbc_ties_go_to_the_leftmost_cluster),
    UT_CASE(no_cluster_gives_a_pbc_count_of_zero),
    UT_CASE(contains_is_true_exactly_on_the_pbc_span),
    UT_CASE(census_equals_a_column_by_column_scan_on_random_lattices),
    UT_CASE(pbc_update_equals_a_rescan_after_random_moves),
    UT_CASE(pbc_update_equals_a_rescan_when_equal_clusters_compete),
    UT_CASE(from_census_takes_the_pbc_and_the_runner_up_as_bound),
};
UT_SUITE(suite_cluster, "cluster", cases);
