/* test_console_view.c - the view format (statfmt.h): a character per column
 * state, the colours, a lattice wider than the view, the stats beside it;
 * the console's `set format view` and `set color`, and the
 * jam that a board's LED shows (console_jam). */
#include "base/aj_err.h"
#include "text/cksum.h"
#include "console_io.h"
#include "sca/spell.h"
#include "text/statfmt.h"

CIO_FILE();

static sca_t ref;

/* ref with an empty lattice of L columns and no counts (a 2-particle start,
 * then cleared: the view reads the lattice alone). */
static bool blank(uint16_t L)
{
    sca_params_t p;
    sca_params_default(&p);
    p.L = L;
    p.N = 2;
    if (sca_init(&ref, &p) != AJ_OK)
        return false;
    lattice_clear(&ref.lat, L);
    return true;
}

static void put(int y, int x, bool right)
{
    lattice_set(&ref.lat, LATTICE_OCC, y, x);
    if (right)
        lattice_set(&ref.lat, LATTICE_DIR, y, x);
}

/* Columns 0 .. 5: empty, right-only, left-only, both, right-only (both
 * lanes), empty. */
static bool six_states(void)
{
    if (!blank(6))
        return false;
    put(0, 1, true);
    put(1, 2, false);
    put(0, 3, true);
    put(1, 3, false);
    put(0, 4, true);
    put(1, 4, true);
    return true;
}

UT_TEST(each_column_is_one_character_dot_empty_gt_right_lt_left_x_both)
{
    UT_CHECK(six_states());
    cio_clear();
    statfmt_view_cells(&cio_out, &ref.lat, CONSOLE_VIEW_COLS, false);
    IS(".><X>.");
}

UT_TEST(in_colour_each_change_of_state_sets_the_background_and_the_end_resets_it)
{
    UT_CHECK(six_states());
    cio_clear();
    statfmt_view_cells(&cio_out, &ref.lat, CONSOLE_VIEW_COLS, true);
    /* red right-only, blue left-only, green both, the terminal's own for empty */
    IS(".\033[41m>\033[44m<\033[42mX\033[41m>\033[49m.");
    /* a picture that ends on a particle ends with the reset; runs share one */
    UT_CHECK(blank(3));
    put(0, 0, false);
    put(0, 1, false);
    put(1, 2, true);
    cio_clear();
    statfmt_view_cells(&cio_out, &ref.lat, CONSOLE_VIEW_COLS, true);
    IS("\033[44m<<\033[41m>\033[49m");
    /* an empty lattice has no colour at all */
    UT_CHECK(blank(4));
    cio_clear();
    statfmt_view_cells(&cio_out, &ref.lat, CONSOLE_VIEW_COLS, true);
    IS("....");
}

UT_TEST(a_lattice_wider_than_the_view_shows_groups_of_columns_as_their_union)
{
    /* L = 10 in 4 characters: 3 columns each (2 would need 5), the last 1. */
    UT_CHECK(blank(10));
    put(0, 0, true);
    put(1, 2, false); /* with column 0: both directions */
    put(1, 7, true);
    put(0, 9, false);
    cio_clear();
    statfmt_view_cells(&cio_out, &ref.lat, 4, false);
    IS("X.><");
    /* L = cols: one column each; L = cols + 1: two each, the last alone */
    UT_CHECK(blank(4));
    put(0, 3, true);
    cio_clear();
    statfmt_view_cells(&cio_out, &ref.lat, 4, false);
    IS("...>");
    UT_CHECK(blank(5));
    put(0, 3, true);
    put(1, 4, false);
    cio_clear();
    statfmt_view_cells(&cio_out, &ref.lat, 4, false);
    IS(".><");
}

UT_TEST(a_view_line_is_the_picture_a_space_and_the_text_line_without_v)
{
    report_t r;
    UT_CHECK(six_states());
    report_start(&r, &ref);
    ref.t = 10;
    ref.c.mcs = 10;
    ref.c.flux_events = 1;
    ref.c.moves = 40;
    ref.c.n_sum = 30;
    ref.c.s_sum = (uint64_t)25 << SCA_S_FRAC_BITS; /* S = 2.5 */
    cio_clear();
    statfmt_sca_view(&r, &ref, &cio_out, CONSOLE_VIEW_COLS, false);
    IS(".><X>. t=10 J=0.1000 S=2.50 n=3.0\n");
    /* the next line covers the MCS since this one */
    ref.t = 20;
    ref.c.mcs = 20;
    cio_clear();
    statfmt_sca_view(&r, &ref, &cio_out, CONSOLE_VIEW_COLS, false);
    IS(".><X>. t=20 J=0.0000 S=0.00 n=0.0\n");
}

static void small_view(void)
{
    cio_boot();
    cio_type(UT_ROM_STR(CIO_SMALL_SCA "set mcs 20\rset every 5\rset format view\r"));
    cio_clear();
}

/* ref started on p prints `lines` view lines to out, one every `every` MCS;
 * false if sca_init refuses p. */
static bool view_lines(const sca_params_t *p, unsigned every, unsigned lines, bool color,
                       const aj_out_t *out)
{
    report_t r;
    unsigned t;
    if (sca_init(&ref, p) != AJ_OK)
        return false;
    report_start(&r, &ref);
    for (t = 1; t <= every * lines; t++) {
        sca_mcs(&ref);
        if (t % every == 0)
            statfmt_sca_view(&r, &ref, out, CONSOLE_VIEW_COLS, color);
    }
    return true;
}

/* The console's output from run\r on must be "run\nOK running\n", a view
 * line of ref every 5 MCS and the end line, each with its checksum, then "OK
 * done\n> ". */
