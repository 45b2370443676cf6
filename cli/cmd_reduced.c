/* cmd_reduced.c - the deterministic side of the reduced model: antjam map,
 * fixed-points, saddle-node and stationary (core/reduced/reduced.h). */
#include <stdio.h>
#include "base/aj_err.h"
#include "cli.h"
#include "cmds.h"
#include "text/parse.h"
#include "port.h"
#include "record.h"
#include "redopt.h"

#define MAP_STEPS_MAX 100000000ull
#define FP_MAX_POINTS 1000000u

static const cli_flag_t json_flag[] = {
    {"json", NULL, NULL, "JSON lines instead of text"},
    CLI_FLAGS_END};

static const char *stab_name(reduced_stab_t s)
{
    return s == REDUCED_STABLE ? "stable" : s == REDUCED_UNSTABLE ? "unstable" : "free-flow";
}

/* ---- map ------------------------------------------------------------------------ */

static const cli_flag_t map_flags[] = {
    {"n0", "n", NULL, "the starting n, 0 <= n0 <= N (required)"},
    {"steps", "n", "100", "steps of the map"},
    CLI_FLAGS_END};

static const cli_cmd_t map_cmd = {
    "map", "--N n --n0 n [flags]",
    "Iterates the deterministic map n_{t+1} = n_t + D(n_t), clamped into [0, N],\n"
    "D(n) = 2v (N - n) / (2L - n) - alpha(n), and prints the trajectory n_0, n_1,\n"
    "..., n_steps, one value per line (9 decimals, trailing zeros trimmed): n_t,\n"
    "the particles of the PBC after t steps of the map.\n",
    CLI_TABLES(redopt_n_flag, redopt_model_flags, map_flags, json_flag),
    "With --json each line is {\"t\":..,\"n\":..}: t and n_t.\n"};

/* --n0 into *n0_e9: 0 .. N (N_e9, N in units of 1e-9); out of it, a message
 * with both ends. */
static int map_n0(const cli_args_t *a, uint64_t N_e9, uint64_t *n0_e9)
{
    const char *text = cli_text(a, "n0");
    char frac[16];
    unsigned k;
    int err = parse_fixed(text, 9, N_e9, false, n0_e9);
    if (err != AJ_ERR_RANGE)
        return err ? cli_fixed(a, "n0", text, 9, N_e9, n0_e9) : AJ_OK;
    snprintf(frac, sizeof frac, ".%09llu", (unsigned long long)(N_e9 % PARSE_E9));
    for (k = 9; k > 0 && frac[k] == '0'; k--)
        frac[k] = '\0';
    return cli_fail(a, "n0", "%s (got '%s'; n0 must be from 0 to N = %llu%s)",
                    aj_strerror(err), text, (unsigned long long)(N_e9 / PARSE_E9),
                    k ? frac : "");
}

int cmd_map(int argc, char **argv)
{
    cli_args_t a;
    redopt_t o;
    reduced_model_t m;
    uint64_t n0_e9, steps, t;
    aj_out_t out = {port_put, NULL};
    fx_t n;
    bool json;
    int err = cli_parse(&a, &map_cmd, argc, argv);
    if (err)
        return err == CLI_HELP ? CLI_OK : err;
    if ((err = redopt_one(&a, &o, &m)))
        return err;
    if (!cli_given(&a, "n0"))
        return cli_fail(&a, "n0", "required (the starting n)");
    if ((err = map_n0(&a, o.N_e9, &n0_e9)) ||
        (err = cli_u64(&a, "steps", cli_text(&a, "steps"), MAP_STEPS_MAX, &steps)))
        return err;
    json = cli_given(&a, "json");
    n = fx_from_e9(n0_e9);
    for (t = 0;; t++) {
        if (json) {
            record_key(&out, "{", "t");
            fmt_u64(&out, t);
            record_key(&out, ",", "n");
            fx_fmt_trim(&out, n, 9);
            fmt_str(&out, "}\n");
        } else {
            fx_fmt_trim(&out, n, 9);
            fmt_char(&out, '\n');
        }
        if (t == steps)
            break;
        n = reduced_map(&m, n);
    }
    return CLI_OK;
}

/* ---- fixed-points ------------------------------------------------------------------ */

static const cli_flag_t fp_flags[] = {
    {"N", "a[:b:step]", NULL,
     "particle numbers a, a+step, ... up to b inclusive, in exact steps of 1e-9 (required)"},
    CLI_FLAGS_END};

