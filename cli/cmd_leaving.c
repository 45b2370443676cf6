/* cmd_leaving.c - antjam leaving: the PBC's leaving interval T_leaving against
 * its size n_bar (paper Fig. 6), from the pbc initial condition, and with
 * --fit the power law T_leaving = A n^b fitted for each f next to the
 * paper's (cli/leaving_fit.h); --refit fits an earlier run's CSV. */
#include <stdio.h>
#include <string.h>
#include "base/aj_config.h"
#include "base/aj_err.h"
#include "cli.h"
#include "cmds.h"
#include "sweep/errbar.h"
#include "leaving_fit.h"
#include "sweep/jobs.h"
#include "port.h"
#include "record.h"
#include "text/report.h"
#include "scaopt.h"

#define LV_MAX_N 256u
#define LV_MAX_F 16u
typedef char lv_fits_rows[LV_MAX_N * LV_MAX_F <= LVFIT_MAX_ROWS && LV_MAX_F <= LVFIT_MAX_F
                              ? 1 : -1];
/* The largest --fit-min, 4096.000000000 (no PBC holds more particles). */
#define LV_FIT_MIN_MAX 4096000000000ull

static const cli_flag_t flags[] = {
    {"N", "list", NULL, "even particle numbers, comma-separated: 20,40,80 (required)"},
    SCAOPT_FLAG_F_LIST,
    SCAOPT_FLAG_Q,
    SCAOPT_FLAG_q,
    {"mcs", "n", "10000", "Monte Carlo steps in each point's measurement window"},
    SCAOPT_FLAG_BURN,
    {"seed", "n", "1", "seed from which each point's seed is derived"},
    JOBS_FLAG,
    ERRBAR_FLAGS,
    {"fit", "file", NULL, "also write the power-law fit of each f to file (CSV, as above)"},
    {"fit-min", "n_bar", "20", "fit the rows with n_bar above this"},
    {"refit", "csv", NULL, "run nothing: fit the rows of csv, an earlier run's output"},
    CLI_FLAGS_END};

static const cli_cmd_t leaving_cmd = {
    "leaving", "--N list [flags], or --refit csv [flags]",
    "Runs the SCA from the pbc initial condition (a full block in the middle,\n"
    "L = (N + 20) / 2) at every (f, N), f outer and N inner, and prints CSV, one\n"
    "row per point:\n"
    "  N,f,engine,n_bar,T_leaving,leaving_events\n"
    "N, f: the point's particles and evaporation probability; engine: the one\n"
    "that ran; n_bar: the mean over the window's MCS of n, the particles of the\n"
    "PBC (the cluster holding the most particles) at the end of each MCS;\n"
    "leaving_events: the moves of the window from inside the PBC's column span\n"
    "to outside it; T_leaving: window MCS per leaving event, empty when there\n"
    "was none. n_bar and T_leaving have 9 decimals. With --replicas R or\n"
    "--batches B (R, B > 1) each row also has\n"
    "  replicas,batches,n_bar_err,T_leaving_err\n"
    "replicas, batches: R and B; n_bar_err, T_leaving_err: the standard errors\n"
    "of n_bar and T_leaving (which then pool the counts of the R runs, replica r\n"
    "seeded as in antjam sweep --replicas).\n"
    ERRBAR_T_HELP
    "--fit FILE writes the least-squares fit of ln T_leaving against ln n_bar,\n"
    "T_leaving = A n_bar^b, over the rows with n_bar > --fit-min and a T_leaving,\n"
    "to FILE as CSV, one row per f:\n"
    "  " LVFIT_COLUMNS "\n"
    "n_bar_min: --fit-min; points: the rows fitted; weighted: 1 when the run\n"
    "has T_leaving_err (--replicas or --batches) and each row weighs\n"
    "1 / (T_leaving_err / T_leaving)^2 (a row without an error is left out), 0\n"
    "when the rows weigh alike; b, A: the exponent and the prefactor; b_err,\n"
    "A_err: their standard errors (weighted: from the error bars, multiplied by\n"
    "sqrt(chi2_dof) when it is above 1, so that the rows' scatter counts too;\n"
    "unweighted: from the residuals); chi2_dof: the weighted fit's chi-square\n"
    "per degree of freedom (points - 2); b_paper = " LVFIT_PAPER_B " and\n"
    "A_paper = 1 / (20 [q + (Q - q)(1 - f)^3]): the paper's law. Two points leave\n"
    "no degree of freedom: b and A with b_err, A_err and chi2_dof empty; with\n"
    "fewer than two, or all at one n_bar, b to chi2_dof are empty. The fit's\n"
    "numbers are doubles to 6 significant digits.\n"
    "--refit CSV runs nothing: it reads CSV, an earlier antjam leaving's output\n"
    "(lines starting with # skipped), and prints the fit file of its rows, the\n"
    "bytes the run's --fit wrote, on stdout (or writes it to --fit FILE). --Q\n"
    "and --q must be the run's (the CSV does not hold them); the flags of a run\n"
    "are refused.\n",
    CLI_TABLES(flags, scaopt_engine_flags),
    "Each point's seed is derived from --seed, N and f as in antjam sweep, so\n"
    "`antjam sweep --init pbc --N <N> --f <f> --seed <seed>` (with the same\n"
    "--engine) gives the same run.\n"};

