/* soak.c - every engine run long across the parameter space, with the rules
 * of tests/lib/invariant.h checked at every MCS (`make soak`; a short run in
 * `make check`).
 *
 *   usage: antjam-soak [UPDATES]   (default 1e9 elementary updates per engine)
 *
 * The configurations: lane lengths from 2 to 500, densities from one particle
 * to a full lattice less one cell, f = 0, 0.01, 0.3 and 1, the paper's Q and
 * q and a few others, both initial conditions. Each engine gets UPDATES
 * elementary updates shared evenly among them (for the multispin engine,
 * slot-updates: one system's update in one slot): the sequential engine; the
 * rejection-free one by its default rule, by events only, and switching at
 * every MCS; the multispin engine with every configuration of one L in one
 * word. At every MCS: the lattice's rules and the counters (invariant.h), the
 * sequential engine's PBC tracker and bytes per cell, the rejection-free
 * engine's classes, and each multispin slot's census against a full scan of
 * its lattice. Prints what it checked, then "N passed, M failed" (one check
 * per engine and configuration); exit status 1 when any failed.
 */
#include <stdio.h>
#include <stdlib.h>
#include "sca/cluster.h"
#include "fixture.h"
#include "invariant.h"
#include "sca/multispin.h"
#include "sca/rfree.h"
#include "sca/sca.h"

#define P(x) ((prob_t)((x) * 2147483648.0 + 0.5))

/* A configuration: its parameters but the seed, which each run sets. */
typedef sca_params_t cfg_t;

#define MAX_CFG 256
static cfg_t cfgs[MAX_CFG];
static unsigned ncfg;

static void add(uint16_t L, uint16_t N, prob_t Q, prob_t q, prob_t f, sca_init_t init)
{
    if (ncfg < MAX_CFG && N >= 1 && N < 2u * L) {
        cfg_t *c = &cfgs[ncfg++];
        fixture_params(c, L, N, Q, q, f, 0);
        c->init = init;
    }
}

static void make_grid(void)
{
    static const uint16_t Ls[] = {2, 3, 7, 64, 65, 130, 500};
    static const double rhos[] = {0.0, 0.075, 0.3, 0.6, 1.0}; /* 0: one particle; 1: 2L - 1 */
    const prob_t fs[] = {0, P(0.01), P(0.3), RNG_PROB_ONE};
    const prob_t Qq[][2] = {{P(0.95), P(0.25)}, {RNG_PROB_ONE, 0}, {P(0.5), P(0.5)}};
    unsigned i, j, k;
    for (i = 0; i < sizeof Ls / sizeof Ls[0]; i++)
        for (j = 0; j < sizeof rhos / sizeof rhos[0]; j++)
            for (k = 0; k < 4; k++) {
                uint16_t L = Ls[i];
                uint16_t N = rhos[j] <= 0.0   ? 1
                             : rhos[j] >= 1.0 ? (uint16_t)(2u * L - 1u)
                                              : (uint16_t)(rhos[j] * 2.0 * L + 0.5);
                unsigned v = (i + j + k) % 3u;
                add(L, N ? N : 1, Qq[v][0], Qq[v][1], fs[k], SCA_INIT_RANDOM);
            }
    /* Ready-made PBC blocks: L = (N + 20) / 2. */
    for (i = 0; i < 4; i++) {
        static const uint16_t Ns[] = {12, 40, 100, 240};
        for (k = 0; k < 4; k++)
            add((uint16_t)((Ns[i] + 20u) / 2u), Ns[i], P(0.95), P(0.25), fs[k], SCA_INIT_PBC);
    }
}

static void params_of(sca_params_t *p, const cfg_t *c, uint64_t seed)
{
    *p = *c;
    p->seed = seed;
}

static unsigned passed, failed;
static uint64_t mcs_checked, updates_done;

