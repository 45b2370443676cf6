/* cmd_mfpt.c - antjam mfpt: the reduced model's exact mean first-passage
 * times between the spells' two levels (cli/mfpt.h), for the paper's drift or
 * for a drift and noise given as a table (cli/mfpt_table.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "base/aj_err.h"
#include "cli.h"
#include "cmds.h"
#include "mfpt.h"
#include "mfpt_reduced.h"
#include "mfpt_table.h"
#include "port.h"
#include "record.h"
#include "redopt.h"
#include "scaopt.h"
#include "spellopt.h"
#include "text/parse.h"

#define MFPT_MAX_N 1000u
#define MFPT_MAX_F 16u
#define MFPT_MAX_N_TEXT "1000"

static const cli_flag_t point_flags[] = {
    {"N", "list", NULL,
     "particle numbers, comma-separated, each n or a:b:step (exact steps of 1e-9), need not "
     "be whole (required)"},
    SCAOPT_FLAG_F_LIST,
    REDOPT_FLAG_L,
    SCAOPT_FLAG_Q,
    SCAOPT_FLAG_q,
    CLI_FLAGS_END};

static const cli_flag_t spell_flags[] = {
    SPELLOPT_FLAGS,
    CLI_FLAGS_END};

static const cli_flag_t flags[] = {
    {"drift-table", "file", NULL,
     "D(n) and Gamma(n) from a CSV file with columns n, D, Gamma (antjam drift's) instead "
     "of the paper's D; a --Gamma given replaces the Gamma column"},
    {"json", NULL, NULL, "JSON lines, one object per row, instead of CSV"},
    CLI_FLAGS_END};

static const cli_cmd_t mfpt_cmd = {
    "mfpt", "--N list [flags]",
    "Prints the exact mean first-passage times of the Langevin equation\n"
    "dn/dt = D(n) + xi(t), <xi(t) xi(s)> = 2 Gamma delta(t - s) (diffusion\n"
    "coefficient Gamma), with reflecting walls at 0 and N, between the spells'\n"
    "levels (antjam langevin --spells, the LED's rule by default):\n"
    "  T_free  from n = down N up to up N     (a jam forms)\n"
    "  T_jam   from n = up N down to down N   (it dissolves)\n"
    "T(a -> b) = int_a^b dy e^(-U(y)/Gamma) int_0^y dz e^(U(z)/Gamma) / Gamma upward\n"
    "(int_y^N downward), U the integral of D from 0, the density of antjam\n"
    "stationary. For every f (outer) and N (inner) a CSV row\n"
    "  L,N,rho,f,Q,q,Gamma,up,down,T_free,T_free_err,T_jam,T_jam_err,jam_fraction\n"
    "with L .. Gamma the point's parameters (rho = N / (2L)), up and down the\n"
    "levels as fractions of N, and the times in the time unit of D (the paper's\n"
    "step, an MCS); jam_fraction is T_jam / (T_free + T_jam), the long-run\n"
    "fraction of time in a jam. T_*_err bounds |T - exact|: fourth-order\n"
    "Runge-Kutta on every smooth piece of D, its Richardson estimate, the\n"
    "arithmetic's bound and D's own fixed-point error (docs/model.md, section 3).\n"
    "With --drift-table FILE, D(n) and Gamma(n) are the straight lines through\n"
    "the table's rows (the end rows' values beyond them; rows with D or Gamma\n"
    "empty are left out, '#' lines skipped; with a column N, the rows of each N\n"
    "of the list) and the rows are\n"
    "  N,Gamma,up,down,T_free,T_free_err,T_jam,T_jam_err,jam_fraction\n"
    "with Gamma empty when it is the table's; --L, --f, --Q, --q do not apply.\n",
    CLI_TABLES(point_flags, redopt_gamma_flag, spell_flags, flags),
    "With --json each row is one object with the same names (Gamma null when it\n"
    "is the table's, up and down as strings) and steps, the Runge-Kutta steps.\n"};

typedef struct {
    double T[2], err[2];
    uint64_t steps;
} row_t;

typedef struct {
    redopt_t o;
    spell_rule_t rule;
    const char *table; /* --drift-table, or NULL */
    bool gamma_given;
    uint64_t N[MFPT_MAX_N];
    prob_t f[MFPT_MAX_F];
    unsigned nn, nf;
    row_t rows[MFPT_MAX_N * MFPT_MAX_F];
} mfpt_run_t;

