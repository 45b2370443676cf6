/* test_lattice.c - the bit planes and the word-at-a-time column scans against
 * cell-by-cell scans, on hand-made lattices at word boundaries and on random
 * ones. No doubles, no big buffers: this suite runs on the smallest boards. */
#include "fixture.h"
#include "lattice.h"
#include "rng.h"
#include "unit.h"

/* A lattice spanning at least three words, as far as ANTJAM_MAX_L allows. */
#define WANT_L (3 * LAT_WBITS + 5)
#define TL (ANTJAM_MAX_L < WANT_L ? ANTJAM_MAX_L : WANT_L)

static lat_t lat;

/* Column x is occupied; columns outside 0 .. L-1 count as empty. */
static bool bf_occ(const lat_t *l, int x)
{
    return x >= 0 && x < (int)l->L && (lat_get(l, LAT_OCC, 0, x) || lat_get(l, LAT_OCC, 1, x));
}

static int bf_next_occ(const lat_t *l, int from)
{
    int x;
    for (x = from < 0 ? 0 : from; x < (int)l->L; x++)
        if (bf_occ(l, x))
            return x;
    return l->L;
}

static int bf_next_gap2(const lat_t *l, int from)
{
    int c;
    for (c = from < 0 ? 0 : from;; c++)
        if (!bf_occ(l, c) && !bf_occ(l, c + 1))
            return c;
}

static int bf_prev_gap2(const lat_t *l, int from)
{
    int c;
    for (c = from;; c--)
        if (!bf_occ(l, c) && !bf_occ(l, c + 1))
            return c;
}

static unsigned bf_count(const lat_t *l, int x0, int x1)
{
    unsigned n = 0;
    int x, y;
    for (y = 0; y < 2; y++)
        for (x = x0; x <= x1; x++)
            n += lat_get(l, LAT_OCC, y, x);
    return n;
}

/* A random lattice: each cell occupied with probability k/8, and random
 * direction and pheromone bits (which the column scans must ignore). */
static void random_lattice(lat_t *l, uint16_t L, rng_t *r, unsigned k)
{
    int y, x;
    lat_clear(l, L);
    for (y = 0; y < 2; y++)
        for (x = 0; x < (int)L; x++) {
            if (rng_below(r, 8) < k)
                lat_set(l, LAT_OCC, y, x);
            if (rng_below(r, 2))
                lat_set(l, LAT_DIR, y, x);
            if (rng_below(r, 2))
                lat_set(l, LAT_PHE, y, x);
        }
}

/* Exactly one bit of all planes and lanes is set, at (plane, y, x). */
static bool only_bit(const lat_t *l, int plane, int y, int x)
{
    int p, yy, xx;
    for (p = 0; p < LAT_PLANES; p++)
        for (yy = 0; yy < 2; yy++)
            for (xx = 0; xx < LAT_WORDS * LAT_WBITS; xx++)
                if (lat_get(l, p, yy, xx) != (p == plane && yy == y && xx == x))
                    return false;
    return true;
}

/* lat cleared on TL cells, then every bit of lane y of plane p set. */
static void filled(int p, int y)
{
    int x;
    lat_clear(&lat, TL);
    for (x = 0; x < TL; x++)
        lat_set(&lat, p, y, x);
}

UT_TEST(clear_empties_every_plane_and_sets_L)
{
    int p, y, i;
    for (p = 0; p < LAT_PLANES; p++)
        for (y = 0; y < 2; y++)
            for (i = 0; i < LAT_WORDS; i++)
                lat.w[p][y][i] = (lat_word_t)~(lat_word_t)0;
    lat_clear(&lat, TL);
    UT_EQ(lat.L, TL);
    UT_CHECK(fixture_clear_from(&lat, 0));
}

