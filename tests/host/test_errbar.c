/* test_errbar.c - the sweep's error bars (cli/sweep/errbar.h) against the
 * spread of independent seeds, host only.
 *
 * At a fixed point, the variance sigma^2 of one run's estimate is measured
 * from KA independent seeds (set A). Set B, KB other seeds, gives the two
 * error bars the sweep prints: replicas (groups of R runs, the standard
 * error of each group's mean) and batch means (each run's window cut into B
 * batches, the standard error of the batches' mean). If the error bars are
 * right, R se_replica^2 and se_batch^2 both average to sigma^2 too. Under the model's own assumptions
 * (normal estimates, independent batches) the ratio of the two sample
 * variances is F-distributed, with d1 = groups (R - 1) or KB (B - 1) and
 * d2 = KA - 1 degrees of freedom, and ln F is close to normal with variance
 * 2/d1 + 2/d2. So each check asks |ln ratio| <= Z sqrt(2/d1 + 2/d2) with
 * Z = 3.9 (two-sided 1e-4; 12 checks: about a 0.1% chance that a right
 * answer fails at some seed). Batches that are too short for the correlation time
 * give a batch variance that is too small, and fail.
 *
 * What this found, and the checks were set to:
 * - Batches must be long: at L = 100, rho = 0.1, f = 0.3 batches of 400 MCS
 *   gave 0.22 of the variance for S and n_bar (correlated batches), 2000
 *   MCS 0.48, 4000 MCS 0.64-0.85: within the bound.
 * - J's batch error is too large, 6 to 10 times the variance at every
 *   batch length tried: J counts leftward arrivals at x = 0, and an arrival
 *   late in one batch is one fewer early in the next, so neighbouring
 *   batches are anticorrelated. Batch means are conservative for J; the
 *   check is one-sided there (not below the bound), and the sweep's J_err
 *   should come from replicas.
 * - T_leaving is a ratio, MCS over leaving events: a window's own ratio has
 *   a long tail (a window with few events) and none at all without an
 *   event, so the error is that of the pooled ratio (errbar.h), from the
 *   spread of both. At N = 40, L = 30, f = 0 (about 7 events per 1000 MCS)
 *   replicas give 0.97 to 1.5 of the variance; batches of 1000 MCS 0.54 to
 *   0.65 (the PBC's size drifts slowly, so neighbouring batches correlate),
 *   of 2000 MCS 0.83, the length checked.
 */
#include <math.h>
#include <string.h>
#include "sweep/errbar.h"
#include "fixture.h"
#include "text/fmt.h"
#include "base/rng.h"
#include "unit.h"


#define KA 32u   /* seeds for sigma^2 */
#define KB 32u   /* seeds for the error bars */
#define R 4u     /* replicas per group */
#define B 10u    /* batches per run */
#define Z 3.9
/* A plan of r replicas, b batches, k workers, no jam fraction. */
#define PLAN(r, b, k) {r, b, k, false, SPELL_RULE_LED}

static engine_t e;

/* One run of the point p0 from seed by plan pl, with the sweep's own code
 * (errbar_run_point): burn MCS of burn-in, a window of B batches of batch MCS.
 * *total gets the pooled counts, *acc the estimates. */
static void run(const sca_params_t *p0, uint64_t seed, unsigned burn, unsigned batch,
                const errbar_plan_t *pl, sca_counts_t *total, errbar_acc_t *acc)
{
    scaopt_t o = {0};
    o.p = *p0;
    o.p.seed = seed;
    o.engine = ENGINE_SEQUENTIAL;
    o.multispin = false;
    o.burn = burn;
    o.mcs = (uint64_t)B * batch;
    o.L_given = false;
    o.L = 0;
    errbar_run_point(&e, &o, pl, total, acc);
}

