/* test_parse.c - the one parser: decimal text to exact fixed point, and every
 * kind of bad input refused without touching the result. */
#include "base/aj_err.h"
#include "text/parse.h"
#include "unit.h"

#define SENTINEL 0xDEADBEEFull

/* parse_fixed(s, scale, max, whole) must give err and leave want in the
 * result: the value on success, the untouched SENTINEL on a refusal. */
#define PARSE_GIVES(s, scale, max, whole, err, want)                \
    do {                                                            \
        uint64_t v_ = SENTINEL;                                     \
        UT_EQ_INT(parse_fixed(s, scale, max, whole, &v_), err);     \
        UT_EQ(v_, want);                                            \
    } while (0)
#define PARSES(s, scale, max, whole, want) PARSE_GIVES(s, scale, max, whole, AJ_OK, want)
#define REFUSES(s, scale, max, whole, err) PARSE_GIVES(s, scale, max, whole, err, SENTINEL)

UT_TEST(whole_numbers_parse_exactly_with_or_without_exponent)
{
    PARSES("0", 0, 100, true, 0);
    PARSES("500", 0, 1000, true, 500);
    PARSES("1e8", 0, UINT64_MAX, true, 100000000u);
    PARSES("2.5e3", 0, UINT64_MAX, true, 2500u);
    PARSES("10000000000", 0, UINT64_MAX, true, 10000000000ull);
    PARSES("9999999999999999999", 0, UINT64_MAX, true, 9999999999999999999ull);
    PARSES("007", 0, 100, true, 7);
}

UT_TEST(a_fraction_where_a_whole_number_is_needed_is_refused)
{
    REFUSES("1.5", 0, 100, true, AJ_ERR_NOT_INT);
    REFUSES("1e-1", 0, 100, true, AJ_ERR_NOT_INT);
    PARSES("1.0", 0, 100, true, 1);
}

UT_TEST(decimals_scale_and_round_half_up)
{
    PARSES("0.95", 9, 1000000000u, false, 950000000u);
    PARSES(".5", 2, 1000, false, 50);
    PARSES("5.", 2, 1000, false, 500);
    PARSES("0.075", 9, UINT64_MAX, false, 75000000u);
    PARSES("0.0000000005", 9, 1000, false, 1);  /* half rounds up */
    PARSES("0.00000000049", 9, 1000, false, 0);
    PARSES("2.5E-3", 4, 1000, false, 25);
    PARSES("0.3333333333333333333333333", 9, UINT64_MAX, false, 333333333u);
    PARSES("0.99999999999", 9, 1000000000u, false, 1000000000u);
}

UT_TEST(values_above_the_maximum_are_out_of_range)
{
    REFUSES("101", 0, 100, true, AJ_ERR_RANGE);
    REFUSES("1e999", 0, UINT64_MAX, true, AJ_ERR_RANGE);
    REFUSES("18446744073709551616", 0, UINT64_MAX, true, AJ_ERR_RANGE);
    REFUSES("9999999999999999999", 0, 9999999999999999998ull, true, AJ_ERR_RANGE);
    REFUSES("2e19", 0, UINT64_MAX, true, AJ_ERR_RANGE);
    REFUSES("1.5", 9, 1000000000u, false, AJ_ERR_RANGE);
}

UT_TEST(a_value_just_above_the_maximum_is_out_of_range_though_it_rounds_to_it)
{
    REFUSES("1.0000000004", 9, 1000000000u, false, AJ_ERR_RANGE);
    REFUSES("100.0000000004", 9, 100000000000ull, false, AJ_ERR_RANGE);
    REFUSES("1000.0000000004", 9, 1000000000000ull, false, AJ_ERR_RANGE);
    REFUSES("1.00000000000000000001", 9, 1000000000u, false, AJ_ERR_RANGE);
    REFUSES("100.4", 0, 100, false, AJ_ERR_RANGE);
    PARSES("1.0000000000", 9, 1000000000u, false, 1000000000u);
    PARSES("0.9999999996", 9, 1000000000u, false, 1000000000u); /* below, rounded up */
    PARSES("99.6", 0, 100, false, 100);
}

