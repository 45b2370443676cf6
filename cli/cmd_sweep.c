/* cmd_sweep.c - antjam sweep: the SCA, or the reduced model's Langevin run
 * or exact stationary answer, over a grid of (f, N), one CSV row per point,
 * each point seeded on its own so a row never depends on the others. */
#include <stdbool.h>
#include <stdio.h>
#include <string.h>
#include "aj_config.h"
#include "aj_err.h"
#include "cli.h"
#include "cmds.h"
#include "errbar.h"
#include "jobs.h"
#include "multispin.h"
#include "parse.h"
#include "port.h"
#include "record.h"
#include "redopt.h"
#include "scaopt.h"
#include "shard.h"

/* Distinct N for one L fit in 2L - 1 values; a --N list may repeat some. */
#define SWEEP_MAX_N (2u * ANTJAM_MAX_L)
#define SWEEP_MAX_F 256u
#define MS_SLOTS_TEXT CLI_STR(MS_SLOTS)

static const cli_flag_t point_flags[] = {
    {"rho", "a[:b:step]", NULL,
     "densities a, a+step, ... up to b inclusive (default " SCAOPT_RHO_DEFAULT ")"},
    {"N", "list", NULL, "particle numbers instead of --rho, comma-separated: 10,20,40"},
    SCAOPT_FLAG_F_LIST,
    {NULL, NULL, NULL, NULL}};

static const cli_flag_t run_flags[] = {
    JOBS_FLAG,
    EB_FLAGS,
    {"shard", "k/m", NULL,
     "run only part k of m (k = 0 .. m-1: items k, k+m, ...), tagged for antjam merge"},
    {"resume", "file", NULL,
     "append to file the rows it does not yet have (a stopped run, same flags)"},
    {"model", "name", "sca",
     "sca (the cellular automaton), langevin (the Langevin equation, run) or "
     "stationary (its exact long-run answer)"},
    {NULL, NULL, NULL, NULL}};

/* The reduced model's flags (--model langevin, stationary). */
static const cli_flag_t reduced_flags[] = {
    {"Gamma", "g", "0.245", "langevin, stationary: noise strength, 0.001 .. 1000"},
    {"dt", "t", "1", "langevin: time step, above 0 and at most 100"},
    {"steps", "n", "1e8", "langevin: steps of each run"},
    {NULL, NULL, NULL, NULL}};

static const cli_flag_t *const tables[] = {point_flags, scaopt_flags, run_flags, reduced_flags, NULL};

typedef enum { MODEL_SCA, MODEL_LANGEVIN, MODEL_STATIONARY } model_t;

static const cli_cmd_t sweep_cmd = {
    "sweep", "[flags]",
    "Runs the SCA at every point of a grid, f outer and N inner, and prints CSV:\n"
    "  L,N,rho,f,Q,q,mcs,burn,seed,init,engine,J,v,S,n_bar,T_leaving,flux_events,\n"
    "  moves,leaving_events\n"
    "one row per point. Observables have 9 decimals; T_leaving is empty when there\n"
    "was no leaving event; rho is N / (2L) as run; engine is the one that ran.\n",
    tables,
    "Each point's seed is rng_derive(--seed, N, f as a 2^-31 fixed-point integer)\n"
    "shifted right by one bit (so it has at most 19 digits), and the seed column\n"
    "prints that derived seed: `antjam sca --seed <seed>` with the row's other\n"
    "parameters (--engine included) reproduces the row exactly.\n"
    "--engine multispin runs the points (all at one L: --init pbc needs --L) in\n"
    "words of up to " MS_SLOTS_TEXT " points, one point per bit slot, in grid order; it\n"
    "measures J, v, S and n_bar, not leaving events: T_leaving and leaving_events\n"
    "are empty. The rows of one word share its seed, rng_derive(--seed, N, f +\n"
    "2^32) of its first point shifted right by one bit, printed in each of its\n"
    "rows, and so share one stream of cell picks: they are not independent of one\n"
    "another (error bars from independent words or runs, never from the rows of\n"
    "one word). A slot's initial condition is seeded as the point's own. Rerunning\n"
    "the same sweep reproduces a row; `antjam sca --seed` does not.\n"
    "A --rho range is stepped in exact units of 1e-9; each rho becomes\n"
    "N = round(rho * 2L), and a point whose N equals the previous point's N is\n"
    "dropped, so every N runs once. A --N list runs as given.\n"
    "With --init pbc and no --L, each point has L = (N + 20) / 2 (use --N then).\n"
    "--model langevin runs antjam langevin at each point (--mcs, --burn, --init,\n"
    "--engine do not apply; L may be up to 32767) and prints\n"
    "  L,N,rho,f,Q,q,Gamma,dt,steps,seed,n_bar,J\n"
    "with the seed derived as above (antjam langevin --seed <seed> reproduces the\n"
    "row); --model stationary prints the exact answer (antjam stationary):\n"
    "  L,N,rho,f,Q,q,Gamma,n_bar,J,n_bar_err\n"};

