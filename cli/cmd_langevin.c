/* cmd_langevin.c - antjam langevin: the Langevin equation of the PBC size,
 * stats lines every K steps and a summary, as text (the lines a board prints,
 * from core/reduced/langevin.h) or as JSON lines. */
#include <math.h>
#include <stdio.h>
#include "base/aj_err.h"
#include "cli.h"
#include "text/observables.h"
#include "cmds.h"
#include "reduced/langevin.h"
#include "port.h"
#include "record.h"
#include "text/parse.h"
#include "redopt.h"
#include "spellopt.h"
#include "spellstat.h"

static const cli_flag_t run_flags[] = {
    {"dt", "t", "1", "time step, above 0 and at most 100"},
    {"steps", "n", "1e8", "steps to run; n_bar is the mean of n after each of them"},
    CLI_SEED_FLAG,
    CLI_STATS_FLAGS("steps", "steps"),
    {"spells", NULL, NULL,
     "time the spells of free flow and of the jam (--up, --down), as antjam mfpt computes "
     "them"},
    SPELLOPT_FLAGS,
    CLI_FLAGS_END};

static const cli_cmd_t langevin_cmd = {
    "langevin", "--N n [flags]",
    "Integrates dn/dt = D(n) + xi(t), <xi(t) xi(s)> = 2 Gamma delta(t - s), with\n"
    "D(n) = 2v (N - n) / (2L - n) - alpha(n), by Euler-Maruyama in fixed point:\n"
    "n <- n + D(n) dt + sqrt(2 Gamma dt) g, reflected into [0, N], from n uniform\n"
    "in [1, N]. Prints a stats line every --every steps and a summary, the same\n"
    "text a board prints:\n"
    "  t=1000000 n=52.31 J=0.0217          (the steps since the last line)\n"
    "  end steps=100000000 n_bar=52.284631 J=0.021744\n"
    "t: the steps since the start; steps: the steps run; n, n_bar: the mean of n,\n"
    "the particles of the PBC, after each step of the line's steps or of the run;\n"
    "J = v (N - n_bar) / (2L), the model's flux per unit of time (an MCS).\n",
    CLI_TABLES(redopt_n_flag, redopt_model_flags, redopt_gamma_flag, run_flags),
    "With --json each stats line is {\"t\":..,\"n\":..,\"J\":..} and the last line holds\n"
    "the inputs (L, N, f, Q, q, Gamma, dt, steps, seed: the flags' values), n_bar\n"
    "and J to 9 decimals. The same flags and seed give the same bytes on every\n"
    "build and board (integer arithmetic only).\n"
    "--spells cuts n(t), after every step, into spells by the LED's hysteresis (a\n"
    "jam from n >= up N, free flow again from n < down N) and adds a line\n"
    "  spells T_free=.. T_free_err=.. spells_free=.. T_jam=.. T_jam_err=..\n"
    "  spells_jam=.. jam_fraction=..\n"
    "after the summary (with --json, those names and up, down in its object): the\n"
    "mean length of the complete spells of each state in time units (steps times\n"
    "dt; the first spell, from the initial state, and the last, unfinished, are\n"
    "left out), the standard error of each mean from the spell-to-spell spread,\n"
    "the spells counted, and the fraction of the steps spent in a jam. A mean\n"
    "with no spell, or an error with fewer than 2, is none (null). Spells are\n"
    "seen only at the steps: a level crossed between two steps is seen late.\n"};

/* The spells of a run: the rule's state machine and each state's sums. */
typedef struct {
    spell_t sp;
    spellstat_t st[2]; /* free flow, the jam */
    uint64_t jam_steps;
} spells_t;

/* k steps, one at a time, each one's n fed to the spells. */
static void run_spells(langevin_t *s, spells_t *w, uint64_t k)
{
    uint64_t len;
    for (; k; k--) {
        spell_kind_t e;
        langevin_run(s, 1);
        e = spell_feed(&w->sp, s->t, (uint64_t)s->n, (uint64_t)s->m.N, &len);
        if (e != SPELL_NONE)
            spellstat_add(&w->st[e == SPELL_JAM], len);
        w->jam_steps += w->sp.jam;
    }
}

/* " name=" (text) or ",\"name\":" (JSON). */
static void key(const aj_out_t *o, bool json, const char *name)
{
    if (json) {
        record_key(o, ",", name);
        return;
    }
    fmt_char(o, ' ');
    fmt_str(o, name);
    fmt_char(o, '=');
}

/* A mean (6 decimals) or an error (6 digits), none (null) when undefined. */
static void spell_value(const aj_out_t *o, bool json, double v, bool err)
{
    char buf[40];
    if (isnan(v)) {
        fmt_str(o, json ? "null" : "none");
        return;
    }
    snprintf(buf, sizeof buf, err ? "%.6g" : "%.6f", v);
    fmt_str(o, buf);
}

