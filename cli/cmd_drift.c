/* cmd_drift.c - antjam drift: the drift and noise of the PBC's size n
 * measured in one SCA run, bin by bin of n (cli/drift_est.h), beside the
 * paper's reduced model; the joining and leaving rates and the jumps of n. */
#include <math.h>
#include <stdio.h>
#include "base/aj_err.h"
#include "cli.h"
#include "cmds.h"
#include "drift_est.h"
#include "record.h"
#include "reduced/langevin.h"
#include "reduced/reduced.h"
#include "scaopt.h"

/* The longest lag: the ring of the last tau + 1 points is 32 bytes each. */
#define DRIFT_TAU_MAX 1000000u
#define DRIFT_WIDTH_MAX 65535u

static const cli_flag_t drift_flags[] = {
    {"tau", "n", "1", "the lag in MCS, 1 .. 1000000: D and Gamma from n(t + tau) - n(t)"},
    {"bin", "n", "1", "particles per bin of n(t): bin k holds k*bin <= n(t) < (k+1)*bin"},
    {"batches", "B", "10", "batches of the window for the errors, 2 .. 100"},
    {"jump", "k", "2",
     "an MCS is a jump when n changes by k or more beyond its joins less its leaves"},
    {"json", NULL, NULL, "JSON lines: one object per bin, then the run's record and totals"},
    {"record", "file", NULL,
     "also write the run's record and totals, --json's last line, to file"},
    CLI_FLAGS_END};

static const cli_cmd_t drift_cmd = {
    "drift", "[flags]",
    "Runs the SCA once (--burn MCS of burn-in, then a window of --mcs MCS) and\n"
    "measures how n(t), the particles of the PBC at the end of each MCS, moves:\n"
    "over the start times t = 0 .. mcs - tau of the window, for each bin of n(t),\n"
    "  D     = E[n(t + tau) - n(t)] / tau        (the drift, particles per MCS)\n"
    "  Gamma = Var[n(t + tau) - n(t)] / (2 tau)  (the noise)\n"
    "the Kramers-Moyal estimates for the Langevin equation of antjam langevin,\n"
    "dn = D dt + sqrt(2 Gamma) dW, beside the paper's D(n) = 2v(N - n)/(2L - n) -\n"
    "alpha(n) and Gamma = 0.245. CSV:\n"
    "  n,count,D,D_err,Gamma,Gamma_err,D_paper,Gamma_paper,join,join_err,join_paper,\n"
    "  leave,leave_err,leave_paper,jump_rate,jump_rate_err,jump_D,jump_Gamma,\n"
    "  switch_rate\n"
    "n: the mean n(t) of the bin's samples, where the paper's columns are taken;\n"
    "count: its samples (start times t); D_paper, Gamma_paper: the paper's D(n) at\n"
    "that n, in particles per MCS, and its Gamma, 0.245. join, leave: joining and\n"
    "leaving events per MCS (a move into the PBC's span from outside it; out of it),\n"
    "against the paper's reaching rate join_paper = 2v(N - n)/(2L - n) and its\n"
    "leaving rate leave_paper = alpha(n) = 20c n^-1.85 (c/2 for n <= 10). The jump\n"
    "columns are per MCS (lag 1) whatever --tau is: jump_rate, the MCS whose change\n"
    "of n differs by --jump or more from its joins less its leaves (a cluster merged\n"
    "into the PBC, the PBC split, another cluster became the largest); jump_D, the\n"
    "drift they carry, E[dn; jump]; jump_Gamma, their part of Gamma at lag 1,\n"
    "E[dn^2; jump] / 2; switch_rate, the MCS after which the PBC shares no column\n"
    "with the PBC before.\n"
    "The lag's bias: for a diffusion, D at lag tau is D(n) + tau/2 (D D' + Gamma\n"
    "D'') and Gamma is Gamma (1 + tau D') to first order in tau. n(t) is no\n"
    "diffusion (it moves by whole particles, it jumps, and the lattice around\n"
    "the PBC remembers), so D and Gamma may change with tau by more than that:\n"
    "compare --tau 1 with longer lags.\n"
    "Errors (*_err): the window's start times cut into --batches runs, each a\n"
    "unit, and the ratio estimator's standard error over them; honest when a\n"
    "batch is much longer than the time n(t) takes to forget where it was (near\n"
    "the threshold, the 1e5 to 1e6 MCS a jam or a free flow lasts), rough when\n"
    "few batches hold the bin, empty when fewer than two do.\n",
    CLI_TABLES(scaopt_point_flags, scaopt_flags, drift_flags),
    "With --json each bin is an object with the CSV's names (null where the CSV is\n"
    "empty), and the last line is the run's record as antjam sca --json gives it\n"
    "(antjam sca --help defines its names), then joining_events (the window's moves\n"
    "into the PBC's span from outside it), tau, bin, batches and jump (the flags'\n"
    "values), samples (the start times t), jumps and switches (the MCS counted as\n"
    "each), Gamma_pooled and Gamma_pooled_err (Gamma as one constant: the mean\n"
    "square deviation of n(t + tau) - n(t) from its bin's mean, over 2 tau) and\n"
    "Gamma_paper. --record FILE writes that line to FILE (with CSV or JSON on\n"
    "standard output), so that the table stays plain CSV. Numbers are doubles to 6\n"
    "significant digits. The same flags and seed give the same bytes.\n"};