typedef struct {
    scaopt_t o;
    eb_plan_t eb;   /* --replicas, --batches (the SCA only) */
    model_t model;
    uint64_t gamma_e9, dt_e9, steps; /* the reduced model's */
    uint16_t L[SWEEP_MAX_N], N[SWEEP_MAX_N];
    prob_t f[SWEEP_MAX_F];
    unsigned nn, nf;
} sweep_t;

/* The observables with error columns, in the CSV's order. */
static const int eb_which[] = {EB_J, EB_V, EB_S, EB_N, EB_T, EB_OBS};
static const char *const eb_names[] = {"J", "v", "S", "n_bar", "T_leaving", NULL};

/* The SCA's parameters at point i of the grid, f outer and N inner, its
 * seed derived. */
static void sca_at(const sweep_t *w, unsigned i, sca_params_t *p)
{
    unsigned in = i % w->nn;
    *p = w->o.p;
    p->f = w->f[i / w->nn];
    p->L = w->L[in];
    p->N = w->N[in];
    p->seed = scaopt_point_seed(w->o.p.seed, p->N, p->f);
}

/* One row of the SCA: its values, then the error columns when asked for. */
static void sca_row(const aj_out_t *out, const sweep_t *w, const sca_params_t *p, bool ms,
                    const sca_counts_t *c, const eb_acc_t *acc)
{
    rec_csv_values(out, p, w->o.engine, ms, w->o.burn, c);
    if (eb_on(&w->eb))
        eb_columns(out, &w->eb, acc, eb_which);
    fmt_char(out, '\n');
}

/* Point i of the grid, f outer and N inner. */
static void run_point(void *ctx, unsigned i, const aj_out_t *out)
{
    static eng_t e;
    const sweep_t *w = ctx;
    scaopt_t pt = w->o;
    sca_counts_t total;
    eb_acc_t acc;
    sca_at(w, i, &pt.p);
    eb_run_point(&e, &pt, &w->eb, &total, &acc);
    sca_row(out, w, &pt.p, false, &total, &acc);
}

/* The multispin engine's word wi: points MS_SLOTS wi .. (the last word may
 * hold fewer). */
static unsigned word_rows(void *ctx, unsigned wi)
{
    const sweep_t *w = ctx;
    unsigned n = w->nn * w->nf, first = wi * MS_SLOTS;
    return n - first < MS_SLOTS ? n - first : MS_SLOTS;
}

/* The seed of word wi: its first point's with f + 2^32 (never a point's own
 * f), so the pick stream is not any slot's initial-condition stream. */
static uint64_t word_seed(const sweep_t *w, unsigned wi)
{
    sca_params_t p;
    sca_at(w, wi * MS_SLOTS, &p);
    return scaopt_point_seed(w->o.p.seed, p.N, (uint64_t)p.f + 0x100000000ull);
}

