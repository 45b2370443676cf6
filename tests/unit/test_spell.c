/* test_spell.c - the hysteresis rule of free flow and the jam, and the
 * spells it cuts n(t) into (core/sca/spell.h). The console's LED follows the
 * same rule: test_console_view.c holds console_jam to spell_next. */
#include "sca/spell.h"
#include "unit.h"

static const spell_rule_t led = SPELL_RULE_LED;

UT_TEST(a_rule_needs_denominators_in_range_and_0_below_down_below_up_at_most_1)
{
    spell_rule_t r = SPELL_RULE_LED;
    UT_CHECK(spell_rule_ok(&r));
    r.down_num = 3;
    r.down_den = 4; /* down = up */
    UT_CHECK(!spell_rule_ok(&r));
    r.down_num = 0; /* down = 0 */
    UT_CHECK(!spell_rule_ok(&r));
    r.down_num = 1;
    r.up_num = 5; /* up = 5/4 */
    UT_CHECK(!spell_rule_ok(&r));
    r.up_num = 4; /* up = 1 */
    UT_CHECK(spell_rule_ok(&r));
    r.up_den = 0;
    UT_CHECK(!spell_rule_ok(&r));
    r.up_num = r.up_den = SPELL_DEN_MAX + 1u;
    UT_CHECK(!spell_rule_ok(&r));
    r.up_num = r.up_den = SPELL_DEN_MAX;
    UT_CHECK(spell_rule_ok(&r));
}

UT_TEST(the_led_rule_jams_from_4n_at_least_3n_and_frees_from_3n_below_n)
{
    /* N = 12: a jam from n = 9, free flow from n = 3, the state kept between */
    UT_CHECK(spell_next(&led, false, 9, 12));
    UT_CHECK(!spell_next(&led, false, 8, 12));
    UT_CHECK(spell_next(&led, true, 8, 12));
    UT_CHECK(spell_next(&led, true, 4, 12));
    UT_CHECK(!spell_next(&led, true, 3, 12));
    UT_CHECK(!spell_next(&led, false, 0, 12));
    UT_CHECK(spell_next(&led, false, 12, 12));
    /* the same in Q32.32 with N = 10.5: 3N/4 = 7.875, N/3 = 3.5, to the last bit */
    UT_CHECK(!spell_next(&led, false, UINT64_C(33822867455), UINT64_C(45097156608)));
    UT_CHECK(spell_next(&led, false, UINT64_C(33822867456), UINT64_C(45097156608)));
    UT_CHECK(!spell_next(&led, true, UINT64_C(15032385535), UINT64_C(45097156608)));
    UT_CHECK(spell_next(&led, true, UINT64_C(15032385536), UINT64_C(45097156608)));
}

/* Feed (t[i], n[i]) with N = 12; the kinds and lengths that come out. */
static unsigned feed(const uint64_t *t, const uint64_t *n, unsigned k, spell_kind_t *kind,
                     uint64_t *len)
{
    spell_t s;
    unsigned i, m = 0;
    spell_init(&s, &led);
    for (i = 0; i < k; i++) {
        spell_kind_t e = spell_feed(&s, t[i], n[i], 12, &len[m]);
        if (e != SPELL_NONE)
            kind[m++] = e;
    }
    return m;
}

UT_TEST(complete_spells_are_timed_from_change_to_change_and_the_first_is_left_out)
{
    /* free (from the start), jam from t = 10, free from 30, jam from 60, free
     * from 70, jam from 100: the spell from the start ends at 10, uncounted */
    static const uint64_t t[] = {0, 10, 20, 30, 50, 60, 70, 100, 110};
    static const uint64_t n[] = {5, 9, 7, 3, 5, 10, 2, 9, 5};
    spell_kind_t kind[8];
    uint64_t len[8];
    UT_EQ_INT(feed(t, n, 9, kind, len), 4);
    UT_CHECK(kind[0] == SPELL_JAM && len[0] == 20);
    UT_CHECK(kind[1] == SPELL_FREE && len[1] == 30);
    UT_CHECK(kind[2] == SPELL_JAM && len[2] == 10);
    UT_CHECK(kind[3] == SPELL_FREE && len[3] == 30);
}

UT_TEST(a_run_that_starts_in_a_jam_leaves_out_that_first_jam)
{
    static const uint64_t t[] = {1, 2, 3, 4, 5, 6};
    static const uint64_t n[] = {11, 6, 2, 6, 9, 1};
    spell_kind_t kind[4];
    uint64_t len[4];
    UT_EQ_INT(feed(t, n, 6, kind, len), 2);
    UT_CHECK(kind[0] == SPELL_FREE && len[0] == 2);
    UT_CHECK(kind[1] == SPELL_JAM && len[1] == 1);
}

UT_TEST(a_run_that_never_changes_state_has_no_complete_spell)
{
    static const uint64_t t[] = {1, 2, 3, 4};
    static const uint64_t n[] = {11, 4, 8, 12};
    spell_kind_t kind[4];
    uint64_t len[4];
    UT_EQ_INT(feed(t, n, 4, kind, len), 0);
}

static const ut_case_t cases[] = {
    UT_CASE(a_rule_needs_denominators_in_range_and_0_below_down_below_up_at_most_1),
    UT_CASE(the_led_rule_jams_from_4n_at_least_3n_and_frees_from_3n_below_n),
    UT_CASE(complete_spells_are_timed_from_change_to_change_and_the_first_is_left_out),
    UT_CASE(a_run_that_starts_in_a_jam_leaves_out_that_first_jam),
    UT_CASE(a_run_that_never_changes_state_has_no_complete_spell),
};
UT_SUITE(suite_spell, "spell", cases);
