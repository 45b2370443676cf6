/* test_console_run.c - runs from the console: stats lines in text, csv and
 * plot, identical to report.h's and langevin.h's lines with a checksum, with
 * either engine; stop,
 * Ctrl-C, busy, reset during a run, output breaking into a typed command, and
 * run refusing a parameter set that makes no valid run. */
#include "base/aj_err.h"
#include "text/cksum.h"
#include "console_io.h"
#include "text/statfmt.h"

CIO_FILE();

static void small_sca(void)
{
    cio_boot();
    cio_type(UT_ROM_STR(CIO_SMALL_SCA "set mcs 20\rset every 5\r"));
    cio_clear();
}

UT_TEST(run_streams_stats_lines_then_the_end_line_then_ok_done)
{
    small_sca();
    cio_type(UT_ROM_STR("run\r"));
    RUN_OUT();
    HAS("run\nOK running\nt=5 J=");
    HAS("\nt=20 J=");
    HAS("\nend mcs=20 J=");
    ENDS("\nOK done\n> ");
    UT_EQ_INT(cio_checked_lines(), 5);
}

UT_TEST(text_lines_are_report_lines_with_a_checksum)
{
    cio_ref_t ref;
    small_sca();
    cio_type(UT_ROM_STR("run\r"));
    RUN_OUT();
    cio_ref_start(&ref);
    UT_CHECK(cio_small_reference(ENGINE_SEQUENTIAL, &ref.k.out));
    REF_WHOLE(&ref);
}

#ifndef ANTJAM_NO_RFREE
UT_TEST(rejection_free_runs_print_the_lines_of_that_engine_with_a_checksum)
{
    cio_ref_t ref;
    small_sca();
    RUN_WITH("set engine rejection-free\r");
    UT_EQ_INT(cio_checked_lines(), 5);
    cio_ref_start(&ref);
    UT_CHECK(cio_small_reference(ENGINE_RFREE, &ref.k.out));
    REF_WHOLE(&ref);
}
#endif

UT_TEST(csv_sends_a_header_then_rows_then_the_end_row_each_with_a_checksum)
{
    small_sca();
    RUN_WITH("set format csv\r");
    HAS("run\nOK running\nt,J,v,S,n*34D2\n5,");
    HAS("\n20,");
    HAS("\nend,");
    ENDS("\nOK done\n> ");
    UT_EQ_INT(cio_checked_lines(), 6);
}

UT_TEST(plot_sends_label_value_pairs_without_checksum_or_end_row)
{
    small_sca();
    RUN_WITH("set format plot\r");
    HAS("run\nOK running\nJx1000:");
    HAS(" vx100:");
    HAS(" S:");
    HAS(" n:");
    HAS_NOT("*");
    HAS_NOT("end");
    ENDS("\nOK done\n> ");
}

/* The plot line that the text stats line at s (to its '*') becomes, into
 * out: each field but t as "key:value", J with its decimal point moved 3
 * places (Jx1000), v 2 places (vx100), leading zeros dropped ("0.0625" is
 * "62.5"). Returns where the next line starts. */
static const char *plot_of(const char *s, char *out)
{
    bool first = true;
    while (*s != ' ')
        s++; /* past t=.. */
    while (*s == ' ') {
        char key = s[1], digits[24] = {0};
        unsigned k = key == 'J' ? 3u : key == 'v' ? 2u : 0u, n = 0, point = 0, i;
        for (s += 3; *s != ' ' && *s != '*'; s++) { /* past " J=" */
            if (*s == '.')
                point = n;
            else
                digits[n++] = *s;
        }
        point += k;
        if (!first)
            *out++ = ' ';
        first = false;
        *out++ = key;
        if (k) {
            *out++ = 'x';
            *out++ = '1';
            for (i = 0; i < k; i++)
                *out++ = '0';
        }
        *out++ = ':';
        for (i = 0; i + 1u < point && digits[i] == '0'; i++)
            ;
        for (; i < n; i++) {
            if (i == point)
                *out++ = '.';
            *out++ = digits[i];
        }
    }
    *out = '\0';
    while (*s != '\n')
        s++;
    return s + 1;
}

/* The next text stats line ("t=...") from the line at s on, or NULL. */
static const char *next_stats_line(const char *s)
{
    while (*s != '\0') {
        if (s[0] == 't' && s[1] == '=')
            return s;
        while (*s != '\0' && *s++ != '\n')
            ;
    }
    return 0;
}

static char text_run[CIO_CAP];

/* The run that the ROM string sets types in, in text format and then in
 * plot format: whether each plot line is its text line's plot_of, and
 * nothing else is there but the head and OK done. */