static void report_fail(const char *engine, const cfg_t *c, uint64_t t, const char *what)
{
    failed++;
    printf("FAIL - %s L=%u N=%u f=%.4g init=%s t=%llu: %s\n", engine, c->L, c->N,
           c->f / 2147483648.0, c->init == SCA_INIT_PBC ? "pbc" : "random", (unsigned long long)t,
           what);
}

/* MCS for one configuration out of an engine's budget of updates. */
static uint64_t mcs_for(uint64_t budget, const cfg_t *c)
{
    uint64_t m = budget / ncfg / (2u * c->L);
    return m ? m : 1;
}

static sca_t seq;
static rfree_t rf;

/* A scalar engine over every configuration: the sequential one (policy < 0)
 * or the rejection-free one with that policy. */
static void soak_scalar(uint64_t budget, int policy, const char *name)
{
    unsigned i;
    for (i = 0; i < ncfg; i++) {
        const cfg_t *c = &cfgs[i];
        sca_params_t p;
        inv_t iv;
        const char *err;
        sca_t *s = policy < 0 ? &seq : &rf.s;
        uint64_t k, m = mcs_for(budget, c);
        params_of(&p, c, (policy < 0 ? 1000u : 2000u) + i);
        if ((policy < 0 ? sca_init(&seq, &p) : rfree_init(&rf, &p)) != 0) {
            report_fail(name, c, 0, "the engine refused the configuration");
            continue;
        }
        if (policy >= 0)
            rfree_set_policy(&rf, (rfree_policy_t)policy);
        err = inv_start(&iv, &s->lat, c->N, c->f, &s->c, s->t);
        if (!err && policy >= 0)
            err = inv_rfree_classes(&rf);
        for (k = 0; !err && k < m; k++) {
            if (policy < 0)
                sca_mcs_updates(&seq);
            else
                rfree_mcs_updates(&rf);
            err = inv_sca_tracker(s);
            if (!err && policy >= 0)
                err = inv_rfree_classes(&rf);
            if (policy < 0)
                sca_mcs_end(&seq);
            else
                rfree_mcs_end(&rf);
            if (!err)
                err = inv_step(&iv, &s->lat, &s->c, s->t);
            if (!err)
                err = inv_sca_snapshot(s);
            mcs_checked++;
        }
        updates_done += k * 2u * c->L;
        if (err)
            report_fail(name, c, s->t, err);
        else
            passed++;
    }
}

static multispin_t ms;
static lattice_t slot_lat;

/* Slot s's census sums for the last MCS against a full scan of its lattice. */
static const char *slot_census(const sca_counts_t *now, const sca_counts_t *then, const lattice_t *lat)
{
    cluster_census_t cen;
    uint32_t sn;
    cluster_census(lat, &cen);
    sn = cen.clusters
             ? (((uint32_t)cen.size_sum << SCA_S_FRAC_BITS) + cen.clusters / 2u) / cen.clusters
             : 0;
    if (now->n_sum - then->n_sum != cen.pbc.count || now->s_sum - then->s_sum != sn ||
        now->cluster_sum - then->cluster_sum != cen.clusters ||
        now->size_sum - then->size_sum != cen.size_sum)
        return "a slot's census differs from a full scan of its lattice";
    return NULL;
}

