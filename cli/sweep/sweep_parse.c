/* sweep_parse.c - antjam sweep's flags: the command's table and help, the
 * grid they describe (sweep_parse), and the sweep's key, the same flags in
 * one fixed form (sweep_key). */
#include <stdbool.h>
#include <stdio.h>
#include <string.h>
#include "base/aj_config.h"
#include "base/aj_err.h"
#include "cli.h"
#include "sweep/errbar.h"
#include "sweep/jobs.h"
#include "sca/multispin.h"
#include "text/parse.h"
#include "record.h"
#include "redopt.h"
#include "scaopt.h"
#include "sweep/sweep.h"
#include "spellopt.h"

#define MULTISPIN_LANE_TEXT CLI_STR(MULTISPIN_LANE_BITS)

const cli_flag_t sweep_point_flags[] = {
    {"rho", "a[:b:step]", NULL,
     "densities a, a+step, ... up to b inclusive (default " SCAOPT_RHO_DEFAULT ")"},
    {"N", "list", NULL, "particle numbers instead of --rho, comma-separated: 10,20,40"},
    SCAOPT_FLAG_F_LIST,
    CLI_FLAGS_END};

static const cli_flag_t run_flags[] = {
    JOBS_FLAG,
    {"word-bits", "B", NULL,
     "multispin's word width: 64, 128, 256 (AVX2) or 512 (AVX-512) bits (default: "
     "by the CPU and the replicas; the rows are the same bytes)"},
    ERRBAR_FLAGS,
    {"jam-fraction", NULL, NULL,
     "add each point's fraction of MCS after which n(t) is in a jam (by --up, --down)"},
    SPELLOPT_FLAGS,
    {"shard", "k/m", NULL,
     "run only part k of m (k = 0 .. m-1: items k, k+m, ...), tagged for antjam merge"},
    {"resume", "file", NULL,
     "append to file the rows it does not yet have (a stopped run, same flags)"},
    {"model", "name", "sca",
     "sca (the cellular automaton), langevin (the Langevin equation, run) or "
     "stationary (its exact long-run answer)"},
    CLI_FLAGS_END};