/* Word wi of the grid on the multispin engine: one row per slot, in point order. */
static void run_word(void *ctx, unsigned wi, const aj_out_t *out)
{
    static ms_t m;
    static sca_params_t p[MS_SLOTS];
    static sca_counts_t total[MS_SLOTS];
    static eb_acc_t acc[MS_SLOTS];
    const sweep_t *w = ctx;
    unsigned ns = word_rows(ctx, wi), s;
    uint64_t seed = word_seed(w, wi);
    for (s = 0; s < ns; s++)
        sca_at(w, wi * MS_SLOTS + s, &p[s]);
    if (eb_run_word(&m, p[0].L, seed, p, ns, w->o.burn, w->o.mcs, &w->eb, total, acc)) {
        /* every point was validated, all at one L: a harness bug */
        fprintf(stderr, "antjam: internal error: ms_init refused validated parameters\n");
        port_exit(CLI_EXIT_FAIL);
    }
    for (s = 0; s < ns; s++) {
        p[s].seed = seed;
        sca_row(out, w, &p[s], true, &total[s], &acc[s]);
    }
}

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

/* The reduced model at point i: its parameters, seed derived as for the SCA. */
static void reduced_at(const sweep_t *w, unsigned i, lgv_params_t *p)
{
    unsigned in = i % w->nn;
    lgv_params_default(p);
    p->model.L = w->L[in];
    p->model.N = FX_INT(w->N[in]);
    p->model.Q = w->o.p.Q;
    p->model.q = w->o.p.q;
    p->model.f = w->f[i / w->nn];
    p->gamma = fx_from_e9(w->gamma_e9);
    p->dt = fx_from_e9(w->dt_e9);
    p->seed = scaopt_point_seed(w->o.p.seed, w->N[in], p->model.f);
}

/* L,N,rho,f,Q,q,Gamma, the columns both reduced rows start with. */
static void reduced_columns(const aj_out_t *out, const sweep_t *w, const lgv_params_t *p)
{
    fmt_u64(out, p->model.L);
    fmt_char(out, ',');
    fmt_u64(out, (uint64_t)(p->model.N / FX_ONE));
    fmt_char(out, ',');
    fmt_ratio_trim(out, (uint64_t)(p->model.N / FX_ONE), 2u * (uint64_t)p->model.L, 9);
    fmt_char(out, ',');
    rec_prob(out, p->model.f);
    fmt_char(out, ',');
    rec_prob(out, p->model.Q);
    fmt_char(out, ',');
    rec_prob(out, p->model.q);
    fmt_char(out, ',');
    rec_e9(out, w->gamma_e9);
    fmt_char(out, ',');
}

static void run_langevin(void *ctx, unsigned i, const aj_out_t *out)
{
    static lgv_t s;
    const sweep_t *w = ctx;
    lgv_params_t p;
    reduced_at(w, i, &p);
    if (lgv_init(&s, &p) != AJ_OK)
        return; /* validated when the grid was built */
    lgv_run(&s, w->steps);
    reduced_columns(out, w, &p);
    rec_e9(out, w->dt_e9);
    fmt_char(out, ',');
    fmt_u64(out, w->steps);
    fmt_char(out, ',');
    fmt_u64(out, p.seed);
    fmt_char(out, ',');
    fx_fmt_trim(out, lgv_n_bar(&s), 9);
    fmt_char(out, ',');
    fx_fmt_trim(out, lgv_J(&s), 9);
    fmt_char(out, '\n');
}

static void run_stationary(void *ctx, unsigned i, const aj_out_t *out)
{
    const sweep_t *w = ctx;
    lgv_params_t p;
    reduced_model_t m;
    reduced_stat_t st;
    reduced_at(w, i, &p);
    if (reduced_init(&m, &p.model) != AJ_OK || reduced_stationary(&m, p.gamma, &st) != AJ_OK)
        return;
    reduced_columns(out, w, &p);
    fx_fmt_trim(out, st.n_bar, 9);
    fmt_char(out, ',');
    fx_fmt_trim(out, st.J, 9);
    fmt_char(out, ',');
    fmt_ratio_trim(out, (uint64_t)st.err, (uint64_t)FX_ONE, 12);
    fmt_char(out, '\n');
}