typedef struct {
    scaopt_t o;
    unsigned tau, bin, batches, jump;
    bool json;
    const char *record; /* --record's path, or NULL */
    reduced_model_t m;
    double gamma_paper;
} drift_run_t;

/* A whole flag value lo .. hi. */
static int whole(const cli_args_t *a, const char *name, uint64_t lo, uint64_t hi, unsigned *v)
{
    uint64_t x;
    int err = cli_u64(a, name, cli_text(a, name), UINT64_MAX, &x);
    if (err)
        return err;
    if (x < lo || x > hi)
        return cli_fail(a, name, "must be %llu .. %llu (got '%s')", (unsigned long long)lo,
                        (unsigned long long)hi, cli_text(a, name));
    *v = (unsigned)x;
    return AJ_OK;
}

static int parse(const cli_args_t *a, drift_run_t *w)
{
    reduced_params_t rp;
    langevin_params_t lp;
    int err;
    if ((err = scaopt_parse(a, &w->o)) || (err = scaopt_single_point(a, &w->o)) ||
        (err = whole(a, "tau", 1, DRIFT_TAU_MAX, &w->tau)) ||
        (err = whole(a, "bin", 1, DRIFT_WIDTH_MAX, &w->bin)) ||
        (err = whole(a, "batches", 2, DRIFT_MAX_BATCHES, &w->batches)) ||
        (err = whole(a, "jump", 1, DRIFT_WIDTH_MAX, &w->jump)))
        return err;
    if (w->tau > w->o.mcs)
        return cli_fail(a, "tau", "the lag must be at most the window, --mcs %llu (got '%s')",
                        (unsigned long long)w->o.mcs, cli_text(a, "tau"));
    if (w->batches > w->o.mcs - w->tau + 1u)
        return cli_fail(a, "batches", "each batch needs a start time: at most mcs - tau + 1 = "
                                      "%llu (got '%s')",
                        (unsigned long long)(w->o.mcs - w->tau + 1u), cli_text(a, "batches"));
    w->json = cli_given(a, "json");
    w->record = cli_given(a, "record") ? cli_text(a, "record") : NULL;
    rp.L = w->o.p.L;
    rp.N = FX_INT(w->o.p.N);
    rp.Q = w->o.p.Q;
    rp.q = w->o.p.q;
    rp.f = w->o.p.f;
    if ((err = reduced_init(&w->m, &rp)) != AJ_OK) /* the SCA's parameters always fit */
        return cli_fail(a, NULL, "%s", aj_strerror(err));
    langevin_params_default(&lp);
    w->gamma_paper = (double)lp.gamma / FX_ONE;
    return AJ_OK;
}

static double fx_d(fx_t x)
{
    return (double)x / FX_ONE;
}

static fx_t d_fx(double x)
{
    return (fx_t)llround(x * FX_ONE);
}

/* A value: %.6g, and NaN empty (CSV) or null (JSON). */
static void num_to(FILE *fp, double x, bool json)
{
    if (!isnan(x))
        fprintf(fp, "%.6g", x);
    else if (json)
        fputs("null", fp);
}

static void num(double x, bool json)
{
    num_to(stdout, x, json);
}

/* The columns of a row, in the CSV's order. */
#define DRIFT_COLS 19u
static const char *const col_names[DRIFT_COLS] = {
    "n", "count", "D", "D_err", "Gamma", "Gamma_err", "D_paper", "Gamma_paper", "join",
    "join_err", "join_paper", "leave", "leave_err", "leave_paper", "jump_rate",
    "jump_rate_err", "jump_D", "jump_Gamma", "switch_rate"};