/* One item of --N: n or a:b:step. */
static int n_item(const cli_args_t *a, const char *name, const char *item, void *ctx)
{
    mfpt_run_t *w = ctx;
    uint64_t v[3], N;
    int err = cli_range(a, name, item, redopt_n, v);
    if (err)
        return err;
    for (N = v[0]; N <= v[1]; N += v[2]) {
        if (w->nn == MFPT_MAX_N)
            return cli_fail(a, name, "more than " MFPT_MAX_N_TEXT " values");
        if (N < PARSE_E9 || N >= 2u * (uint64_t)REDUCED_L_MAX * PARSE_E9)
            return cli_fail(a, name, "%s (got '%s')", aj_strerror(AJ_ERR_RED_N), item);
        w->N[w->nn++] = N;
        if (v[1] - N < v[2])
            break;
    }
    return AJ_OK;
}

/* N in units of 1e-9 as text, for a message. */
static const char *N_text(uint64_t N_e9, char *buf, unsigned size)
{
    fmt_buf_t b;
    aj_out_t o;
    fmt_buf_init(&b, &o, buf, size);
    record_e9(&o, N_e9);
    return buf;
}

/* The two times of one diffusion at N (f: the point's f, or NULL for a
 * table), named in a message. */
static int times(const cli_args_t *a, const mfpt_run_t *w, const mfpt_model_t *m,
                 uint64_t N_e9, const prob_t *f, row_t *r)
{
    const spell_rule_t *s = &w->rule;
    /* the levels of the model's own N (Q32 in the paper's model) */
    double lo = m->N * s->down_num / s->down_den, hi = m->N * s->up_num / s->up_den;
    mfpt_t t;
    unsigned k;
    r->steps = 0;
    for (k = 0; k < 2; k++) {
        int err = k == 0 ? mfpt_time(m, lo, hi, &t) : mfpt_time(m, hi, lo, &t);
        if (err) {
            char where[64];
            fmt_buf_t b;
            aj_out_t o;
            fmt_buf_init(&b, &o, where, sizeof where);
            fmt_str(&o, "N = ");
            record_e9(&o, N_e9);
            if (f) {
                fmt_str(&o, ", f = ");
                record_prob(&o, *f);
            }
            return cli_fail(a, err == MFPT_ERR_OVERFLOW ? "Gamma" : "N",
                            err == MFPT_ERR_OVERFLOW
                                ? "%s at %s is beyond a double (above 1.8e308): a larger Gamma"
                                : "%s at %s: no first passage to compute",
                            k == 0 ? "T_free" : "T_jam", where);
        }
        r->T[k] = t.T;
        r->err[k] = t.err;
        r->steps += t.steps;
    }
    return AJ_OK;
}

static int run_model(const cli_args_t *a, mfpt_run_t *w)
{
    static mfpt_reduced_t red;
    unsigned jf, in;
    for (jf = 0; jf < w->nf; jf++)
        for (in = 0; in < w->nn; in++) {
            reduced_model_t m;
            mfpt_model_t d;
            char Nt[32];
            int err;
            w->o.p.f = w->f[jf];
            if ((err = redopt_model(a, &w->o, w->N[in], N_text(w->N[in], Nt, sizeof Nt), &m)))
                return err;
            mfpt_reduced(&red, &m, (double)w->o.gamma_e9 / PARSE_E9, &d);
            if ((err = times(a, w, &d, w->N[in], &w->f[jf], &w->rows[jf * w->nn + in])))
                return err;
        }
    return AJ_OK;
}

static int run_table(const cli_args_t *a, mfpt_run_t *w)
{
    static mfpt_table_t t;
    double gamma = w->gamma_given ? (double)w->o.gamma_e9 / PARSE_E9 : 0;
    unsigned in;
    for (in = 0; in < w->nn; in++) {
        char msg[200];
        mfpt_model_t d;
        int err;
        if (mfpt_table_read(&t, w->table, w->N[in], gamma, msg, sizeof msg))
            return cli_fail(a, "drift-table", "%s: %s", w->table, msg);
        mfpt_table_model(&t, (double)w->N[in] / PARSE_E9, &d);
        if ((err = times(a, w, &d, w->N[in], NULL, &w->rows[in])))
            return err;
    }
    return AJ_OK;
}

/* x to 10 significant digits; an error bound rounded up to 3. */
static void put_g(const aj_out_t *o, double x)
{
    char buf[40];
    snprintf(buf, sizeof buf, "%.10g", x);
    fmt_str(o, buf);
}

static void put_up(const aj_out_t *o, double x)
{
    char buf[40];
    double y = x;
    unsigned i;
    for (i = 0; i < 4u; i++, y *= 1.004) {
        snprintf(buf, sizeof buf, "%.3g", y);
        if (strtod(buf, NULL) >= x)
            break;
    }
    fmt_str(o, buf);
}

/* A fraction in [0, 1] to 9 decimals, trailing zeros trimmed. */
static void put_frac(const aj_out_t *o, double x)
{
    fmt_ratio_trim(o, (uint64_t)llround(x * 1e9), PARSE_E9, 9);
}

