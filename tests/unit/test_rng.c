/* test_rng.c - the generator against its published definition, and the draws
 * built on it. */
#include "base/rng.h"
#include "unit.h"

UT_TEST(xoshiro128starstar_matches_reference_vectors_from_state_1_2_3_4)
{
    /* From the algorithm's definition (Blackman and Vigna), state {1, 2, 3, 4}. */
    static const uint32_t want[8] = {11520u,      0u,          5927040u,    70819200u,
                                     2031721883u, 1637235492u, 1287239034u, 3734860849u};
    rng_t r = {{1, 2, 3, 4}};
    unsigned i;
    for (i = 0; i < 8; i++)
        UT_EQ(rng_next(&r), want[i]);
}

/* xoshiro128** spelled as its definition, with plain shifts and products:
 * the reference for rng_next, whichever spelling a target builds (the C of
 * rng.h, or AVR assembly). */
static uint32_t ref_rotl(uint32_t x, unsigned k)
{
    return (x << k) | (x >> (32u - k));
}

static uint32_t ref_next(uint32_t s[4])
{
    uint32_t result = ref_rotl(s[1] * 5u, 7) * 9u, t = s[1] << 9;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = ref_rotl(s[3], 11);
    return result;
}

UT_TEST(xoshiro128starstar_matches_its_definition_over_many_outputs_and_states)
{
    /* States with every byte's carries and rotations at work: seeded ones,
     * and ones of single bits and all ones in a word. */
    static const uint32_t starts[4][4] = {{0x80000000u, 0u, 0u, 1u},
                                          {0xFFFFFFFFu, 0xFFFFFFFFu, 0u, 0x80808080u},
                                          {0x01010101u, 0x80000001u, 0x7FFFFFFFu, 0xFFFFFFFEu},
                                          {0u, 0x00FF00FFu, 0xFF00FF00u, 0x0F0F0F0Fu}};
    unsigned k, i, j;
    for (k = 0; k < 6; k++) {
        rng_t r;
        uint32_t ref[4];
        if (k < 4) {
            for (j = 0; j < 4; j++)
                r.s[j] = starts[k][j];
        } else {
            rng_seed(&r, 12345u + k);
        }
        for (j = 0; j < 4; j++)
            ref[j] = r.s[j];
        for (i = 0; i < 500; i++) {
            uint32_t want = ref_next(ref);
            UT_EQ(rng_next(&r), want);
        }
        for (j = 0; j < 4; j++)
            UT_EQ(r.s[j], ref[j]);
    }
}

UT_TEST(splitmix64_matches_reference_vectors_from_seed_1234567)
{
    static const uint64_t want[5] = {6457827717110365317ull, 3203168211198807973ull,
                                     9817491932198370423ull, 4593380528125082431ull,
                                     16408922859458223821ull};
    uint64_t st = 1234567u;
    unsigned i;
    for (i = 0; i < 5; i++)
        UT_EQ(rng_splitmix64(&st), want[i]);
}

UT_TEST(seeding_fills_the_state_from_two_splitmix64_outputs)
{
    rng_t r;
    rng_seed(&r, 1);
    UT_EQ(r.s[0], 2298633409u);
    UT_EQ(r.s[1], 2433363436u);
    UT_EQ(r.s[2], 1703865447u);
    UT_EQ(r.s[3], 3203108257u);
    UT_EQ(rng_next(&r), 1695105466u);
    UT_EQ(rng_next(&r), 1423115009u);
    UT_EQ(rng_next(&r), 634581793u);
    UT_EQ(rng_next(&r), 1068227753u);
}

UT_TEST(no_seed_gives_the_all_zero_state)
{
    uint64_t seed;
    for (seed = 0; seed < 2000; seed++) {
        rng_t r;
        rng_seed(&r, seed);
        UT_CHECK((r.s[0] | r.s[1] | r.s[2] | r.s[3]) != 0);
    }
}

/* r seeded with seed; returns a copy, the stream the test replays by hand
 * (or holds the state against). */
static rng_t seeded(rng_t *r, uint64_t seed)
{
    rng_seed(r, seed);
    return *r;
}

UT_TEST(bounded_draws_stay_below_n_and_redraw_instead_of_folding)
{
    rng_t r, ref;
    unsigned i;
    ref = seeded(&r, 7);
    for (i = 0; i < 2000; i++) {
        /* The rule: mask to the smallest power of two covering n, redraw >= n. */
        uint32_t want, x;
        do {
            want = rng_next(&ref) & 1023u;
        } while (want >= 1000u);
        x = rng_below(&r, 1000u);
        UT_EQ(x, want);
        UT_CHECK(x < 1000u);
    }
    UT_EQ(rng_below(&r, 1), 0);
    UT_EQ(rng_below(&r, 0), 0);
}

