/* lifetimes.c - antjam lifetimes: the spells of free flow and of the jam of
 * the SCA (core/sca/spell.h's rule on n(t) at every MCS) at every point of a
 * sweep's grid, their mean lengths with errors (cli/spellstat.h) and, with
 * --hist, the survival function of each state's spells. The grid, the key,
 * --shard and --resume are the sweep's (sweep.h, MODEL_LIFETIMES); here the
 * command's table, one point's run and its rows. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "base/aj_err.h"
#include "cli.h"
#include "record.h"
#include "spellopt.h"
#include "spellstat.h"
#include "sweep/errbar.h"
#include "sweep/jobs.h"
#include "sweep/sweep.h"

static const cli_flag_t lifetimes_run_flags[] = {
    SPELLOPT_FLAGS,
    JOBS_FLAG,
    {"replicas", "R", "1", "independent runs per point, their spells pooled"},
    {"hist", "file", NULL,
     "write the survival function of each state's spells there (CSV)"},
    {"shard", "k/m", NULL,
     "run only part k of m (k = 0 .. m-1: points k, k+m, ...), tagged for antjam merge"},
    {"resume", "file", NULL,
     "append to file the rows it does not yet have (a stopped run, same flags)"},
    CLI_FLAGS_END};

const cli_cmd_t lifetimes_cmd = {
    "lifetimes", "[flags]",
    "Runs the SCA at every point of a grid, f outer and N inner, cuts n(t), the\n"
    "path-blocking cluster's size after every MCS of the window, into spells of\n"
    "free flow and of the jam by the LED's hysteresis (a jam from n >= up N, free\n"
    "flow again from n < down N) and prints CSV:\n"
    "  L,N,rho,f,Q,q,mcs,burn,seed,init,engine,up,down,replicas,T_free,T_free_err,\n"
    "  T_jam,T_jam_err,spells_free,spells_jam,jam_fraction\n"
    "one row per point:\n"
    RECORD_PARAMS_HELP
    "  up, down        the hysteresis' levels, as fractions of N\n"
    "  replicas        the runs whose spells the row pools\n"
    "  T_free, T_jam   the mean length in MCS of the complete spells of free flow,\n"
    "                  of the jam (the first spell, from the state at the window's\n"
    "                  start, and the last, unfinished, are left out)\n"
    "  T_free_err, T_jam_err\n"
    "                  the standard error of each mean, from the spell-to-spell\n"
    "                  spread\n"
    "  spells_free, spells_jam\n"
    "                  the complete spells counted\n"
    "  jam_fraction    the fraction of the window's MCS that ended in a jam\n"
    "with seed the point's derived seed. A mean with no spell, or an error with\n"
    "fewer than 2, is empty.\n",
    CLI_TABLES(sweep_point_flags, scaopt_flags, lifetimes_run_flags),
    "The grid and each point's seed are antjam sweep's (--rho a:b:step or --N\n"
    "list, --f list; the seed column is the point's derived seed). --replicas R\n"
    "runs each point R times, replica r seeded as in antjam sweep (replica 0: the\n"
    "row's seed), and pools their spells: the counts and means are over all R\n"
    "runs' spells (mcs is R times --mcs), each run's first spell left out.\n"
    "--engine sequential or rejection-free: both give n(t) at every MCS; multispin\n"
    "is refused: its slots share one stream of picks.\n"
    "--hist FILE writes, for each point this run runs and each state with a\n"
    "spell, the fraction of its spells longer than t MCS at t = 1, 2, 5, 10, 20,\n"
    "... up to the first t no spell outlasts:\n"
    "  L,N,f,state,spells,t,survival,exponential\n"
    "state free or jam, spells its spells counted, survival that fraction at t,\n"
    "exponential = exp(-t / T) with T the row's mean: the survival of spells\n"
    "that end at a constant rate (memoryless flips).\n"
    "--jobs, --shard (antjam merge puts the parts back together) and --resume\n"
    "are antjam sweep's; --hist covers the points the run runs, not those a\n"
    "--resume keeps.\n"};

/* The t at which --hist gives the survival: 1, 2, 5 times 10^k, up to 1e10
 * (SCAOPT_MCS_MAX: no spell is longer than a window). */
