/* errbar.c - means and standard errors of the sweep's observables, and the
 * replicas and batches of a point that give them. */
#include "sweep/errbar.h"
#include <math.h>
#include <stdio.h>
#include "base/aj_err.h"
#include "sweep/jobs.h"
#include "text/report.h"
#include "base/rng.h"

static double value(const aj_ratio_t *r)
{
    return r->den ? (double)r->num / (double)r->den : NAN;
}

void errbar_observables(const sca_counts_t *c, unsigned N, double x[ERRBAR_OBS])
{
    aj_ratio_t r;
    sca_J(c, &r);
    x[ERRBAR_J] = value(&r);
    sca_v(c, N, &r);
    x[ERRBAR_V] = value(&r);
    sca_S(c, &r);
    x[ERRBAR_S] = value(&r);
    sca_n_bar(c, &r);
    x[ERRBAR_N] = value(&r);
    sca_T_leaving(c, &r);
    x[ERRBAR_T] = c->mcs ? value(&r) : NAN;
}

void errbar_clear(errbar_acc_t *a)
{
    int i;
    for (i = 0; i < ERRBAR_OBS; i++) {
        a->n[i] = 0;
        a->mean[i] = a->m2[i] = 0;
    }
    a->e_mean = a->e_m2 = a->te_c2 = 0;
    a->jam_mcs = 0;
    a->jam_n = 0;
    a->jam_mean = a->jam_m2 = 0;
}

/* Welford's update: the sample (mean, m2) of n - 1 values, and x its n-th. */
static void welford(unsigned n, double *mean, double *m2, double x)
{
    double d = x - *mean;
    *mean += d / n;
    *m2 += d * (x - *mean);
}

void errbar_add(errbar_acc_t *a, const sca_counts_t *c, unsigned N)
{
    double x[ERRBAR_OBS], t = (double)c->mcs, e = (double)c->leaving_events, de;
    int i;
    if (!c->mcs)
        return;
    errbar_observables(c, N, x);
    for (i = 0; i < ERRBAR_T; i++) {
        a->n[i]++;
        welford(a->n[i], &a->mean[i], &a->m2[i], x[i]);
    }
    /* T_leaving: the window's time and its events, an empty window as well
     * (its time and 0 events), with their co-moment: the ratio estimator. */
    a->n[ERRBAR_T]++;
    de = e - a->e_mean;
    welford(a->n[ERRBAR_T], &a->e_mean, &a->e_m2, e);
    welford(a->n[ERRBAR_T], &a->mean[ERRBAR_T], &a->m2[ERRBAR_T], t);
    a->te_c2 += de * (t - a->mean[ERRBAR_T]);
}

double errbar_se(const errbar_acc_t *a, int which)
{
    unsigned n = a->n[which];
    double T, var;
    if (n < 2u)
        return NAN;
    if (which != ERRBAR_T)
        return sqrt(a->m2[which] / (n - 1u) / n);
    if (!(a->e_mean > 0))
        return NAN;
    /* T = tbar / ebar; the residuals t - T e (mean 0) have the sample
     * variance (Stt - 2 T Ste + T^2 See) / (n - 1), and T's standard error
     * is that over n, divided by ebar (the delta method). */
    T = a->mean[ERRBAR_T] / a->e_mean;
    var = (a->m2[ERRBAR_T] - 2.0 * T * a->te_c2 + T * T * a->e_m2) / (n - 1u);
    return sqrt((var > 0 ? var : 0) / n) / a->e_mean;
}

void errbar_add_jam(errbar_acc_t *a, uint64_t jam, uint64_t mcs)
{
    if (!mcs)
        return;
    a->jam_n++;
    welford(a->jam_n, &a->jam_mean, &a->jam_m2, (double)jam / (double)mcs);
}

double errbar_jam_se(const errbar_acc_t *a)
{
    return a->jam_n < 2u ? NAN : sqrt(a->jam_m2 / (a->jam_n - 1u) / a->jam_n);
}

int errbar_parse(const cli_args_t *a, uint64_t mcs, errbar_plan_t *pl)
{
    static const char *const names[2] = {"replicas", "batches"};
    uint64_t v[2];
    unsigned i;
    int err;
    for (i = 0; i < 2; i++) {
        /* a command without --batches (lifetimes) has one batch */
        if (!cli_has(a, names[i]))
            v[i] = 1;
        else if ((err = cli_u64(a, names[i], cli_text(a, names[i]), ERRBAR_MAX, &v[i])))
            return err;
        if (v[i] == 0)
            return cli_fail(a, names[i], "at least 1 is needed (got '0')");
    }
    if (v[0] > 1u && v[1] > 1u)
        return cli_fail(a, "batches", "cannot be used with --replicas (the errors come from "
                                      "one or the other: give one)");
    if (v[1] > mcs)
        return cli_fail(a, "batches", "more batches than MCS in the window (%llu > --mcs %llu)",
                        (unsigned long long)v[1], (unsigned long long)mcs);
    pl->replicas = (unsigned)v[0];
    pl->batches = (unsigned)v[1];
    pl->workers = 1;
    pl->jam = false;
    return AJ_OK;
}