static void soak_multispin(uint64_t budget)
{
    static sca_params_t p[MULTISPIN_SLOTS];
    static unsigned idx[MULTISPIN_SLOTS];
    static inv_t iv[MULTISPIN_SLOTS];
    static const char *err[MULTISPIN_SLOTS];
    unsigned i = 0;
    while (i < ncfg) {
        /* One word: the next configurations with this L (random starts; a
         * pbc block needs its own L, which the grid gives it). */
        uint16_t L = cfgs[i].L;
        unsigned n = 0, s;
        uint64_t k, m;
        while (i < ncfg && cfgs[i].L == L && n < MULTISPIN_SLOTS) {
            params_of(&p[n], &cfgs[i], 3000u + i);
            idx[n++] = i++;
        }
        if (multispin_init(&ms, L, 77u + i, p, n) != 0) {
            for (s = 0; s < n; s++)
                report_fail("multispin", &cfgs[idx[s]], 0, "multispin_init refused the word");
            continue;
        }
        m = mcs_for(budget, &cfgs[idx[0]]);
        for (s = 0; s < n; s++) {
            sca_counts_t c0;
            multispin_counts(&ms, s, &c0);
            multispin_lattice(&ms, s, &slot_lat);
            err[s] = inv_start(&iv[s], &slot_lat, p[s].N, p[s].f, &c0, ms.t);
        }
        for (k = 0; k < m; k++) {
            multispin_mcs(&ms);
            for (s = 0; s < n; s++) {
                sca_counts_t now;
                if (err[s])
                    continue;
                multispin_counts(&ms, s, &now);
                multispin_lattice(&ms, s, &slot_lat);
                err[s] = slot_census(&now, &iv[s].prev, &slot_lat);
                if (!err[s])
                    err[s] = inv_step(&iv[s], &slot_lat, &now, ms.t);
                if (!err[s] && now.leaving_events)
                    err[s] = "leaving events counted by the multispin engine";
                mcs_checked++;
            }
        }
        updates_done += k * 2u * L * n;
        for (s = 0; s < n; s++) {
            if (err[s])
                report_fail("multispin", &cfgs[idx[s]], ms.t, err[s]);
            else
                passed++;
        }
    }
}

static void phase(const char *name, uint64_t *mcs0, uint64_t *upd0, unsigned *fail0)
{
    printf("soak: %-26s %3u configurations, %14llu updates, %11llu MCS checked, %u failed\n", name,
           ncfg, (unsigned long long)(updates_done - *upd0),
           (unsigned long long)(mcs_checked - *mcs0), failed - *fail0);
    fflush(stdout);
    *mcs0 = mcs_checked;
    *upd0 = updates_done;
    *fail0 = failed;
}

int main(int argc, char **argv)
{
    uint64_t budget = 1000000000u, m0 = 0, u0 = 0;
    unsigned f0 = 0;
    if (argc > 2 || (argc == 2 && (budget = (uint64_t)strtod(argv[1], NULL)) < 1000u)) {
        fprintf(stderr, "usage: %s [UPDATES]   (updates per engine, at least 1000; default 1e9)\n",
                argv[0]);
        return 2;
    }
    make_grid();
    printf("soak: %llu updates per engine; at every MCS: N, one particle per cell, no bit beyond"
           " L - 1, direction bits only under particles, pheromone under every particle that"
           " has moved (and only under particles at f = 1), counters monotone with one MCS"
           " more, flux and leaving events within moves; the PBC tracker between MCS ends, n(t), S(t) and the"
           " bytes per cell against a full scan (sequential, rejection-free); the classes"
           " against a recount (rejection-free, by events); each slot's census against a full"
           " scan of its lattice (multispin)\n",
           (unsigned long long)budget);
    {
        static const struct {
            int policy;
            const char *name;
        } scalar[] = {{-1, "sequential"},
                      {RFREE_AUTO, "rejection-free (rule)"},
                      {RFREE_EVENTS_ONLY, "rejection-free (events)"},
                      {RFREE_FLIP, "rejection-free (switching)"}};
        unsigned e;
        for (e = 0; e < sizeof scalar / sizeof scalar[0]; e++) {
            soak_scalar(budget, scalar[e].policy, scalar[e].name);
            phase(scalar[e].name, &m0, &u0, &f0);
        }
    }
    soak_multispin(budget);
    phase("multispin (slot-updates)", &m0, &u0, &f0);
    printf("soak: %llu updates, %llu MCS checked in all\n", (unsigned long long)updates_done,
           (unsigned long long)mcs_checked);
    printf("%u passed, %u failed\n", passed, failed);
    return failed ? 1 : 0;
}