const cli_cmd_t sweep_cmd = {
    "sweep", "[flags]",
    "Runs the SCA at every point of a grid, f outer and N inner, and prints CSV:\n"
    "  L,N,rho,f,Q,q,mcs,burn,seed,init,engine,J,v,S,n_bar,T_leaving,flux_events,\n"
    "  moves,leaving_events\n"
    "one row per point, the observables to 9 decimals:\n"
    RECORD_COLUMNS_HELP
    "with seed the point's derived seed (below) and T_leaving empty when there\n"
    "was no leaving event.\n"
    "With --replicas R or --batches B (R, B > 1) each row also has\n"
    "  replicas,batches,J_err,v_err,S_err,n_bar_err,T_leaving_err\n"
    "R and B, and the standard errors of J, v, S, n_bar and T_leaving (empty when\n"
    "undefined).\n"
    "--model langevin runs antjam langevin at each point (--mcs, --burn, --init,\n"
    "--engine do not apply; L may be up to 32767) and prints\n"
    "  L,N,rho,f,Q,q,Gamma,dt,steps,seed,n_bar,J\n"
    "with the seed derived as above (antjam langevin --seed <seed> reproduces the\n"
    "row); --model stationary prints the exact answer (antjam stationary):\n"
    "  L,N,rho,f,Q,q,Gamma,n_bar,J,n_bar_err\n"
    "L .. q as above; Gamma: the noise strength (<xi xi> = 2 Gamma delta); dt:\n"
    "the time step, in the drift's unit of time (an MCS); steps: the steps run;\n"
    "n_bar: the mean of n, the PBC's particles (langevin: after each step;\n"
    "stationary: under the exact stationary density); J = v (N - n_bar) / (2L),\n"
    "the model's flux per unit of time; n_bar_err: a bound on |n_bar - exact|.\n",
    CLI_TABLES(sweep_point_flags, scaopt_flags, run_flags, redopt_sweep_flags),
    "Each point's seed is rng_derive(--seed, N, f as a 2^-31 fixed-point integer)\n"
    "shifted right by one bit (so it has at most 19 digits), and the seed column\n"
    "prints that derived seed: `antjam sca --seed <seed>` with the row's other\n"
    "parameters (--engine included) reproduces the row exactly.\n"
    "--engine multispin runs the points (all at one L: --init pbc needs --L) in\n"
    "lanes of up to " MULTISPIN_LANE_TEXT " points, one point per bit slot, in grid order; it\n"
    "measures J, v, S and n_bar, not leaving events: T_leaving and leaving_events\n"
    "are empty. The rows of one lane share its seed, rng_derive(--seed, N, f +\n"
    "2^32) of its first point shifted right by one bit, printed in each of its\n"
    "rows, and so share one stream of cell picks: they are not independent of one\n"
    "another (error bars from replicas, never from the rows of one lane). A\n"
    "slot's initial condition is seeded as the point's own. Lanes run side by\n"
    "side in words of 64 to 512 bits (--word-bits; by default the narrowest that\n"
    "holds a process's replicas, of those this CPU runs); every width gives the\n"
    "same bytes. Rerunning the same sweep reproduces a row; `antjam sca --seed`\n"
    "does not.\n"
    "A --rho range is stepped in exact units of 1e-9; each rho becomes\n"
    "N = round(rho * 2L), and a point whose N equals the previous point's N is\n"
    "dropped, so every N runs once. A --N list runs as given.\n"
    "With --init pbc and no --L, each point has L = (N + 20) / 2 (use --N then).\n"
    "Error bars (--model sca): --replicas R runs each point R times, replica r\n"
    "seeded rng_derive(<the row's seed>, r, 2^34) shifted right by one bit\n"
    "(replica 0: the row's seed, so --replicas 1 is the plain sweep), multispin\n"
    "lanes likewise (each replica a lane of its own: its pick stream and every\n"
    "slot); the row's observables and\n"
    "counts pool the R runs (mcs is R times --mcs) and *_err is the standard\n"
    "error of the R runs' mean. --batches B cuts each point's one window into B\n"
    "batches: the columns are those of the plain sweep, and *_err the batch-means\n"
    "standard error, good only when a batch is far longer than the correlation\n"
    "time (and conservative for J, whose neighbouring batches anticorrelate).\n"
    ERRBAR_T_HELP
    "--jam-fraction (--model sca) adds the columns\n"
    "  up,down,jam_fraction\n"
    "and with --replicas or --batches then jam_fraction_err (the error of the runs'\n"
    "or batches' jam fractions, as the others): the fraction of the window's MCS\n"
    "after which n(t), the path-blocking cluster's size, is in a jam by antjam\n"
    "lifetimes' hysteresis (a jam from n >= up N, free flow again from n < down N;\n"
    "at the window's start, after the burn-in, a jam when n >= up N there). With a\n"
    "scalar engine it is antjam lifetimes' jam_fraction at the same point, seed and\n"
    "--burn; --engine multispin measures it slot by slot.\n"
    "--shard k/m runs items k, k + m, ... (items: the points, or the multispin\n"
    "engine's lanes of points) and prints a tag line before the header,\n"
    "  # antjam shard k/m items=I per=P rows=R of: <flags>\n"
    "(the whole sweep's items, the rows of its first item, all its rows, then\n"
    "every flag that shapes a row, in one fixed form); antjam merge puts\n"
    "the m parts back into the unsplit sweep's bytes. With SLURM: --array=0-(m-1)\n"
    "and --shard $SLURM_ARRAY_TASK_ID/m. --resume FILE appends to FILE (created\n"
    "if missing) the rows it does not have: a stopped run started again with the\n"
    "same flags ends byte-identical to an uninterrupted one; a row cut short (and\n"
    "a multispin lane with rows missing) runs again; a FILE from other flags (any\n"
    "row whose parameter columns differ from this sweep's there) is refused and\n"
    "left as it is, and so is one that is not a regular file. A FILE that already\n"
    "holds the whole run is left untouched (nothing runs).\n"};


