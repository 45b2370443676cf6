/* test_fmt.c - the one formatter: integers and exact ratios. */
#include "text/fmt.h"
#include "unit.h"

/* call, formatting into a small buffer through o, prints want. */
#define FMT_IS(call, want)                      \
    do {                                        \
        char buf_[64];                          \
        fmt_buf_t b_;                           \
        aj_out_t o_;                            \
        const aj_out_t *o = &o_;                \
        fmt_buf_init(&b_, &o_, buf_, sizeof buf_); \
        call;                                   \
        UT_EQ_STR(buf_, want);                  \
    } while (0)

UT_TEST(integers_print_in_decimal_including_extremes)
{
    FMT_IS(fmt_u64(o, 0), "0");
    FMT_IS(fmt_u64(o, 1234567890123ull), "1234567890123");
    FMT_IS(fmt_u64(o, UINT64_MAX), "18446744073709551615");
    FMT_IS(fmt_i64(o, -42), "-42");
    FMT_IS(fmt_i64(o, INT64_MIN), "-9223372036854775808");
}

UT_TEST(ratios_round_half_up_at_the_last_decimal)
{
    FMT_IS(fmt_ratio(o, 1, 3, 4), "0.3333");
    FMT_IS(fmt_ratio(o, 2, 3, 4), "0.6667");
    FMT_IS(fmt_ratio(o, 1, 8, 2), "0.13"); /* 0.125 exactly: half rounds up */
    FMT_IS(fmt_ratio(o, 7, 2, 0), "4");
    FMT_IS(fmt_ratio(o, 5, 1, 3), "5.000");
}

UT_TEST(a_rounding_carry_ripples_into_the_integer_part)
{
    FMT_IS(fmt_ratio(o, 99999, 100000, 3), "1.000");
    FMT_IS(fmt_ratio(o, 19999, 2000, 2), "10.00");
}

UT_TEST(a_zero_denominator_prints_inf)
{
    FMT_IS(fmt_ratio(o, 3, 0, 3), "inf");
}

UT_TEST(trimmed_ratios_drop_trailing_zeros_and_a_bare_point)
{
    FMT_IS(fmt_ratio_trim(o, 950000000, 1000000000, 9), "0.95");
    FMT_IS(fmt_ratio_trim(o, 2, 1, 9), "2");
    FMT_IS(fmt_ratio_trim(o, 0, 7, 9), "0");
    FMT_IS(fmt_ratio_trim(o, 1, 3, 5), "0.33333");
}

UT_TEST(huge_numerators_and_denominators_do_not_overflow)
{
    FMT_IS(fmt_ratio(o, UINT64_MAX, UINT64_MAX, 3), "1.000");
    FMT_IS(fmt_ratio(o, UINT64_MAX, 1, 0), "18446744073709551615");
    FMT_IS(fmt_ratio(o, 10000000000ull, 30000000000ull, 6), "0.333333");
}

static const ut_case_t cases[] = {
    UT_CASE(integers_print_in_decimal_including_extremes),
    UT_CASE(ratios_round_half_up_at_the_last_decimal),
    UT_CASE(a_rounding_carry_ripples_into_the_integer_part),
    UT_CASE(a_zero_denominator_prints_inf),
    UT_CASE(trimmed_ratios_drop_trailing_zeros_and_a_bare_point),
    UT_CASE(huge_numerators_and_denominators_do_not_overflow),
};
UT_SUITE(suite_fmt, "fmt", cases);
