/* cmd_sca.c - antjam sca: one SCA run, stats lines every K MCS and a summary,
 * as text (the lines a board prints) or as JSON lines. */
#include <stdbool.h>
#include "base/aj_err.h"
#include "cli.h"
#include "cmds.h"
#include "port.h"
#include "record.h"
#include "text/report.h"
#include "scaopt.h"

static const cli_flag_t out_flags[] = {
    CLI_STATS_FLAGS("MCS of the window", "mcs"),
    CLI_FLAGS_END};

static const cli_cmd_t sca_cmd = {
    "sca", "[flags]",
    "Runs the stochastic cellular automaton once: sca_init, --burn MCS of burn-in,\n"
    "then a window of --mcs MCS, printing a stats line every --every MCS and a\n"
    "summary at the end, the same text a board prints:\n"
    "  t=1000 J=0.0712 v=0.9311 S=2.43 n=3.1      (the MCS since the last line)\n"
    "  end mcs=10000 J=0.071234 v=0.931100 ...    (the whole window)\n"
    "A stats line's t is the MCS since the start and its n the n_bar of its MCS;\n"
    "its J, v and S are those of its MCS too. The summary's mcs, J, v, S, n_bar,\n"
    "T_leaving (inf when there was no leaving event), flux_events, moves and\n"
    "leaving_events, and the JSON record's parameters, are:\n"
    RECORD_COLUMNS_HELP
    "--engine rejection-free runs the same Markov chain with its own random stream:\n"
    "the same flags give the same bytes on the host and on a board, but not the\n"
    "bytes of the sequential engine (they agree in distribution).\n",
    CLI_TABLES(scaopt_point_flags, scaopt_flags, out_flags),
    "With --json each stats line is {\"t\":..,\"J\":..,\"v\":..,\"S\":..,\"n\":..} and the\n"
    "last line holds the parameters (the engine among them), the observables to 9\n"
    "decimals (T_leaving null when undefined) and the raw counts:\n"
    RECORD_JSON_HELP
    "The same flags and seed give the same bytes.\n"};

typedef struct {
    aj_out_t out;
    bool json;
    report_t rep;      /* text: report_line's interval state */
    sca_counts_t last; /* json: the counters at the previous line */
} sca_lines_t;

static void stats_line(sca_lines_t *l, const sca_t *s)
{
    sca_counts_t d;
    if (!l->json) {
        report_line(&l->rep, s, &l->out);
        return;
    }
    sca_counts_diff(&d, &s->c, &l->last);
    sca_counts_copy(&l->last, &s->c);
    record_json_line(&l->out, s->t, s->p.N, &d);
}

int cmd_sca(int argc, char **argv)
{
    static engine_t e; /* tens of KB at ANTJAM_MAX_L = 4096: keep it off the stack */
    const sca_t *s = engine_sca(&e);
    cli_args_t a;
    scaopt_t o;
    sca_lines_t l;
    uint64_t every, k;
    int err = cli_parse(&a, &sca_cmd, argc, argv);
    if (err)
        return err == CLI_HELP ? CLI_OK : err;
    if ((err = scaopt_parse(&a, &o)) || (err = scaopt_single_point(&a, &o)) ||
        (err = cli_every(&a, o.mcs, &every)))
        return err;

    l.out.put = port_put;
    l.out.ctx = NULL;
    l.json = cli_given(&a, "json");
    scaopt_start(&e, &o);
    report_start(&l.rep, s);
    sca_counts_copy(&l.last, &s->c);
    for (k = 1; k <= o.mcs; k++) {
        engine_mcs(&e);
        if (every && k % every == 0)
            stats_line(&l, s);
    }
    if (l.json)
        record_json(&l.out, &s->p, o.engine, o.burn, &s->c);
    else
        report_summary(s, &l.out);
    return CLI_OK;
}
