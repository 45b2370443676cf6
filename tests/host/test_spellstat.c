/* test_spellstat.c - the spells' sums (cli/spellstat.h): the mean, the
 * standard error from the spell-to-spell spread, and pooling by adding. Host
 * only (doubles). */
#include <math.h>
#include "spellstat.h"
#include "unit.h"

UT_TEST(three_spells_give_their_mean_and_sd_over_root_3_times_the_unit)
{
    spellstat_t s;
    spellstat_clear(&s);
    spellstat_add(&s, 2);
    spellstat_add(&s, 4);
    spellstat_add(&s, 6);
    UT_CHECK(s.count == 3u && s.sum == 12u);
    /* mean 4, sample standard deviation 2 */
    UT_CHECK(fabs(spellstat_mean(&s, 0.5) - 2.0) < 1e-15);
    UT_CHECK(fabs(spellstat_err(&s, 0.5) - 0.5 * 2.0 / sqrt(3.0)) < 1e-15);
}

UT_TEST(no_spell_has_no_mean_and_one_spell_no_error)
{
    spellstat_t s;
    spellstat_clear(&s);
    UT_CHECK(isnan(spellstat_mean(&s, 1)) && isnan(spellstat_err(&s, 1)));
    spellstat_add(&s, 7);
    UT_CHECK(spellstat_mean(&s, 1) == 7.0 && isnan(spellstat_err(&s, 1)));
}

UT_TEST(runs_pool_by_adding_their_sums_and_long_spells_square_exactly)
{
    spellstat_t a, b, all;
    uint64_t big = UINT64_C(1000000000000); /* 10^12: its square needs 80 bits */
    spellstat_clear(&a);
    spellstat_clear(&b);
    spellstat_clear(&all);
    spellstat_add(&a, big);
    spellstat_add(&all, big);
    spellstat_add(&b, big + 2);
    spellstat_add(&all, big + 2);
    spellstat_merge(&a, &b);
    UT_CHECK(a.count == all.count && a.sum == all.sum && a.sum2.hi == all.sum2.hi &&
             a.sum2.lo == all.sum2.lo);
    UT_CHECK(a.sum2.hi > 0u);
    /* mean 10^12 + 1, sd sqrt(2), error 1 (within the double's 2^-52 of 2e24) */
    UT_CHECK(fabs(spellstat_err(&a, 1) - 1.0) < 1e-3);
}

static const ut_case_t cases[] = {
    UT_CASE(three_spells_give_their_mean_and_sd_over_root_3_times_the_unit),
    UT_CASE(no_spell_has_no_mean_and_one_spell_no_error),
    UT_CASE(runs_pool_by_adding_their_sums_and_long_spells_square_exactly),
};
UT_SUITE(suite_spellstat, "spellstat", cases);
