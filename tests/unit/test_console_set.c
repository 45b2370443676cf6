/* test_console_set.c - the console's parameters: set and show, rho and N,
 * the engines of the build, every kind of bad value refused with its code, a
 * refused set changing nothing, reset. */
#include "base/aj_err.h"
#include "text/cksum.h"
#include "console_io.h"

CIO_FILE();

UT_TEST(set_stores_each_parameter_as_show_then_shows_it)
{
    cio_boot();
    EXPECT("set f 0.3\r", "set f 0.3\nOK\n> ");
    EXPECT("set Q .5\r", "set Q .5\nOK\n> ");
    EXPECT("set q 1e-1\r", "set q 1e-1\nOK\n> ");
    EXPECT("set seed 9999999999999999999\r", "set seed 9999999999999999999\nOK\n> ");
    EXPECT("set mcs 1e10\r", "set mcs 1e10\nOK\n> ");
    EXPECT("set every 250\r", "set every 250\nOK\n> ");
    EXPECT("set init pbc\r", "set init pbc\nOK\n> ");
    EXPECT("set engine sequential\r", "set engine sequential\nOK\n> ");
    EXPECT("set Gamma 0.001\r", "set Gamma 0.001\nOK\n> ");
    EXPECT("set dt 0.5\r", "set dt 0.5\nOK\n> ");
    EXPECT("set format csv\r", "set format csv\nOK\n> ");
    EXPECT("set color on\r", "set color on\nOK\n> ");
    EXPECT("set L 10\r", "set L 10\nOK\n> ");
    cio_show();
    HAS("\nL=10\nN=2\nrho=0.075\nf=0.3\nQ=0.5\nq=0.1\n"
                                "seed=9999999999999999999\nmcs=10000000000\nevery=250\n"
                                "init=pbc\nengine=sequential\nGamma=0.001\ndt=0.5\n"
                                "format=csv\ncolor=on\nOK\n");
}

#ifndef ANTJAM_NO_RFREE
UT_TEST(set_engine_takes_rejection_free_and_sequential_and_show_lists_it)
{
    cio_boot();
    EXPECT("set engine rejection-free\r", "set engine rejection-free\nOK\n> ");
    UT_EQ(cio_con.p.engine, ENGINE_RFREE);
    cio_show();
    HAS("\ninit=random\nengine=rejection-free\nGamma=0.245\n");
    EXPECT("set engine sequential\r", "set engine sequential\nOK\n> ");
    UT_EQ(cio_con.p.engine, ENGINE_SEQUENTIAL);
}
#else
UT_TEST(a_console_without_the_rejection_free_engine_refuses_it_and_keeps_sequential)
{
    uint32_t before;
    cio_boot();
    cio_show();
    HAS("\ninit=random\nengine=sequential\nGamma=0.245\n");
    before = cio_cap.hash;
    REFUSED("set engine rejection-free", UT_ROM_STR(CONSOLE_ERR_REPLY(RANGE) ": sequential"));
    UT_EQ(cio_con.p.engine, ENGINE_SEQUENTIAL);
    cio_show();
    UT_EQ(cio_cap.hash, before);
    EXPECT("set engine sequential\r", "set engine sequential\nOK\n> ");
}
#endif

UT_TEST(rho_sets_n_from_l_and_n_follows_l_until_n_is_set)
{
    cio_boot();
    EXPECT("set L 50\r", "set L 50\nOK\n> ");
    UT_EQ(cio_con.p.N, 8); /* round(0.075 * 100) = 7.5 -> 8 */
    EXPECT("set rho 0.2\r", "set rho 0.2\nOK\n> ");
    UT_EQ(cio_con.p.N, 20);
    EXPECT("set L 20\r", "set L 20\nOK\n> ");
    UT_EQ(cio_con.p.N, 8);
    EXPECT("set N 7\r", "set N 7\nOK\n> ");
    EXPECT("set L 30\r", "set L 30\nOK\n> ");
    UT_EQ(cio_con.p.N, 7);
    cio_show();
    HAS("\nL=30\nN=7\nrho=0.116667\n");
}

UT_TEST(invalid_numbers_get_err_4)
{
    cio_boot();
    REFUSED("set f abc", cio_e4);
    REFUSED("set f nan", cio_e4);
    REFUSED("set f inf", cio_e4);
    REFUSED("set L 0x10", cio_e4);
    REFUSED("set L +5", cio_e4);
    REFUSED("set L 1e", cio_e4);
    REFUSED("set L 1,5", cio_e4);
    REFUSED("set seed 5x", cio_e4);
    REFUSED("set Gamma .", cio_e4);
    REFUSED("set rho --1", cio_e4);
}

