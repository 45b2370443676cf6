/* test_u64.c - 64-bit words by pointer (u64.h): the same results as the
 * compiler's 64-bit arithmetic, at the ends of the range too. */
#include "base/u64.h"
#include "unit.h"

static const uint64_t values[] = {
    0, 1, 9, 10, 255, 256, 65535, 4294967295ull, 4294967296ull, 999999999999999999ull,
    1000000000000000000ull, 1844674407370955161ull, 1844674407370955162ull,
    9999999999999999999ull, 0x8000000000000000ull, UINT64_MAX - 1u, UINT64_MAX,
};
#define N_VALUES (sizeof values / sizeof values[0])

UT_TEST(times_a_small_number_plus_a_digit_gives_the_low_word_and_the_carry)
{
    static const unsigned m[] = {0, 1, 2, 10, 255};
    unsigned i, j;
    for (i = 0; i < N_VALUES; i++)
        for (j = 0; j < sizeof m / sizeof m[0]; j++) {
            uint64_t v = values[i], lo = values[i] & 0xffffffffu, hi = values[i] >> 32;
            uint64_t plo = lo * m[j] + 7u, phi = hi * m[j] + (plo >> 32);
            UT_EQ(u64_mul_add(&v, m[j], 7u), phi >> 32);
            UT_EQ(v, values[i] * m[j] + 7u);
        }
}

UT_TEST(a_carry_is_reported_exactly_when_ten_times_the_number_overflows)
{
    uint64_t v = UINT64_MAX / 10u;
    UT_EQ(u64_mul_add(&v, 10u, 0), 0);
    v = UINT64_MAX / 10u + 1u;
    UT_CHECK(u64_mul_add(&v, 10u, 0) != 0);
    v = UINT64_MAX;
    UT_EQ(u64_mul_add(&v, 1u, 1u), 1);
    UT_EQ(v, 0);
}

UT_TEST(division_by_a_small_number_gives_quotient_and_remainder)
{
    static const unsigned d[] = {1, 2, 3, 10, 255};
    unsigned i, j;
    for (i = 0; i < N_VALUES; i++)
        for (j = 0; j < sizeof d / sizeof d[0]; j++) {
            uint64_t v = values[i];
            UT_EQ(u64_div(&v, d[j]), values[i] % d[j]);
            UT_EQ(v, values[i] / d[j]);
        }
}

UT_TEST(a_subtraction_happens_only_when_it_does_not_borrow)
{
    unsigned i, j;
    for (i = 0; i < N_VALUES; i++)
        for (j = 0; j < N_VALUES; j++) {
            uint64_t r = values[i];
            bool did = u64_sub_if(&r, &values[j]);
            UT_EQ(did, values[i] >= values[j]);
            UT_EQ(r, did ? values[i] - values[j] : values[i]);
        }
}

UT_TEST(long_division_gives_quotient_and_remainder)
{
    unsigned i, j;
    for (i = 0; i < N_VALUES; i++)
        for (j = 1; j < N_VALUES; j++) {
            uint64_t q, n = values[i];
            u64_divmod(&q, &n, &values[j]);
            UT_EQ(q, values[i] / values[j]);
            UT_EQ(n, values[i] % values[j]);
        }
}

UT_TEST(a_copy_moves_the_whole_word_signed_or_not)
{
    int64_t s = INT64_MIN + 12345, t = 0;
    uint64_t u = 0;
    unsigned i;
    u64_copy(&t, &s);
    UT_EQ(t == s, 1);
    for (i = 0; i < N_VALUES; i++) {
        u64_copy(&u, &values[i]);
        UT_EQ(u, values[i]);
    }
}

static const ut_case_t cases[] = {
    UT_CASE(times_a_small_number_plus_a_digit_gives_the_low_word_and_the_carry),
    UT_CASE(a_carry_is_reported_exactly_when_ten_times_the_number_overflows),
    UT_CASE(division_by_a_small_number_gives_quotient_and_remainder),
    UT_CASE(a_subtraction_happens_only_when_it_does_not_borrow),
    UT_CASE(long_division_gives_quotient_and_remainder),
    UT_CASE(a_copy_moves_the_whole_word_signed_or_not),
};
UT_SUITE(suite_u64, "u64", cases);
