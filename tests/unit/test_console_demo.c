/* test_console_demo.c - `demo`: the demo's run (console.h, CONSOLE_DEMO_*)
 * in the format that is set (view lines for text), whatever else was set;
 * the parameters left as they were, so that run and show are the person's
 * own after it; color kept; its jam by its own N; busy and arguments. */
#include "base/aj_err.h"
#include "text/cksum.h"
#include "console_io.h"
#include "text/statfmt.h"

CIO_FILE();

/* What the console prints from `demo` typed in format `format` (color as
 * given) until it is stopped after mcs MCS, into h: the head, the lines
 * of the demo's run, stop's echo, the end line of the format and OK
 * stopped. The reference run is the idle console's engine, after the stop. */
static bool demo_reference(unsigned format, bool color, unsigned mcs, cio_fnv_t *h)
{
    engine_t *e = &cio_con.run.sca.e;
    sca_t *s = engine_sca(e);
    sca_params_t p;
    report_t r;
    cksum_t k;
    unsigned t;
    cio_fnv_start(h);
    cksum_init(&k, &h->out);
    sca_params_default(&p);
    p.L = CONSOLE_DEMO_L;
    p.N = CONSOLE_DEMO_N;
    p.seed = CONSOLE_DEMO_SEED;
    if (engine_init(e, ENGINE_SEQUENTIAL, &p) != AJ_OK)
        return false;
    report_start(&r, s);
    cio_fnv_rom(h, UT_ROM_STR("demo\nOK running\n"));
    if (format == CONSOLE_FORMAT_CSV)
        statfmt_sca_header(&k.out);
    for (t = 1; t <= mcs; t++) {
        engine_mcs(e);
        if (t % CONSOLE_DEMO_EVERY)
            continue;
        if (format == CONSOLE_FORMAT_CSV)
            statfmt_sca_line(&r, s, &k.out, false);
        else if (format == CONSOLE_FORMAT_PLOT)
            statfmt_sca_line(&r, s, &h->out, true);
        else
            statfmt_sca_view(&r, s, &k.out, CONSOLE_VIEW_COLS, color);
    }
    cio_fnv_rom(h, UT_ROM_STR("stop\n"));
    if (format == CONSOLE_FORMAT_CSV)
        statfmt_sca_end(s, &k.out);
    else if (format != CONSOLE_FORMAT_PLOT)
        report_summary(s, &k.out);
    cio_fnv_rom(h, UT_ROM_STR("OK stopped\n> "));
    return true;
}

/* demo typed after sets (a ROM string), polled to mcs MCS, then stopped:
 * whether the whole output was the demo's run in format, checksums
 * included. */
static bool demo_as_reference(const char *sets, unsigned format, bool color, unsigned mcs)
{
    cio_fnv_t h;
    cio_boot();
    cio_type(sets);
    cio_clear();
    cio_type(UT_ROM_STR("demo\r")); /* and a poll: 1 MCS */
    cio_polls(mcs - 1u);
    if (!cio_con.running)
        return false;
    cio_type_raw(UT_ROM_STR("stop\r"));
    return demo_reference(format, color, mcs, &h) && cio_fnv_same(&h);
}

/* Everything the demo has of its own set otherwise beforehand. */
#define OTHERS "set L 40\rset N 9\rset f 0.3\rset Q 0.5\rset q 0.7\rset seed 9\r" \
               "set mcs 7\rset every 3\rset init pbc\r"

UT_TEST(demo_in_text_format_streams_the_demo_s_view_lines_until_stop_whatever_was_set)
{
    UT_CHECK(demo_as_reference(UT_ROM_STR(""), CONSOLE_FORMAT_TEXT, false,
                               3u * CONSOLE_DEMO_EVERY + 4u));
    UT_CHECK(demo_as_reference(UT_ROM_STR(OTHERS), CONSOLE_FORMAT_TEXT, false,
                               2u * CONSOLE_DEMO_EVERY));
#ifndef ANTJAM_NO_LANGEVIN
    UT_CHECK(demo_as_reference(UT_ROM_STR("set model langevin\r" OTHERS), CONSOLE_FORMAT_TEXT,
                               false, 2u * CONSOLE_DEMO_EVERY));
#endif
#ifndef ANTJAM_NO_RFREE
    UT_CHECK(demo_as_reference(UT_ROM_STR("set engine rejection-free\r"), CONSOLE_FORMAT_TEXT,
                               false, 2u * CONSOLE_DEMO_EVERY));
#endif
    /* it runs until stopped (mcs = 0 of its own) */
    cio_boot();
    cio_type(UT_ROM_STR("set mcs 7\rdemo\r"));
    cio_polls(300);
    UT_CHECK(cio_con.running);
    cio_type_raw(UT_ROM_STR("stop\r"));
}