UT_TEST(values_out_of_range_get_err_5)
{
    cio_boot();
    REFUSED("set f -0.1", cio_e5);
    REFUSED("set f 1.5", cio_e5);
    REFUSED("set Q 1e999", cio_e5);
    REFUSED("set L 1e999", cio_e5);
    REFUSED("set L 1", cio_e5);
    REFUSED("set L 2.5", cio_e5);
    REFUSED("set L 32768", cio_e5);
    REFUSED("set N 0", cio_e5);
    REFUSED("set N -3", cio_e5);
    REFUSED("set rho 0", cio_e5);
    REFUSED("set rho 1", cio_e5);
    REFUSED("set seed 1e19", cio_e5);
    REFUSED("set mcs 1e11", cio_e5);
    REFUSED("set every 0", cio_e5);
    REFUSED("set Gamma 0.0009", cio_e5);
    REFUSED("set Gamma 1000.1", cio_e5);
    REFUSED("set dt 0", cio_e5);
    REFUSED("set dt 100.5", cio_e5);
}

#define E5(words) UT_ROM_STR(CONSOLE_ERR_REPLY(RANGE) ": " words)

UT_TEST(a_word_a_parameter_does_not_take_gets_err_5_with_the_words_it_takes)
{
    cio_boot();
    REFUSED("set model ising", E5(MODELS));
    REFUSED("set init full", E5("random|pbc"));
    REFUSED("set engine fast", E5(ENGINES));
    REFUSED("set engine Sequential", E5(ENGINES));
    REFUSED("set engine rejection", E5(ENGINES));
    REFUSED("set engine rejection-freex", E5(ENGINES));
    REFUSED("set format json", E5("text|csv|plot|view"));
    REFUSED("set format TEXT", E5("text|csv|plot|view"));
    REFUSED("set format View", E5("text|csv|plot|view"));
    REFUSED("set color 1", E5("off|on"));
    REFUSED("set color ON", E5("off|on"));
    REFUSED("set color yes", E5("off|on"));
}

/* The console's engine words are engine.h's names, in the order of
 * engine_kind_t, of the engines this build has. */
UT_TEST(the_engine_words_are_the_names_engine_h_gives_the_engines_of_the_build)
{
    cio_cmp_t m = {0, false};
    aj_out_t mo = {cio_cmp_put, &m};
    unsigned k, n = 0;
    cio_boot();
    cio_clear();
    cio_type(UT_ROM_STR("set engine x\r"));
    fmt_str_rom(&mo, UT_ROM_STR("set engine x\n" CONSOLE_ERR_REPLY(RANGE) ": "));
    for (k = 0; k < ENGINE_KINDS; k++) {
        if (!engine_available((engine_kind_t)k))
            continue;
        if (n++)
            fmt_char(&mo, '|');
        fmt_str_rom(&mo, engine_name((engine_kind_t)k));
    }
    fmt_str_rom(&mo, UT_ROM_STR("\n> "));
    UT_CHECK(!m.bad && m.pos == cio_cap.total);
    for (k = 0; k < ENGINE_KINDS; k++) {
        if (!engine_available((engine_kind_t)k))
            continue;
        cio_type(UT_ROM_STR("set engine "));
        cio_type(engine_name((engine_kind_t)k));
        cio_clear();
        cio_type(UT_ROM_STR("\r"));
        IS("\nOK\n> ");
        UT_EQ(cio_con.p.engine, k);
    }
}

UT_TEST(a_value_just_above_a_range_s_top_gets_err_5_though_it_rounds_into_it)
{
    cio_boot();
    REFUSED("set Q 1.0000000004", cio_e5);
    REFUSED("set f 1.0000000004", cio_e5);
    REFUSED("set Gamma 1000.0000000004", cio_e5);
    REFUSED("set dt 100.0000000004", cio_e5);
}

UT_TEST(n_beyond_2l_minus_1_is_out_of_range)
{
    cio_boot();
    EXPECT("set L 10\r", "set L 10\nOK\n> ");
    REFUSED("set N 20", cio_e5);
    EXPECT("set N 19\r", "set N 19\nOK\n> ");
}

/* N, L and rho are checked together at set, not only at run: a set that
 * would leave N outside 1 .. 2L-1 gets ERR 8 with the reason and changes
 * nothing (show stays the same). */