/* Check one point's N and keep it (rho ranges drop a repeated N). */
static int add_n(const cli_args_t *a, sweep_t *w, const scaopt_n_t *n, bool dedup)
{
    int err = w->model == MODEL_SCA ? scaopt_point(a, &w->o, n) : reduced_point(a, w, n);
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
    static const char *const sca_only[6] = {"mcs", "burn", "init", "engine", "replicas",
                                            "batches"};
    const char *name = cli_text(a, "model");
    unsigned i;
    int err;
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
        return AJ_OK;
    }
    for (i = 0; i < 6; i++)
        if (cli_given(a, sca_only[i]))
            return cli_fail(a, sca_only[i], "only with --model sca");
    if (w->model == MODEL_STATIONARY && (cli_given(a, "dt") || cli_given(a, "steps")))
        return cli_fail(a, cli_given(a, "dt") ? "dt" : "steps", "only with --model langevin");
    if ((err = redopt_gamma(a, &w->gamma_e9)))
        return err;
    return redopt_run(a, &w->dt_e9, &w->steps);
}

/* The parameter columns row r of item it would start with, each followed
 * by its comma: what --resume checks a kept row against. */
static void row_params(const sweep_t *w, unsigned it, unsigned r, const aj_out_t *o)
{
    lgv_params_t lp;
    sca_params_t p;
    sca_counts_t c;
    char row[512];
    fmt_buf_t b;
    aj_out_t ro;
    unsigned i, commas;
    if (w->model != MODEL_SCA) {
        reduced_at(w, it, &lp);
        reduced_columns(o, w, &lp);
        if (w->model == MODEL_LANGEVIN) {
            rec_e9(o, w->dt_e9);
            fmt_char(o, ',');
            fmt_u64(o, w->steps);
            fmt_char(o, ',');
            fmt_u64(o, lp.seed);
            fmt_char(o, ',');
        }
        return;
    }
    /* The SCA's row with no counts but its MCS, up to the engine column. */
    sca_at(w, w->o.multispin ? it * MS_SLOTS + r : it, &p);
    if (w->o.multispin)
        p.seed = word_seed(w, it);
    sca_counts_copy(&c, &(sca_counts_t){0});
    c.mcs = w->o.mcs * w->eb.replicas;
    fmt_buf_init(&b, &ro, row, sizeof row);
    rec_csv_values(&ro, &p, w->o.engine, w->o.multispin, w->o.burn, &c);
    for (i = commas = 0; row[i] && commas < 11u; i++) {
        fmt_char(o, row[i]);
        commas += row[i] == ',';
    }
}

/* What runs: the sweep's items (points, or multispin words), or the shard's. */
typedef struct {
    sweep_t *w;
    unsigned items;     /* the whole sweep's */
    shard_t sh;         /* 0/1 without --shard */
    unsigned skip;      /* the shard's items already done (--resume) */
    jobs_point_fn run;  /* one item */
} plan_t;

/* The sweep's item of the j-th item this run prints. */
static unsigned plan_item(const plan_t *pl, unsigned j)
{
    return pl->sh.k + (pl->skip + j) * pl->sh.m;
}

/* The items of the shard. */
static unsigned plan_count(const plan_t *pl)
{
    return pl->items > pl->sh.k ? (pl->items - pl->sh.k - 1u) / pl->sh.m + 1u : 0u;
}

static unsigned item_rows(const plan_t *pl, unsigned it)
{
    return pl->w->model == MODEL_SCA && pl->w->o.multispin ? word_rows(pl->w, it) : 1u;
}

static void plan_run(void *ctx, unsigned j, const aj_out_t *out)
{
    const plan_t *pl = ctx;
    pl->run(pl->w, plan_item(pl, j), out);
}

static unsigned plan_rows(void *ctx, unsigned j)
{
    const plan_t *pl = ctx;
    return item_rows(pl, plan_item(pl, j));
}

static bool plan_row_ok(void *ctx, unsigned j, unsigned r, const char *line, size_t len)
{
    const plan_t *pl = ctx;
    char want[512];
    fmt_buf_t b;
    aj_out_t o;
    size_t n;
    fmt_buf_init(&b, &o, want, sizeof want);
    row_params(pl->w, plan_item(pl, j), r, &o);
    n = strlen(want);
    return len >= n && memcmp(line, want, n) == 0;
}

