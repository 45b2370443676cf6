/* test_options.c - the host application's option layer (cli/cli.h, scaopt.h,
 * redopt.h, jobs.h): the range and list parsers, the flag checks, rho to N,
 * each point's seed, and the one-line messages bad input gets. Host-only: it
 * reads what the layer writes to stderr through a temporary file. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <string.h>
#include <unistd.h>
#include "cli.h"
#include "sweep/jobs.h"
#include "redopt.h"
#include "scaopt.h"
#include "base/aj_err.h"
#include "text/parse.h"
#include "base/rng.h"
#include "unit.h"

/* ---- a command line, and what it said on stderr ---------------------------- */

static const cli_flag_t range_flags[] = {
    {"rho", "a[:b:step]", NULL, "a range"},
    {"f", "list", "0", "a list"},
    {"every", "K", NULL, "stats lines"},
    JOBS_FLAG,
    {NULL, NULL, NULL, NULL}};
static const cli_flag_t *const range_tables[] = {range_flags, NULL};
static const cli_cmd_t range_cmd = {"t", "", "", range_tables, NULL};

static const cli_flag_t *const sca_tables[] = {scaopt_point_flags, scaopt_flags, NULL};
static const cli_cmd_t sca_cmd = {"sca", "", "", sca_tables, NULL};

static const cli_flag_t run_flags[] = {
    {"dt", "t", "1", "time step"},
    {"steps", "n", "1e8", "steps"},
    {NULL, NULL, NULL, NULL}};
static const cli_flag_t *const reduced_tables[] = {redopt_n_flag, redopt_model_flags,
                                               redopt_gamma_flag, run_flags, NULL};
static const cli_cmd_t reduced_cmd = {"langevin", "", "", reduced_tables, NULL};

static char words[512], err_text[512];
static FILE *cap;
static int saved_fd = -1;

/* Parse line (words separated by single spaces) for cmd into *a. */
static int parse(cli_args_t *a, const cli_cmd_t *cmd, const char *line)
{
    char *argv[32], *p;
    int argc = 0;
    strncpy(words, line, sizeof words - 1);
    words[sizeof words - 1] = '\0';
    for (p = strtok(words, " "); p && argc < 32; p = strtok(NULL, " "))
        argv[argc++] = p;
    return cli_parse(a, cmd, argc, argv);
}

/* stderr into a temporary file from here to capture_end. */
static void capture_begin(void)
{
    fflush(stderr);
    cap = tmpfile();
    if (!cap)
        return;
    saved_fd = dup(STDERR_FILENO);
    dup2(fileno(cap), STDERR_FILENO);
}

/* What was written to stderr since capture_begin, its line end removed. */
static const char *capture_end(void)
{
    size_t n = 0;
    err_text[0] = '\0';
    if (!cap)
        return err_text;
    fflush(stderr);
    dup2(saved_fd, STDERR_FILENO);
    close(saved_fd);
    rewind(cap);
    n = fread(err_text, 1, sizeof err_text - 1, cap);
    err_text[n] = '\0';
    if (n && err_text[n - 1] == '\n')
        err_text[n - 1] = '\0';
    fclose(cap);
    cap = NULL;
    return err_text;
}

/* line parsed for cmd into *a, then stderr captured (capture_begin); false
 * (a soft failure, nothing captured) when the test's own line does not parse. */
static bool parse_captured(cli_args_t *a, const cli_cmd_t *cmd, const char *line)
{
    if (parse(a, cmd, line) != CLI_OK) {
        UT_FAIL_SOFT("the test's command line parses");
        return false;
    }
    capture_begin();
    return true;
}

static int rho_value(const cli_args_t *a, const char *name, const char *text, uint64_t *v)
{
    return cli_fixed(a, name, text, 9, PARSE_E9, v);
}

/* cli_range on --rho's text: its status, v, and the message in err_text. */
static int range_of(const char *line, uint64_t v[3])
{
    cli_args_t a;
    int st;
    if (!parse_captured(&a, &range_cmd, line))
        return -1;
    st = cli_range(&a, "rho", cli_text(&a, "rho"), rho_value, v);
    capture_end();
    return st;
}