/* The name of column i (JSON: its key); CSV separators come from the caller. */
static void col(const aj_out_t *o, bool json, bool first, const char *name)
{
    if (json)
        record_key(o, first ? "{" : ",", name);
    else if (!first)
        fmt_char(o, ',');
}

static void put_rule(const aj_out_t *o, bool json, unsigned num, unsigned den)
{
    if (json)
        fmt_char(o, '"');
    spellopt_put(o, num, den);
    if (json)
        fmt_char(o, '"');
}

static void print_row(const aj_out_t *o, const mfpt_run_t *w, bool json, unsigned jf,
                      unsigned in)
{
    const row_t *r = &w->rows[jf * w->nn + in];
    static const char *const T_names[2][2] = {{"T_free", "T_free_err"}, {"T_jam", "T_jam_err"}};
    unsigned k;
    if (!w->table) {
        col(o, json, true, "L");
        fmt_u64(o, w->o.p.L);
    }
    col(o, json, w->table != NULL, "N");
    record_e9(o, w->N[in]);
    if (!w->table) {
        col(o, json, false, "rho");
        fmt_ratio_trim(o, w->N[in], 2u * (uint64_t)w->o.p.L * PARSE_E9, 9);
        col(o, json, false, "f");
        record_prob(o, w->f[jf]);
        col(o, json, false, "Q");
        record_prob(o, w->o.p.Q);
        col(o, json, false, "q");
        record_prob(o, w->o.p.q);
    }
    col(o, json, false, "Gamma");
    if (!w->table || w->gamma_given)
        record_e9(o, w->o.gamma_e9);
    else if (json)
        fmt_str(o, "null");
    col(o, json, false, "up");
    put_rule(o, json, w->rule.up_num, w->rule.up_den);
    col(o, json, false, "down");
    put_rule(o, json, w->rule.down_num, w->rule.down_den);
    for (k = 0; k < 2; k++) {
        col(o, json, false, T_names[k][0]);
        put_g(o, r->T[k]);
        col(o, json, false, T_names[k][1]);
        put_up(o, r->err[k]);
    }
    col(o, json, false, "jam_fraction");
    put_frac(o, r->T[1] / (r->T[0] + r->T[1]));
    if (json) {
        col(o, json, false, "steps");
        fmt_u64(o, r->steps);
        fmt_char(o, '}');
    }
    fmt_char(o, '\n');
}

/* --drift-table: what applies, and whether --Gamma replaces the column. */
static int table_flags(const cli_args_t *a, mfpt_run_t *w)
{
    static const char *const model_only[] = {"L", "f", "Q", "q"};
    unsigned i;
    w->table = cli_given(a, "drift-table") ? cli_text(a, "drift-table") : NULL;
    w->gamma_given = cli_given(a, "Gamma");
    if (!w->table)
        return AJ_OK;
    for (i = 0; i < 4u; i++)
        if (cli_given(a, model_only[i]))
            return cli_fail(a, model_only[i], "only without --drift-table (the table gives "
                                              "the drift)");
    return AJ_OK;
}

int cmd_mfpt(int argc, char **argv)
{
    static mfpt_run_t w;
    cli_args_t a;
    aj_out_t out = {port_put, NULL};
    unsigned jf, in;
    bool json;
    int err = cli_parse(&a, &mfpt_cmd, argc, argv);
    if (err)
        return err == CLI_HELP ? CLI_OK : err;
    w.nn = w.nf = 0;
    if (!cli_given(&a, "N"))
        return cli_fail(&a, "N", "required (the particle numbers)");
    if ((err = table_flags(&a, &w)) || (err = redopt_parse_no_f(&a, &w.o)) ||
        (err = scaopt_f_list(&a, w.f, MFPT_MAX_F, &w.nf)) ||
        (err = cli_list(&a, "N", n_item, &w)) || (err = spellopt_parse(&a, &w.rule)))
        return err;
    if (w.nn == 0)
        return cli_fail(&a, "N", "the list is empty");
    if (w.table)
        w.nf = 1;
    if ((err = w.table ? run_table(&a, &w) : run_model(&a, &w)))
        return err;
    json = cli_given(&a, "json");
    if (!json)
        fmt_str(&out, w.table ? "N,Gamma,up,down,T_free,T_free_err,T_jam,T_jam_err,jam_fraction\n"
                              : "L,N,rho,f,Q,q,Gamma,up,down,T_free,T_free_err,T_jam,T_jam_err,"
                                "jam_fraction\n");
    for (jf = 0; jf < w.nf; jf++)
        for (in = 0; in < w.nn; in++)
            print_row(&out, &w, json, jf, in);
    return CLI_OK;
}
