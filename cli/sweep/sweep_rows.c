/* sweep_rows.c - the rows of antjam sweep: one SCA point (its replicas and
 * batches), one multispin word, one Langevin run, one stationary answer;
 * and the header and parameter columns of each. */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>
#include "base/aj_err.h"
#include "cli.h"
#include "sweep/errbar.h"
#include "sca/multispin.h"
#include "port.h"
#include "record.h"
#include "reduced/reduced.h"
#include "reduced/langevin.h"
#include "spellopt.h"
#include "sweep/sweep.h"

/* The observables with error columns, in the CSV's order. */
static const int errbar_which[] = {ERRBAR_J, ERRBAR_V, ERRBAR_S, ERRBAR_N, ERRBAR_T, ERRBAR_OBS};
static const char *const errbar_names[] = {"J", "v", "S", "n_bar", "T_leaving", NULL};

/* The SCA's parameters at point i of the grid, f outer and N inner, its
 * seed derived. */
static void sca_at(const sweep_t *w, unsigned i, sca_params_t *p)
{
    unsigned in = i % w->nn;
    scaopt_point_params(&w->o, w->f[i / w->nn], w->L[in], w->N[in], p);
}

/* The SCA's columns before --jam-fraction's, with error bars and without. */
#define SCA_COLS 19u
#define SCA_ERR_COLS 26u

/* ",up,down" of --jam-fraction, the rule reduced. */
static void jam_rule(const aj_out_t *out, const sweep_t *w)
{
    fmt_char(out, ',');
    spellopt_put(out, w->rule.up_num, w->rule.up_den);
    fmt_char(out, ',');
    spellopt_put(out, w->rule.down_num, w->rule.down_den);
}

/* --jam-fraction's columns: ",up,down,jam_fraction" (the jam MCS over the
 * row's MCS), then with error bars ",jam_fraction_err" (%.6g, empty when
 * undefined). */
static void jam_columns(const aj_out_t *out, const sweep_t *w, const errbar_acc_t *acc)
{
    char buf[32];
    double se;
    jam_rule(out, w);
    fmt_char(out, ',');
    fmt_ratio(out, acc->jam_mcs, w->o.mcs * w->eb.replicas, 6);
    if (!errbar_on(&w->eb))
        return;
    fmt_char(out, ',');
    se = errbar_jam_se(acc);
    if (!isnan(se)) {
        snprintf(buf, sizeof buf, "%.6g", se);
        fmt_str(out, buf);
    }
}

/* One row of the SCA: its values, then the error columns and the jam
 * fraction's when asked for. */
static void sca_row(const aj_out_t *out, const sweep_t *w, const sca_params_t *p, bool ms,
                    const sca_counts_t *c, const errbar_acc_t *acc)
{
    record_csv_values(out, p, w->o.engine, ms, w->o.burn, c);
    if (errbar_on(&w->eb))
        errbar_columns(out, &w->eb, acc, errbar_which);
    if (w->eb.jam)
        jam_columns(out, w, acc);
    fmt_char(out, '\n');
}

/* Point i of the grid, f outer and N inner. */
static void run_point(void *ctx, unsigned i, const aj_out_t *out)
{
    static engine_t e;
    const sweep_t *w = ctx;
    scaopt_t pt = w->o;
    sca_counts_t total;
    errbar_acc_t acc;
    sca_at(w, i, &pt.p);
    errbar_run_point(&e, &pt, &w->eb, &total, &acc);
    sca_row(out, w, &pt.p, false, &total, &acc);
}

/* The multispin engine's item wi: points MULTISPIN_LANE_BITS wi .., a lane's
 * (the last may hold fewer). */
static unsigned word_rows(const void *ctx, unsigned wi)
{
    const sweep_t *w = ctx;
    unsigned n = w->nn * w->nf, first = wi * MULTISPIN_LANE_BITS;
    return n - first < MULTISPIN_LANE_BITS ? n - first : MULTISPIN_LANE_BITS;
}

/* The seed of item wi: its first point's with f + 2^32 (never a point's own
 * f), so the pick stream is not any slot's initial-condition stream. */
static uint64_t word_seed(const sweep_t *w, unsigned wi)
{
    sca_params_t p;
    sca_at(w, wi * MULTISPIN_LANE_BITS, &p);
    return scaopt_point_seed(w->o.p.seed, p.N, (uint64_t)p.f + 0x100000000ull);
}

/* The multispin width item runs at: --word-bits, or the narrowest usable
 * here whose lanes hold the replicas one process runs, else the widest. */
static const widths_engine_t *word_engine(const sweep_t *w)
{
    unsigned per = w->eb.workers > 1u ? w->eb.workers : 1u;
    if (w->word_bits)
        return widths_get(w->word_bits);
    return widths_for_lanes(w->eb.batches > 1u ? 1u : (w->eb.replicas + per - 1u) / per);
}