static bool agree(const char *what, int obs, double var, double want, unsigned d1, unsigned d2)
{
    static const char *const names[ERRBAR_OBS] = {"J", "v", "S", "n_bar", "T_leaving"};
    double lim = Z * sqrt(2.0 / d1 + 2.0 / d2), lr = log(var / want);
    bool ok = fabs(lr) <= lim && var > 0 && want > 0;
    fmt_str(ut_out(), "  ");
    fmt_str(ut_out(), what);
    fmt_char(ut_out(), ' ');
    fmt_str(ut_out(), names[obs]);
    fmt_str(ut_out(), ": variance ratio ");
    fmt_ratio(ut_out(), (uint64_t)(var / want * 1000.0 + 0.5), 1000u, 3);
    fmt_str(ut_out(), ", allowed ");
    fmt_ratio(ut_out(), (uint64_t)(exp(-lim) * 1000.0 + 0.5), 1000u, 3);
    fmt_str(ut_out(), " .. ");
    fmt_ratio(ut_out(), (uint64_t)(exp(lim) * 1000.0 + 0.5), 1000u, 3);
    fmt_char(ut_out(), '\n');
    return ok;
}

/* The checks at one point for the observables in obs[0 .. nobs-1]. */
static void point(const sca_params_t *p, unsigned burn, unsigned batch, const int *obs,
                  unsigned nobs, bool j_one_sided)
{
    static const errbar_plan_t one = PLAN(1, 1, 1), bat = PLAN(1, B, 1), rep = PLAN(R, 1, 1);
    sca_counts_t total;
    double grp_var[ERRBAR_OBS] = {0}, bat_var[ERRBAR_OBS] = {0};
    errbar_acc_t a, acc;
    unsigned i, j, fails = 0;
    /* Set A: the whole runs as the estimates of one sample. */
    errbar_clear(&a);
    for (i = 0; i < KA; i++) {
        run(p, 1000u + i, burn, batch, &one, &total, &acc);
        errbar_add(&a, &total, p->N);
    }
    /* Set B: the mean over runs of se_batch^2, and over groups of R
     * replicas of R se_rep^2. */
    for (i = 0; i < KB; i++) {
        run(p, 5000u + i, burn, batch, &bat, &total, &acc);
        for (j = 0; j < ERRBAR_OBS; j++) /* the window's variance */
            bat_var[j] += errbar_se(&acc, (int)j) * errbar_se(&acc, (int)j) / KB;
    }
    for (i = 0; i < KB / R; i++) {
        run(p, 9000u + i, burn, batch, &rep, &total, &acc);
        for (j = 0; j < ERRBAR_OBS; j++)
            grp_var[j] += R * errbar_se(&acc, (int)j) * errbar_se(&acc, (int)j) / (KB / R);
    }
    for (j = 0; j < nobs; j++) {
        int o = obs[j];
        double sa = errbar_se(&a, o), var_a = sa * sa * a.n[o]; /* one run's variance */
        if (!agree("replicas", o, grp_var[o], var_a, (KB / R) * (R - 1u), a.n[o] - 1u))
            fails++;
        if (!agree("batches", o, bat_var[o], var_a, KB * (B - 1u), a.n[o] - 1u) &&
            !(o == ERRBAR_J && j_one_sided && bat_var[o] > var_a)) /* conservative: see the top */
            fails++;
    }
    if (fails)
        UT_FAIL_SOFT("an error bar disagrees with the spread of independent seeds");
}

/* Counts equal field by field. */
static bool counts_equal(const sca_counts_t *a, const sca_counts_t *b)
{
    return a->mcs == b->mcs && a->moves == b->moves && a->flux_events == b->flux_events &&
           a->leaving_events == b->leaving_events && a->n_sum == b->n_sum &&
           a->s_sum == b->s_sum && a->cluster_sum == b->cluster_sum &&
           a->size_sum == b->size_sum;
}

UT_TEST(replica_seeds_are_the_point_seed_then_derived_ones_all_distinct)
{
    unsigned r, q;
    uint64_t s[8];
    UT_CHECK(errbar_replica_seed(12345u, 0) == 12345u);
    for (r = 0; r < 8; r++) {
        s[r] = errbar_replica_seed(777u, r);
        if (r)
            UT_CHECK(s[r] == rng_derive(777u, r, 1ull << 34) >> 1);
        UT_CHECK(s[r] < (1ull << 63));
        for (q = 0; q < r; q++)
            UT_CHECK(s[q] != s[r]);
    }
}