/* ---- ranges and lists ------------------------------------------------------ */

/* --rho's text gives AJ_OK and the range a .. b by step, in units of 1e-9. */
static void range_gives(const char *line, uint64_t a, uint64_t b, uint64_t step)
{
    uint64_t v[3];
    UT_EQ_INT(range_of(line, v), AJ_OK);
    UT_EQ(v[0], a);
    UT_EQ(v[1], b);
    UT_EQ(v[2], step);
}

/* A --rho text that is refused, and the message it is refused with. */
typedef struct {
    const char *line, *err;
} range_no_t;

/* Every row's text is refused as a usage error, with its message. */
static void range_refused(const range_no_t *rows, unsigned n)
{
    uint64_t v[3];
    unsigned i;
    for (i = 0; i < n; i++) {
        UT_EQ_INT(range_of(rows[i].line, v), CLI_EXIT_USAGE);
        UT_EQ_STR(err_text, rows[i].err);
    }
}
#define RANGE_REFUSED(rows) range_refused(rows, sizeof rows / sizeof rows[0])

UT_TEST(a_range_of_one_value_is_that_value_with_step_one)
{
    range_gives("--rho 0.075", 75000000u, 75000000u, 1u);
}

UT_TEST(a_range_a_b_step_gives_its_parts_in_units_of_1e9)
{
    range_gives("--rho 0.02:0.2:0.04", 20000000u, 200000000u, 40000000u);
}

UT_TEST(a_range_that_is_not_a_or_a_b_step_is_refused_naming_the_flag)
{
    static const range_no_t rows[] = {
        {"--rho 0.1:0.2", "antjam t: --rho: give a or a:b:step (got '0.1:0.2')"},
        {"--rho 0.1:0.2:0.01:4", "antjam t: --rho: give a or a:b:step (got '0.1:0.2:0.01:4')"},
    };
    RANGE_REFUSED(rows);
}

UT_TEST(a_range_with_step_zero_or_b_below_a_is_refused)
{
    static const range_no_t rows[] = {
        {"--rho 0.1:0.2:0", "antjam t: --rho: the step must be above 0 (got '0')"},
        {"--rho 0.3:0.1:0.02", "antjam t: --rho: the range is empty, b < a (got '0.3:0.1:0.02')"},
    };
    RANGE_REFUSED(rows);
}

UT_TEST(a_range_part_that_is_no_number_or_too_long_is_refused_before_any_rule)
{
    static const range_no_t rows[] = {
        {"--rho 0.1:x:0", "antjam t: --rho: not a number (got 'x')"},
        {"--rho 0.1:2:0.1", "antjam t: --rho: number out of range (got '2'; at most 1)"},
    };
    char line[160];
    uint64_t v[3];
    RANGE_REFUSED(rows);
    UT_RETURN_IF_FAILED();
    /* 63 characters are a part; 64 are refused, not cut. */
    strcpy(line, "--rho 0.");
    memset(line + 8, '1', 61);
    line[69] = '\0';
    UT_EQ_INT(range_of(line, v), AJ_OK);
    strcat(line, "1");
    UT_EQ_INT(range_of(line, v), CLI_EXIT_USAGE);
    UT_EQ_STR(err_text, "antjam t: --rho: a part is longer than 63 characters");
}

UT_TEST(a_probability_list_is_read_in_order_and_bounded)
{
    cli_args_t a;
    prob_t f[3];
    unsigned n;
    UT_EQ_INT(parse(&a, &range_cmd, "--f 0,0.5,1"), CLI_OK);
    UT_EQ_INT(cli_prob_list(&a, "f", f, 3, &n), AJ_OK);
    UT_EQ_INT(n, 3);
    UT_EQ(f[0], 0u);
    UT_EQ(parse_prob_e9(f[1]), 500000000u);
    UT_EQ(f[2], RNG_PROB_ONE);
    capture_begin();
    UT_EQ_INT(cli_prob_list(&a, "f", f, 2, &n), CLI_EXIT_USAGE);
    UT_EQ_STR(capture_end(), "antjam t: --f: more than 2 values");
    UT_CHECK(parse_captured(&a, &range_cmd, "--f 0,1.5"));
    UT_EQ_INT(scaopt_f_list(&a, f, 3, &n), CLI_EXIT_USAGE);
    UT_EQ_STR(capture_end(), "antjam t: --f: a probability must be in [0, 1] (got '1.5')");
}