/* Item wi of the grid on the multispin engine: one row per slot, in point order. */
static void run_word(void *ctx, unsigned wi, const aj_out_t *out)
{
    static sca_params_t p[MULTISPIN_LANE_BITS];
    static sca_counts_t total[MULTISPIN_LANE_BITS];
    static errbar_acc_t acc[MULTISPIN_LANE_BITS];
    const sweep_t *w = ctx;
    unsigned ns = word_rows(ctx, wi), s;
    uint64_t seed = word_seed(w, wi);
    for (s = 0; s < ns; s++)
        sca_at(w, wi * MULTISPIN_LANE_BITS + s, &p[s]);
    switch (errbar_run_word(word_engine(w), p[0].L, seed, p, ns, w->o.burn, w->o.mcs, &w->eb, total, acc)) {
    case 0:
        break;
    case -1: /* every point was validated, all at one L: a harness bug */
        fprintf(stderr, "antjam: internal error: multispin_init refused validated parameters\n");
        port_exit(CLI_EXIT_FAIL);
        break;
    default: /* a replica's process failed: jobs_map said why */
        port_exit(CLI_EXIT_FAIL);
        break;
    }
    for (s = 0; s < ns; s++) {
        p[s].seed = seed;
        sca_row(out, w, &p[s], true, &total[s], &acc[s]);
    }
}