UT_TEST(set_and_clr_touch_exactly_one_bit_at_word_boundaries)
{
    /* Columns 0, the last of word 0, the first of word 1, and L-1. */
    int xs[4], p, y, k;
    xs[0] = 0;
    xs[1] = LAT_WBITS - 1;
    xs[2] = LAT_WBITS;
    xs[3] = TL - 1;
    for (k = 0; k < 4; k++) {
        if (xs[k] >= TL)
            continue;
        for (p = 0; p < LAT_PLANES; p++)
            for (y = 0; y < 2; y++) {
                lat_clear(&lat, TL);
                lat_set(&lat, p, y, xs[k]);
                UT_CHECK(lat_get(&lat, p, y, xs[k]));
                UT_CHECK(only_bit(&lat, p, y, xs[k]));
                lat_set(&lat, p, y, xs[k]); /* setting twice is still one bit */
                UT_CHECK(only_bit(&lat, p, y, xs[k]));
                lat_clr(&lat, p, y, xs[k]);
                UT_CHECK(fixture_clear_from(&lat, 0));
            }
    }
}

UT_TEST(clr_leaves_the_neighbouring_bits_of_a_full_word)
{
    int x;
    filled(LAT_PHE, 1);
    lat_clr(&lat, LAT_PHE, 1, LAT_WBITS - 1);
    for (x = 0; x < TL; x++)
        UT_EQ(lat_get(&lat, LAT_PHE, 1, x), x != LAT_WBITS - 1);
    UT_CHECK(!lat_get(&lat, LAT_PHE, 0, 0));
}

UT_TEST(column_state_is_empty_right_left_or_both)
{
    /* Column 3, one bit set or cleared at a time, and its state after each. */
    static const struct {
        bool set;
        uint8_t plane, y, want;
    } steps[] = {
        {true, LAT_DIR, 0, LAT_COL_EMPTY}, /* a direction bit on an empty cell means nothing */
        {true, LAT_OCC, 0, LAT_COL_RIGHT},
        {true, LAT_OCC, 1, LAT_COL_BOTH},
        {true, LAT_DIR, 1, LAT_COL_RIGHT},
        {false, LAT_DIR, 0, LAT_COL_BOTH},
        {false, LAT_DIR, 1, LAT_COL_LEFT},
        {false, LAT_OCC, 0, LAT_COL_LEFT},
        {false, LAT_OCC, 1, LAT_COL_EMPTY},
    };
    unsigned k;
    lat_clear(&lat, TL);
    UT_EQ(lat_column(&lat, 3), LAT_COL_EMPTY);
    for (k = 0; k < sizeof steps / sizeof steps[0]; k++) {
        if (steps[k].set)
            lat_set(&lat, steps[k].plane, steps[k].y, 3);
        else
            lat_clr(&lat, steps[k].plane, steps[k].y, 3);
        UT_EQ(lat_column(&lat, 3), steps[k].want);
    }
}

UT_TEST(next_occ_finds_particles_on_either_side_of_a_word_boundary)
{
    lat_clear(&lat, TL);
    UT_EQ_INT(lat_next_occ(&lat, 0), TL); /* none: L */
    lat_set(&lat, LAT_OCC, 1, LAT_WBITS);
    UT_EQ_INT(lat_next_occ(&lat, 0), LAT_WBITS);
    UT_EQ_INT(lat_next_occ(&lat, LAT_WBITS), LAT_WBITS);
    UT_EQ_INT(lat_next_occ(&lat, LAT_WBITS + 1), TL);
    lat_set(&lat, LAT_OCC, 0, LAT_WBITS - 1);
    UT_EQ_INT(lat_next_occ(&lat, 0), LAT_WBITS - 1);
    UT_EQ_INT(lat_next_occ(&lat, LAT_WBITS - 1), LAT_WBITS - 1);
    lat_set(&lat, LAT_OCC, 0, 0);
    UT_EQ_INT(lat_next_occ(&lat, 0), 0);
    lat_set(&lat, LAT_OCC, 1, TL - 1);
    UT_EQ_INT(lat_next_occ(&lat, LAT_WBITS + 1), TL - 1);
    UT_EQ_INT(lat_next_occ(&lat, TL - 1), TL - 1);
    UT_EQ_INT(lat_next_occ(&lat, TL), TL);
}