/* Windows of mcs[i] MCS with ev[i] leaving events, i < n, into a fresh sample. */
static void windows(errbar_acc_t *a, const unsigned *mcs, const unsigned *ev, unsigned n)
{
    unsigned i;
    errbar_clear(a);
    for (i = 0; i < n; i++) {
        sca_counts_t c = {0};
        c.mcs = mcs[i];
        c.leaving_events = ev[i];
        c.n_sum = 3u * mcs[i];
        errbar_add(a, &c, 10);
    }
}

UT_TEST(t_leaving_err_counts_the_windows_without_an_event_as_their_time_and_no_event)
{
    /* 10 batches of 1 MCS, one event in two of them: T = 10 / 2 = 5, the
     * residuals t - T e are -4 twice and 1 eight times, so the error is
     * sqrt(40 / 9 / 10) / (2 / 10) = 10 / 3, not 0 (the two batches with an
     * event alone agree exactly). */
    static const unsigned one[10] = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
    static const unsigned ev[10] = {0, 0, 1, 0, 0, 0, 0, 1, 0, 0};
    errbar_acc_t a;
    windows(&a, one, ev, 10);
    UT_EQ_INT(a.n[ERRBAR_T], 10);
    UT_CHECK(fabs(errbar_se(&a, ERRBAR_T) - 10.0 / 3.0) < 1e-12);
    UT_CHECK(errbar_se(&a, ERRBAR_N) == 0); /* n_bar 3 in every window */
}

UT_TEST(t_leaving_err_is_that_of_the_pooled_ratio_of_time_to_events)
{
    /* Windows of 3, 4 and 5 MCS with 1, 2 and 0 events: T = 12 / 3 = 4,
     * residuals -1, -4, 5, their n - 1 variance 21, so the error is
     * sqrt(21 / 3) / (3 / 3) = sqrt(7). */
    static const unsigned mcs[3] = {3, 4, 5}, ev[3] = {1, 2, 0};
    errbar_acc_t a;
    windows(&a, mcs, ev, 3);
    UT_CHECK(fabs(errbar_se(&a, ERRBAR_T) - sqrt(7.0)) < 1e-12);
}

UT_TEST(t_leaving_err_is_undefined_without_an_event_or_with_one_window)
{
    static const unsigned mcs[3] = {5, 5, 5}, none[3] = {0, 0, 0}, ev[3] = {2, 1, 0};
    errbar_acc_t a;
    windows(&a, mcs, none, 3);
    UT_CHECK(isnan(errbar_se(&a, ERRBAR_T)));
    UT_CHECK(errbar_se(&a, ERRBAR_N) == 0);
    windows(&a, mcs, ev, 1);
    UT_CHECK(isnan(errbar_se(&a, ERRBAR_T)));
    UT_CHECK(isnan(errbar_se(&a, ERRBAR_N)));
}

UT_TEST(replicas_pool_the_counts_of_runs_from_their_own_seeds)
{
    static const errbar_plan_t rep = PLAN(3, 1, 1);
    scaopt_t o = {0};
    sca_counts_t total, sum = {0};
    errbar_acc_t acc;
    unsigned r;
    fixture_params(&o.p, 40, 12, P_095, P_025, P_030, 99);
    o.engine = ENGINE_SEQUENTIAL;
    o.multispin = false;
    o.burn = 30;
    o.mcs = 200;
    errbar_run_point(&e, &o, &rep, &total, &acc);
    for (r = 0; r < 3; r++) {
        scaopt_t one = o;
        uint64_t k;
        one.p.seed = errbar_replica_seed(o.p.seed, r);
        scaopt_start(&e, &one);
        for (k = 0; k < one.mcs; k++)
            engine_mcs(&e);
        sca_counts_add(&sum, &engine_sca(&e)->c);
    }
    UT_CHECK(counts_equal(&total, &sum));
    UT_EQ_INT(acc.n[ERRBAR_J], 3);
    UT_EQ_INT(acc.n[ERRBAR_S], 3);
}