UT_TEST(a_set_of_l_or_rho_that_would_leave_n_outside_1_to_2l_minus_1_gets_err_8)
{
    uint32_t before;
    cio_boot();
    cio_type(UT_ROM_STR("set L 40\rset N 60\r"));
    cio_show();
    before = cio_cap.hash;
    REFUSED_WHY("set L 10", AJ_ERR_N); /* N = 60 stays: 2L - 1 = 19 */
    REFUSED_WHY("set L 30", AJ_ERR_N); /* 59 */
    cio_show();
    UT_EQ(cio_con.p.L, 40u);
    UT_EQ(cio_con.p.N, 60u);
    UT_EQ(cio_cap.hash, before);
    EXPECT("set L 31\r", "set L 31\nOK\n> "); /* 61 */
    UT_EQ(cio_con.p.N, 60u);
    /* rho set last: N = round(rho * 2L) must be in 1 .. 2L-1 too */
    cio_type(UT_ROM_STR("reset\rset L 50\r"));
    REFUSED_WHY("set rho 0.004", AJ_ERR_N); /* round(0.4) = 0 */
    REFUSED_WHY("set rho 0.996", AJ_ERR_N); /* round(99.6) = 100 = 2L */
    UT_EQ(cio_con.p.N, 8u);
    EXPECT("set rho 0.005\r", "set rho 0.005\nOK\n> "); /* round(0.5) = 1 */
    UT_EQ(cio_con.p.N, 1u);
    EXPECT("set rho 0.994\r", "set rho 0.994\nOK\n> "); /* round(99.4) = 99 */
    UT_EQ(cio_con.p.N, 99u);
    cio_type(UT_ROM_STR("set rho 0.075\r"));
    REFUSED_WHY("set L 3", AJ_ERR_N); /* round(0.45) = 0 */
    REFUSED_WHY("set L 2", AJ_ERR_N);
    UT_EQ(cio_con.p.L, 50u);
    EXPECT("set L 4\r", "set L 4\nOK\n> "); /* round(0.6) = 1 */
    cio_show();
    HAS("\nL=4\nN=1\nrho=0.075\n");
}

UT_TEST(unknown_parameter_names_get_err_3_and_names_are_case_sensitive)
{
    cio_boot();
    REFUSED("set foo 1", cio_e3);
    REFUSED("set l 10", cio_e3);
    REFUSED("set gamma 1", cio_e3);
    REFUSED("set F 0", cio_e3);
}

UT_TEST(a_refused_set_changes_nothing)
{
    uint32_t before;
    cio_boot();
    cio_show();
    before = cio_cap.hash;
    cio_type(UT_ROM_STR("set f -0.1\rset f abc\rset L 1\rset L 0x10\rset N 0\rset rho 1\r"
                    "set every 0\rset seed 1e19\rset Gamma 0\rset dt 0\rset model x\r"
                    "set init x\rset format x\rset foo 1\rset mcs -1\rset Q 2\rset q nan\r"
                    "set engine x\rset engine sequentia\rset color x\rset color\r"));
    cio_show();
    UT_EQ(cio_cap.hash, before);
}

UT_TEST(reset_brings_every_parameter_back_to_its_default)
{
    uint32_t before;
    cio_boot();
    cio_show();
    before = cio_cap.hash;
    cio_type(UT_ROM_STR("set f 0.3\rset L 20\rset N 3\rset format view\rset seed 5\rset dt 2\r"
                        "set color on\r"
                        "set engine rejection-free\r")); /* refused where not built */
    EXPECT("reset\r", "reset\nOK\n> ");
    cio_show();
    UT_EQ(cio_cap.hash, before);
}

static const ut_case_t cases[] = {
    UT_CASE(set_stores_each_parameter_as_show_then_shows_it),
#ifndef ANTJAM_NO_RFREE
    UT_CASE(set_engine_takes_rejection_free_and_sequential_and_show_lists_it),
#else
    UT_CASE(a_console_without_the_rejection_free_engine_refuses_it_and_keeps_sequential),
#endif
    UT_CASE(rho_sets_n_from_l_and_n_follows_l_until_n_is_set),
    UT_CASE(a_set_of_l_or_rho_that_would_leave_n_outside_1_to_2l_minus_1_gets_err_8),
    UT_CASE(invalid_numbers_get_err_4),
    UT_CASE(values_out_of_range_get_err_5),
    UT_CASE(a_value_just_above_a_range_s_top_gets_err_5_though_it_rounds_into_it),
    UT_CASE(a_word_a_parameter_does_not_take_gets_err_5_with_the_words_it_takes),
    UT_CASE(the_engine_words_are_the_names_engine_h_gives_the_engines_of_the_build),
    UT_CASE(n_beyond_2l_minus_1_is_out_of_range),
    UT_CASE(unknown_parameter_names_get_err_3_and_names_are_case_sensitive),
    UT_CASE(a_refused_set_changes_nothing),
    UT_CASE(reset_brings_every_parameter_back_to_its_default),
};
UT_SUITE(suite_console_set, "console_set", cases);