UT_TEST(gap2_scans_treat_columns_outside_the_lattice_as_empty)
{
    int x;
    lat_clear(&lat, TL);
    for (x = 0; x < TL; x++)
        lat_set(&lat, LAT_OCC, x % 2, x); /* every column occupied */
    UT_EQ_INT(lat_next_gap2(&lat, 0), TL);    /* columns L, L+1 */
    UT_EQ_INT(lat_next_gap2(&lat, TL), TL);
    UT_EQ_INT(lat_prev_gap2(&lat, TL - 1), -2); /* columns -2, -1 */
    lat_clr(&lat, LAT_OCC, 0, 0);
    UT_EQ_INT(lat_prev_gap2(&lat, TL - 1), -1); /* columns -1, 0 */
    lat_clr(&lat, LAT_OCC, (TL - 1) % 2, TL - 1);
    UT_EQ_INT(lat_next_gap2(&lat, 1), TL - 1); /* columns L-1, L */
}

UT_TEST(gap2_scans_find_a_gap_straddling_a_word_boundary)
{
    filled(LAT_OCC, 0);
    /* Columns W-1 and W are the only gap of two. */
    lat_clr(&lat, LAT_OCC, 0, LAT_WBITS - 1);
    lat_clr(&lat, LAT_OCC, 0, LAT_WBITS);
    UT_EQ_INT(lat_next_gap2(&lat, 0), LAT_WBITS - 1);
    UT_EQ_INT(lat_next_gap2(&lat, LAT_WBITS - 1), LAT_WBITS - 1);
    UT_EQ_INT(lat_next_gap2(&lat, LAT_WBITS), TL);
    UT_EQ_INT(lat_prev_gap2(&lat, TL - 1), LAT_WBITS - 1);
    UT_EQ_INT(lat_prev_gap2(&lat, LAT_WBITS - 1), LAT_WBITS - 1);
    UT_EQ_INT(lat_prev_gap2(&lat, LAT_WBITS - 2), -2);
    /* A single empty column is no gap of two. */
    lat_set(&lat, LAT_OCC, 1, LAT_WBITS);
    UT_EQ_INT(lat_next_gap2(&lat, 0), TL);
    UT_EQ_INT(lat_prev_gap2(&lat, TL - 1), -2);
}

UT_TEST(count_adds_both_lanes_across_words)
{
    int x;
    filled(LAT_OCC, 0);
    for (x = 0; x < TL; x += 3)
        lat_set(&lat, LAT_OCC, 1, x);
    UT_EQ(lat_count(&lat, 0, 0), 2);
    UT_EQ(lat_count(&lat, LAT_WBITS - 1, LAT_WBITS), bf_count(&lat, LAT_WBITS - 1, LAT_WBITS));
    UT_EQ(lat_count(&lat, 0, TL - 1), bf_count(&lat, 0, TL - 1));
    UT_EQ(lat_particles(&lat), bf_count(&lat, 0, TL - 1));
    UT_EQ(lat_count(&lat, TL - 1, TL - 1), bf_count(&lat, TL - 1, TL - 1));
}

UT_TEST(scans_equal_cell_by_cell_scans_on_random_lattices)
{
    /* Densities from empty to full, and lane lengths that end inside a word,
     * on a word boundary and just after one. */
    static const uint16_t Ls[] = {2, 3, LAT_WBITS - 1, LAT_WBITS, LAT_WBITS + 1, TL};
    rng_t r;
    unsigned li, k, rep;
    int from, x1;
    rng_seed(&r, 4242);
    for (li = 0; li < sizeof Ls / sizeof Ls[0]; li++) {
        uint16_t L = Ls[li];
        if (L > ANTJAM_MAX_L || L < 2)
            continue;
        for (k = 0; k <= 8; k++)
            for (rep = 0; rep < 3; rep++) {
                random_lattice(&lat, L, &r, k);
                for (from = 0; from <= (int)L; from++) {
                    UT_EQ_INT(lat_next_occ(&lat, from), bf_next_occ(&lat, from));
                    UT_EQ_INT(lat_next_gap2(&lat, from), bf_next_gap2(&lat, from));
                    UT_EQ_INT(lat_prev_gap2(&lat, from), bf_prev_gap2(&lat, from));
                }
                for (from = 0; from < (int)L; from++)
                    for (x1 = from; x1 < (int)L; x1++)
                        UT_EQ(lat_count(&lat, from, x1), bf_count(&lat, from, x1));
                UT_EQ(lat_particles(&lat), bf_count(&lat, 0, L - 1));
                for (from = 0; from < (int)L; from++) {
                    lat_col_t want = LAT_COL_EMPTY;
                    int y;
                    for (y = 0; y < 2; y++)
                        if (lat_get(&lat, LAT_OCC, y, from))
                            want = (lat_col_t)(want | (lat_get(&lat, LAT_DIR, y, from)
                                                           ? LAT_COL_RIGHT
                                                           : LAT_COL_LEFT));
                    UT_EQ(lat_column(&lat, from), want);
                }
            }
    }
}