/* The reduced model at point i: its parameters, seed derived as for the SCA. */
static void reduced_at(const sweep_t *w, unsigned i, langevin_params_t *p)
{
    unsigned in = i % w->nn;
    langevin_params_default(p);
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
static void reduced_columns(const aj_out_t *out, const sweep_t *w, const langevin_params_t *p)
{
    fmt_u64(out, p->model.L);
    fmt_char(out, ',');
    fmt_u64(out, (uint64_t)(p->model.N / FX_ONE));
    fmt_char(out, ',');
    fmt_ratio_trim(out, (uint64_t)(p->model.N / FX_ONE), 2u * (uint64_t)p->model.L, 9);
    fmt_char(out, ',');
    record_prob(out, p->model.f);
    fmt_char(out, ',');
    record_prob(out, p->model.Q);
    fmt_char(out, ',');
    record_prob(out, p->model.q);
    fmt_char(out, ',');
    record_e9(out, w->gamma_e9);
    fmt_char(out, ',');
}

/* dt,steps,seed, the Langevin row's next columns, each with its comma. */
static void langevin_columns(const aj_out_t *out, const sweep_t *w, const langevin_params_t *p)
{
    const uint64_t v[2] = {w->steps, p->seed};
    unsigned i;
    record_e9(out, w->dt_e9);
    for (i = 0; i < 2; i++) {
        fmt_char(out, ',');
        fmt_u64(out, v[i]);
    }
    fmt_char(out, ',');
}

static void run_langevin(void *ctx, unsigned i, const aj_out_t *out)
{
    static langevin_t s;
    const sweep_t *w = ctx;
    langevin_params_t p;
    reduced_at(w, i, &p);
    if (langevin_init(&s, &p) != AJ_OK)
        return; /* validated when the grid was built */
    langevin_run(&s, w->steps);
    reduced_columns(out, w, &p);
    langevin_columns(out, w, &p);
    fx_fmt_trim(out, langevin_n_bar(&s), 9);
    fmt_char(out, ',');
    fx_fmt_trim(out, langevin_J(&s), 9);
    fmt_char(out, '\n');
}

static void run_stationary(void *ctx, unsigned i, const aj_out_t *out)
{
    const sweep_t *w = ctx;
    langevin_params_t p;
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

/* The parameter columns row r of item it would start with, each followed
 * by its comma: L .. engine of the SCA, L .. Gamma (.. seed) of the reduced
 * model. */
static void row_params(const sweep_t *w, unsigned it, unsigned r, const aj_out_t *o)
{
    langevin_params_t lp;
    sca_params_t p;
    sca_counts_t c;
    char row[SHARD_ROW_MAX];
    fmt_buf_t b;
    aj_out_t ro;
    unsigned i, commas;
    if (w->model == MODEL_LANGEVIN || w->model == MODEL_STATIONARY) {
        reduced_at(w, it, &lp);
        reduced_columns(o, w, &lp);
        if (w->model == MODEL_LANGEVIN)
            langevin_columns(o, w, &lp);
        return;
    }
    /* The SCA's row with no counts but its MCS, up to the engine column. */
    sca_at(w, w->o.multispin ? it * MULTISPIN_LANE_BITS + r : it, &p);
    if (w->o.multispin)
        p.seed = word_seed(w, it);
    sca_counts_copy(&c, &(sca_counts_t){0});
    c.mcs = w->o.mcs * w->eb.replicas;
    fmt_buf_init(&b, &ro, row, sizeof row);
    record_csv_values(&ro, &p, w->o.engine, w->o.multispin, w->o.burn, &c);
    for (i = commas = 0; row[i] && commas < 11u; i++) {
        fmt_char(o, row[i]);
        commas += row[i] == ',';
    }
    if (w->model == MODEL_LIFETIMES)
        lifetimes_params(w, o);
}

void sweep_row_params(const sweep_t *w, unsigned it, const aj_out_t *o)
{
    row_params(w, it, 0, o);
}

/* The commas in s (n bytes). */
static unsigned commas_in(const char *s, size_t n)
{
    unsigned c = 0;
    size_t i;
    for (i = 0; i < n; i++)
        c += s[i] == ',';
    return c;
}

/* Column k of s (n bytes) into *f, its length into *fl; false when s has
 * fewer columns. */
static bool column(const char *s, size_t n, unsigned k, const char **f, size_t *fl)
{
    const char *e = s + n, *c;
    for (; k; k--) {
        if (!(c = memchr(s, ',', (size_t)(e - s))))
            return false;
        s = c + 1;
    }
    c = memchr(s, ',', (size_t)(e - s));
    *f = s;
    *fl = (size_t)((c ? c : e) - s);
    return true;
}

bool sweep_row_ok(const sweep_t *w, unsigned it, unsigned r, const char *line, size_t len,
                  char *why, size_t size)
{
    char want[SHARD_ROW_MAX], head[SHARD_ROW_MAX];
    fmt_buf_t b;
    aj_out_t o;
    const char *f = line, *g, *h = line;
    size_t fl = 0, gl, hl = 0;
    unsigned k, np, ncol, have;
    bool eb = w->model == MODEL_SCA && errbar_on(&w->eb), jam = w->model == MODEL_SCA && w->eb.jam;
    unsigned jc = eb ? SCA_ERR_COLS : SCA_COLS; /* --jam-fraction's up, down */
    if (len + 1u > SHARD_ROW_MAX) {
        snprintf(why, size, "it is longer than %u bytes", SHARD_ROW_MAX - 1u);
        return false;
    }
    fmt_buf_init(&b, &o, head, sizeof head);
    sweep_header(w, &o);
    ncol = commas_in(head, strlen(head)) + 1u;
    if (commas_in(line, len) + 1u != ncol) {
        snprintf(why, size, "it has %u columns, the header %u", commas_in(line, len) + 1u, ncol);
        return false;
    }
    /* The parameter columns, then (error bars) ",replicas,batches" after
     * the SCA's 19 columns, and (--jam-fraction) ",up,down" after those
     * and the errors; empty columns between them. */
    fmt_buf_init(&b, &o, want, sizeof want);
    row_params(w, it, r, &o);
    have = np = commas_in(want, strlen(want));
    if (eb) {
        for (; have < SCA_COLS - 1u; have++)
            fmt_char(&o, ',');
        fmt_char(&o, ','); /* errbar_columns' ",R,B" */
        fmt_u64(&o, w->eb.replicas);
        fmt_char(&o, ',');
        fmt_u64(&o, w->eb.batches);
        have = SCA_COLS + 1u;
    }
    if (jam) {
        for (; have < jc - 1u; have++)
            fmt_char(&o, ',');
        jam_rule(&o, w);
    }
    for (k = 0; column(want, strlen(want), k, &g, &gl); k++) {
        if (k >= np && (!eb || k < SCA_COLS || k >= SCA_COLS + 2u) && (!jam || k < jc))
            continue;
        column(line, len, k, &f, &fl);
        if (fl != gl || memcmp(f, g, fl) != 0) {
            column(head, strlen(head) - 1u, k, &h, &hl);
            snprintf(why, size, "%.*s %.*s, where this sweep has %.*s", (int)hl, h,
                     (int)(fl < 40u ? fl : 40u), f, (int)gl, g);
            return false;
        }
    }
    return true;
}


unsigned sweep_items(const sweep_t *w)
{
    unsigned n = w->nn * w->nf;
    return w->model == MODEL_SCA && w->o.multispin ? (n + MULTISPIN_LANE_BITS - 1u) / MULTISPIN_LANE_BITS : n;
}

unsigned sweep_item_rows(const sweep_t *w, unsigned it)
{
    return w->model == MODEL_SCA && w->o.multispin ? word_rows(w, it) : 1u;
}

void sweep_run_item(void *ctx, unsigned it, const aj_out_t *out)
{
    const sweep_t *w = ctx;
    switch (w->model) {
    case MODEL_LANGEVIN: run_langevin(ctx, it, out); break;
    case MODEL_STATIONARY: run_stationary(ctx, it, out); break;
    case MODEL_LIFETIMES: lifetimes_item(w, it, out); break;
    default: (w->o.multispin ? run_word : run_point)(ctx, it, out);
    }
}

void sweep_header(const sweep_t *w, const aj_out_t *o)
{
    switch (w->model) {
    case MODEL_LANGEVIN: fmt_str(o, "L,N,rho,f,Q,q,Gamma,dt,steps,seed,n_bar,J"); break;
    case MODEL_STATIONARY: fmt_str(o, "L,N,rho,f,Q,q,Gamma,n_bar,J,n_bar_err"); break;
    case MODEL_LIFETIMES: lifetimes_header(o); break;
    default:
        record_csv_names(o);
        if (errbar_on(&w->eb))
            errbar_header(o, errbar_names);
        if (w->eb.jam)
            fmt_str(o, errbar_on(&w->eb) ? ",up,down,jam_fraction,jam_fraction_err"
                                         : ",up,down,jam_fraction");
    }
    fmt_char(o, '\n');
}