static const cli_cmd_t fp_cmd = {
    "fixed-points", "--N a:b:step [flags]",
    "Prints every fixed point of the map in [0, N], for each N of the range, as\n"
    "CSV (paper Fig. 7): the header N,n,stability, then a row per fixed point:\n"
    "N of the range, n the fixed point, where D(n) = 0 (particles of the PBC, 9\n"
    "decimals), and its stability:\n"
    "  stable      D > 0 below n, D < 0 above: the map and the noise come back\n"
    "  unstable    D < 0 below, D > 0 above: the threshold between the two\n"
    "  free-flow   n = 0 with D(0) <= 0: no cluster grows\n"
    "Roots are found to 2^-32 by bisection on the pieces n <= 10 and n > 10 of\n"
    "D; the jump of alpha at n = 10 is never reported as a root. An N with no\n"
    "fixed point prints no row.\n",
    CLI_TABLES(fp_flags, redopt_model_flags, json_flag),
    "With --json each row is {\"N\":..,\"n\":..,\"stability\":\"..\"}.\n"};

/* "a" or "a:b:step" in units of 1e-9 into v[0..2], at most FP_MAX_POINTS. */
static int range(const cli_args_t *a, const char *name, const char *text, uint64_t v[3])
{
    int err = cli_range(a, name, text, redopt_n, v);
    if (err)
        return err;
    if ((v[1] - v[0]) / v[2] >= FP_MAX_POINTS)
        return cli_fail(a, name, "more than %u points", FP_MAX_POINTS);
    return AJ_OK;
}

int cmd_fixed_points(int argc, char **argv)
{
    cli_args_t a;
    redopt_t o;
    reduced_model_t m;
    uint64_t v[3], N;
    aj_out_t out = {port_put, NULL};
    bool json;
    int err = cli_parse(&a, &fp_cmd, argc, argv);
    if (err)
        return err == CLI_HELP ? CLI_OK : err;
    if (!cli_given(&a, "N"))
        return cli_fail(&a, "N", "required (a range a:b:step, or one N)");
    if ((err = redopt_parse(&a, &o)) || (err = range(&a, "N", cli_text(&a, "N"), v)))
        return err;
    /* Check both ends before printing anything. */
    if ((err = redopt_model(&a, &o, v[0], cli_text(&a, "N"), &m)) ||
        (err = redopt_model(&a, &o, v[0] + (v[1] - v[0]) / v[2] * v[2], cli_text(&a, "N"), &m)))
        return err;
    json = cli_given(&a, "json");
    if (!json)
        fmt_str(&out, "N,n,stability\n");
    for (N = v[0]; N <= v[1]; N += v[2]) {
        reduced_fp_t fp[REDUCED_FP_MAX];
        unsigned k, i;
        (void)redopt_model(&a, &o, N, cli_text(&a, "N"), &m);
        reduced_fixed_points(&m, fp, &k);
        for (i = 0; i < k; i++) {
            if (json) {
                record_key(&out, "{", "N");
                record_e9(&out, N);
                record_key(&out, ",", "n");
                fx_fmt_trim(&out, fp[i].n, 9);
                record_key(&out, ",", "stability");
                fmt_char(&out, '"');
                fmt_str(&out, stab_name(fp[i].stab));
                fmt_str(&out, "\"}\n");
            } else {
                record_e9(&out, N);
                fmt_char(&out, ',');
                fx_fmt_trim(&out, fp[i].n, 9);
                fmt_char(&out, ',');
                fmt_str(&out, stab_name(fp[i].stab));
                fmt_char(&out, '\n');
            }
        }
    }
    return CLI_OK;
}

/* ---- saddle-node ------------------------------------------------------------------- */

static const cli_cmd_t sn_cmd = {
    "saddle-node", "[flags]",
    "Prints the saddle-node point of the map: the smallest N_c at which D has a\n"
    "pair of roots above n = 10, and the n_c where they meet:\n"
    "  N_c=47.874130186 n_c=31.264279023\n"
    "(N_c = min g(n), g(n) = n + alpha(n) (2L - n) / (2v), found to 2^-32 in n):\n"
    "N_c in particles of the lattice, n_c in particles of the PBC, 9 decimals.\n"
    "When there is none (g has no minimum above 10) both are printed as none.\n",
    CLI_TABLES(redopt_model_flags, json_flag),
    "With --json one object holds the inputs (L, f, Q, q: the flags' values), N_c\n"
    "and n_c (null when none).\n"};