typedef struct {
    scaopt_t o; /* Q, q, mcs, burn, seed, engine, init pbc; N, L, f per point */
    errbar_plan_t eb; /* --replicas, --batches */
    uint16_t N[LV_MAX_N];
    prob_t f[LV_MAX_F];
    unsigned nn, nf;
    lvfit_t fit; /* the rows, for --fit */
    int fit_err; /* a row the fit could not read: 0 or -1 */
} leaving_t;

static const int errbar_which[] = {ERRBAR_N, ERRBAR_T, ERRBAR_OBS};

static void run_point(void *ctx, unsigned i, const aj_out_t *out)
{
    static engine_t e;
    const leaving_t *w = ctx;
    uint16_t N = w->N[i % w->nn];
    scaopt_t pt = w->o;
    sca_counts_t c;
    errbar_acc_t acc;
    aj_ratio_t r;
    scaopt_point_params(&w->o, w->f[i / w->nn], (uint16_t)((N + 20u) / 2u), N, &pt.p);
    errbar_run_point(&e, &pt, &w->eb, &c, &acc);
    fmt_u64(out, N);
    fmt_char(out, ',');
    record_prob(out, pt.p.f);
    fmt_char(out, ',');
    fmt_str(out, engine_name(w->o.engine));
    fmt_char(out, ',');
    sca_n_bar(&c, &r);
    fmt_ratio_trim(out, r.num, r.den, 9);
    fmt_char(out, ',');
    sca_T_leaving(&c, &r);
    if (r.den)
        fmt_ratio_trim(out, r.num, r.den, 9);
    fmt_char(out, ',');
    fmt_u64(out, c.leaving_events);
    if (errbar_on(&w->eb))
        errbar_columns(out, &w->eb, &acc, errbar_which);
    fmt_char(out, '\n');
}

/* Each row, as printed, into the fit's table: the fit reads the same text a
 * --refit of the CSV reads. */
static void keep(void *ctx, unsigned i, const char *line)
{
    leaving_t *w = ctx;
    char msg[CLI_MSG_MAX];
    (void)i;
    if (!w->fit_err)
        w->fit_err = lvfit_row(&w->fit, line, msg, sizeof msg);
}

static double prob_d(prob_t p)
{
    return (double)p / (double)RNG_PROB_ONE;
}

/* One item of the --N list: an even N whose pbc L fits. */
static int n_item(const cli_args_t *a, const char *name, const char *item, void *ctx)
{
    leaving_t *w = ctx;
    uint64_t v;
    int err;
    if ((err = cli_u64(a, name, item, UINT64_MAX, &v)))
        return err;
    if (v < 2u || v > 2u * ANTJAM_MAX_L - 20u || v % 2u)
        return cli_fail(a, name, "an even number 2 .. %u is needed, as L = (N + 20) / 2 "
                                 "(got '%s')", 2u * ANTJAM_MAX_L - 20u, item);
    if (w->nn == LV_MAX_N)
        return cli_fail(a, name, "more than %u values", LV_MAX_N);
    w->N[w->nn++] = (uint16_t)v;
    return AJ_OK;
}

static int n_list(const cli_args_t *a, leaving_t *w)
{
    int err = cli_list(a, "N", n_item, w);
    if (!err && w->nn == 0)
        return cli_fail(a, "N", "the list is empty");
    return err;
}

/* The flags of a run, which --refit refuses. */
static const char *const run_flags[] = {"N",        "f",       "mcs",    "burn", "seed", "jobs",
                                        "replicas", "batches", "engine", NULL};

