/* test_console.c - the serial console of docs/protocol.md, byte by byte: the
 * banner, echo and line editing, line ends, unprintable bytes and garbage,
 * the line limit, the commands and their argument counts, and the checksum.
 * (test_console_set.c: the parameters; test_console_run.c: runs.) */
#include "base/aj_err.h"
#include "text/cksum.h"
#include "console_io.h"

CIO_FILE();

UT_TEST(the_banner_names_the_board_and_the_protocol_then_the_prompt)
{
    static console_board_t b; /* the console keeps a pointer to it */
    static const char name[] ANTJAM_ROM = "test";
    b.name = name;
    b.clock_hz = 16000000u;
    b.rx_lost = 0;
    cio_clear();
    console_init(&cio_con, &cio_out, &b);
    HAS("antjam " ANTJAM_VERSION " board=test clock=16000000 max_l=");
    ENDS(" protocol=2\n> ");
}

UT_TEST(an_empty_line_when_idle_brings_the_banner_back_then_the_prompt)
{
    cio_boot();
    cio_clear();
    cio_type(UT_ROM_STR("\r"));
    HAS("\nantjam " ANTJAM_VERSION " board=test clock=1 max_l=");
    ENDS(" protocol=2\n> ");
    UT_EQ(cio_cap.buf[0], '\n'); /* the echo of the line end comes first */
    EXPECT("\n", ""); /* the LF of that CR */
    cio_clear();
    cio_type(UT_ROM_STR("\n"));
    HAS("\nantjam " ANTJAM_VERSION " board=test");
    /* Spaces make a line that is not empty: just the prompt. */
    EXPECT("   \r", "   \n> ");
}

static uint32_t lost_seven(void)
{
    return 7u;
}

UT_TEST(status_shows_the_bytes_the_board_lost_when_it_counts_them)
{
    static console_board_t b;
    static const char name[] ANTJAM_ROM = "test";
    b.name = name;
    b.clock_hz = 1u;
    b.rx_lost = lost_seven;
    console_init(&cio_con, &cio_out, &b);
    EXPECT("status\r", "status\nstate=idle rx_lost=7\nOK\n> ");
    cio_boot(); /* a board that does not count them: no field */
    EXPECT("status\r", "status\nstate=idle\nOK\n> ");
}

UT_TEST(each_printable_byte_is_echoed_and_the_line_end_is_a_newline)
{
    cio_boot();
    EXPECT("stat", "stat");
    EXPECT("us\r", "us\nstate=idle\nOK\n> ");
}

UT_TEST(backspace_and_del_erase_the_last_character)
{
    cio_boot();
    EXPECT("statuz\bs\r", "statuz\b \bs\nstate=idle\nOK\n> ");
    EXPECT("statux\x7f" "s\r", "statux\b \bs\nstate=idle\nOK\n> ");
    EXPECT("\b\x7f", ""); /* nothing to erase: nothing sent */
}

UT_TEST(cr_lf_and_crlf_each_end_one_line)
{
    cio_boot();
    EXPECT("status\r\n", "status\nstate=idle\nOK\n> ");
    EXPECT("status\n", "status\nstate=idle\nOK\n> ");
    EXPECT("stop\rstop\r", "stop\nOK\n> stop\nOK\n> ");
}

UT_TEST(words_may_be_separated_by_several_spaces)
{
    cio_boot();
    EXPECT("  set   f  0.5 \r", "  set   f  0.5 \nOK\n> ");
}

UT_TEST(bytes_that_are_not_printable_are_not_echoed_and_make_the_line_invalid)
{
    cio_boot();
    EXPECT("sta\x01tus\r", "status\n" CONSOLE_ERR_REPLY(NUMBER) "\n> ");
    EXPECT("\xff\xfe\x80\x1b[A\r", "[A\n" CONSOLE_ERR_REPLY(NUMBER) "\n> ");
    EXPECT("\t\r", "\n" CONSOLE_ERR_REPLY(NUMBER) "\n> ");
    /* A NUL too (it cannot sit in a C string, so it is fed on its own). */
    cio_clear();
    cio_type(UT_ROM_STR("sta"));
    console_feed(&cio_con, 0);
    cio_type(UT_ROM_STR("tus\r"));
    IS("status\n" CONSOLE_ERR_REPLY(NUMBER) "\n> ");
    /* The next line is a line like any other. */
    EXPECT("status\r", "status\nstate=idle\nOK\n> ");
}