#define LT_TS 31u

static uint64_t lt_t(unsigned i)
{
    static const uint64_t m[3] = {1u, 2u, 5u};
    uint64_t t = m[i % 3u];
    unsigned k;
    for (k = 0; k < i / 3u; k++)
        t *= 10u;
    return t;
}

/* One point's spells, pooled over its replicas. */
typedef struct {
    spellstat_t st[2];      /* free flow, the jam */
    uint64_t longer[2][LT_TS]; /* the spells longer than lt_t(i) */
    uint64_t jam_mcs;       /* MCS of the window that ended in a jam */
} lt_point_t;

static void lt_spell(lt_point_t *r, unsigned k, uint64_t len)
{
    unsigned i;
    spellstat_add(&r->st[k], len);
    for (i = 0; i < LT_TS && len > lt_t(i); i++)
        r->longer[k][i]++;
}

/* Point i of the grid (f outer, N inner) with its seed derived. */
static void lt_at(const sweep_t *w, unsigned i, sca_params_t *p)
{
    unsigned in = i % w->nn;
    scaopt_point_params(&w->o, w->f[i / w->nn], w->L[in], w->N[in], p);
}

static void lt_run(const sweep_t *w, unsigned it, lt_point_t *r)
{
    static engine_t e; /* tens of KB at ANTJAM_MAX_L: off the stack */
    const sca_t *s = engine_sca(&e);
    scaopt_t pt = w->o;
    sca_params_t p;
    spell_t sp;
    uint64_t t, len;
    unsigned rep;
    memset(r, 0, sizeof *r);
    spellstat_clear(&r->st[0]);
    spellstat_clear(&r->st[1]);
    lt_at(w, it, &p);
    for (rep = 0; rep < w->eb.replicas; rep++) {
        pt.p = p;
        pt.p.seed = errbar_replica_seed(p.seed, rep);
        scaopt_start(&e, &pt);
        spell_init(&sp, &w->rule);
        spell_feed(&sp, 0, s->n_now, p.N, &len); /* the initial state: no spell ends */
        for (t = 1; t <= w->o.mcs; t++) {
            engine_mcs(&e);
            switch (spell_feed(&sp, t, s->n_now, p.N, &len)) {
            case SPELL_FREE: lt_spell(r, 0, len); break;
            case SPELL_JAM: lt_spell(r, 1, len); break;
            default: break;
            }
            r->jam_mcs += sp.jam;
        }
    }
}

void lifetimes_params(const sweep_t *w, const aj_out_t *o)
{
    spellopt_put(o, w->rule.up_num, w->rule.up_den);
    fmt_char(o, ',');
    spellopt_put(o, w->rule.down_num, w->rule.down_den);
    fmt_char(o, ',');
    fmt_u64(o, w->eb.replicas);
    fmt_char(o, ',');
}

void lifetimes_header(const aj_out_t *o)
{
    fmt_str(o, "L,N,rho,f,Q,q,mcs,burn,seed,init,engine,up,down,replicas,T_free,T_free_err,"
               "T_jam,T_jam_err,spells_free,spells_jam,jam_fraction");
}

/* A mean (6 decimals) or an error (6 digits), empty when undefined. */
static void lt_value(const aj_out_t *o, double v, bool err)
{
    char buf[40];
    if (isnan(v))
        return;
    snprintf(buf, sizeof buf, err ? "%.6g" : "%.6f", v);
    fmt_str(o, buf);
}