static int count_item(const cli_args_t *a, const char *name, const char *item, void *ctx)
{
    (void)a;
    (void)name;
    (void)item;
    ++*(unsigned *)ctx;
    return AJ_OK;
}

UT_TEST(a_list_item_of_64_characters_is_refused_not_cut)
{
    cli_args_t a;
    char line[160];
    unsigned n = 0;
    strcpy(line, "--f 1,");
    memset(line + 6, '0', 64);
    line[70] = '\0';
    UT_CHECK(parse_captured(&a, &range_cmd, line));
    UT_EQ_INT(cli_list(&a, "f", count_item, &n), CLI_EXIT_USAGE);
    UT_EQ_STR(capture_end(), "antjam t: --f: a list item is longer than 63 characters");
    UT_EQ_INT(n, 1);
}

/* ---- the flag checks -------------------------------------------------------- */

UT_TEST(every_defaults_to_a_tenth_of_the_run_and_at_least_one)
{
    cli_args_t a;
    uint64_t every;
    UT_EQ_INT(parse(&a, &range_cmd, ""), CLI_OK);
    UT_EQ_INT(cli_every(&a, 10000, &every), AJ_OK);
    UT_EQ(every, 1000u);
    UT_EQ_INT(cli_every(&a, 9, &every), AJ_OK);
    UT_EQ(every, 1u);
    UT_EQ_INT(parse(&a, &range_cmd, "--every 0"), CLI_OK);
    UT_EQ_INT(cli_every(&a, 10000, &every), AJ_OK);
    UT_EQ(every, 0u);
}

/* The option readers under test, their values thrown away. */
static int read_jobs(const cli_args_t *a)
{
    unsigned k;
    return jobs_count(a, &k);
}

static int read_gamma(const cli_args_t *a)
{
    uint64_t g;
    return redopt_gamma(a, &g);
}

static int read_run(const cli_args_t *a)
{
    uint64_t dt, steps;
    return redopt_run(a, &dt, &steps);
}

/* cmd's line parses, and read refuses it as a usage error with message want. */
static void refused_by(const cli_cmd_t *cmd, int (*read)(const cli_args_t *a), const char *line,
                       const char *want)
{
    cli_args_t a;
    UT_CHECK(parse_captured(&a, cmd, line));
    UT_EQ_INT(read(&a), CLI_EXIT_USAGE);
    UT_EQ_STR(capture_end(), want);
}

/* refused_by on each row (range_no_t: a line and its message) in turn. */
static void refused_all(const cli_cmd_t *cmd, int (*read)(const cli_args_t *a),
                        const range_no_t *rows, unsigned n)
{
    unsigned i;
    for (i = 0; i < n && !ut_failed(); i++)
        refused_by(cmd, read, rows[i].line, rows[i].err);
}
#define REFUSED_BY(cmd, read, rows) refused_all(cmd, read, rows, sizeof rows / sizeof rows[0])

UT_TEST(jobs_is_one_to_256_processes)
{
    static const range_no_t refused[] = {
        {"--jobs 0", "antjam t: --jobs: at least 1 process is needed (got '0')"},
        {"--jobs 257", "antjam t: --jobs: number out of range (got '257'; at most 256)"},
    };
    cli_args_t a;
    unsigned k;
    UT_EQ_INT(parse(&a, &range_cmd, "--jobs 256"), CLI_OK);
    UT_EQ_INT(jobs_count(&a, &k), AJ_OK);
    UT_EQ_INT(k, 256);
    REFUSED_BY(&range_cmd, read_jobs, refused);
}