uint64_t errbar_replica_seed(uint64_t seed, unsigned r)
{
    return r ? rng_derive(seed, r, 1ull << 34) >> 1 : seed;
}

static void counts_zero(sca_counts_t *c)
{
    static const sca_counts_t zero;
    sca_counts_copy(c, &zero);
}

/* The end of batch b of pl's batches in a window of mcs MCS. */
static uint64_t batch_end(const errbar_plan_t *pl, uint64_t mcs, unsigned b)
{
    return mcs / pl->batches * (b + 1u) + mcs % pl->batches * (b + 1u) / pl->batches;
}

/* A window that has ended, its counts c and jam MCS jam: into the totals,
 * and, with replicas, its observables as one estimate. */
static void window_done(const errbar_plan_t *pl, const sca_counts_t *c, uint64_t jam, unsigned N,
                        sca_counts_t *total, errbar_acc_t *acc)
{
    sca_counts_add(total, c);
    acc->jam_mcs += jam;
    if (pl->replicas > 1u) {
        errbar_add(acc, c, N);
        if (pl->jam)
            errbar_add_jam(acc, jam, c->mcs);
    }
}

/* A batch that has ended (counts and jam MCS now, then at its start): with
 * batches, its observables as one estimate. */
static void batch_done(const errbar_plan_t *pl, const sca_counts_t *now, const sca_counts_t *then,
                       uint64_t jam, unsigned N, errbar_acc_t *acc)
{
    sca_counts_t d;
    if (pl->batches < 2u)
        return;
    sca_counts_diff(&d, now, then);
    errbar_add(acc, &d, N);
    if (pl->jam)
        errbar_add_jam(acc, jam, d.mcs);
}

/* The jam state by pl's rule after an observation n of a system of N
 * particles, from the state *jam before it; into *mcs when a jam. */
static void jam_step(const errbar_plan_t *pl, bool *jam, uint64_t n, unsigned N, uint64_t *mcs)
{
    *jam = spell_next(&pl->rule, *jam, n, N);
    *mcs += *jam;
}

void errbar_run_point(engine_t *e, const scaopt_t *o, const errbar_plan_t *pl, sca_counts_t *total,
                  errbar_acc_t *acc)
{
    scaopt_t pt = *o;
    sca_counts_t then;
    unsigned r, b;
    uint64_t k, end, jm, jm_then;
    bool jam;
    counts_zero(total);
    errbar_clear(acc);
    for (r = 0; r < pl->replicas; r++) {
        const sca_t *s = engine_sca(e);
        pt.p.seed = errbar_replica_seed(o->p.seed, r);
        scaopt_start(e, &pt);
        counts_zero(&then);
        /* the state at the window's start, not counted */
        jam = pl->jam && spell_next(&pl->rule, false, s->n_now, o->p.N);
        jm = jm_then = 0;
        for (k = 0, b = 0; b < pl->batches; b++) {
            for (end = batch_end(pl, o->mcs, b); k < end; k++) {
                engine_mcs(e);
                if (pl->jam)
                    jam_step(pl, &jam, s->n_now, o->p.N, &jm);
            }
            batch_done(pl, &s->c, &then, jm - jm_then, o->p.N, acc);
            sca_counts_copy(&then, &s->c);
            jm_then = jm;
        }
        window_done(pl, &s->c, jm, o->p.N, total, acc);
    }
}

/* The replicas of a word's points, as tasks of jobs_map: task t runs
 * replicas t lanes .. in the lanes of one word of we's width, replica
 * t lanes + l in lane l. */
typedef struct {
    const widths_engine_t *we;
    uint16_t L;
    uint64_t seed, burn, mcs;
    const sca_params_t *p;
    unsigned ns;
    const errbar_plan_t *pl;
    sca_counts_t *total;
    errbar_acc_t *acc;
    int err; /* the first task's init refusal, or AJ_OK */
} word_run_t;

typedef struct {
    int err;
    sca_counts_t c[WIDTHS_MAX_LANES][MULTISPIN_LANE_BITS];
    uint64_t jam[WIDTHS_MAX_LANES][MULTISPIN_LANE_BITS]; /* each slot's jam MCS (pl->jam) */
} word_end_t;

/* Task t (see word_run_t), batch by batch (with batches, there is one
 * replica, run here), into acc as the batches end and into *out, a
 * word_end_t, at the window's end. */