UT_TEST(batches_leave_the_window_and_its_counts_as_one_run)
{
    static const errbar_plan_t one = PLAN(1, 1, 1), bat = PLAN(1, 7, 1);
    scaopt_t o = {0};
    sca_counts_t plain, cut;
    errbar_acc_t acc;
    fixture_params(&o.p, 40, 12, P_095, P_025, P_030, 5);
    o.engine = ENGINE_RFREE;
    o.multispin = false;
    o.burn = 10;
    o.mcs = 100; /* not a multiple of 7: batches of 14 and 15 MCS */
    errbar_run_point(&e, &o, &one, &plain, &acc);
    UT_EQ_INT(acc.n[ERRBAR_J], 0);
    errbar_run_point(&e, &o, &bat, &cut, &acc);
    UT_CHECK(counts_equal(&plain, &cut));
    UT_EQ_INT(acc.n[ERRBAR_J], 7);
}

/* Every multispin width this build has and this CPU runs. */
static const unsigned widths_all[] = {64, 128, 256, 512};

UT_TEST(a_multispin_word_s_replicas_and_batches_are_its_runs_from_the_replica_seeds_at_every_width)
{
    static const errbar_plan_t one = PLAN(1, 1, 1), rep = PLAN(3, 1, 1), bat = PLAN(1, 4, 1);
    static multispin_t m;
    sca_params_t p[3];
    sca_counts_t t1[3], t2[3], t3[3], c, sum[3] = {{0}}, first[3];
    errbar_acc_t acc[3];
    unsigned s, r, w, widths = 0;
    uint64_t k;
    for (s = 0; s < 3; s++)
        fixture_params(&p[s], 30, (uint16_t)(10 + 4 * s), P_095, P_025, P_030, 40u + s);
    /* each replica alone, on a 64-bit word of its own seeds */
    for (r = 0; r < 3; r++) {
        sca_params_t rp[3];
        for (s = 0; s < 3; s++) {
            rp[s] = p[s];
            rp[s].seed = errbar_replica_seed(p[s].seed, r);
        }
        UT_EQ_INT(multispin_init(&m, 30, errbar_replica_seed(77u, r), rp, 3), 0);
        for (k = 0; k < 20; k++)
            multispin_mcs(&m);
        multispin_reset_counts(&m);
        for (k = 0; k < 90; k++)
            multispin_mcs(&m);
        for (s = 0; s < 3; s++) {
            multispin_counts(&m, s, &c);
            sca_counts_add(&sum[s], &c);
            if (r == 0)
                first[s] = c;
        }
    }
    for (w = 0; w < sizeof widths_all / sizeof widths_all[0]; w++) {
        const widths_engine_t *we = widths_get(widths_all[w]);
        if (!we)
            continue;
        widths++;
        UT_EQ_INT(errbar_run_word(we, 30, 77u, p, 3, 20, 90, &one, t1, acc), 0);
        UT_EQ_INT(errbar_run_word(we, 30, 77u, p, 3, 20, 90, &bat, t3, acc), 0);
        UT_EQ_INT(errbar_run_word(we, 30, 77u, p, 3, 20, 90, &rep, t2, acc), 0);
        for (s = 0; s < 3; s++) {
            UT_CHECK(counts_equal(&first[s], &t1[s]));
            UT_CHECK(counts_equal(&t1[s], &t3[s]));
            UT_CHECK(counts_equal(&t2[s], &sum[s]));
            UT_EQ_INT(acc[s].n[ERRBAR_S], 3);
        }
    }
    /* 64 and 128 bits run everywhere */
    UT_CHECK(widths >= 2u);
}