/* The fit file into fp (path's, or stdout) and fp closed. */
static int write_fit(const leaving_t *w, FILE *fp, const char *path, uint64_t nmin)
{
    lvfit_write(fp, &w->fit, nmin, prob_d(w->o.p.Q), prob_d(w->o.p.q));
    if (fp == stdout ? fflush(stdout) != 0 || ferror(stdout) : fclose(fp) != 0) {
        fprintf(stderr, "antjam leaving: --fit: writing '%s' failed\n", path);
        return CLI_EXIT_FAIL;
    }
    return CLI_OK;
}

/* --refit: the fit file of an earlier run's rows. */
static int refit(const cli_args_t *a, leaving_t *w, uint64_t nmin)
{
    const char *csv = cli_text(a, "refit"), *path = "standard output";
    char msg[CLI_MSG_MAX];
    FILE *fp = stdout;
    unsigned k;
    int err;
    for (k = 0; run_flags[k]; k++)
        if (cli_given(a, run_flags[k]))
            return cli_fail(a, "refit", "runs nothing: --%s is a run's flag", run_flags[k]);
    if ((err = scaopt_run_flags(a, &w->o)))
        return err;
    if (lvfit_read(&w->fit, csv, msg, sizeof msg))
        return cli_fail(a, "refit", "'%s': %s", csv, msg);
    if (cli_given(a, "fit")) {
        path = cli_text(a, "fit");
        if (!(fp = fopen(path, "w")))
            return cli_fail(a, "fit", "cannot write '%s'", path);
    }
    return write_fit(w, fp, path, nmin);
}

int cmd_leaving(int argc, char **argv)
{
    static leaving_t w;
    static char head[128];
    char msg[CLI_MSG_MAX];
    const char *fit = NULL;
    FILE *fp = NULL;
    cli_args_t a;
    unsigned jobs;
    uint64_t nmin;
    int err = cli_parse(&a, &leaving_cmd, argc, argv), status;
    if (err)
        return err == CLI_HELP ? CLI_OK : err;
    w.nn = w.nf = 0;
    w.fit_err = 0;
    sca_params_default(&w.o.p);
    w.o.p.init = SCA_INIT_PBC;
    w.o.multispin = false;
    if ((err = cli_fixed(&a, "fit-min", cli_text(&a, "fit-min"), 9, LV_FIT_MIN_MAX, &nmin)))
        return err;
    if (cli_given(&a, "fit-min") && !cli_given(&a, "fit") && !cli_given(&a, "refit"))
        return cli_fail(&a, "fit-min", "applies to a fit: give --fit or --refit");
    if (cli_given(&a, "refit"))
        return refit(&a, &w, nmin);
    if (!cli_given(&a, "N"))
        return cli_fail(&a, "N", "is required: the particle numbers to run");
    if ((err = n_list(&a, &w)) || (err = scaopt_f_list(&a, w.f, LV_MAX_F, &w.nf)) ||
        (err = scaopt_run_flags(&a, &w.o)) || (err = jobs_count(&a, &jobs)) ||
        (err = scaopt_engine(&a, &w.o.engine)) || (err = scaopt_window(&a, &w.o)))
        return err;
    w.o.p.N = w.N[0];
    w.o.p.L = (uint16_t)((w.N[0] + 20u) / 2u);
    if ((err = sca_validate(&w.o.p)) != AJ_OK)
        return cli_fail(&a, NULL, "%s", aj_strerror(err));
    if ((err = errbar_parse(&a, w.o.mcs, &w.eb)))
        return err;
    /* --fit's file before the run: a path it cannot write fails at once */
    if (cli_given(&a, "fit") && !(fp = fopen(fit = cli_text(&a, "fit"), "w")))
        return cli_fail(&a, "fit", "cannot write '%s'", fit);
    snprintf(head, sizeof head, "N,f,engine,n_bar,T_leaving,leaving_events%s",
             errbar_on(&w.eb) ? ",replicas,batches,n_bar_err,T_leaving_err" : "");
    puts(head);
    fflush(stdout);
    w.fit_err = lvfit_header(&w.fit, head, msg, sizeof msg);
    status = jobs_run_lines(w.nn * w.nf, jobs, run_point, &w, fp ? keep : NULL);
    if (!fp)
        return status;
    if (status == 0 && w.fit_err) {
        fprintf(stderr, "antjam leaving: --fit: the rows could not be fitted\n");
        status = CLI_EXIT_FAIL;
    }
    if (status != 0) {
        fclose(fp);
        return status;
    }
    return write_fit(&w, fp, fit, nmin);
}