static void lt_row(const sweep_t *w, unsigned it, const lt_point_t *r, const aj_out_t *o)
{
    unsigned k;
    sweep_row_params(w, it, o);
    for (k = 0; k < 2u; k++) {
        lt_value(o, spellstat_mean(&r->st[k], 1.0), false);
        fmt_char(o, ',');
        lt_value(o, spellstat_err(&r->st[k], 1.0), true);
        fmt_char(o, ',');
    }
    fmt_u64(o, r->st[0].count);
    fmt_char(o, ',');
    fmt_u64(o, r->st[1].count);
    fmt_char(o, ',');
    fmt_ratio(o, r->jam_mcs, w->o.mcs * w->eb.replicas, 6);
    fmt_char(o, '\n');
}

void lifetimes_item(const sweep_t *w, unsigned it, const aj_out_t *o)
{
    static lt_point_t r;
    lt_run(w, it, &r);
    lt_row(w, it, &r, o);
}

static void lt_hist(FILE *h, const sweep_t *w, unsigned it, const lt_point_t *r)
{
    static const char *const state[2] = {"free", "jam"};
    char buf[64];
    fmt_buf_t b;
    aj_out_t o;
    sca_params_t p;
    unsigned k, i;
    lt_at(w, it, &p);
    for (k = 0; k < 2u; k++) {
        uint64_t n = r->st[k].count;
        double T = spellstat_mean(&r->st[k], 1.0);
        for (i = 0; n && i < LT_TS; i++) {
            fprintf(h, "%u,%u,", (unsigned)p.L, (unsigned)p.N);
            fmt_buf_init(&b, &o, buf, sizeof buf);
            record_prob(&o, p.f);
            fprintf(h, "%s,%s,%llu,%llu,", buf, state[k], (unsigned long long)n,
                    (unsigned long long)lt_t(i));
            fmt_buf_init(&b, &o, buf, sizeof buf);
            fmt_ratio(&o, r->longer[k][i], n, 6);
            fprintf(h, "%s,%.6f\n", buf, exp(-(double)lt_t(i) / T));
            if (!r->longer[k][i])
                break;
        }
    }
}

/* What the runs of lifetimes_main share: the sweep, its items, the file. */
typedef struct {
    const sweep_t *w;
    unsigned first, stride;
    FILE *hist;
} lt_plan_t;

/* A task's result: the point's spells. */
static void lt_task(void *ctx, unsigned j, void *out)
{
    const lt_plan_t *pl = ctx;
    lt_run(pl->w, pl->first + j * pl->stride, out);
}

static void lt_done(void *ctx, unsigned j, const void *res)
{
    const lt_plan_t *pl = ctx;
    unsigned it = pl->first + j * pl->stride;
    char row[SHARD_ROW_MAX];
    fmt_buf_t b;
    aj_out_t o;
    fmt_buf_init(&b, &o, row, sizeof row);
    lt_row(pl->w, it, res, &o);
    fputs(row, stdout);
    fflush(stdout);
    if (pl->hist)
        lt_hist(pl->hist, pl->w, it, res);
}

int lifetimes_hist(const cli_args_t *a, FILE **hist)
{
    *hist = NULL;
    if (!cli_given(a, "hist"))
        return CLI_OK;
    if (!(*hist = fopen(cli_text(a, "hist"), "w")))
        return cli_fail(a, "hist", "cannot write '%s'", cli_text(a, "hist"));
    fputs("L,N,f,state,spells,t,survival,exponential\n", *hist);
    return CLI_OK;
}

int lifetimes_main(const sweep_t *w, unsigned n, unsigned first, unsigned stride, FILE *hist)
{
    lt_plan_t pl;
    int st;
    pl.w = w;
    pl.first = first;
    pl.stride = stride;
    pl.hist = hist;
    st = jobs_map(n, w->jobs, lt_task, lt_done, &pl, sizeof(lt_point_t));
    if (hist && fclose(hist) != 0) {
        fprintf(stderr, "antjam lifetimes: --hist: a write failed\n");
        return CLI_EXIT_FAIL;
    }
    return st ? CLI_EXIT_FAIL : CLI_OK;
}
