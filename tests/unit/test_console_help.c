/* test_console_help.c - `help <name>`: a parameter's values (its words, or
 * its least and greatest value) and its default, for every parameter; an
 * unknown name; and the console's defaults against the SCA's own. */
#include "base/aj_err.h"
#include "console_io.h"

CIO_FILE();


UT_TEST(help_with_a_name_gives_its_values_and_its_default)
{
    cio_boot();
    EXPECT("help rho\r", "help rho\nrho: 0.000000001..0.999999999, default 0.075\nOK\n> ");
    EXPECT("help f\r", "help f\nf: 0..1, default 0\nOK\n> ");
    EXPECT("help Q\r", "help Q\nQ: 0..1, default 0.95\nOK\n> ");
    EXPECT("help q\r", "help q\nq: 0..1, default 0.25\nOK\n> ");
    EXPECT("help seed\r", "help seed\nseed: 0..9999999999999999999, default 1\nOK\n> ");
    EXPECT("help mcs\r", "help mcs\nmcs: 0..10000000000, default 10000\nOK\n> ");
    EXPECT("help every\r", "help every\nevery: 1..10000000000, default 100\nOK\n> ");
    EXPECT("help Gamma\r", "help Gamma\nGamma: 0.001..1000, default 0.245\nOK\n> ");
    EXPECT("help dt\r", "help dt\ndt: 0.000000001..100, default 1\nOK\n> ");
    EXPECT("help model\r", "help model\nmodel: " MODELS ", default sca\nOK\n> ");
    EXPECT("help init\r", "help init\ninit: random|pbc, default random\nOK\n> ");
    EXPECT("help engine\r", "help engine\nengine: " ENGINES ", default sequential\nOK\n> ");
    EXPECT("help format\r", "help format\nformat: text|csv|plot|view, default text\nOK\n> ");
    EXPECT("help color\r", "help color\ncolor: off|on, default off\nOK\n> ");
}

/* The ROM string s into the comparer. */
static void rom_to(const aj_out_t *o, const char *s)
{
    char c;
    while ((c = CIO_ROM_BYTE(s++)) != '\0')
        fmt_char(o, c);
}

/* L's greatest is the build's capacity, N's 2L-1; their defaults are
 * L = 500 (or the capacity, if less) and N = round(0.075 * 2L). */
UT_TEST(help_l_gives_the_build_s_capacity_and_help_n_says_n_stays_below_2l)
{
    unsigned L = ANTJAM_MAX_L < 500 ? ANTJAM_MAX_L : 500;
    cio_cmp_t m = {0, false};
    aj_out_t mo = {cio_cmp_put, &m};
    cio_boot();
    cio_type(UT_ROM_STR("set L 10\rset N 3\r")); /* help gives the defaults, not these */
    cio_clear();
    cio_type(UT_ROM_STR("help L\rhelp N\r"));
    rom_to(&mo, UT_ROM_STR("help L\nL: 2.."));
    fmt_u64(&mo, ANTJAM_MAX_L);
    rom_to(&mo, UT_ROM_STR(", default "));
    fmt_u64(&mo, L);
    rom_to(&mo, UT_ROM_STR("\nOK\n> help N\nN: 1..2L-1, default "));
    fmt_u64(&mo, (L * 150u + 500u) / 1000u);
    rom_to(&mo, UT_ROM_STR("\nOK\n> "));
    UT_CHECK(!m.bad && m.pos == cio_cap.total);
}

static char shown[CIO_CAP];

/* Whether the output is the line "help <name>", "<name>: ", something,
 * ", default <value>", then OK: name and value the text from name to '='
 * and from there to the line end. */
static bool describes(const char *name)
{
    const char *v = name, *b = cio_cap.buf, *d;
    unsigned n = 0, k;
    while (v[n] != '=')
        n++;
    v += n + 1;
    if (b[0] != 'h' || b[4] != ' ')
        return false;
    for (k = 0; k < n; k++)
        if (b[5 + k] != name[k] || b[6 + n + k] != name[k])
            return false;
    if (b[5 + n] != '\n' || b[6 + 2 * n] != ':')
        return false;
    for (d = b + 6 + 2 * n; *d != '\0' && *d != ','; d++)
        ;
    if (d[0] != ',' || d[1] != ' ' || d[2] != 'd')
        return false;
    for (d += 10, k = 0; v[k] != '\n'; k++) /* past ", default " */
        if (d[k] != v[k])
            return false;
    return d[k] == '\n' && d[k + 1] == 'O' && d[k + 2] == 'K' && d[k + 3] == '\n';
}

/* Every parameter show lists: help <name> describes it, with as its
 * default what show says after reset. */
UT_TEST(help_describes_every_parameter_show_lists_with_show_s_value_after_reset_as_default)
{
    const char *line;
    unsigned i, count = 0;
    cio_boot();
    cio_show();
    for (i = 0; i <= cio_cap.n; i++)
        shown[i] = cio_cap.buf[i];
    line = shown + 5; /* past "show\n" */
    while (line[0] != 'O') {
        cio_clear();
        cio_type(UT_ROM_STR("help "));
        for (i = 0; line[i] != '='; i++)
            console_feed(&cio_con, (unsigned char)line[i]);
        console_feed(&cio_con, '\r');
        if (!describes(line))
            UT_FAIL("help <name> must give the name, its values and show's value as default");
        while (*line++ != '\n')
            ;
        count++;
    }
    UT_EQ(count, 16u);
}

UT_TEST(help_with_an_unknown_name_gets_err_3_and_with_two_names_err_2)
{
    cio_boot();
    REFUSED("help foo", cio_e3);
    REFUSED("help l", cio_e3);
    REFUSED("help Format", cio_e3);
    REFUSED("help L N", cio_e2);
    cio_type(UT_ROM_STR("set mcs 0\rrun\r"));
    cio_clear();
    cio_type_raw(UT_ROM_STR("help L\r"));
    IS("help L\n" CONSOLE_ERR_REPLY(BUSY) "\n");
    cio_type_raw(UT_ROM_STR("stop\r"));
}

/* The console's defaults are the paper's SCA, as sca_params_default gives it. */
UT_TEST(the_console_s_sca_defaults_are_sca_params_default_s)
{
    sca_params_t s;
    sca_params_default(&s);
    cio_boot();
    UT_EQ(cio_con.p.L, s.L);
    UT_EQ(cio_con.p.N, s.N);
    UT_EQ(cio_con.p.f, s.f);
    UT_EQ(cio_con.p.Q, s.Q);
    UT_EQ(cio_con.p.q, s.q);
    UT_EQ(cio_con.p.seed, s.seed);
    UT_EQ(cio_con.p.init, s.init);
}

static const ut_case_t cases[] = {
    UT_CASE(help_with_a_name_gives_its_values_and_its_default),
    UT_CASE(help_l_gives_the_build_s_capacity_and_help_n_says_n_stays_below_2l),
    UT_CASE(help_describes_every_parameter_show_lists_with_show_s_value_after_reset_as_default),
    UT_CASE(help_with_an_unknown_name_gets_err_3_and_with_two_names_err_2),
    UT_CASE(the_console_s_sca_defaults_are_sca_params_default_s),
};
UT_SUITE(suite_console_help, "console_help", cases);