UT_TEST(gamma_is_0_001_to_1000_with_the_model_s_message)
{
    cli_args_t a;
    uint64_t g;
    char want[128];
    UT_EQ_INT(parse(&a, &reduced_cmd, "--Gamma 0.001"), CLI_OK);
    UT_EQ_INT(redopt_gamma(&a, &g), AJ_OK);
    UT_EQ(g, 1000000u);
    snprintf(want, sizeof want, "antjam langevin: --Gamma: %s (got '0.0009')",
             aj_strerror(AJ_ERR_GAMMA));
    refused_by(&reduced_cmd, read_gamma, "--Gamma 0.0009", want);
    UT_RETURN_IF_FAILED();
    refused_by(&reduced_cmd, read_gamma, "--Gamma 1000.5",
               "antjam langevin: --Gamma: number out of range (got '1000.5'; at most 1000)");
}

UT_TEST(dt_above_0_and_steps_at_least_1_are_checked_after_both_are_parsed)
{
    static const range_no_t refused[] = {
        {"--steps 0", "antjam langevin: --steps: n_bar needs at least 1 step (got '0')"},
        /* dt 0 is a rule, steps x a parse error: the parse error comes first. */
        {"--dt 0 --steps x", "antjam langevin: --steps: not a number (got 'x')"},
        {"--dt 101", "antjam langevin: --dt: number out of range (got '101'; at most 100)"},
    };
    cli_args_t a;
    uint64_t dt, steps;
    char want[128];
    UT_EQ_INT(parse(&a, &reduced_cmd, "--dt 0.5 --steps 1e3"), CLI_OK);
    UT_EQ_INT(redopt_run(&a, &dt, &steps), AJ_OK);
    UT_EQ(dt, 500000000u);
    UT_EQ(steps, 1000u);
    snprintf(want, sizeof want, "antjam langevin: --dt: %s (got '0')", aj_strerror(AJ_ERR_DT));
    refused_by(&reduced_cmd, read_run, "--dt 0", want);
    UT_RETURN_IF_FAILED();
    REFUSED_BY(&reduced_cmd, read_run, refused);
}

UT_TEST(the_window_needs_one_mcs)
{
    cli_args_t a;
    scaopt_t o;
    UT_CHECK(parse_captured(&a, &sca_cmd, "--mcs 0"));
    UT_EQ_INT(scaopt_parse(&a, &o), CLI_EXIT_USAGE);
    UT_EQ_STR(capture_end(), "antjam sca: --mcs: the window needs at least 1 MCS (got '0')");
}

/* ---- rho to N, and the point's checks -------------------------------------- */

UT_TEST(rho_becomes_N_rounded_half_up_at_every_L_up_to_the_reduced_model_s)
{
    scaopt_n_t n;
    n.is_rho = true;
    n.text = "";
    n.value = 75000000u; /* 0.075 */
    UT_EQ(scaopt_N(&n, 500), 75u);
    n.value = 500000u; /* 0.0005 * 1000 = 0.5: up */
    UT_EQ(scaopt_N(&n, 500), 1u);
    n.value = 499999u;
    UT_EQ(scaopt_N(&n, 500), 0u);
    n.value = PARSE_E9; /* rho 1 at L = REDUCED_L_MAX: 2L, above the SCA's range */
    UT_EQ(scaopt_N(&n, REDUCED_L_MAX), 2u * REDUCED_L_MAX);
    n.is_rho = false;
    n.value = 123456789u; /* a given N is N, whatever L */
    UT_EQ(scaopt_N(&n, 10), 123456789u);
}

/* scaopt_parse and scaopt_single_point on line: the status, o, err_text. */
static int point_of(const char *line, scaopt_t *o)
{
    cli_args_t a;
    int st;
    if (!parse_captured(&a, &sca_cmd, line))
        return -1;
    st = scaopt_parse(&a, o);
    if (!st)
        st = scaopt_single_point(&a, o);
    capture_end();
    return st;
}

