/* cmd_leaving.c - antjam leaving: the PBC's leaving interval T_leaving against
 * its size n_bar (paper Fig. 6), from the pbc initial condition, with a power
 * law T_leaving = A n^b fitted for each f next to the paper's. */
#include <math.h>
#include <stdio.h>
#include "base/aj_config.h"
#include "base/aj_err.h"
#include "cli.h"
#include "cmds.h"
#include "sweep/errbar.h"
#include "fit.h"
#include "sweep/jobs.h"
#include "port.h"
#include "record.h"
#include "text/report.h"
#include "scaopt.h"

#define LV_MAX_N 256u
#define LV_MAX_F 16u
/* The fit uses the points whose PBC holds more than this many particles. */
#define LV_FIT_MIN_N 10.0
/* The paper's exponent. */
#define LV_PAPER_B "1.85"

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
    CLI_FLAGS_END};

static const cli_cmd_t leaving_cmd = {
    "leaving", "--N list [flags]",
    "Runs the SCA from the pbc initial condition (a full block in the middle,\n"
    "L = (N + 20) / 2) at every (f, N), f outer and N inner, and prints CSV:\n"
    "  N,f,engine,n_bar,T_leaving,leaving_events\n"
    "(T_leaving = window MCS per leaving event, empty when there was none), and\n"
    "with --replicas R or --batches B the columns replicas,batches,n_bar_err,\n"
    "T_leaving_err (standard errors; n_bar and T_leaving then pool the counts of\n"
    "the R runs, replica r seeded as in antjam sweep --replicas).\n"
    ERRBAR_T_HELP
    "Then, for each f, a comment line with the least-squares fit of ln T_leaving\n"
    "against ln n_bar over the points with n_bar > 10:\n"
    "  # fit f=0: b=1.80 +- 0.03 A=0.061 (6 points); paper: b=1.85 A=0.0526\n"
    "weighted by 1 / (T_leaving_err / T_leaving)^2 with --replicas or --batches,\n"
    "with A's error and chi2/dof (the errors multiplied by sqrt(chi2/dof) when it\n"
    "is above 1: the points' scatter, not only their error bars);\n"
    "where the paper's A = 1 / (20 [q + (Q - q)(1 - f)^3]). Two points leave no\n"
    "degree of freedom: the line then gives b and A with \"no error\".\n",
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
    double n_bar[LV_MAX_N * LV_MAX_F], T[LV_MAX_N * LV_MAX_F];
    double T_err[LV_MAX_N * LV_MAX_F]; /* 0: none */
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

/* Keep each row's n_bar, T_leaving and T_leaving_err for the fit (T 0:
 * none; T_err 0: none). */
static void keep(void *ctx, unsigned i, const char *line)
{
    leaving_t *w = ctx;
    double N, f, nerr;
    unsigned long ev, rep, bat;
    w->T[i] = w->n_bar[i] = w->T_err[i] = 0;
    if (sscanf(line, "%lf,%lf,%*[a-z-],%lf,%lf", &N, &f, &w->n_bar[i], &w->T[i]) < 4)
        w->T[i] = 0;
    else if (errbar_on(&w->eb) &&
             sscanf(line, "%*[^,],%*[^,],%*[^,],%*[^,],%*[^,],%lu,%lu,%lu,%lf,%lf", &ev, &rep,
                    &bat, &nerr, &w->T_err[i]) < 5)
        w->T_err[i] = 0;
}

static double prob_d(prob_t p)
{
    return (double)p / (double)RNG_PROB_ONE;
}

static void fit_lines(const leaving_t *w)
{
    static double x[LV_MAX_N], y[LV_MAX_N], sy[LV_MAX_N];
    aj_out_t out = {port_put, NULL};
    unsigned jf, in, m;
    for (jf = 0; jf < w->nf; jf++) {
        double Q = prob_d(w->o.p.Q), q = prob_d(w->o.p.q), g = 1.0 - prob_d(w->f[jf]);
        double A_paper = 1.0 / (20.0 * (q + (Q - q) * g * g * g));
        bool wt = errbar_on(&w->eb), fitted;
        fit_t ft;
        fitw_t fw;
        for (in = m = 0; in < w->nn; in++) {
            unsigned i = jf * w->nn + in;
            if (w->n_bar[i] > LV_FIT_MIN_N && w->T[i] > 0) {
                x[m] = w->n_bar[i];
                sy[m] = w->T_err[i];
                y[m++] = w->T[i];
            }
        }
        fflush(stdout);
        fmt_str(&out, "# fit f=");
        record_prob(&out, w->f[jf]);
        fflush(stdout);
        fitted = wt ? fit_power_weighted(x, y, sy, m, &fw) == 0 : fit_power(x, y, m, &ft) == 0;
        /* Two points leave no degree of freedom: the line through both, and
         * no error (fit.h's NaN), which the line says rather than print. */
        if (fitted && (wt ? isnan(fw.se_b_scaled) : isnan(ft.se_b)))
            printf(": b=%.4f A=%.6g (no error: %u points with n_bar > 10, 0 degrees of"
                   " freedom%s)", wt ? fw.b : ft.b, wt ? fw.A : ft.A, wt ? fw.n : ft.n,
                   wt ? "; weighted by T_leaving_err" : "");
        else if (fitted && wt)
            printf(": b=%.4f +- %.4f A=%.6g +- %.2g chi2/dof=%.3g (%u points with n_bar > 10,"
                   " weighted by T_leaving_err; errors x sqrt(chi2/dof) when above 1)",
                   fw.b, fw.se_b_scaled, fw.A, fw.se_A_scaled, fw.chi2_dof, fw.n);
        else if (fitted)
            printf(": b=%.4f +- %.4f A=%.6g (%u points with n_bar > 10)", ft.b, ft.se_b, ft.A,
                   ft.n);
        else
            printf(": no fit, %u point%s with n_bar > 10 and a leaving event%s", m,
                   m == 1u ? "" : "s", wt ? " and an error" : "");
        printf("; paper: b=" LV_PAPER_B " A=%.6g\n", A_paper);
        fflush(stdout);
    }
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

int cmd_leaving(int argc, char **argv)
{
    static leaving_t w;
    cli_args_t a;
    unsigned jobs;
    int err = cli_parse(&a, &leaving_cmd, argc, argv), status;
    if (err)
        return err == CLI_HELP ? CLI_OK : err;
    w.nn = w.nf = 0;
    sca_params_default(&w.o.p);
    w.o.p.init = SCA_INIT_PBC;
    w.o.multispin = false;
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
    printf("N,f,engine,n_bar,T_leaving,leaving_events%s\n",
           errbar_on(&w.eb) ? ",replicas,batches,n_bar_err,T_leaving_err" : "");
    fflush(stdout);
    status = jobs_run_lines(w.nn * w.nf, jobs, run_point, &w, keep);
    if (status == 0)
        fit_lines(&w);
    return status;
}