/* The CSV header, and before it the tag of a shard, into head. */
static int plan_head(const cli_args_t *a, const plan_t *pl, char *head, size_t size)
{
    static const char *const not_in_key[] = {"jobs", "shard", "resume", NULL};
    static char key[4096];
    fmt_buf_t b;
    aj_out_t o;
    size_t n = 0;
    unsigned per = item_rows(pl, 0), rows = 0, i;
    if (cli_given(a, "shard")) {
        for (i = 0; i < pl->items; i++)
            rows += item_rows(pl, i);
        if (shard_key(a, not_in_key, key, sizeof key) ||
            shard_tag(head, size, &pl->sh, pl->items, per, rows, key))
            return cli_fail(a, "shard", "the flags are too long for a shard's tag line");
        n = strlen(head);
    }
    fmt_buf_init(&b, &o, head + n, (unsigned)(size - n));
    switch (pl->w->model) {
    case MODEL_LANGEVIN: fmt_str(&o, "L,N,rho,f,Q,q,Gamma,dt,steps,seed,n_bar,J"); break;
    case MODEL_STATIONARY: fmt_str(&o, "L,N,rho,f,Q,q,Gamma,n_bar,J,n_bar_err"); break;
    default:
        rec_csv_names(&o);
        if (eb_on(&pl->w->eb))
            eb_header(&o, eb_names);
    }
    fmt_char(&o, '\n');
    return AJ_OK;
}

/* --shard and --resume into the plan; the head printed unless the resumed
 * file has it. */
static int plan_start(const cli_args_t *a, plan_t *pl)
{
    static char head[8192];
    char msg[160];
    shard_run_t run;
    bool fresh = true;
    int err;
    pl->sh.k = 0;
    pl->sh.m = 1;
    pl->skip = 0;
    if (cli_given(a, "shard") && shard_parse(cli_text(a, "shard"), &pl->sh, msg, sizeof msg))
        return cli_fail(a, "shard", "%s", msg);
    if ((err = plan_head(a, pl, head, sizeof head)))
        return err;
    if (cli_given(a, "resume")) {
        unsigned done;
        run.head = head;
        run.items = plan_count(pl);
        run.rows = plan_rows;
        run.row_ok = plan_row_ok;
        run.ctx = pl;
        if (shard_resume(cli_text(a, "resume"), &run, &done, &fresh))
            return CLI_EXIT_FAIL;
        pl->skip = done;
    }
    if (fresh)
        fputs(head, stdout);
    return AJ_OK;
}

int cmd_sweep(int argc, char **argv)
{
    static sweep_t w;
    static plan_t pl;
    cli_args_t a;
    unsigned jobs;
    int err = cli_parse(&a, &sweep_cmd, argc, argv);
    if (err)
        return err == CLI_HELP ? CLI_OK : err;
    w.nn = w.nf = 0;
    if ((err = parse_model(&a, &w)) || (err = scaopt_parse_ms(&a, &w.o, true)) ||
        (err = scaopt_f_list(&a, w.f, SWEEP_MAX_F, &w.nf)))
        return err;
    if (cli_given(&a, "N") && cli_given(&a, "rho"))
        return cli_fail(&a, "rho", "cannot be used with --N (give one of them)");
    if (w.o.multispin && w.o.p.init == SCA_INIT_PBC && !w.o.L_given)
        return cli_fail(&a, "init", "pbc without --L gives each point its own L, and "
                                    "--engine multispin runs all points at one L: give --L");
    if ((err = cli_given(&a, "N") ? cli_list(&a, "N", n_item, &w) : rho_range(&a, &w)) ||
        (err = jobs_count(&a, &jobs)) || (err = eb_parse(&a, w.o.mcs, &w.eb)))
        return err;

    pl.w = &w;
    pl.items = w.nn * w.nf;
    switch (w.model) {
    case MODEL_LANGEVIN: pl.run = run_langevin; break;
    case MODEL_STATIONARY: pl.run = run_stationary; break;
    default:
        pl.run = w.o.multispin ? run_word : run_point;
        if (w.o.multispin)
            pl.items = (pl.items + MS_SLOTS - 1u) / MS_SLOTS;
    }
    if ((err = plan_start(&a, &pl)))
        return err;
    return jobs_run_rows(plan_count(&pl) - pl.skip, jobs, plan_run, &pl, plan_rows);
}