UT_TEST(demo_in_view_csv_and_plot_format_streams_those_lines)
{
    UT_CHECK(demo_as_reference(UT_ROM_STR("set format view\r" OTHERS), CONSOLE_FORMAT_VIEW, false,
                               2u * CONSOLE_DEMO_EVERY + 1u));
    UT_CHECK(demo_as_reference(UT_ROM_STR("set format csv\r" OTHERS), CONSOLE_FORMAT_CSV, false,
                               3u * CONSOLE_DEMO_EVERY));
    UT_CHECK(demo_as_reference(UT_ROM_STR("set format plot\r" OTHERS), CONSOLE_FORMAT_PLOT, false,
                               3u * CONSOLE_DEMO_EVERY + 2u));
    cio_boot();
    cio_type(UT_ROM_STR("set format plot\rdemo\r"));
    cio_polls(CONSOLE_DEMO_EVERY);
    HAS("demo\nOK running\nJx1000:");
    HAS_NOT("*");
    cio_type_raw(UT_ROM_STR("\x03"));
    ENDS("\nOK stopped\n> ");
}

UT_TEST(demo_keeps_color_as_it_was)
{
    UT_CHECK(demo_as_reference(UT_ROM_STR("set color on\r"), CONSOLE_FORMAT_TEXT, true,
                               2u * CONSOLE_DEMO_EVERY));
    UT_EQ(cio_con.p.color, 1);
}

/* After the demo, stopped by stop, Ctrl-C or reset, show is as before it. */
UT_TEST(the_demo_leaves_every_parameter_as_it_was)
{
    uint32_t before;
    cio_boot();
    cio_type(UT_ROM_STR(OTHERS "set format plot\rset color on\r"));
    cio_show();
    before = cio_cap.hash;
    cio_type(UT_ROM_STR("demo\r"));
    cio_polls(40);
    cio_type_raw(UT_ROM_STR("stop\r"));
    cio_show();
    UT_EQ(cio_cap.hash, before);
    cio_type(UT_ROM_STR("demo\r"));
    cio_polls(3);
    cio_type_raw(UT_ROM_STR("\x03"));
    cio_show();
    UT_EQ(cio_cap.hash, before);
    /* reset during the demo: the defaults, as reset when idle gives them */
    cio_type(UT_ROM_STR("reset\r"));
    cio_show();
    before = cio_cap.hash;
    cio_type(UT_ROM_STR(OTHERS "demo\r"));
    cio_type_raw(UT_ROM_STR("reset\r"));
    UT_CHECK(!cio_con.running);
    cio_show();
    UT_EQ(cio_cap.hash, before);
}

/* So a run after the demo is the person's own run, not the demo's. */
UT_TEST(run_after_the_demo_runs_the_parameters_set_before_it)
{
    cio_ref_t ref;
    cio_boot();
    cio_type(UT_ROM_STR(CIO_SMALL_SCA "set mcs 20\rset every 5\rdemo\r"));
    cio_polls(50);
    cio_type_raw(UT_ROM_STR("stop\r"));
    cio_clear();
    cio_type(UT_ROM_STR("run\r"));
    RUN_OUT();
    cio_ref_start(&ref);
    UT_CHECK(cio_small_reference(ENGINE_SEQUENTIAL, &ref.k.out));
    REF_WHOLE(&ref);
}

/* console_jam's rule with the demo's N, not the N that is set: with N = 79
 * set, 3N/4 is more than the demo's 25 particles. */
UT_TEST(the_demo_s_jam_follows_the_rule_with_the_demo_s_n)
{
    const sca_t *s = engine_sca_const(&cio_con.run.sca.e);
    unsigned t, on = 0, n, N = CONSOLE_DEMO_N;
    bool want = false;
    cio_boot();
    cio_type(UT_ROM_STR("set L 40\rset N 79\rdemo"));
    console_feed(&cio_con, '\r');
    for (t = 0; t < 3000u; t++) {
        console_poll(&cio_con);
        n = s->n_now;
        if (4u * n >= 3u * N) {
            on += !want;
            want = true;
        } else if (3u * n < N) {
            want = false;
        }
        if (console_jam(&cio_con) != want)
            UT_FAIL("the demo's jam must follow the rule with the demo's N");
    }
    UT_CHECK(on >= 1u);
    cio_type_raw(UT_ROM_STR("stop\r"));
}

UT_TEST(demo_takes_no_argument_and_is_busy_while_a_run_streams)
{
    cio_boot();
    REFUSED("demo now", cio_e2);
    REFUSED("Demo", cio_e1);
    cio_type(UT_ROM_STR("set mcs 0\rrun\r"));
    cio_clear();
    cio_type_raw(UT_ROM_STR("demo\r"));
    IS("demo\n" CONSOLE_ERR_REPLY(BUSY) "\n");
    UT_EQ(cio_con.running, CONSOLE_RUN); /* the run goes on */
    cio_type_raw(UT_ROM_STR("stop\r"));
}

static const ut_case_t cases[] = {
    UT_CASE(demo_in_text_format_streams_the_demo_s_view_lines_until_stop_whatever_was_set),
    UT_CASE(demo_in_view_csv_and_plot_format_streams_those_lines),
    UT_CASE(demo_keeps_color_as_it_was),
    UT_CASE(the_demo_leaves_every_parameter_as_it_was),
    UT_CASE(run_after_the_demo_runs_the_parameters_set_before_it),
    UT_CASE(the_demo_s_jam_follows_the_rule_with_the_demo_s_n),
    UT_CASE(demo_takes_no_argument_and_is_busy_while_a_run_streams),
};
UT_SUITE(suite_console_demo, "console_demo", cases);
