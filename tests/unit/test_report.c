/* test_report.c - the exact bytes of the stats line and the summary
 * (core/text/report.h) for counts set by hand, and the observables' exact
 * integer fractions. No doubles, no big buffers. */
#include "base/aj_err.h"
#include "fixture.h"
#include "text/report.h"
#include "sca/sca.h"
#include "sca_hand.h"
#include "unit.h"

#define OL 16 /* the lane length of the engine the lines are printed for */

/* Text output into a buffer. */
static char text[200];
static unsigned text_n;

static void to_text(void *ctx, char c)
{
    (void)ctx;
    if (text_n + 1 < sizeof text)
        text[text_n++] = c;
    text[text_n] = 0;
}

static bool text_is(const char *want)
{
    unsigned i;
    for (i = 0; want[i]; i++)
        if (i >= text_n || text[i] != want[i])
            return false;
    return i == text_n;
}

static void set_counts(sca_counts_t *c, uint64_t mcs, uint64_t moves, uint64_t flux,
                       uint64_t leaving, uint64_t n_sum, uint64_t s_sum)
{
    /* The fields not named (the cluster sums, where the build has them) 0. */
    const sca_counts_t want = {.mcs = mcs, .moves = moves, .flux_events = flux,
                               .leaving_events = leaving, .n_sum = n_sum, .s_sum = s_sum};
    *c = want;
}

UT_TEST(stats_line_covers_the_mcs_since_the_previous_line)
{
    aj_out_t o = {to_text, 0};
    report_t r;
    fixture_empty(&hand_s, OL, ONE, ONE, 0, 777);
    UT_RETURN_IF_FAILED();
    hand_s.p.N = 10;
    hand_s.t = 2;
    set_counts(&hand_s.c, 2, 5, 1, 0, 4, 65536);
    report_start(&r, &hand_s);
    /* Interval: 3 MCS, 20 moves, 1 flux event, n_sum 10, S(t) sum 4.5. */
    hand_s.t = 5;
    set_counts(&hand_s.c, 5, 25, 2, 1, 14, 65536u + 294912u);
    text_n = 0;
    report_line(&r, &hand_s, &o);
    /* J = 1/3, v = 20/30 (rounds up), S = 1.5, n = 10/3. */
    UT_CHECK(text_is("t=5 J=0.3333 v=0.6667 S=1.50 n=3.3\n"));
    /* The next line starts from here. */
    hand_s.t = 13;
    set_counts(&hand_s.c, 13, 65, 10, 1, 30, 65536u + 294912u + 8u * 65536u);
    text_n = 0;
    report_line(&r, &hand_s, &o);
    UT_CHECK(text_is("t=13 J=1.0000 v=0.5000 S=1.00 n=2.0\n"));
}

UT_TEST(summary_prints_the_window_observables_and_raw_counts)
{
    aj_out_t o = {to_text, 0};
    fixture_empty(&hand_s, OL, ONE, ONE, 0, 777);
    UT_RETURN_IF_FAILED();
    hand_s.p.N = 10;
    /* J = 2/5, v = 2/50, S = 5 * 87381 / (5 * 2^16) = 1.33332825 (4 places),
     * n_bar = 7/5, T_leaving = 5/3. */
    set_counts(&hand_s.c, 5, 2, 2, 3, 7, 5u * 87381u);
    text_n = 0;
    report_summary(&hand_s, &o);
    UT_CHECK(text_is("end mcs=5 J=0.400000 v=0.040000 S=1.3333 n_bar=1.400 T_leaving=1.667"
                     " flux_events=2 moves=2 leaving_events=3\n"));
    /* Without leaving events T_leaving is undefined. */
    hand_s.c.leaving_events = 0;
    text_n = 0;
    report_summary(&hand_s, &o);
    UT_CHECK(text_is("end mcs=5 J=0.400000 v=0.040000 S=1.3333 n_bar=1.400 T_leaving=inf"
                     " flux_events=2 moves=2 leaving_events=0\n"));
}

UT_TEST(observable_ratios_are_exact_integer_fractions)
{
    sca_counts_t c;
    aj_ratio_t r;
    set_counts(&c, 7, 100, 3, 2, 40, 9u * 65536u);
    sca_J(&c, &r);
    UT_EQ(r.num, 3);
    UT_EQ(r.den, 7);
    sca_v(&c, 5, &r);
    UT_EQ(r.num, 100);
    UT_EQ(r.den, 35);
    sca_S(&c, &r);
    UT_EQ(r.num, 9u * 65536u);
    UT_EQ(r.den, 7u * 65536u);
    sca_n_bar(&c, &r);
    UT_EQ(r.num, 40);
    UT_EQ(r.den, 7);
    sca_T_leaving(&c, &r);
    UT_EQ(r.num, 7);
    UT_EQ(r.den, 2);
}

static const ut_case_t cases[] = {
    UT_CASE(stats_line_covers_the_mcs_since_the_previous_line),
    UT_CASE(summary_prints_the_window_observables_and_raw_counts),
    UT_CASE(observable_ratios_are_exact_integer_fractions),
};
UT_SUITE(suite_report, "report", cases);
