/* cmd_langevin.c - antjam langevin: the Langevin equation of the PBC size,
 * stats lines every K steps and a summary, as text (the lines a board prints,
 * from core/reduced/langevin.h) or as JSON lines. */
#include "base/aj_err.h"
#include "cli.h"
#include "text/observables.h"
#include "cmds.h"
#include "reduced/langevin.h"
#include "port.h"
#include "record.h"
#include "redopt.h"

static const cli_flag_t run_flags[] = {
    {"dt", "t", "1", "time step, above 0 and at most 100"},
    {"steps", "n", "1e8", "steps to run; n_bar is the mean of n after each of them"},
    CLI_SEED_FLAG,
    CLI_STATS_FLAGS("steps", "steps"),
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
    "n, n_bar: the mean of n; J = v (N - n_bar) / (2L), the model's flux.\n",
    CLI_TABLES(redopt_n_flag, redopt_model_flags, redopt_gamma_flag, run_flags),
    "With --json each stats line is {\"t\":..,\"n\":..,\"J\":..} and the last line holds\n"
    "the inputs, n_bar and J to 9 decimals. The same flags and seed give the same\n"
    "bytes on every build and board (integer arithmetic only).\n"};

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
                     uint64_t seed)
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
    fmt_str(o, "}\n");
}

int cmd_langevin(int argc, char **argv)
{
    static langevin_t s;
    cli_args_t a;
    redopt_t r;
    reduced_model_t m;
    langevin_params_t p;
    langevin_report_t rep;
    uint64_t dt_e9, steps, every, done = 0;
    aj_out_t out = {port_put, NULL};
    bool json;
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
    if ((err = langevin_init(&s, &p)))
        return cli_fail(&a, NULL, "%s", aj_strerror(err)); /* validated above: not reached */

    json = cli_given(&a, "json");
    langevin_report_start(&rep, &s);
    while (done < steps) {
        uint64_t k = every && every < steps - done ? every : steps - done;
        langevin_run(&s, k);
        done += k;
        if (every && k == every) {
            if (json)
                json_line(&out, &s, langevin_report_interval(&rep, &s));
            else
                langevin_report_line(&rep, &s, &out);
        }
    }
    if (json)
        json_end(&out, &r, &s, dt_e9, p.seed);
    else
        langevin_report_summary(&s, &out);
    return CLI_OK;
}
