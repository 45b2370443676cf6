/* test_fmt.c - the one formatter: integers and exact ratios. */
#include "fmt.h"
#include "unit.h"

/* Formats into a small buffer so a test can compare the bytes. */
typedef struct {
    char buf[64];
    unsigned n;
} sink_t;

static void sink_put(void *ctx, char c)
{
    sink_t *s = (sink_t *)ctx;
    if (s->n < sizeof s->buf - 1)
        s->buf[s->n++] = c;
    s->buf[s->n] = '\0';
}

static bool same(const char *a, const char *b)
{
    while (*a && *a == *b) {
        a++;
        b++;
    }
    return *a == *b;
}

#define FMT_IS(call, want)                  \
    do {                                    \
        sink_t sk_ = {{0}, 0};              \
        aj_out_t o_ = {sink_put, &sk_};     \
        const aj_out_t *o = &o_;            \
        call;                               \
        if (!same(sk_.buf, want)) {         \
            UT_FAIL_SOFT(#call " gives \"" want "\"");  \
            fmt_str(ut_out(), "  got: ");   \
            fmt_str(ut_out(), sk_.buf);     \
            fmt_char(ut_out(), '\n');       \
            return;                         \
        }                                   \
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
UT_SUITE(suite_fmt, "fmt", cases, false);