UT_TEST(negative_numbers_are_out_of_range_but_minus_zero_is_zero)
{
    REFUSES("-0.1", 9, 1000000000u, false, AJ_ERR_RANGE);
    REFUSES("-5", 0, 100, true, AJ_ERR_RANGE);
    PARSES("-0", 0, 100, true, 0);
    PARSES("0e999", 0, 100, true, 0);
}

UT_TEST(malformed_text_is_a_syntax_error)
{
    static const char *const bad[] = {"",    "abc", "nan",  "inf",   "0x10", "1e",  "1e+",
                                      ".",   "-",   "+1",   " 1",    "1 ",   "1..2", "1.2.3",
                                      "1e5x", "--1", "\x01\xff", "1,5", "e5"};
    unsigned i;
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        uint64_t v = SENTINEL;
        int err = parse_fixed(bad[i], 9, UINT64_MAX, false, &v);
        if (err != AJ_ERR_SYNTAX || v != SENTINEL) {
            UT_FAIL_SOFT("malformed text was accepted:");
            fmt_str(ut_out(), "  input: \"");
            fmt_str(ut_out(), bad[i]);
            fmt_str(ut_out(), "\"\n");
            return;
        }
    }
}

UT_TEST(probabilities_round_to_the_nearest_multiple_of_2_pow_minus_31)
{
    prob_t p = 7;
    UT_EQ_INT(parse_prob("0.95", &p), AJ_OK);
    UT_EQ(p, 2040109466u); /* round(0.95 * 2^31) */
    UT_EQ_INT(parse_prob("0.25", &p), AJ_OK);
    UT_EQ(p, 536870912u);
    UT_EQ_INT(parse_prob("1", &p), AJ_OK);
    UT_EQ(p, RNG_PROB_ONE);
    UT_EQ_INT(parse_prob("0", &p), AJ_OK);
    UT_EQ(p, 0);
    UT_EQ(parse_prob_e9(2040109466u), 950000000u);
    UT_EQ(parse_prob_e9(RNG_PROB_ONE), 1000000000u);
}

UT_TEST(probabilities_outside_0_1_are_refused_and_change_nothing)
{
    prob_t p = 7;
    UT_EQ_INT(parse_prob("1.5", &p), AJ_ERR_PROB);
    UT_EQ_INT(parse_prob("-0.1", &p), AJ_ERR_PROB);
    UT_EQ_INT(parse_prob("1e999", &p), AJ_ERR_PROB);
    UT_EQ_INT(parse_prob("1.0000000004", &p), AJ_ERR_PROB);
    UT_EQ_INT(parse_prob("nan", &p), AJ_ERR_SYNTAX);
    UT_EQ(p, 7);
}

UT_TEST(every_9_decimal_probability_round_trips)
{
    /* parse_prob then parse_prob_e9 gives back the 9-decimal value: 2^-31 is
     * finer than 1e-9, so nothing is lost. Checked on a stride through [0, 1]. */
    uint64_t e9;
    for (e9 = 0; e9 <= 1000000000u; e9 += 999983u) {
        char buf[16];
        int i = 10;
        uint64_t v = e9;
        prob_t p;
        buf[11] = '\0';
        while (i > 1) { /* "d.ddddddddd" */
            buf[i--] = (char)('0' + (int)(v % 10u));
            v /= 10u;
        }
        buf[1] = '.';
        buf[0] = (char)('0' + (int)v);
        UT_EQ_INT(parse_prob(buf, &p), AJ_OK);
        UT_EQ(parse_prob_e9(p), e9);
    }
}

static const ut_case_t cases[] = {
    UT_CASE(whole_numbers_parse_exactly_with_or_without_exponent),
    UT_CASE(a_fraction_where_a_whole_number_is_needed_is_refused),
    UT_CASE(decimals_scale_and_round_half_up),
    UT_CASE(values_above_the_maximum_are_out_of_range),
    UT_CASE(a_value_just_above_the_maximum_is_out_of_range_though_it_rounds_to_it),
    UT_CASE(negative_numbers_are_out_of_range_but_minus_zero_is_zero),
    UT_CASE(malformed_text_is_a_syntax_error),
    UT_CASE(probabilities_round_to_the_nearest_multiple_of_2_pow_minus_31),
    UT_CASE(probabilities_outside_0_1_are_refused_and_change_nothing),
    UT_CASE(every_9_decimal_probability_round_trips),
};
UT_SUITE(suite_parse, "parse", cases);