static bool plot_lines_are_the_text_lines_scaled(const char *sets)
{
    char want[72];
    const char *t = text_run;
    unsigned i, j, lines = 0;
    cio_boot();
    cio_type(sets);
    cio_clear();
    cio_type(UT_ROM_STR("run\r"));
    if (!cio_run_out())
        return false;
    for (i = 0; i <= cio_cap.n; i++)
        text_run[i] = cio_cap.buf[i];
    cio_type(UT_ROM_STR("set format plot\r"));
    cio_clear();
    cio_type(UT_ROM_STR("run\r"));
    if (!cio_run_out())
        return false;
    i = 15; /* "run\nOK running\n" */
    while ((t = next_stats_line(t)) != 0) {
        t = plot_of(t, want);
        for (j = 0; want[j] != '\0'; j++, i++)
            if (i >= cio_cap.n || cio_cap.buf[i] != want[j])
                return false;
        if (i >= cio_cap.n || cio_cap.buf[i++] != '\n')
            return false;
        lines++;
    }
    return lines > 0 && i + 10u == cio_cap.total; /* then "OK done\n> " */
}

UT_TEST(plot_lines_hold_the_text_lines_digits_with_j_times_1000_and_v_times_100)
{
    UT_CHECK(plot_lines_are_the_text_lines_scaled(UT_ROM_STR(CIO_SMALL_SCA "set mcs 20\rset every 5\r")));
    /* J of 0.5 and of none, v above 1 (v=1.5000 is vx100:150.00) */
    UT_CHECK(plot_lines_are_the_text_lines_scaled(
        UT_ROM_STR("set L 6\rset N 3\rset Q 1\rset q 1\rset seed 2\rset mcs 8\rset every 2\r")));
#ifndef ANTJAM_NO_LANGEVIN
    /* the Langevin model's n and J (n:5.53 Jx1000:12.3) */
    UT_CHECK(plot_lines_are_the_text_lines_scaled(
        UT_ROM_STR("set model langevin\rset L 20\rset N 6\rset mcs 60\rset every 20\r")));
#endif
}

/* small_sca's run with mcs 0 (until it is stopped) started, polled n times
 * after the poll that follows run's CR, and the output cleared. */
static void endless_run(unsigned n)
{
    small_sca();
    cio_type(UT_ROM_STR("set mcs 0\rrun\r"));
    cio_polls(n);
    cio_clear();
}

UT_TEST(stop_ends_a_run_between_two_mcs_with_its_end_line)
{
    endless_run(2); /* with the poll after the CR: 3 MCS */
    cio_type_raw(UT_ROM_STR("stop\r"));
    HAS("stop\nend mcs=3 J=");
    ENDS("\nOK stopped\n> ");
    UT_EQ_INT(cio_checked_lines(), 1);
    UT_CHECK(!console_poll(&cio_con));
}

UT_TEST(ctrl_c_stops_a_run_at_once_and_drops_the_line_being_typed)
{
    endless_run(6);
    cio_type_raw(UT_ROM_STR("sta\x03"));
    HAS("sta\nend mcs=7 J=");
    ENDS("\nOK stopped\n> ");
    EXPECT("status\r", "status\nstate=idle\nOK\n> ");
}

UT_TEST(while_running_only_stop_status_and_reset_are_accepted)
{
    endless_run(3);
    cio_type_raw(UT_ROM_STR("status\r"));
    IS("status\nstate=running t=4\nOK\n");
    cio_clear();
    cio_type_raw(UT_ROM_STR("set f 0.9\rshow\rrun\rhelp\r"));
    IS("set f 0.9\n" CONSOLE_ERR_REPLY(BUSY) "\nshow\n" CONSOLE_ERR_REPLY(BUSY) "\n"
                               "run\n" CONSOLE_ERR_REPLY(BUSY) "\nhelp\n" CONSOLE_ERR_REPLY(BUSY) "\n");
    cio_clear();
    cio_type_raw(UT_ROM_STR("nonsense\r"));
    IS("nonsense\n" CONSOLE_ERR_REPLY(COMMAND) "\n");
    cio_type_raw(UT_ROM_STR("stop\r"));
    UT_EQ(cio_con.p.f, RNG_PROB_ONE / 10u + 1u); /* the busy set changed nothing */
}

UT_TEST(a_half_typed_command_moves_below_a_stats_line_and_is_shown_again)
{
    small_sca();
    cio_type(UT_ROM_STR("run\r"));
    cio_clear();
    cio_type_raw(UT_ROM_STR("sta"));
    cio_polls(4); /* t = 5: a stats line */
    HAS("sta\nt=5 J=");
    ENDS("\nsta");
    UT_EQ_INT(cio_checked_lines(), 1);
    cio_clear();
    cio_type_raw(UT_ROM_STR("tus\r"));
    IS("tus\nstate=running t=5\nOK\n");
    RUN_OUT();
}

UT_TEST(reset_during_a_run_ends_it_with_its_end_line)
{
    endless_run(0);
    cio_type_raw(UT_ROM_STR("reset\r"));
    HAS("reset\nend mcs=1 J=");
    ENDS("\nOK\n> ");
    UT_CHECK(!console_poll(&cio_con));
    UT_EQ(cio_con.p.mcs, 10000u);
}

/* N against L is checked at set (test_console_set.c); what only the whole
 * set decides, init pbc's N and L, is checked at run. */