/* The reduced model's L and N for one point: L up to REDUCED_L_MAX, any N in
 * 1 .. 2L-1 (whole, like the SCA's, so the two sweeps share their grid). */
static int reduced_point(const cli_args_t *a, sweep_t *w, const scaopt_n_t *n)
{
    const char *nf = n->is_rho ? "rho" : "N";
    uint64_t L = w->o.L_given ? w->o.L : SCAOPT_L_DEFAULT, N;
    if (L < 1u || L > REDUCED_L_MAX)
        return cli_fail(a, "L", "%s (got '%s')", aj_strerror(AJ_ERR_RED_L), cli_text(a, "L"));
    N = scaopt_N(n, L);
    if (N < 1u || N >= 2u * L)
        return cli_fail(a, nf, "%s (got '%s', so N = %llu; L = %llu)",
                        aj_strerror(AJ_ERR_RED_N), n->text, (unsigned long long)N,
                        (unsigned long long)L);
    w->o.p.L = (uint16_t)L;
    w->o.p.N = (uint16_t)N;
    return AJ_OK;
}

/* Check one point's N and keep it (rho ranges drop a repeated N). */
static int add_n(const cli_args_t *a, sweep_t *w, const scaopt_n_t *n, bool dedup)
{
    bool sca = w->model == MODEL_SCA || w->model == MODEL_LIFETIMES;
    int err = sca ? scaopt_point(a, &w->o, n) : reduced_point(a, w, n);
    if (err)
        return err;
    if (dedup && w->nn && w->N[w->nn - 1] == w->o.p.N && w->L[w->nn - 1] == w->o.p.L)
        return AJ_OK;
    if (w->nn == SWEEP_MAX_N)
        return cli_fail(a, n->is_rho ? "rho" : "N", "more than %u points", SWEEP_MAX_N);
    w->L[w->nn] = w->o.p.L;
    w->N[w->nn++] = w->o.p.N;
    return AJ_OK;
}

/* One item of a --N list, run as given. */
static int n_item(const cli_args_t *a, const char *name, const char *item, void *ctx)
{
    scaopt_n_t n;
    int err;
    n.is_rho = false;
    n.text = item;
    if ((err = cli_u64(a, name, item, UINT64_MAX, &n.value)))
        return err;
    return add_n(a, ctx, &n, false);
}

/* One rho of a range, in units of 1e-9: 0 .. 1. */
static int rho_value(const cli_args_t *a, const char *name, const char *text, uint64_t *v)
{
    return cli_fixed(a, name, text, 9, PARSE_E9, v);
}

/* "a" or "a:b:step" of rho; a point whose N repeats the previous one's is dropped. */
static int rho_range(const cli_args_t *a, sweep_t *w)
{
    const char *text = cli_given(a, "rho") ? cli_text(a, "rho") : SCAOPT_RHO_DEFAULT;
    char label[32];
    fmt_buf_t lb;
    aj_out_t lo;
    uint64_t v[3], r;
    scaopt_n_t n;
    int err;
    if ((err = cli_range(a, "rho", text, rho_value, v)))
        return err;
    /* The range as run, for the key: b the last value it reaches. */
    w->rho[0] = v[0];
    w->rho[1] = v[0] + (v[1] - v[0]) / v[2] * v[2];
    w->rho[2] = v[2];
    n.is_rho = true;
    n.text = label;
    for (r = v[0]; r <= v[1]; r += v[2]) {
        /* the point as text for messages, not the user's a:b:step */
        fmt_buf_init(&lb, &lo, label, sizeof label);
        fmt_ratio_trim(&lo, r, PARSE_E9, 9);
        n.value = r;
        if ((err = add_n(a, w, &n, true)))
            return err;
    }
    return AJ_OK;
}

