/* test_lattice.c - the bit planes and the word-at-a-time column scans against
 * cell-by-cell scans, on hand-made lattices at word boundaries and on random
 * ones. No doubles, no big buffers: this suite runs on the smallest boards. */
#include "fixture.h"
#include "sca/lattice.h"
#include "base/rng.h"
#include "unit.h"

/* A lattice spanning at least three words, as far as ANTJAM_MAX_L allows. */
#define WANT_L (3 * LATTICE_WBITS + 5)
#define TL (ANTJAM_MAX_L < WANT_L ? ANTJAM_MAX_L : WANT_L)

static lattice_t lat;

/* Column x is occupied; columns outside 0 .. L-1 count as empty. */
static bool bf_occ(const lattice_t *l, int x)
{
    return x >= 0 && x < (int)l->L && (lattice_get(l, LATTICE_OCC, 0, x) || lattice_get(l, LATTICE_OCC, 1, x));
}

static int bf_next_occ(const lattice_t *l, int from)
{
    int x;
    for (x = from < 0 ? 0 : from; x < (int)l->L; x++)
        if (bf_occ(l, x))
            return x;
    return l->L;
}

static int bf_next_gap2(const lattice_t *l, int from)
{
    int c;
    for (c = from < 0 ? 0 : from;; c++)
        if (!bf_occ(l, c) && !bf_occ(l, c + 1))
            return c;
}

static int bf_prev_gap2(const lattice_t *l, int from)
{
    int c;
    for (c = from;; c--)
        if (!bf_occ(l, c) && !bf_occ(l, c + 1))
            return c;
}

static unsigned bf_count(const lattice_t *l, int x0, int x1)
{
    unsigned n = 0;
    int x, y;
    for (y = 0; y < 2; y++)
        for (x = x0; x <= x1; x++)
            n += lattice_get(l, LATTICE_OCC, y, x);
    return n;
}

/* A random lattice: each cell occupied with probability k/8, and random
 * direction and pheromone bits (which the column scans must ignore). */
static void random_lattice(lattice_t *l, uint16_t L, rng_t *r, unsigned k)
{
    int y, x;
    lattice_clear(l, L);
    for (y = 0; y < 2; y++)
        for (x = 0; x < (int)L; x++) {
            if (rng_below(r, 8) < k)
                lattice_set(l, LATTICE_OCC, y, x);
            if (rng_below(r, 2))
                lattice_set(l, LATTICE_DIR, y, x);
            if (rng_below(r, 2))
                lattice_set(l, LATTICE_PHE, y, x);
        }
}

/* Exactly one bit of all planes and lanes is set, at (plane, y, x). */
static bool only_bit(const lattice_t *l, int plane, int y, int x)
{
    int p, yy, xx;
    for (p = 0; p < LATTICE_PLANES; p++)
        for (yy = 0; yy < 2; yy++)
            for (xx = 0; xx < LATTICE_WORDS * LATTICE_WBITS; xx++)
                if (lattice_get(l, p, yy, xx) != (p == plane && yy == y && xx == x))
                    return false;
    return true;
}

/* lat cleared on TL cells, then every bit of lane y of plane p set. */
static void filled(int p, int y)
{
    int x;
    lattice_clear(&lat, TL);
    for (x = 0; x < TL; x++)
        lattice_set(&lat, p, y, x);
}

UT_TEST(clear_empties_every_plane_and_sets_L)
{
    int p, y, i;
    for (p = 0; p < LATTICE_PLANES; p++)
        for (y = 0; y < 2; y++)
            for (i = 0; i < LATTICE_WORDS; i++)
                lat.w[p][y][i] = (lattice_word_t)~(lattice_word_t)0;
    lattice_clear(&lat, TL);
    UT_EQ(lat.L, TL);
    UT_CHECK(fixture_clear_from(&lat, 0));
}

UT_TEST(set_and_clr_touch_exactly_one_bit_at_word_boundaries)
{
    /* Columns 0, the last of word 0, the first of word 1, and L-1. */
    int xs[4], p, y, k;
    xs[0] = 0;
    xs[1] = LATTICE_WBITS - 1;
    xs[2] = LATTICE_WBITS;
    xs[3] = TL - 1;
    for (k = 0; k < 4; k++) {
        if (xs[k] >= TL)
            continue;
        for (p = 0; p < LATTICE_PLANES; p++)
            for (y = 0; y < 2; y++) {
                lattice_clear(&lat, TL);
                lattice_set(&lat, p, y, xs[k]);
                UT_CHECK(lattice_get(&lat, p, y, xs[k]));
                UT_CHECK(only_bit(&lat, p, y, xs[k]));
                lattice_set(&lat, p, y, xs[k]); /* setting twice is still one bit */
                UT_CHECK(only_bit(&lat, p, y, xs[k]));
                lattice_clr(&lat, p, y, xs[k]);
                UT_CHECK(fixture_clear_from(&lat, 0));
            }
    }
}