static void row(const drift_run_t *w, const drift_row_t *r)
{
    fx_t n = d_fx(r->n);
    double v[DRIFT_COLS] = {r->n, (double)r->count, r->D, r->D_err, r->Gamma, r->Gamma_err,
                            fx_d(reduced_drift(&w->m, n)), w->gamma_paper, r->join,
                            r->join_err, fx_d(reduced_reach(&w->m, n)), r->leave, r->leave_err,
                            fx_d(reduced_alpha(&w->m, n)), r->jump_rate, r->jump_rate_err,
                            r->jump_D, r->jump_Gamma, r->switch_rate};
    unsigned i;
    for (i = 0; i < DRIFT_COLS; i++) {
        if (w->json)
            printf("%s\"%s\":", i ? "," : "{", col_names[i]);
        else if (i)
            putchar(',');
        if (i == 1)
            printf("%llu", (unsigned long long)r->count);
        else
            num(v[i], w->json);
    }
    puts(w->json ? "}" : "");
}

/* The run's record and totals, one JSON line, to fp. */
static void summary(FILE *fp, const drift_run_t *w, const sca_t *s, const drift_est_t *e)
{
    aj_out_t out = {cli_put_file, NULL};
    drift_pooled_t pl;
    out.ctx = fp;
    drift_est_pooled(e, &pl);
    fflush(fp);
    record_json_open(&out, &w->o.p, w->o.engine, w->o.burn, &s->c);
    fprintf(fp,
            ",\"joining_events\":%llu,\"tau\":%u,\"bin\":%u,\"batches\":%u,\"jump\":%u,"
            "\"samples\":%llu,\"jumps\":%llu,\"switches\":%llu,\"Gamma_pooled\":",
            (unsigned long long)s->c.joining_events, w->tau, w->bin, w->batches, w->jump,
            (unsigned long long)pl.samples, (unsigned long long)pl.jumps,
            (unsigned long long)pl.switches);
    num_to(fp, pl.Gamma, true);
    fputs(",\"Gamma_pooled_err\":", fp);
    num_to(fp, pl.Gamma_err, true);
    fputs(",\"Gamma_paper\":", fp);
    num_to(fp, w->gamma_paper, true);
    fputs("}\n", fp);
}

static void observe(const sca_t *s, drift_obs_t *ob)
{
    ob->n = s->n_now;
    ob->joins = s->c.joining_events;
    ob->leaves = s->c.leaving_events;
    ob->start = s->pbc.pbc.start;
    ob->end = s->pbc.pbc.end;
}

int cmd_drift(int argc, char **argv)
{
    static engine_t e; /* tens of KB at ANTJAM_MAX_L = 4096: keep it off the stack */
    static drift_run_t w;
    const sca_t *s = engine_sca(&e);
    drift_est_t est;
    drift_cfg_t c;
    drift_obs_t ob;
    drift_row_t r;
    FILE *rec = NULL;
    cli_args_t a;
    uint64_t k;
    unsigned b;
    int err = cli_parse(&a, &drift_cmd, argc, argv);
    if (err)
        return err == CLI_HELP ? CLI_OK : err;
    if ((err = parse(&a, &w)))
        return err;
    /* --record's file before the run: a path it cannot write fails at once */
    if (w.record && !(rec = fopen(w.record, "w")))
        return cli_fail(&a, "record", "cannot write '%s'", w.record);
    c.tau = w.tau;
    c.bin = w.bin;
    c.n_max = w.o.p.N;
    c.batches = w.batches;
    c.samples = w.o.mcs - w.tau + 1u;
    c.jump = w.jump;
    if (drift_est_init(&est, &c) != 0) {
        fprintf(stderr, "antjam drift: out of memory for --tau %u and %u batches\n", w.tau,
                w.batches);
        if (rec)
            fclose(rec);
        return CLI_EXIT_FAIL;
    }
    scaopt_start(&e, &w.o);
    observe(s, &ob);
    drift_est_add(&est, &ob);
    for (k = 0; k < w.o.mcs; k++) {
        engine_mcs(&e);
        observe(s, &ob);
        drift_est_add(&est, &ob);
    }
    if (!w.json) {
        for (b = 0; b < DRIFT_COLS; b++)
            printf("%s%s", b ? "," : "", col_names[b]);
        putchar('\n');
    }
    for (b = 0; b < est.bins; b++)
        if (drift_est_row(&est, b, &r))
            row(&w, &r);
    if (w.json)
        summary(stdout, &w, s, &est);
    if (rec) {
        summary(rec, &w, s, &est);
        if (fclose(rec) != 0) {
            drift_est_free(&est);
            fprintf(stderr, "antjam drift: --record: writing '%s' failed\n", w.record);
            return CLI_EXIT_FAIL;
        }
    }
    drift_est_free(&est);
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "antjam drift: writing the output failed\n");
        return CLI_EXIT_FAIL;
    }
    return CLI_OK;
}