/* --model and the flags that belong to one model only. */
static int parse_model(const cli_args_t *a, sweep_t *w)
{
    static const char *const sca_only[7] = {"mcs", "burn", "init", "engine", "replicas",
                                            "batches", "jam-fraction"};
    const char *name;
    unsigned i;
    int err;
    if (!cli_has(a, "model")) {
        w->model = MODEL_LIFETIMES;
        return spellopt_parse(a, &w->rule);
    }
    if (!cli_given(a, "jam-fraction") && (cli_given(a, "up") || cli_given(a, "down")))
        return cli_fail(a, cli_given(a, "up") ? "up" : "down", "only with --jam-fraction");
    name = cli_text(a, "model");
    if (strcmp(name, "sca") == 0)
        w->model = MODEL_SCA;
    else if (strcmp(name, "langevin") == 0)
        w->model = MODEL_LANGEVIN;
    else if (strcmp(name, "stationary") == 0)
        w->model = MODEL_STATIONARY;
    else
        return cli_fail(a, "model", "sca, langevin or stationary (got '%s')", name);
    if (w->model == MODEL_SCA) {
        if (cli_given(a, "Gamma") || cli_given(a, "dt") || cli_given(a, "steps"))
            return cli_fail(a, cli_given(a, "Gamma") ? "Gamma" : cli_given(a, "dt") ? "dt" : "steps",
                            "only with --model langevin or stationary");
        return cli_given(a, "jam-fraction") ? spellopt_parse(a, &w->rule) : AJ_OK;
    }
    for (i = 0; i < 7; i++)
        if (cli_given(a, sca_only[i]))
            return cli_fail(a, sca_only[i], "only with --model sca");
    if (w->model == MODEL_STATIONARY && (cli_given(a, "dt") || cli_given(a, "steps")))
        return cli_fail(a, cli_given(a, "dt") ? "dt" : "steps", "only with --model langevin");
    if ((err = redopt_gamma(a, &w->gamma_e9)))
        return err;
    return redopt_run(a, &w->dt_e9, &w->steps);
}

/* --word-bits: a width this build has and this CPU runs, multispin only. */
static int word_bits(const cli_args_t *a, sweep_t *w)
{
    uint64_t b;
    int err;
    w->word_bits = 0;
    if (!cli_has(a, "word-bits") || !cli_given(a, "word-bits")) /* lifetimes has none */
        return AJ_OK;
    if (!w->o.multispin)
        return cli_fail(a, "word-bits", "only with --engine multispin");
    if ((err = cli_u64(a, "word-bits", cli_text(a, "word-bits"), 4096, &b)))
        return err;
    if (!widths_get((unsigned)b))
        return cli_fail(a, "word-bits", "%s: %s (widths built: %s)", cli_text(a, "word-bits"),
                        widths_why((unsigned)b), widths_built());
    w->word_bits = (unsigned)b;
    return AJ_OK;
}

int sweep_parse(cli_args_t *a, const cli_cmd_t *cmd, int argc, char **argv, sweep_t *w)
{
    int err;
    if ((err = cli_parse(a, cmd, argc, argv)))
        return err;
    w->nn = w->nf = 0;
    w->by_rho = !cli_given(a, "N");
    if ((err = parse_model(a, w)) || (err = scaopt_parse_ms(a, &w->o, w->model == MODEL_SCA)) ||
        (err = scaopt_f_list(a, w->f, SWEEP_MAX_F, &w->nf)))
        return err;
    if (cli_given(a, "N") && cli_given(a, "rho"))
        return cli_fail(a, "rho", "cannot be used with --N (give one of them)");
    if (w->o.multispin && w->o.p.init == SCA_INIT_PBC && !w->o.L_given)
        return cli_fail(a, "init", "pbc without --L gives each point its own L, and "
                                   "--engine multispin runs all points at one L: give --L");
    if ((err = cli_given(a, "N") ? cli_list(a, "N", n_item, w) : rho_range(a, w)) ||
        (err = jobs_count(a, &w->jobs)) || (err = errbar_parse(a, w->o.mcs, &w->eb)))
        return err;
    if ((err = word_bits(a, w)))
        return err;
    if (w->model == MODEL_SCA && cli_given(a, "jam-fraction")) {
        w->eb.jam = true;
        w->eb.rule = w->rule;
    }
    return AJ_OK;
}