UT_TEST(clr_leaves_the_neighbouring_bits_of_a_full_word)
{
    int x;
    filled(LATTICE_PHE, 1);
    lattice_clr(&lat, LATTICE_PHE, 1, LATTICE_WBITS - 1);
    for (x = 0; x < TL; x++)
        UT_EQ(lattice_get(&lat, LATTICE_PHE, 1, x), x != LATTICE_WBITS - 1);
    UT_CHECK(!lattice_get(&lat, LATTICE_PHE, 0, 0));
}

UT_TEST(column_state_is_empty_right_left_or_both)
{
    /* Column 3, one bit set or cleared at a time, and its state after each. */
    static const struct {
        bool set;
        uint8_t plane, y, want;
    } steps[] = {
        {true, LATTICE_DIR, 0, LATTICE_COL_EMPTY}, /* a direction bit on an empty cell means nothing */
        {true, LATTICE_OCC, 0, LATTICE_COL_RIGHT},
        {true, LATTICE_OCC, 1, LATTICE_COL_BOTH},
        {true, LATTICE_DIR, 1, LATTICE_COL_RIGHT},
        {false, LATTICE_DIR, 0, LATTICE_COL_BOTH},
        {false, LATTICE_DIR, 1, LATTICE_COL_LEFT},
        {false, LATTICE_OCC, 0, LATTICE_COL_LEFT},
        {false, LATTICE_OCC, 1, LATTICE_COL_EMPTY},
    };
    unsigned k;
    lattice_clear(&lat, TL);
    UT_EQ(lattice_column(&lat, 3), LATTICE_COL_EMPTY);
    for (k = 0; k < sizeof steps / sizeof steps[0]; k++) {
        if (steps[k].set)
            lattice_set(&lat, steps[k].plane, steps[k].y, 3);
        else
            lattice_clr(&lat, steps[k].plane, steps[k].y, 3);
        UT_EQ(lattice_column(&lat, 3), steps[k].want);
    }
}

UT_TEST(next_occ_finds_particles_on_either_side_of_a_word_boundary)
{
    lattice_clear(&lat, TL);
    UT_EQ_INT(lattice_next_occ(&lat, 0), TL); /* none: L */
    lattice_set(&lat, LATTICE_OCC, 1, LATTICE_WBITS);
    UT_EQ_INT(lattice_next_occ(&lat, 0), LATTICE_WBITS);
    UT_EQ_INT(lattice_next_occ(&lat, LATTICE_WBITS), LATTICE_WBITS);
    UT_EQ_INT(lattice_next_occ(&lat, LATTICE_WBITS + 1), TL);
    lattice_set(&lat, LATTICE_OCC, 0, LATTICE_WBITS - 1);
    UT_EQ_INT(lattice_next_occ(&lat, 0), LATTICE_WBITS - 1);
    UT_EQ_INT(lattice_next_occ(&lat, LATTICE_WBITS - 1), LATTICE_WBITS - 1);
    lattice_set(&lat, LATTICE_OCC, 0, 0);
    UT_EQ_INT(lattice_next_occ(&lat, 0), 0);
    lattice_set(&lat, LATTICE_OCC, 1, TL - 1);
    UT_EQ_INT(lattice_next_occ(&lat, LATTICE_WBITS + 1), TL - 1);
    UT_EQ_INT(lattice_next_occ(&lat, TL - 1), TL - 1);
    UT_EQ_INT(lattice_next_occ(&lat, TL), TL);
}

UT_TEST(gap2_scans_treat_columns_outside_the_lattice_as_empty)
{
    int x;
    lattice_clear(&lat, TL);
    for (x = 0; x < TL; x++)
        lattice_set(&lat, LATTICE_OCC, x % 2, x); /* every column occupied */
    UT_EQ_INT(lattice_next_gap2(&lat, 0), TL);    /* columns L, L+1 */
    UT_EQ_INT(lattice_next_gap2(&lat, TL), TL);
    UT_EQ_INT(lattice_prev_gap2(&lat, TL - 1), -2); /* columns -2, -1 */
    lattice_clr(&lat, LATTICE_OCC, 0, 0);
    UT_EQ_INT(lattice_prev_gap2(&lat, TL - 1), -1); /* columns -1, 0 */
    lattice_clr(&lat, LATTICE_OCC, (TL - 1) % 2, TL - 1);
    UT_EQ_INT(lattice_next_gap2(&lat, 1), TL - 1); /* columns L-1, L */
}