UT_TEST(binary_garbage_gets_errors_and_the_console_still_answers)
{
    uint16_t i;
    uint32_t x = 12345u;
    cio_boot();
    for (i = 0; i < 3000u; i++) {
        x = x * 1103515245u + 12345u;
        console_feed(&cio_con, (int)((x >> 16) & 0xFFu));
        console_poll(&cio_con);
    }
    console_feed(&cio_con, 3); /* stop whatever it may have started */
    EXPECT("reset\r", "reset\nOK\n> ");
    EXPECT("status\r", "status\nstate=idle\nOK\n> ");
}

UT_TEST(a_line_of_63_characters_is_kept_and_one_of_64_is_discarded_with_err_6)
{
    unsigned i;
    cio_boot();
    /* "set seed " and 54 digits: 63 characters, parsed (and too big). */
    cio_clear();
    cio_type(UT_ROM_STR("set seed "));
    for (i = 0; i < 54u; i++)
        console_feed(&cio_con, '1');
    cio_type(UT_ROM_STR("\r"));
    ENDS("11\n" CONSOLE_ERR_REPLY(RANGE) "\n> ");
    /* the echo, its line end, the reply, its line end, the prompt */
    UT_EQ(cio_cap.total, 63u + 1u + (sizeof CONSOLE_ERR_REPLY(RANGE) - 1u) + 1u + 2u);
    /* 64 characters: the 64th is neither stored nor echoed. */
    cio_clear();
    for (i = 0; i < 200u; i++)
        console_feed(&cio_con, 'x');
    UT_EQ(cio_cap.total, 63u);
    cio_type(UT_ROM_STR("\r"));
    ENDS("xxx\n" CONSOLE_ERR_REPLY(LONG) "\n> ");
    /* Backspace cannot revive a discarded line. */
    cio_clear();
    for (i = 0; i < 70u; i++)
        console_feed(&cio_con, 'x');
    cio_type(UT_ROM_STR("\b\b\b\b\b\b\b\b\r"));
    ENDS("xxx\n" CONSOLE_ERR_REPLY(LONG) "\n> ");
    EXPECT("status\r", "status\nstate=idle\nOK\n> ");
}

UT_TEST(unknown_commands_get_err_1_and_commands_are_lowercase)
{
    cio_boot();
    REFUSED("foo", cio_e1);
    REFUSED("HELP", cio_e1);
    REFUSED("runrun", cio_e1);
}

UT_TEST(a_wrong_number_of_arguments_gets_err_2)
{
    cio_boot();
    REFUSED("set", cio_e2);
    REFUSED("set f", cio_e2);
    REFUSED("set f 1 2", cio_e2);
    REFUSED("set a b c d e", cio_e2);
    REFUSED("run now", cio_e2);
    REFUSED("help me now", cio_e2);
    REFUSED("show x", cio_e2);
    REFUSED("stop x", cio_e2);
    REFUSED("status x", cio_e2);
    REFUSED("reset x", cio_e2);
}

UT_TEST(help_lists_every_command_then_ok)
{
    cio_boot();
    cio_clear();
    cio_type(UT_ROM_STR("help\r"));
    /* every command (ANTJAM_TERSE_HELP: the words alone, on one line) */
#ifdef ANTJAM_TERSE_HELP
    HAS("help [name] ");
#else
    HAS("help <name> ");
#endif
    HAS("show ");
    HAS("set <name> <value>");
    HAS("stop ");
    HAS("status ");
    HAS("reset ");
    HAS("demo");
    ENDS("Gamma dt format color\nOK\n> ");
}

UT_TEST(show_lists_every_parameter_with_its_default)
{
    cio_boot();
    cio_show();
    HAS("show\nmodel=sca\nL=");
    HAS("\nrho=0.075\nf=0\nQ=0.95\nq=0.25\nseed=1\nmcs=10000\n"
                                "every=100\ninit=random\nengine=sequential\nGamma=0.245\ndt=1\n"
                                "format=text\ncolor=off\nOK\n> ");
    UT_EQ(cio_con.p.L, ANTJAM_MAX_L < 500 ? ANTJAM_MAX_L : 500);
    UT_EQ(cio_con.p.N, (cio_con.p.L * 150u + 500u) / 1000u);
}

UT_TEST(stop_and_ctrl_c_when_idle_just_say_ok)
{
    cio_boot();
    EXPECT("stop\r", "stop\nOK\n> ");
    EXPECT("sho\x03", "sho\nOK\n> "); /* the line typed so far is dropped */
    EXPECT("status\r", "status\nstate=idle\nOK\n> ");
}