UT_TEST(a_multispin_word_s_replicas_in_three_processes_give_its_counts_and_errors_in_one_word)
{
    static const errbar_plan_t here = PLAN(3, 1, 1), side = PLAN(3, 1, 3);
    sca_params_t p[3];
    sca_counts_t t1[3], t3[3];
    errbar_acc_t a1[3], a3[3];
    unsigned s, o;
    const widths_engine_t *wide = widths_for_lanes(4);
    for (s = 0; s < 3; s++)
        fixture_params(&p[s], 30, (uint16_t)(10 + 4 * s), P_095, P_025, P_030, 60u + s);
    /* the widest word that holds all three, against one lane per process */
    UT_EQ_INT(errbar_run_word(wide, 30, 78u, p, 3, 20, 90, &here, t1, a1), 0);
    UT_EQ_INT(errbar_run_word(widths_get(64), 30, 78u, p, 3, 20, 90, &side, t3, a3), 0);
    for (s = 0; s < 3; s++) {
        UT_CHECK(counts_equal(&t1[s], &t3[s]));
        for (o = 0; o < ERRBAR_OBS; o++) {
            UT_EQ_INT(a1[s].n[o], a3[s].n[o]);
            UT_CHECK(memcmp(&a1[s].mean[o], &a3[s].mean[o], sizeof(double)) == 0);
            UT_CHECK(memcmp(&a1[s].m2[o], &a3[s].m2[o], sizeof(double)) == 0);
        }
        UT_CHECK(memcmp(&a1[s].e_mean, &a3[s].e_mean, sizeof(double)) == 0);
        UT_CHECK(memcmp(&a1[s].e_m2, &a3[s].e_m2, sizeof(double)) == 0);
        UT_CHECK(memcmp(&a1[s].te_c2, &a3[s].te_c2, sizeof(double)) == 0);
        UT_EQ_INT(a3[s].n[ERRBAR_J], 3);
    }
}

UT_TEST(replica_and_batch_errors_agree_with_the_spread_of_seeds_in_free_flow)
{
    sca_params_t p;
    static const int obs[] = {ERRBAR_J, ERRBAR_V, ERRBAR_S, ERRBAR_N};
    fixture_params(&p, 100, 20, P_095, P_025, P_030, 1);
    point(&p, 500u, 4000u, obs, 4, true);
}

UT_TEST(replica_and_batch_errors_agree_with_the_spread_of_seeds_for_a_pbc)
{
    sca_params_t p;
    static const int obs[] = {ERRBAR_N};
    fixture_params(&p, 60, 100, P_095, P_025, P_030, 1);
    p.init = SCA_INIT_PBC;
    point(&p, 200u, 1000u, obs, 1, false);
}

UT_TEST(replica_and_batch_errors_of_t_leaving_agree_with_the_spread_of_seeds)
{
    sca_params_t p;
    static const int obs[] = {ERRBAR_T};
    fixture_params(&p, 30, 40, P_095, P_025, 0, 1);
    p.init = SCA_INIT_PBC;
    point(&p, 200u, 2000u, obs, 1, false);
}

static const ut_case_t cases[] = {
    UT_CASE(replica_seeds_are_the_point_seed_then_derived_ones_all_distinct),
    UT_CASE(t_leaving_err_counts_the_windows_without_an_event_as_their_time_and_no_event),
    UT_CASE(t_leaving_err_is_that_of_the_pooled_ratio_of_time_to_events),
    UT_CASE(t_leaving_err_is_undefined_without_an_event_or_with_one_window),
    UT_CASE(replicas_pool_the_counts_of_runs_from_their_own_seeds),
    UT_CASE(batches_leave_the_window_and_its_counts_as_one_run),
    UT_CASE(a_multispin_word_s_replicas_and_batches_are_its_runs_from_the_replica_seeds_at_every_width),
    UT_CASE(a_multispin_word_s_replicas_in_three_processes_give_its_counts_and_errors_in_one_word),
    UT_CASE(replica_and_batch_errors_agree_with_the_spread_of_seeds_in_free_flow),
    UT_CASE(replica_and_batch_errors_agree_with_the_spread_of_seeds_for_a_pbc),
    UT_CASE(replica_and_batch_errors_of_t_leaving_agree_with_the_spread_of_seeds),
};
UT_SUITE(suite_errbar, "errbar", cases);