UT_TEST(bounded_draws_take_the_same_values_and_leave_the_same_state_for_every_n)
{
    /* rng_below_masked, rng_below_ahead (two outputs at a time) and the rule
     * written out: the same value and the same state after every draw, at n
     * just above a power of two (half the masked values refused) and
     * everywhere between, with plain outputs in between. */
    static const uint32_t ns[] = {1, 2, 3, 5, 6, 9, 17, 33, 65, 80, 129, 260, 513, 1000, 1025, 4097,
                                  65537u, 100000u, 0x40000001u, 0x80000001u, 0xFFFFFFFFu};
    rng_t r, a, ref;
    unsigned k, i, j;
    ref = a = seeded(&r, 99);
    for (k = 0; k < sizeof ns / sizeof ns[0]; k++) {
        uint32_t n = ns[k], mask = rng_mask_for(n), want, x;
        for (i = 0; i < 3000u; i++) {
            do {
                want = rng_next(&ref) & mask;
            } while (want >= n);
            x = rng_below_masked(&r, n, mask);
            UT_EQ(x, want);
            UT_EQ(rng_below_ahead(&a, n, mask), want);
            for (j = 0; j < 4; j++) {
                UT_EQ(r.s[j], ref.s[j]);
                UT_EQ(a.s[j], ref.s[j]);
            }
            if (i % 7u == 0) {
                UT_EQ(rng_next(&a), rng_next(&ref));
                (void)rng_next(&r);
            }
        }
    }
}

UT_TEST(bounded_draws_are_uniform_by_chi_square)
{
    /* n = 6 wastes 2 of 8 masked values: a folding bug would show at once.
     * 600000 draws, 5 degrees of freedom: chi^2 > 25 has p < 1.4e-4. */
    uint32_t cnt[6] = {0, 0, 0, 0, 0, 0};
    uint64_t chi_num = 0; /* sum (c - e)^2, e = 100000 */
    rng_t r;
    uint32_t i;
    rng_seed(&r, 12345);
    for (i = 0; i < 600000u; i++)
        cnt[rng_below(&r, 6)]++;
    for (i = 0; i < 6; i++) {
        int64_t d = (int64_t)cnt[i] - 100000;
        chi_num += (uint64_t)(d * d);
    }
    UT_CHECK(chi_num < 25u * 100000u);
}

UT_TEST(bernoulli_is_exactly_the_top_31_bits_below_the_threshold)
{
    rng_t r, ref;
    prob_t p = 1234567890u;
    unsigned i;
    ref = seeded(&r, 99);
    for (i = 0; i < 5000; i++)
        UT_EQ(rng_bernoulli(&r, p), (rng_next(&ref) >> 1) < p);
}

UT_TEST(bernoulli_with_p_0_or_1_is_certain_and_consumes_nothing)
{
    rng_t r, before;
    unsigned i;
    before = seeded(&r, 5);
    for (i = 0; i < 100; i++) {
        UT_CHECK(!rng_bernoulli(&r, 0));
        UT_CHECK(rng_bernoulli(&r, RNG_PROB_ONE));
    }
    UT_EQ(r.s[0], before.s[0]);
    UT_EQ(r.s[3], before.s[3]);
}

UT_TEST(bernoulli_frequency_matches_p_within_four_sigma)
{
    /* p = 0.3, n = 1e6: sigma = sqrt(n p (1-p)) = 458.3. */
    rng_t r;
    uint32_t hits = 0, i;
    rng_seed(&r, 2024);
    for (i = 0; i < 1000000u; i++)
        hits += rng_bernoulli(&r, 644245094u); /* round(0.3 * 2^31) */
    UT_CHECK(hits > 300000u - 1834u && hits < 300000u + 1834u);
}

UT_TEST(derived_seeds_depend_on_every_input_and_nothing_else)
{
    UT_EQ(rng_derive(1, 2, 3), rng_derive(1, 2, 3));
    UT_CHECK(rng_derive(1, 2, 3) != rng_derive(2, 2, 3));
    UT_CHECK(rng_derive(1, 2, 3) != rng_derive(1, 3, 3));
    UT_CHECK(rng_derive(1, 2, 3) != rng_derive(1, 2, 4));
    UT_CHECK(rng_derive(1, 2, 3) != rng_derive(1, 3, 2));
}

static const ut_case_t cases[] = {
    UT_CASE(xoshiro128starstar_matches_reference_vectors_from_state_1_2_3_4),
    UT_CASE(xoshiro128starstar_matches_its_definition_over_many_outputs_and_states),
    UT_CASE(splitmix64_matches_reference_vectors_from_seed_1234567),
    UT_CASE(seeding_fills_the_state_from_two_splitmix64_outputs),
    UT_CASE(no_seed_gives_the_all_zero_state),
    UT_CASE(bounded_draws_stay_below_n_and_redraw_instead_of_folding),
    UT_CASE(bounded_draws_take_the_same_values_and_leave_the_same_state_for_every_n),
    UT_CASE(bounded_draws_are_uniform_by_chi_square),
    UT_CASE(bernoulli_is_exactly_the_top_31_bits_below_the_threshold),
    UT_CASE(bernoulli_with_p_0_or_1_is_certain_and_consumes_nothing),
    UT_CASE(bernoulli_frequency_matches_p_within_four_sigma),
    UT_CASE(derived_seeds_depend_on_every_input_and_nothing_else),
};
UT_SUITE(suite_rng, "rng", cases);