UT_TEST(the_checksum_is_the_crc16_of_the_line_in_four_uppercase_hex_digits)
{
    cksum_t k;
    static const char doc[] = "t=200 J=0.1000 v=0.9360 S=2.80 n=4.9*CC29";
    cio_clear();
    cksum_init(&k, &cio_out);
    fmt_str_rom(&k.out, UT_ROM_STR("t=200 J=0.1000 v=0.9360 S=2.80 n=4.9\nabc\n\n"));
    IS("t=200 J=0.1000 v=0.9360 S=2.80 n=4.9*CC29\nabc*514A\n*FFFF\n");
    UT_CHECK(cksum_line_ok(doc, sizeof doc - 1u));
    UT_CHECK(!cksum_line_ok(doc, sizeof doc - 2u));
    UT_CHECK(!cksum_line_ok("*FFF", 4) && cksum_line_ok("*FFFF", 5));
    UT_CHECK(cksum_line_ok("abc*514A", 8));
    UT_CHECK(!cksum_line_ok("abd*514A", 8) && cksum_line_ok("abd*21AD", 8)); /* one byte */
    UT_CHECK(!cksum_line_ok("bac*514A", 8)); /* two bytes swapped */
    UT_CHECK(!cksum_line_ok("abc*514a", 8) && cksum_line_ok("J*087E", 6) &&
             !cksum_line_ok("J*087e", 6));
    UT_CHECK(!cksum_line_ok("abc*60", 6)); /* version 1's XOR is no CRC */
    /* CRC-16/CCITT-FALSE's check value, and a csv end row's */
    UT_EQ(cksum_crc("123456789", 9), 0x29B1);
    UT_EQ(cksum_crc("end,0.075000,0.766333,2.7855,5.170", 34), 0x47D0);
}

/* The one place the tests spell the replies out, as the protocol's table
 * does (the same in versions 1 and 2) and its readers rely on; elsewhere they are CONSOLE_ERR_REPLY, the
 * console's own. */
UT_TEST(the_error_replies_are_spelled_as_the_protocol_says)
{
    unsigned i;
    cio_boot();
    EXPECT("foo\r", "foo\nERR 1 unknown command\n> ");
    EXPECT("run now\r", "run now\nERR 2 wrong number of arguments\n> ");
    EXPECT("set foo 1\r", "set foo 1\nERR 3 unknown parameter\n> ");
    EXPECT("set f x\r", "set f x\nERR 4 invalid number\n> ");
    EXPECT("set f 2\r", "set f 2\nERR 5 out of range\n> ");
    cio_clear();
    for (i = 0; i < 64u; i++)
        console_feed(&cio_con, 'x');
    cio_type(UT_ROM_STR("\r"));
    ENDS("x\nERR 6 line too long\n> ");
    cio_clear();
    cio_type(UT_ROM_STR("set L 2\r")); /* N = round(0.075 * 4) = 0 */
    HAS("set L 2\nERR 8 ");
    cio_type(UT_ROM_STR("set init pbc\r")); /* N = 75 is odd */
    cio_clear();
    cio_type(UT_ROM_STR("run\r"));
    HAS("run\nERR 8 ");
    cio_type(UT_ROM_STR("reset\rset L 16\rset mcs 0\rrun\r"));
    cio_clear();
    cio_type_raw(UT_ROM_STR("help\r"));
    IS("help\nERR 7 busy\n");
    console_feed(&cio_con, 3);
}

static const ut_case_t cases[] = {
    UT_CASE(the_banner_names_the_board_and_the_protocol_then_the_prompt),
    UT_CASE(an_empty_line_when_idle_brings_the_banner_back_then_the_prompt),
    UT_CASE(status_shows_the_bytes_the_board_lost_when_it_counts_them),
    UT_CASE(each_printable_byte_is_echoed_and_the_line_end_is_a_newline),
    UT_CASE(backspace_and_del_erase_the_last_character),
    UT_CASE(cr_lf_and_crlf_each_end_one_line),
    UT_CASE(words_may_be_separated_by_several_spaces),
    UT_CASE(bytes_that_are_not_printable_are_not_echoed_and_make_the_line_invalid),
    UT_CASE(binary_garbage_gets_errors_and_the_console_still_answers),
    UT_CASE(a_line_of_63_characters_is_kept_and_one_of_64_is_discarded_with_err_6),
    UT_CASE(unknown_commands_get_err_1_and_commands_are_lowercase),
    UT_CASE(a_wrong_number_of_arguments_gets_err_2),
    UT_CASE(help_lists_every_command_then_ok),
    UT_CASE(show_lists_every_parameter_with_its_default),
    UT_CASE(stop_and_ctrl_c_when_idle_just_say_ok),
    UT_CASE(the_checksum_is_the_crc16_of_the_line_in_four_uppercase_hex_digits),
    UT_CASE(the_error_replies_are_spelled_as_the_protocol_says),
};
UT_SUITE(suite_console, "console", cases);