UT_TEST(a_point_s_N_is_checked_against_L_with_the_rho_it_came_from)
{
    scaopt_t o;
    char want[160];
    UT_EQ_INT(point_of("--L 100 --rho 0.2 --f 0.5", &o), AJ_OK);
    UT_EQ_INT(o.p.L, 100);
    UT_EQ_INT(o.p.N, 40);
    UT_EQ(parse_prob_e9(o.p.f), 500000000u);
    UT_EQ_INT(point_of("--L 100 --rho 0.001", &o), CLI_EXIT_USAGE);
    snprintf(want, sizeof want,
             "antjam sca: --rho: %s (got '0.001', which gives N = 0 at L = 100)",
             aj_strerror(AJ_ERR_N));
    UT_EQ_STR(err_text, want);
    UT_EQ_INT(point_of("--L 100 --N 200", &o), CLI_EXIT_USAGE);
    snprintf(want, sizeof want, "antjam sca: --N: %s (got '200'; L = 100)",
             aj_strerror(AJ_ERR_N));
    UT_EQ_STR(err_text, want);
    UT_EQ_INT(point_of("--N 10 --rho 0.1", &o), CLI_EXIT_USAGE);
    UT_EQ_STR(err_text, "antjam sca: --rho: cannot be used with --N (give one of them)");
}

UT_TEST(pbc_without_L_takes_L_from_N_and_refuses_rho)
{
    scaopt_t o;
    UT_EQ_INT(point_of("--init pbc --N 40", &o), AJ_OK);
    UT_EQ_INT(o.p.L, 30);
    UT_EQ_INT(point_of("--init pbc --rho 0.1", &o), CLI_EXIT_USAGE);
    UT_EQ_STR(err_text, "antjam sca: --init: pbc without --L needs --N, not --rho "
                        "(L is then (N + 20) / 2)");
}

/* ---- the point's seed -------------------------------------------------------- */

UT_TEST(a_point_s_seed_is_rng_derive_without_its_top_bit)
{
    uint64_t s = scaopt_point_seed(1, 75, 0);
    UT_EQ(s, rng_derive(1, 75, 0) >> 1);
    UT_CHECK(s < (UINT64_C(1) << 63)); /* below 1e19: --seed reads it back */
    UT_EQ(scaopt_point_seed(1, 75, 0), s);
    UT_CHECK(scaopt_point_seed(2, 75, 0) != s);
    UT_CHECK(scaopt_point_seed(1, 76, 0) != s);
    UT_CHECK(scaopt_point_seed(1, 75, 1) != s);
    /* multispin's word seed (f + 2^32) is no point's seed */
    UT_CHECK(scaopt_point_seed(1, 75, UINT64_C(0x100000000)) != s);
    UT_CHECK(scaopt_point_seed(1, 75, (uint64_t)RNG_PROB_ONE + UINT64_C(0x100000000)) !=
             scaopt_point_seed(1, 75, RNG_PROB_ONE));
}

static const ut_case_t cases[] = {
    UT_CASE(a_range_of_one_value_is_that_value_with_step_one),
    UT_CASE(a_range_a_b_step_gives_its_parts_in_units_of_1e9),
    UT_CASE(a_range_that_is_not_a_or_a_b_step_is_refused_naming_the_flag),
    UT_CASE(a_range_with_step_zero_or_b_below_a_is_refused),
    UT_CASE(a_range_part_that_is_no_number_or_too_long_is_refused_before_any_rule),
    UT_CASE(a_probability_list_is_read_in_order_and_bounded),
    UT_CASE(a_list_item_of_64_characters_is_refused_not_cut),
    UT_CASE(every_defaults_to_a_tenth_of_the_run_and_at_least_one),
    UT_CASE(jobs_is_one_to_256_processes),
    UT_CASE(gamma_is_0_001_to_1000_with_the_model_s_message),
    UT_CASE(dt_above_0_and_steps_at_least_1_are_checked_after_both_are_parsed),
    UT_CASE(the_window_needs_one_mcs),
    UT_CASE(rho_becomes_N_rounded_half_up_at_every_L_up_to_the_reduced_model_s),
    UT_CASE(a_point_s_N_is_checked_against_L_with_the_rho_it_came_from),
    UT_CASE(pbc_without_L_takes_L_from_N_and_refuses_rho),
    UT_CASE(a_point_s_seed_is_rng_derive_without_its_top_bit),
};
UT_SUITE(suite_options, "options", cases);
