/* chain_agree.c - an engine's runs against the exact chain (chain_agree.h). */
#include <math.h>
#include <stdlib.h>
#include "chain_agree.h"
#include "chi2_tail.h"
#include "sample.h"
#include "unit.h"

#define POOL (1u << 19)  /* the final laws of all configurations, kept */
#define MIN_EXPECTED 5.0 /* chi-square cells expecting fewer runs are pooled */
#define P_MIN 1e-6       /* the chi-square test fails below this p-value */
#define SIGMAS 5.0       /* mean counts: within this many standard errors */

/* The laws of all configurations, kept (chain_agree.h), and in pool_hist the
 * runs that ended in each state. */
uint32_t chain_pool_key[POOL];
double chain_pool_p[POOL];
static uint32_t pool_hist[POOL], pool_n;

/* A value on a line of its own, under a failing configuration's line. */
static void show(const char *name, double v)
{
    sample_show(ut_out(), "  ", name, v);
    fmt_char(ut_out(), '\n');
}

static void show_cfg(unsigned ci, which_t w, path_t path)
{
    static const char *const names[] = {"sequential", "reference", "rejection-free",
                                        "rejection-free, switching", "rejection-free, auto"};
    static const char *const paths[] = {"updates", "mcs", "pieces"};
    const aj_out_t *o = ut_out();
    fmt_str(o, "  configuration ");
    fmt_u64(o, ci);
    fmt_str(o, ", ");
    fmt_str(o, names[w]);
    fmt_str(o, " engine, by ");
    fmt_str(o, paths[path]);
    fmt_char(o, '\n');
}

/* Pearson's X^2 of the runs (runs in all) against the law kept in k, cells
 * expecting fewer than MIN_EXPECTED pooled. */
static void chi_square(const kept_t *k, unsigned runs, double *x2, unsigned *df)
{
    double pool_e = 0, pool_o = 0, x = 0;
    unsigned bins = 0;
    uint32_t i, end = k->first + k->n;
    static uint8_t pooled[POOL];
    for (i = k->first; i < end; i++) {
        double e = chain_pool_p[i] * runs;
        pooled[i] = e < MIN_EXPECTED;
        if (pooled[i]) {
            pool_e += e;
            pool_o += pool_hist[i];
        }
    }
    /* Too little in the pool: move the smallest other cells into it. */
    while (pool_e > 0 && pool_e < MIN_EXPECTED) {
        uint32_t at = end;
        for (i = k->first; i < end; i++)
            if (!pooled[i] && (at == end || chain_pool_p[i] < chain_pool_p[at]))
                at = i;
        if (at == end)
            break;
        pooled[at] = 1;
        pool_e += chain_pool_p[at] * runs;
        pool_o += pool_hist[at];
    }
    for (i = k->first; i < end; i++)
        if (!pooled[i]) {
            double e = chain_pool_p[i] * runs;
            x += (pool_hist[i] - e) * (pool_hist[i] - e) / e;
            bins++;
        }
    if (pool_e > 0) {
        x += (pool_o - pool_e) * (pool_o - pool_e) / pool_e;
        bins++;
    }
    *x2 = x;
    *df = bins > 1 ? bins - 1 : 0;
}

static int by_key(const void *a, const void *b)
{
    uint32_t x = chain_pool_key[*(const uint32_t *)a], y = chain_pool_key[*(const uint32_t *)b];
    return x < y ? -1 : x > y;
}

/* The kept-law index of a state, or k->first + k->n when its chance is 0. */
static uint32_t kept_index(const kept_t *k, uint32_t key)
{
    uint32_t lo = k->first, hi = k->first + k->n;
    while (lo < hi) {
        uint32_t mid = lo + (hi - lo) / 2u;
        if (chain_pool_key[mid] < key)
            lo = mid + 1u;
        else
            hi = mid;
    }
    return lo < k->first + k->n && chain_pool_key[lo] == key ? lo : k->first + k->n;
}

/* A mean count over the runs against its exact expectation. */
static bool mean_agrees(const char *what, double sum, double sum_sq, unsigned runs, double want)
{
    double mean = sum / runs, var = sum_sq / runs - mean * mean;
    if (var < 0)
        var = 0;
    return sample_within(ut_out(), what, mean, want, sqrt(var / (runs - 1.0)), SIGMAS,
                         1e-9 * (1 + fabs(want)));
}

static kept_t kept[CHAIN_N_CFGS];

/* A configuration's fixed start into *t; false (and a failure) when it does
 * not hold N particles. */
static bool fixed_start(const chain_cfg_t *g, ch_state_t *t)
{
    ch_from_text(t, g->L, g->start);
    if (ch_particles_of(t) == g->N)
        return true;
    UT_FAIL_SOFT("a fixed start holds other than N particles");
    return false;
}

/* The exact law of the state after chain_cfgs[ci].k updates and the expectations,
 * computed on first use and kept. NULL on a failure. */