UT_TEST(run_checks_the_whole_set_first_and_says_why_it_will_not_start)
{
    cio_boot();
    cio_type(UT_ROM_STR("set L 20\rset N 7\rset init pbc\r"));
    REFUSED_RUN(AJ_ERR_PBC_N);
    cio_type(UT_ROM_STR("set N 8\r"));
    REFUSED_RUN(AJ_ERR_PBC_L);
    EXPECT("status\r", "status\nstate=idle\nOK\n> ");
    RUN_WITH("set L 14\rset N 8\rset init pbc\rset mcs 3\rset every 3\r");
    ENDS("\nOK done\n> ");
}

#ifndef ANTJAM_NO_LANGEVIN
static langevin_t lref;

UT_TEST(langevin_runs_print_the_lines_of_langevin_report_with_a_checksum)
{
    cio_ref_t ref;
    langevin_params_t p;
    langevin_report_t r;
    unsigned n;
    cio_boot();
    RUN_WITH("set model langevin\rset L 20\rset N 6\rset mcs 40\rset every 20\r"
             "set Gamma 0.5\rset seed 2\r");
    UT_EQ_INT(cio_checked_lines(), 3);
    cio_ref_start(&ref);
    langevin_params_default(&p);
    p.model.L = 20;
    p.model.N = FX_INT(6);
    p.gamma = FX_ONE / 2;
    p.seed = 2;
    UT_EQ_INT(langevin_init(&lref, &p), AJ_OK);
    langevin_report_start(&r, &lref);
    for (n = 0; n < 2u; n++) {
        langevin_run(&lref, 20);
        langevin_report_line(&r, &lref, &ref.k.out);
    }
    langevin_report_summary(&lref, &ref.k.out);
    REF_WHOLE(&ref);
}

UT_TEST(langevin_csv_has_its_own_header_and_stop_works_between_steps)
{
    cio_boot();
    cio_type(UT_ROM_STR("set model langevin\rset L 20\rset N 6\rset mcs 0\rset every 20\r"
                    "set format csv\r"));
    cio_clear();
    cio_type(UT_ROM_STR("run\r"));
    cio_polls(2); /* 16 + 4 + 16 steps: one row */
    cio_type_raw(UT_ROM_STR("stop\r"));
    HAS("run\nOK running\nt,n,J*D79F\n20,");
    HAS("\nend,");
    ENDS("\nOK stopped\n> ");
    UT_EQ_INT(cio_checked_lines(), 3);
}

/* The Langevin model has the SCA's bound, N below 2L (AJ_ERR_RED_N at run):
 * a set that breaks it is refused at once, as for the SCA. */
UT_TEST(langevin_sets_refuse_an_l_that_leaves_n_outside_1_to_2l_minus_1)
{
    cio_boot();
    cio_type(UT_ROM_STR("set model langevin\rset L 10\rset N 19\r"));
    REFUSED_WHY("set L 5", AJ_ERR_N);
    UT_EQ(cio_con.p.L, 10u);
    RUN_WITH("set mcs 20\rset every 20\r");
    ENDS("\nOK done\n> ");
}

#else
UT_TEST(a_console_without_langevin_refuses_that_model)
{
    cio_boot();
    REFUSED("set model langevin", UT_ROM_STR(CONSOLE_ERR_REPLY(RANGE) ": sca"));
}

#endif

static const ut_case_t cases[] = {
    UT_CASE(run_streams_stats_lines_then_the_end_line_then_ok_done),
    UT_CASE(text_lines_are_report_lines_with_a_checksum),
#ifndef ANTJAM_NO_RFREE
    UT_CASE(rejection_free_runs_print_the_lines_of_that_engine_with_a_checksum),
#endif
    UT_CASE(csv_sends_a_header_then_rows_then_the_end_row_each_with_a_checksum),
    UT_CASE(plot_sends_label_value_pairs_without_checksum_or_end_row),
    UT_CASE(plot_lines_hold_the_text_lines_digits_with_j_times_1000_and_v_times_100),
    UT_CASE(stop_ends_a_run_between_two_mcs_with_its_end_line),
    UT_CASE(ctrl_c_stops_a_run_at_once_and_drops_the_line_being_typed),
    UT_CASE(while_running_only_stop_status_and_reset_are_accepted),
    UT_CASE(a_half_typed_command_moves_below_a_stats_line_and_is_shown_again),
    UT_CASE(reset_during_a_run_ends_it_with_its_end_line),
    UT_CASE(run_checks_the_whole_set_first_and_says_why_it_will_not_start),
#ifndef ANTJAM_NO_LANGEVIN
    UT_CASE(langevin_runs_print_the_lines_of_langevin_report_with_a_checksum),
    UT_CASE(langevin_csv_has_its_own_header_and_stop_works_between_steps),
    UT_CASE(langevin_sets_refuse_an_l_that_leaves_n_outside_1_to_2l_minus_1),
#else
    UT_CASE(a_console_without_langevin_refuses_that_model),
#endif
};
UT_SUITE(suite_console_run, "console_run", cases);