/* The rule as a JSON string member. */
static void rule_member(const aj_out_t *o, const char *name, unsigned num, unsigned den)
{
    record_key(o, ",", name);
    fmt_char(o, '"');
    spellopt_put(o, num, den);
    fmt_char(o, '"');
}

static void spell_fields(const aj_out_t *o, bool json, const spells_t *w, const langevin_t *s,
                         double dt)
{
    static const char *const names[2][3] = {{"T_free", "T_free_err", "spells_free"},
                                            {"T_jam", "T_jam_err", "spells_jam"}};
    unsigned k;
    if (json) {
        rule_member(o, "up", w->sp.rule.up_num, w->sp.rule.up_den);
        rule_member(o, "down", w->sp.rule.down_num, w->sp.rule.down_den);
    } else {
        fmt_str(o, "spells");
    }
    for (k = 0; k < 2u; k++) {
        key(o, json, names[k][0]);
        spell_value(o, json, spellstat_mean(&w->st[k], dt), false);
        key(o, json, names[k][1]);
        spell_value(o, json, spellstat_err(&w->st[k], dt), true);
        key(o, json, names[k][2]);
        fmt_u64(o, w->st[k].count);
    }
    key(o, json, "jam_fraction");
    fmt_ratio(o, w->jam_steps, s->t, 6);
}

static void json_line(const aj_out_t *o, const langevin_t *s, fx_t n)
{
    record_key(o, "{", "t");
    fmt_u64(o, s->t);
    record_key(o, ",", "n");
    fx_fmt(o, n, observables_decimals(&observables_langevin[OBSERVABLES_LANGEVIN_N], false));
    record_key(o, ",", "J");
    fx_fmt(o, reduced_flux(&s->m, n), observables_decimals(&observables_langevin[OBSERVABLES_LANGEVIN_J], false));
    fmt_str(o, "}\n");
}

static void json_end(const aj_out_t *o, const redopt_t *r, const langevin_t *s, uint64_t dt_e9,
                     uint64_t seed, const spells_t *w)
{
    fmt_char(o, '{');
    redopt_json_inputs(o, r, true);
    record_key(o, ",", "dt");
    record_e9(o, dt_e9);
    record_key(o, ",", "steps");
    fmt_u64(o, s->t);
    record_key(o, ",", "seed");
    fmt_u64(o, seed);
    record_key(o, ",", "n_bar");
    fx_fmt_trim(o, langevin_n_bar(s), 9);
    record_key(o, ",", "J");
    fx_fmt_trim(o, langevin_J(s), 9);
    if (w)
        spell_fields(o, true, w, s, (double)dt_e9 / PARSE_E9);
    fmt_str(o, "}\n");
}

int cmd_langevin(int argc, char **argv)
{
    static langevin_t s;
    static spells_t sw;
    cli_args_t a;
    redopt_t r;
    reduced_model_t m;
    langevin_params_t p;
    langevin_report_t rep;
    uint64_t dt_e9, steps, every, done = 0;
    aj_out_t out = {port_put, NULL};
    bool json, spells;
    int err = cli_parse(&a, &langevin_cmd, argc, argv);
    if (err)
        return err == CLI_HELP ? CLI_OK : err;
    if ((err = redopt_one(&a, &r, &m)) || (err = redopt_run(&a, &dt_e9, &steps)))
        return err;
    langevin_params_default(&p);
    p.model = r.p;
    p.gamma = r.gamma;
    p.dt = fx_from_e9(dt_e9);
    if ((err = cli_seed(&a, "seed", &p.seed)) ||
        (err = cli_every(&a, steps, &every)))
        return err;
    spells = cli_given(&a, "spells");
    if (!spells && (cli_given(&a, "up") || cli_given(&a, "down")))
        return cli_fail(&a, cli_given(&a, "up") ? "up" : "down", "only with --spells");
    if (spells) {
        spell_rule_t rule;
        if ((err = spellopt_parse(&a, &rule)))
            return err;
        spell_init(&sw.sp, &rule);
        spellstat_clear(&sw.st[0]);
        spellstat_clear(&sw.st[1]);
        sw.jam_steps = 0;
    }
    if ((err = langevin_init(&s, &p)))
        return cli_fail(&a, NULL, "%s", aj_strerror(err)); /* validated above: not reached */

    json = cli_given(&a, "json");
    langevin_report_start(&rep, &s);
    while (done < steps) {
        uint64_t k = every && every < steps - done ? every : steps - done;
        if (spells)
            run_spells(&s, &sw, k);
        else
            langevin_run(&s, k);
        done += k;
        if (every && k == every) {
            if (json)
                json_line(&out, &s, langevin_report_interval(&rep, &s));
            else
                langevin_report_line(&rep, &s, &out);
        }
    }
    if (json) {
        json_end(&out, &r, &s, dt_e9, p.seed, spells ? &sw : NULL);
    } else {
        langevin_report_summary(&s, &out);
        if (spells) {
            spell_fields(&out, false, &sw, &s, (double)dt_e9 / PARSE_E9);
            fmt_char(&out, '\n');
        }
    }
    return CLI_OK;
}