int cmd_saddle_node(int argc, char **argv)
{
    cli_args_t a;
    redopt_t o;
    reduced_model_t m;
    fx_t Nc, nc;
    bool found;
    aj_out_t out = {port_put, NULL};
    int err = cli_parse(&a, &sn_cmd, argc, argv);
    if (err)
        return err == CLI_HELP ? CLI_OK : err;
    if ((err = redopt_parse(&a, &o)) || (err = redopt_model(&a, &o, PARSE_E9, "1", &m)))
        return err;
    found = reduced_saddle_node(&m, &Nc, &nc);
    if (cli_given(&a, "json")) {
        fmt_char(&out, '{');
        redopt_json_inputs(&out, &o, false);
        record_key(&out, ",", "N_c");
        if (found)
            fx_fmt_trim(&out, Nc, 9);
        else
            fmt_str(&out, "null");
        record_key(&out, ",", "n_c");
        if (found)
            fx_fmt_trim(&out, nc, 9);
        else
            fmt_str(&out, "null");
        fmt_str(&out, "}\n");
    } else if (found) {
        fmt_str(&out, "N_c=");
        fx_fmt_trim(&out, Nc, 9);
        fmt_str(&out, " n_c=");
        fx_fmt_trim(&out, nc, 9);
        fmt_char(&out, '\n');
    } else {
        fmt_str(&out, "N_c=none n_c=none\n");
    }
    return CLI_OK;
}

/* ---- stationary -------------------------------------------------------------------- */

static const cli_cmd_t st_cmd = {
    "stationary", "--N n [flags]",
    "Prints the exact long-run answer of the Langevin equation: the mean of n\n"
    "under the stationary density p(n) ~ exp(U(n) / Gamma) on [0, N], U the\n"
    "integral of D from 0, by quadrature, and its flux J = v (N - n_bar) / (2L):\n"
    "  n_bar=90.389260378 J=0.009130203 n_bar_err=0.000000012806\n"
    "n_bar: the mean particles of the PBC; J: the flux per unit of time (an MCS);\n"
    "n_bar_err bounds |n_bar - exact|: the quadrature's Richardson estimate plus\n"
    "the fixed-point arithmetic's bound (docs/model.md, section 3).\n",
    CLI_TABLES(redopt_n_flag, redopt_model_flags, redopt_gamma_flag, json_flag),
    "With --json one object holds the inputs (L, N, f, Q, q, Gamma: the flags'\n"
    "values), n_bar, J, n_bar_err and points, the number of quadrature points.\n"};

int cmd_stationary(int argc, char **argv)
{
    cli_args_t a;
    redopt_t o;
    reduced_model_t m;
    reduced_stat_t st;
    aj_out_t out = {port_put, NULL};
    int err = cli_parse(&a, &st_cmd, argc, argv);
    if (err)
        return err == CLI_HELP ? CLI_OK : err;
    if ((err = redopt_one(&a, &o, &m)))
        return err;
    if ((err = reduced_stationary(&m, o.gamma, &st)))
        return cli_fail(&a, "Gamma", "%s (got '%s')", aj_strerror(err), cli_text(&a, "Gamma"));
    if (cli_given(&a, "json")) {
        fmt_char(&out, '{');
        redopt_json_inputs(&out, &o, true);
        record_key(&out, ",", "n_bar");
        fx_fmt_trim(&out, st.n_bar, 9);
        record_key(&out, ",", "J");
        fx_fmt_trim(&out, st.J, 9);
        record_key(&out, ",", "n_bar_err");
        fmt_ratio_trim(&out, (uint64_t)st.err, (uint64_t)FX_ONE, 12);
        record_key(&out, ",", "points");
        fmt_u64(&out, st.points);
        fmt_str(&out, "}\n");
    } else {
        fmt_str(&out, "n_bar=");
        fmt_ratio(&out, (uint64_t)st.n_bar, (uint64_t)FX_ONE, 9);
        fmt_str(&out, " J=");
        fmt_ratio(&out, (uint64_t)st.J, (uint64_t)FX_ONE, 9);
        fmt_str(&out, " n_bar_err=");
        fmt_ratio(&out, (uint64_t)st.err, (uint64_t)FX_ONE, 12);
        fmt_char(&out, '\n');
    }
    return CLI_OK;
}