UT_TEST(scans_equal_cell_by_cell_scans_at_the_largest_L)
{
    /* Sparse and dense lattices of ANTJAM_MAX_L columns, from random starts. */
    rng_t r;
    unsigned k, i;
    rng_seed(&r, 777);
    for (k = 1; k <= 7; k += 3) {
        random_lattice(&lat, ANTJAM_MAX_L, &r, k);
        for (i = 0; i < 100; i++) {
            int from = (int)rng_below(&r, ANTJAM_MAX_L + 1u);
            int x1 = from + (int)rng_below(&r, (uint32_t)(ANTJAM_MAX_L - from) + 1u);
            UT_EQ_INT(lat_next_occ(&lat, from), bf_next_occ(&lat, from));
            UT_EQ_INT(lat_next_gap2(&lat, from), bf_next_gap2(&lat, from));
            UT_EQ_INT(lat_prev_gap2(&lat, from), bf_prev_gap2(&lat, from));
            if (from < ANTJAM_MAX_L && x1 < ANTJAM_MAX_L)
                UT_EQ(lat_count(&lat, from, x1), bf_count(&lat, from, x1));
        }
        UT_EQ(lat_particles(&lat), bf_count(&lat, 0, ANTJAM_MAX_L - 1));
    }
}

/* lat_ctz, lat_msb and lat_popcount, whatever the word's width, bit by bit:
 * every byte's value, each at the bottom and (where the word is wider) at
 * the top of a word. */
UT_TEST(bit_counts_on_a_word_equal_bit_by_bit_counts)
{
    unsigned v, sh;
    for (v = 1; v < 256u; v++)
        for (sh = 0; sh + 8u <= LAT_WBITS; sh += LAT_WBITS - 8u) {
            lat_word_t m = (lat_word_t)((lat_word_t)v << sh);
            int lo = -1, hi = -1;
            unsigned b, n = 0;
            for (b = 0; b < LAT_WBITS; b++)
                if ((m >> b) & 1u) {
                    if (lo < 0)
                        lo = (int)b;
                    hi = (int)b;
                    n++;
                }
            UT_EQ_INT(lat_ctz(m), lo);
            UT_EQ_INT(lat_msb(m), hi);
            UT_EQ(lat_popcount(m), n);
            if (LAT_WBITS == 8)
                break;
        }
}

static const ut_case_t cases[] = {
    UT_CASE(clear_empties_every_plane_and_sets_L),
    UT_CASE(bit_counts_on_a_word_equal_bit_by_bit_counts),
    UT_CASE(set_and_clr_touch_exactly_one_bit_at_word_boundaries),
    UT_CASE(clr_leaves_the_neighbouring_bits_of_a_full_word),
    UT_CASE(column_state_is_empty_right_left_or_both),
    UT_CASE(next_occ_finds_particles_on_either_side_of_a_word_boundary),
    UT_CASE(gap2_scans_treat_columns_outside_the_lattice_as_empty),
    UT_CASE(gap2_scans_find_a_gap_straddling_a_word_boundary),
    UT_CASE(count_adds_both_lanes_across_words),
    UT_CASE(scans_equal_cell_by_cell_scans_on_random_lattices),
    UT_CASE(scans_equal_cell_by_cell_scans_at_the_largest_L),
};
UT_SUITE(suite_lattice, "lattice", cases);