static void word_task(void *ctx, unsigned t, void *out)
{
    const word_run_t *w = ctx;
    const widths_engine_t *we = w->we;
    word_end_t *e = out;
    static sca_params_t rp[WIDTHS_MAX_LANES][MULTISPIN_LANE_BITS];
    static sca_counts_t then[MULTISPIN_LANE_BITS];
    static uint64_t jam_then[MULTISPIN_LANE_BITS];
    static bool jam[WIDTHS_MAX_LANES][MULTISPIN_LANE_BITS];
    const sca_params_t *lp[WIDTHS_MAX_LANES];
    uint64_t seeds[WIDTHS_MAX_LANES];
    unsigned nsl[WIDTHS_MAX_LANES];
    const errbar_plan_t *pl = w->pl;
    unsigned r0 = t * we->lanes, nl = pl->replicas - r0 < we->lanes ? pl->replicas - r0 : we->lanes;
    void *m = we->word();
    sca_counts_t c;
    unsigned b, s, l;
    uint64_t k, end;
    for (l = 0; l < we->lanes; l++) {
        lp[l] = rp[l];
        nsl[l] = l < nl ? w->ns : 0u;
        seeds[l] = l < nl ? errbar_replica_seed(w->seed, r0 + l) : 0u;
        for (s = 0; s < nsl[l]; s++) {
            rp[l][s] = w->p[s];
            rp[l][s].seed = errbar_replica_seed(w->p[s].seed, r0 + l);
            e->jam[l][s] = 0;
        }
    }
    for (s = 0; s < w->ns; s++) {
        counts_zero(&then[s]);
        jam_then[s] = 0;
    }
    e->err = we->init_lanes(m, w->L, seeds, lp, nsl);
    if (e->err != AJ_OK)
        return;
    for (k = 0; k < w->burn; k++)
        we->mcs(m);
    we->reset_counts(m);
    /* each slot's state at the window's start, not counted */
    for (l = 0; l < nl; l++)
        for (s = 0; s < w->ns; s++)
            jam[l][s] = pl->jam && spell_next(&pl->rule, false, we->n_now(m, l * we->lane_bits + s), w->p[s].N);
    for (k = 0, b = 0; b < pl->batches; b++) {
        for (end = batch_end(pl, w->mcs, b); k < end; k++) {
            we->mcs(m);
            for (l = 0; l < nl && pl->jam; l++)
                for (s = 0; s < w->ns; s++)
                    jam_step(pl, &jam[l][s], we->n_now(m, l * we->lane_bits + s), w->p[s].N, &e->jam[l][s]);
        }
        /* batches: one replica, in lane 0 */
        for (s = 0; s < w->ns && pl->batches > 1u; s++) {
            we->counts(m, s, &c);
            batch_done(pl, &c, &then[s], e->jam[0][s] - jam_then[s], w->p[s].N, &w->acc[s]);
            sca_counts_copy(&then[s], &c);
            jam_then[s] = e->jam[0][s];
        }
    }
    for (l = 0; l < nl; l++)
        for (s = 0; s < w->ns; s++)
            we->counts(m, l * we->lane_bits + s, &e->c[l][s]);
}

/* A task's end, in task order, so the replicas come in order: into the
 * totals and the estimates. */
static void word_done(void *ctx, unsigned t, const void *res)
{
    word_run_t *w = ctx;
    const word_end_t *e = res;
    unsigned r0 = t * w->we->lanes, l, s;
    if (e->err != AJ_OK) {
        w->err = e->err;
        return;
    }
    for (l = 0; l < w->we->lanes && r0 + l < w->pl->replicas; l++)
        for (s = 0; s < w->ns; s++)
            window_done(w->pl, &e->c[l][s], e->jam[l][s], w->p[s].N, &w->total[s], &w->acc[s]);
}

int errbar_run_word(const widths_engine_t *we, uint16_t L, uint64_t seed, const sca_params_t *p,
                    unsigned ns, uint64_t burn, uint64_t mcs, const errbar_plan_t *pl,
                    sca_counts_t *total, errbar_acc_t *acc)
{
    word_run_t w = {we, L, seed, burn, mcs, p, ns, pl, total, acc, AJ_OK};
    unsigned s, tasks = (pl->replicas + we->lanes - 1u) / we->lanes;
    for (s = 0; s < ns; s++) {
        counts_zero(&total[s]);
        errbar_clear(&acc[s]);
    }
    /* The words side by side in pl->workers processes; batches (one
     * replica, their estimates made as they end) in this one. */
    if (jobs_map(tasks, pl->batches > 1u ? 1u : pl->workers, word_task, word_done, &w,
                 sizeof(word_end_t)) != 0)
        return -2;
    return w.err != AJ_OK ? -1 : 0;
}

void errbar_header(const aj_out_t *o, const char *const *names)
{
    fmt_str(o, ",replicas,batches");
    for (; *names; names++) {
        fmt_char(o, ',');
        fmt_str(o, *names);
        fmt_str(o, "_err");
    }
}

void errbar_columns(const aj_out_t *o, const errbar_plan_t *pl, const errbar_acc_t *acc, const int *which)
{
    char buf[32];
    fmt_char(o, ',');
    fmt_u64(o, pl->replicas);
    fmt_char(o, ',');
    fmt_u64(o, pl->batches);
    for (; *which != ERRBAR_OBS; which++) {
        double se = errbar_se(acc, *which);
        fmt_char(o, ',');
        if (!isnan(se)) {
            snprintf(buf, sizeof buf, "%.6g", se);
            fmt_str(o, buf);
        }
    }
}