/* " --name=" of the key. */
static void key_flag(const aj_out_t *o, const char *name)
{
    fmt_str(o, " --");
    fmt_str(o, name);
    fmt_char(o, '=');
}

static void key_u64(const aj_out_t *o, const char *name, uint64_t v)
{
    key_flag(o, name);
    fmt_u64(o, v);
}

static void key_prob(const aj_out_t *o, const char *name, prob_t p)
{
    key_flag(o, name);
    record_prob(o, p);
}

static void key_e9(const aj_out_t *o, const char *name, uint64_t v)
{
    key_flag(o, name);
    record_e9(o, v);
}

static void key_word(const aj_out_t *o, const char *name, const char *v)
{
    key_flag(o, name);
    fmt_str(o, v);
}

/* --rho as run, or the --N list; then --f. */
static void key_grid(const aj_out_t *o, const sweep_t *w)
{
    unsigned i;
    if (w->by_rho) {
        key_e9(o, "rho", w->rho[0]);
        if (w->rho[1] != w->rho[0]) {
            fmt_char(o, ':');
            record_e9(o, w->rho[1]);
            fmt_char(o, ':');
            record_e9(o, w->rho[2]);
        }
    } else {
        key_flag(o, "N");
        for (i = 0; i < w->nn; i++) {
            if (i)
                fmt_char(o, ',');
            fmt_u64(o, w->N[i]);
        }
    }
    key_flag(o, "f");
    for (i = 0; i < w->nf; i++) {
        if (i)
            fmt_char(o, ',');
        record_prob(o, w->f[i]);
    }
}

/* --up and --down, reduced. */
static void key_rule(const aj_out_t *o, const sweep_t *w)
{
    key_flag(o, "up");
    spellopt_put(o, w->rule.up_num, w->rule.up_den);
    key_flag(o, "down");
    spellopt_put(o, w->rule.down_num, w->rule.down_den);
}

int sweep_key(const sweep_t *w, char *buf, size_t size)
{
    static const char *const model[] = {"sca", "langevin", "stationary"};
    fmt_buf_t b;
    aj_out_t o;
    bool lt = w->model == MODEL_LIFETIMES, sca = w->model == MODEL_SCA || lt;
    if (size < 2u || size > 0xffffffffu)
        return -1;
    fmt_buf_init(&b, &o, buf, (unsigned)size);
    key_grid(&o, w);
    /* pbc without --L gives each point its own L; otherwise every point has one. */
    if (!sca || w->o.L_given || w->o.p.init != SCA_INIT_PBC)
        key_u64(&o, "L", w->o.L_given ? w->o.L : SCAOPT_L_DEFAULT);
    key_prob(&o, "Q", w->o.p.Q);
    key_prob(&o, "q", w->o.p.q);
    if (sca) {
        key_u64(&o, "mcs", w->o.mcs);
        key_u64(&o, "burn", w->o.burn);
    }
    if (w->model != MODEL_STATIONARY) /* the exact answer draws no random number */
        key_u64(&o, "seed", w->o.p.seed);
    if (sca) {
        key_word(&o, "init", scaopt_init_name(w->o.p.init));
        key_word(&o, "engine", w->o.multispin ? SCAOPT_MULTISPIN : engine_name(w->o.engine));
        key_u64(&o, "replicas", w->eb.replicas);
    }
    if (lt) { /* lifetimes has no --batches and no --model, but --up and --down */
        key_rule(&o, w);
        return b.n + 1u < b.size ? 0 : -1;
    }
    if (sca)
        key_u64(&o, "batches", w->eb.batches);
    key_word(&o, "model", model[w->model]);
    if (w->eb.jam) {
        fmt_str(&o, " --jam-fraction"); /* a switch: no value */
        key_rule(&o, w);
    }
    if (!sca)
        key_e9(&o, "Gamma", w->gamma_e9);
    if (w->model == MODEL_LANGEVIN) {
        key_e9(&o, "dt", w->dt_e9);
        key_u64(&o, "steps", w->steps);
    }
    /* A full buffer may have dropped the key's end. */
    return b.n + 1u < b.size ? 0 : -1;
}