UT_TEST(gap2_scans_find_a_gap_straddling_a_word_boundary)
{
    filled(LATTICE_OCC, 0);
    /* Columns W-1 and W are the only gap of two. */
    lattice_clr(&lat, LATTICE_OCC, 0, LATTICE_WBITS - 1);
    lattice_clr(&lat, LATTICE_OCC, 0, LATTICE_WBITS);
    UT_EQ_INT(lattice_next_gap2(&lat, 0), LATTICE_WBITS - 1);
    UT_EQ_INT(lattice_next_gap2(&lat, LATTICE_WBITS - 1), LATTICE_WBITS - 1);
    UT_EQ_INT(lattice_next_gap2(&lat, LATTICE_WBITS), TL);
    UT_EQ_INT(lattice_prev_gap2(&lat, TL - 1), LATTICE_WBITS - 1);
    UT_EQ_INT(lattice_prev_gap2(&lat, LATTICE_WBITS - 1), LATTICE_WBITS - 1);
    UT_EQ_INT(lattice_prev_gap2(&lat, LATTICE_WBITS - 2), -2);
    /* A single empty column is no gap of two. */
    lattice_set(&lat, LATTICE_OCC, 1, LATTICE_WBITS);
    UT_EQ_INT(lattice_next_gap2(&lat, 0), TL);
    UT_EQ_INT(lattice_prev_gap2(&lat, TL - 1), -2);
}

UT_TEST(count_adds_both_lanes_across_words)
{
    int x;
    filled(LATTICE_OCC, 0);
    for (x = 0; x < TL; x += 3)
        lattice_set(&lat, LATTICE_OCC, 1, x);
    UT_EQ(lattice_count(&lat, 0, 0), 2);
    UT_EQ(lattice_count(&lat, LATTICE_WBITS - 1, LATTICE_WBITS), bf_count(&lat, LATTICE_WBITS - 1, LATTICE_WBITS));
    UT_EQ(lattice_count(&lat, 0, TL - 1), bf_count(&lat, 0, TL - 1));
    UT_EQ(lattice_particles(&lat), bf_count(&lat, 0, TL - 1));
    UT_EQ(lattice_count(&lat, TL - 1, TL - 1), bf_count(&lat, TL - 1, TL - 1));
}

UT_TEST(scans_equal_cell_by_cell_scans_on_random_lattices)
{
    /* Densities from empty to full, and lane lengths that end inside a word,
     * on a word boundary and just after one. */
    static const uint16_t Ls[] = {2, 3, LATTICE_WBITS - 1, LATTICE_WBITS, LATTICE_WBITS + 1, TL};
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
                    UT_EQ_INT(lattice_next_occ(&lat, from), bf_next_occ(&lat, from));
                    UT_EQ_INT(lattice_next_gap2(&lat, from), bf_next_gap2(&lat, from));
                    UT_EQ_INT(lattice_prev_gap2(&lat, from), bf_prev_gap2(&lat, from));
                }
                for (from = 0; from < (int)L; from++)
                    for (x1 = from; x1 < (int)L; x1++)
                        UT_EQ(lattice_count(&lat, from, x1), bf_count(&lat, from, x1));
                UT_EQ(lattice_particles(&lat), bf_count(&lat, 0, L - 1));
                for (from = 0; from < (int)L; from++) {
                    lattice_col_t want = LATTICE_COL_EMPTY;
                    int y;
                    for (y = 0; y < 2; y++)
                        if (lattice_get(&lat, LATTICE_OCC, y, from))
                            want = (lattice_col_t)(want | (lattice_get(&lat, LATTICE_DIR, y, from)
                                                           ? LATTICE_COL_RIGHT
                                                           : LATTICE_COL_LEFT));
                    UT_EQ(lattice_column(&lat, from), want);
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
            UT_EQ_INT(lattice_next_occ(&lat, from), bf_next_occ(&lat, from));
            UT_EQ_INT(lattice_next_gap2(&lat, from), bf_next_gap2(&lat, from));
            UT_EQ_INT(lattice_prev_gap2(&lat, from), bf_prev_gap2(&lat, from));
            if (from < ANTJAM_MAX_L && x1 < ANTJAM_MAX_L)
                UT_EQ(lattice_count(&lat, from, x1), bf_count(&lat, from, x1));
        }
        UT_EQ(lattice_particles(&lat), bf_count(&lat, 0, ANTJAM_MAX_L - 1));
    }
}

/* lattice_ctz, lattice_msb and lattice_popcount, whatever the word's width, bit by bit:
 * every byte's value, each at the bottom and (where the word is wider) at
 * the top of a word. */
UT_TEST(bit_counts_on_a_word_equal_bit_by_bit_counts)
{
    unsigned v, sh;
    for (v = 1; v < 256u; v++)
        for (sh = 0; sh + 8u <= LATTICE_WBITS; sh += LATTICE_WBITS - 8u) {
            lattice_word_t m = (lattice_word_t)((lattice_word_t)v << sh);
            int lo = -1, hi = -1;
            unsigned b, n = 0;
            for (b = 0; b < LATTICE_WBITS; b++)
                if ((m >> b) & 1u) {
                    if (lo < 0)
                        lo = (int)b;
                    hi = (int)b;
                    n++;
                }
            UT_EQ_INT(lattice_ctz(m), lo);
            UT_EQ_INT(lattice_msb(m), hi);
            UT_EQ(lattice_popcount(m), n);
            if (LATTICE_WBITS == 8)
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
