/* test_normal.c - the ziggurat's table and golden draws that every target must
 * reproduce bit for bit. Integers only (runs on the boards);
 * test_normal_stats.c tests the distribution. */
#include "reduced/normal.h"
#include "unit.h"

UT_TEST(the_layer_edges_fall_strictly_from_the_base_to_zero_at_the_top)
{
    unsigned i;
    for (i = 0; i < 128u; i++)
        UT_CHECK(ANTJAM_ROM_READ_U32(&normal_x[i]) > ANTJAM_ROM_READ_U32(&normal_x[i + 1u]));
    UT_EQ(ANTJAM_ROM_READ_U32(&normal_x[128]), 0u);
    UT_EQ(ANTJAM_ROM_READ_U32(&normal_x[1]), 924121231u); /* r = 3.442619855896652 in Q28 */
}

UT_TEST(the_draws_from_seed_1_are_the_golden_ones_on_every_target)
{
    /* Computed on the host; 5000 draws take the wedge about 140 times and the
     * tail a few times, so the hash covers every path. */
    rng_t r;
    uint64_t h = 0;
    unsigned i;
    rng_seed(&r, 1);
    UT_EQ_INT(normal_draw(&r), INT64_C(-2738659918));
    UT_EQ_INT(normal_draw(&r), INT64_C(4899244425));
    UT_EQ_INT(normal_draw(&r), INT64_C(1273056218));
    UT_EQ_INT(normal_draw(&r), INT64_C(-1996155613));
    rng_seed(&r, 1);
    for (i = 0; i < 5000u; i++)
        h = (h ^ (uint64_t)normal_draw(&r)) * UINT64_C(0x100000001b3);
    UT_EQ(h, UINT64_C(194533426237844979));
}

UT_TEST(half_the_draws_are_negative_within_four_standard_deviations)
{
    rng_t r;
    unsigned i, neg = 0;
    rng_seed(&r, 2);
    for (i = 0; i < 4000u; i++)
        neg += normal_draw(&r) < 0;
    UT_CHECK(neg > 2000u - 127u && neg < 2000u + 127u); /* sd 31.6 */
}

static const ut_case_t cases[] = {
    UT_CASE(the_layer_edges_fall_strictly_from_the_base_to_zero_at_the_top),
    UT_CASE(the_draws_from_seed_1_are_the_golden_ones_on_every_target),
    UT_CASE(half_the_draws_are_negative_within_four_standard_deviations),
};
UT_SUITE(suite_normal, "normal", cases);