const kept_t *chain_exact(unsigned ci)
{
    const chain_cfg_t *g = &chain_cfgs[ci];
    kept_t *k = &kept[ci];
    ch_model_t m;
    unsigned j, cells = 2u * g->L;
    uint32_t i;
    static uint32_t order[CAP];
    if (k->done)
        return k;
    m.L = g->L;
    m.Q = ch_prob(g->Q);
    m.q = ch_prob(g->q);
    m.f = ch_prob(g->f);
    k->e.moves = k->e.flux = k->e.leaving = k->e.n_sum = k->e.s_sum = 0;
    if (g->start) {
        ch_state_t t;
        if (!fixed_start(g, &t))
            return NULL;
        ch_law_clear();
        ch_slot_p[ch_slot_of(ch_index_of(&t))] = 1;
    } else {
        ch_random_start_law(g->L, g->N);
    }
    for (j = 1; j <= g->k; j++) {
        ch_propagate(&m, &k->e);
        if (ch_n_used > CAP / 10u * 7u) {
            UT_FAIL_SOFT("more states than the hash table holds");
            return NULL;
        }
        if (j % cells == 0)
            for (i = 0; i < ch_n_used; i++) {
                uint32_t h = ch_used[i];
                ch_state_t t;
                double nn, s16;
                ch_from_index(&t, g->L, ch_slot_key[h] - 1u);
                ch_snapshot_of(&t, &nn, &s16);
                k->e.n_sum += ch_slot_p[h] * nn;
                k->e.s_sum += ch_slot_p[h] * s16;
            }
    }
    k->first = pool_n;
    for (i = 0; i < ch_n_used; i++) {
        uint32_t h = ch_used[i];
        if (ch_slot_p[h] <= 0)
            continue;
        if (pool_n == POOL) {
            UT_FAIL_SOFT("the kept laws fill the pool");
            return NULL;
        }
        chain_pool_key[pool_n] = ch_slot_key[h] - 1u;
        chain_pool_p[pool_n++] = ch_slot_p[h];
    }
    k->n = pool_n - k->first;
    /* Sort the new entries by state index, through an order array. */
    for (i = 0; i < k->n; i++)
        order[i] = k->first + i;
    qsort(order, k->n, sizeof order[0], by_key);
    {
        static uint32_t key_tmp[CAP];
        static double p_tmp[CAP];
        for (i = 0; i < k->n; i++) {
            key_tmp[i] = chain_pool_key[order[i]];
            p_tmp[i] = chain_pool_p[order[i]];
        }
        for (i = 0; i < k->n; i++) {
            chain_pool_key[k->first + i] = key_tmp[i];
            chain_pool_p[k->first + i] = p_tmp[i];
        }
    }
    k->done = true;
    return k;
}

/* Engine w by `path` on configuration ci against the exact chain; false (with
 * the reason printed) when they disagree. */
static bool agrees(which_t w, path_t path, unsigned ci)
{
    const chain_cfg_t *g = &chain_cfgs[ci];
    const kept_t *k;
    ch_state_t fixed;
    double sums[5] = {0, 0, 0, 0, 0}, sq[5] = {0, 0, 0, 0, 0}, x2 = 0, p;
    unsigned r, df = 0, mcs = path == BY_MCS ? g->k / (2u * g->L) : 0, unreachable = 0;
    uint32_t i;
    bool ok;
    k = chain_exact(ci);
    if (!k || (g->start && !fixed_start(g, &fixed))) {
        show_cfg(ci, w, path);
        return false;
    }
    for (i = k->first; i < k->first + k->n; i++)
        pool_hist[i] = 0;
    for (r = 0; r < g->runs; r++) {
        result_t res;
        double v[5];
        unsigned j;
        uint64_t seed = ((uint64_t)(ci + 1) << 40) + ((uint64_t)w << 36) +
                        ((uint64_t)path << 32) + r;
        chain_run_once(w, g, g->start ? &fixed : NULL, path, seed, &res);
        i = kept_index(k, res.state);
        if (i < k->first + k->n)
            pool_hist[i]++;
        else
            unreachable++;
        v[0] = (double)res.c.moves;
        v[1] = (double)res.c.flux_events;
        v[2] = (double)res.c.leaving_events;
        v[3] = (double)res.c.n_sum;
        v[4] = (double)res.c.s_sum;
        for (j = 0; j < 5; j++) {
            sums[j] += v[j];
            sq[j] += v[j] * v[j];
        }
        if (res.c.mcs != mcs) {
            show_cfg(ci, w, path);
            UT_FAIL_SOFT("the counters hold other than the MCS made");
            return false;
        }
    }
    if (unreachable) {
        show_cfg(ci, w, path);
        show("runs in states the chain cannot reach", unreachable);
        UT_FAIL_SOFT("the engine reached a state of chance 0");
        return false;
    }
    chi_square(k, g->runs, &x2, &df);
    p = chi2_upper(x2, df);
    if (p < P_MIN) {
        show_cfg(ci, w, path);
        show("X^2", x2);
        show("df", df);
        show("p", p);
        UT_FAIL_SOFT("the final state's law is not the exact chain's");
        return false;
    }
    ok = mean_agrees("moves", sums[0], sq[0], g->runs, k->e.moves) &&
         mean_agrees("flux events", sums[1], sq[1], g->runs, k->e.flux) &&
         mean_agrees("leaving events", sums[2], sq[2], g->runs, k->e.leaving);
    if (ok && path == BY_MCS)
        ok = mean_agrees("n_sum", sums[3], sq[3], g->runs, k->e.n_sum) &&
             mean_agrees("s_sum", sums[4], sq[4], g->runs, k->e.s_sum);
    if (!ok) {
        show_cfg(ci, w, path);
        UT_FAIL_SOFT("a mean count is off the exact chain's");
    }
    return ok;
}

/* Engine w by `path` on every configuration (all of them, so that a failure
 * shows every configuration it breaks). */
void chain_check_engine(which_t w, path_t path)
{
    unsigned ci;
    for (ci = 0; ci < CHAIN_N_CFGS; ci++)
        (void)agrees(w, path, ci);
}