static bool same_as_ref(bool color)
{
    cio_fnv_t h;
    cksum_t k;
    sca_params_t p;
    cio_fnv_start(&h);
    cksum_init(&k, &h.out);
    cio_small_params(&p);
    cio_fnv_rom(&h, UT_ROM_STR("run\nOK running\n"));
    if (!view_lines(&p, 5, 4, color, &k.out))
        return false;
    report_summary(&ref, &k.out);
    cio_fnv_rom(&h, UT_ROM_STR("OK done\n> "));
    return cio_fnv_same(&h);
}

UT_TEST(set_format_view_streams_view_lines_with_a_checksum_then_the_text_end_line)
{
    small_view();
    cio_type(UT_ROM_STR("run\r"));
    RUN_OUT();
    HAS("run\nOK running\n");
    HAS(" t=5 J=");
    HAS(" t=20 J=");
    HAS("\nend mcs=20 J=");
    ENDS("\nOK done\n> ");
    UT_EQ_INT(cio_checked_lines(), 5);
    UT_CHECK(same_as_ref(false));
}

UT_TEST(set_color_on_paints_the_same_view_lines)
{
    small_view();
    RUN_WITH("set color on\r");
    HAS("\033[4");
    UT_CHECK(same_as_ref(true)); /* the checksums included */
    /* set color off: plain again */
    small_view();
    RUN_WITH("set color on\rset color off\r");
    HAS_NOT("\033");
}

#ifndef ANTJAM_NO_LANGEVIN
UT_TEST(the_langevin_model_has_no_lattice_and_prints_its_text_lines_in_view_format)
{
    cio_boot();
    RUN_WITH("set model langevin\rset format view\rset mcs 40\rset every 20\r");
    HAS("run\nOK running\nt=20 n=");
    HAS("\nend steps=40 n_bar=");
    UT_EQ_INT(cio_checked_lines(), 3);
}
#endif

/* Whether n particles of N in the PBC set (1), clear (0) or keep (2) the jam,
 * by the spells' rule (core/sca/spell.h) with the LED's thresholds. */
static unsigned rule(unsigned n, unsigned N)
{
    static const spell_rule_t led = SPELL_RULE_LED;
    bool from_free = spell_next(&led, false, n, N), from_jam = spell_next(&led, true, n, N);
    return from_free == from_jam ? (unsigned)from_jam : 2u;
}

UT_TEST(the_jam_is_set_at_three_quarters_of_n_in_the_pbc_and_cleared_below_a_third)
{
    const sca_t *s = engine_sca_const(&cio_con.run.sca.e);
    bool want = false;
    unsigned t, on = 0, off = 0, kept = 0;
    /* the spells' rule as the LED's is written: 4n >= 3N on, 3n < N off */
    UT_CHECK(rule(9, 12) == 1u && rule(8, 12) == 2u && rule(4, 12) == 2u && rule(3, 12) == 0u);
    cio_boot();
    UT_CHECK(!console_jam(&cio_con)); /* idle */
    cio_type(UT_ROM_STR("set L 32\rset N 12\rset seed 2\rset mcs 0\rset every 1000\rrun"));
    UT_CHECK(!console_jam(&cio_con));
    console_feed(&cio_con, '\r');
    for (t = 0; t < 1000u; t++) {
        unsigned r;
        console_poll(&cio_con);
        r = rule(s->n_now, 12);
        if (r == 2u) {
            kept += want;
        } else if ((r == 1u) != want) {
            on += r;
            off += 1u - r;
            want = r == 1u;
        }
        if (console_jam(&cio_con) != want)
            UT_FAIL("the jam must follow the rule at every MCS");
    }
    /* the run had jams that formed and dissolved, and kept through a dip */
    UT_CHECK(on >= 2u && off >= 2u && kept > 0u);
    cio_type_raw(UT_ROM_STR("stop\r"));
    UT_CHECK(!console_jam(&cio_con)); /* idle again */
}

UT_TEST(a_run_starts_without_a_jam_and_reset_clears_it)
{
    unsigned t;
    cio_boot();
    /* init pbc: all N in one block, a jam after the first MCS */
    cio_type(UT_ROM_STR("set init pbc\rset N 20\rset L 20\rset mcs 0\rrun\r"));
    for (t = 0; t < 5u && !console_jam(&cio_con); t++)
        console_poll(&cio_con);
    UT_CHECK(console_jam(&cio_con));
    cio_type_raw(UT_ROM_STR("reset\r"));
    UT_CHECK(!cio_con.running && !console_jam(&cio_con));
}

static const ut_case_t cases[] = {
    UT_CASE(each_column_is_one_character_dot_empty_gt_right_lt_left_x_both),
    UT_CASE(in_colour_each_change_of_state_sets_the_background_and_the_end_resets_it),
    UT_CASE(a_lattice_wider_than_the_view_shows_groups_of_columns_as_their_union),
    UT_CASE(a_view_line_is_the_picture_a_space_and_the_text_line_without_v),
    UT_CASE(set_format_view_streams_view_lines_with_a_checksum_then_the_text_end_line),
    UT_CASE(set_color_on_paints_the_same_view_lines),
#ifndef ANTJAM_NO_LANGEVIN
    UT_CASE(the_langevin_model_has_no_lattice_and_prints_its_text_lines_in_view_format),
#endif
    UT_CASE(the_jam_is_set_at_three_quarters_of_n_in_the_pbc_and_cleared_below_a_third),
    UT_CASE(a_run_starts_without_a_jam_and_reset_clears_it),
};
UT_SUITE(suite_console_view, "console_view", cases);
