/* test_drift.c - the drift estimator (cli/drift_est.h) against paths whose
 * drift and noise are known exactly, host only.
 *
 * The Langevin model of core/reduced/langevin.h with its linear test drift
 * -k (n - m) and step dt = 1 is the chain n' = m + a (n - m) + sqrt(2 Gamma) g,
 * a = 1 - k, g normal: given n(t), n(t + tau) - n(t) has mean (a^tau - 1)
 * (n - m) and variance 2 Gamma (1 - a^(2 tau)) / (1 - a^2), exactly, at
 * every lag. So each bin's D and Gamma have a known value, and their errors
 * can be held to it: z = (estimate - exact) / error over the bins must look
 * like a standard normal's (each within 4.5, their mean square in 0.6 ..
 * 1.8: the errors are neither too small nor too large). The same path read
 * at a lag one step off gives values (a^(tau +- 1) - 1) / tau, which fail.
 * The paper's drift D(n) (k = 0) at lag 1: D(n) and Gamma in every bin the
 * path visits often. Then hand-made paths for the events, the jumps and
 * the errors' arithmetic.
 */
#include <math.h>
#include "drift_est.h"
#include "reduced/langevin.h"
#include "text/fmt.h"
#include "unit.h"

#define Q32 4294967296.0
#define ZMAX 4.5
#define MIN_COUNT 2000u

static langevin_t lg;
static drift_est_t est;

static double fx_d(fx_t x)
{
    return (double)x / Q32;
}

/* A path of the Langevin model p (ou_k 0: the paper's drift), started at
 * n0, into est at lag tau, bins of 1, 20 batches. */
static bool run_path(const langevin_params_t *p, double n0, unsigned tau, uint64_t steps)
{
    drift_cfg_t c = {tau, 1.0, fx_d(p->model.N), 20u, steps - tau, 2.0};
    drift_obs_t o = {0, 0, 0, 0, 0};
    uint64_t i;
    if (langevin_init(&lg, p) != 0 || drift_est_init(&est, &c) != 0)
        return false;
    lg.n = (fx_t)(n0 * Q32);
    for (i = 0; i < steps; i++) {
        o.n = fx_d(lg.n);
        drift_est_add(&est, &o);
        langevin_run(&lg, 1);
    }
    return true;
}

static void num(double x)
{
    if (isnan(x) || x < 0)
        fmt_str(ut_out(), "nan");
    else if (x > 1e9)
        fmt_str(ut_out(), "above 1e9");
    else
        fmt_ratio(ut_out(), (uint64_t)(x * 100 + 0.5), 100, 2);
}

/* The largest |z| so far, NaN once a z is NaN (an error of 0 or none). */
static double worse(double zmax, double zd, double zg)
{
    if (isnan(zmax) || isnan(zd) || isnan(zg))
        return NAN;
    return fmax(zmax, fmax(fabs(zd), fabs(zg)));
}

/* Print one line of the z's found, for a failing test's reader. */
static void say(const char *what, unsigned bins, double z_max, double z2)
{
    fmt_str(ut_out(), "  ");
    fmt_str(ut_out(), what);
    fmt_str(ut_out(), ": ");
    fmt_u64(ut_out(), bins);
    fmt_str(ut_out(), " bins, max |z| ");
    num(z_max);
    fmt_str(ut_out(), ", mean z^2 ");
    num(z2);
    fmt_char(ut_out(), '\n');
}

/* The linear drift's bins against their exact values at lag tau. */
static void check_linear(unsigned tau)
{
    const double k = 0.02, m = 40, gamma = 0.5, a = 1 - k;
    double want_G = 2 * gamma * (1 - pow(a, 2 * tau)) / (1 - a * a) / (2 * tau);
    double zmax = 0, z2 = 0;
    unsigned b, used = 0;
    langevin_params_t p;
    drift_row_t r;
    langevin_params_default(&p);
    p.model.L = 500;
    p.model.N = FX_INT(80);
    p.gamma = FX_ONE / 2;
    p.ou_k = FX_ONE / 50;
    p.ou_m = FX_INT(40);
    p.seed = 7u + tau;
    UT_CHECK(run_path(&p, m, tau, 2000000u));
    UT_RETURN_IF_FAILED();
    for (b = 0; b < est.bins; b++) {
        double zd, zg;
        if (!drift_est_row(&est, b, &r) || r.count < MIN_COUNT)
            continue;
        zd = (r.D - (pow(a, tau) - 1) * (r.n - m) / tau) / r.D_err;
        zg = (r.Gamma - want_G) / r.Gamma_err;
        zmax = worse(zmax, zd, zg);
        z2 += zd * zd + zg * zg;
        used += 2;
    }
    drift_est_free(&est);
    z2 /= used ? used : 1;
    say(tau == 1 ? "lag 1" : "lag 4", used / 2, zmax, z2);
    UT_CHECK(used >= 40u);
    UT_CHECK(zmax <= ZMAX); /* false for NaN */
    UT_CHECK(z2 >= 0.6 && z2 <= 1.8);
}

UT_TEST(drift_and_gamma_of_a_linear_langevin_path_are_recovered_at_lag_1)
{
    check_linear(1);
}

UT_TEST(drift_and_gamma_of_a_linear_langevin_path_carry_the_exact_finite_lag_bias_at_lag_4)
{
    check_linear(4);
}

UT_TEST(the_papers_drift_and_gamma_are_recovered_from_its_langevin_path_at_lag_1)
{
    /* N = 75 at L = 500, f = 0: the path stays in the jam's well (n about
     * 40 .. 75) in 2e6 steps from n = 55. A step reflected at the wall N
     * is no step of D: the bins within 3 of it (4 standard deviations of a
     * step) are left out. */
    double zmax = 0, z2 = 0, gamma;
    unsigned b, used = 0;
    langevin_params_t p;
    drift_row_t r;
    langevin_params_default(&p);
    p.seed = 3;
    gamma = fx_d(p.gamma);
    UT_CHECK(run_path(&p, 55, 1, 2000000u));
    UT_RETURN_IF_FAILED();
    for (b = 0; b < est.bins; b++) {
        double zd, zg;
        if (!drift_est_row(&est, b, &r) || r.count < MIN_COUNT || r.n > fx_d(p.model.N) - 3)
            continue;
        zd = (r.D - fx_d(reduced_drift(&lg.m, (fx_t)(r.n * Q32)))) / r.D_err;
        zg = (r.Gamma - gamma) / r.Gamma_err;
        zmax = worse(zmax, zd, zg);
        z2 += zd * zd + zg * zg;
        used += 2;
    }
    drift_est_free(&est);
    z2 /= used ? used : 1;
    say("paper", used / 2, zmax, z2);
    UT_CHECK(used >= 20u);
    UT_CHECK(zmax <= ZMAX); /* false for NaN */
    UT_CHECK(z2 >= 0.6 && z2 <= 1.8);
}

/* A hand-made path: n, the running joins and leaves, the PBC's span. */
static void feed(const drift_obs_t *o, unsigned n)
{
    unsigned i;
    for (i = 0; i < n; i++)
        drift_est_add(&est, &o[i]);
}

UT_TEST(joins_leaves_jumps_and_switches_are_counted_per_mcs_in_the_bin_of_n_at_its_start)
{
    /* Steps: 5 -> 6 one join; 6 -> 6 a join and a leave; 6 -> 9 one join
     * and a cluster of two merged (a jump of 3, rest 2); 9 -> 4 another
     * cluster became the PBC (a switch, rest -5, a jump); 4 -> 4 nothing. */
    static const drift_obs_t path[6] = {
        {5, 0, 0, 10, 14}, {6, 1, 0, 10, 15}, {6, 2, 1, 10, 15},
        {9, 3, 1, 10, 19}, {4, 3, 1, 30, 32}, {4, 3, 1, 30, 32},
    };
    drift_cfg_t c = {1, 1.0, 20, 2u, 5u, 2.0};
    drift_row_t r;
    drift_pooled_t pl;
    UT_CHECK(drift_est_init(&est, &c) == 0);
    UT_RETURN_IF_FAILED();
    feed(path, 6);
    UT_CHECK(drift_est_row(&est, 6, &r)); /* two samples: 6 -> 6, 6 -> 9 */
    UT_EQ(r.count, 2);
    UT_CHECK(r.n == 6 && r.D == 1.5 && r.join == 1 && r.leave == 0.5);
    UT_CHECK(r.Gamma == 4.5 / 2); /* Delta 0 and 3: variance 4.5 */
    UT_CHECK(r.jump_rate == 0.5 && r.jump_D == 1.5 && r.jump_Gamma == 9.0 / 4);
    UT_CHECK(r.switch_rate == 0);
    UT_CHECK(drift_est_row(&est, 9, &r));
    UT_CHECK(r.count == 1 && r.D == -5 && r.jump_rate == 1 && r.switch_rate == 1);
    UT_CHECK(isnan(r.Gamma) && isnan(r.D_err)); /* one sample, one batch */
    UT_CHECK(drift_est_row(&est, 5, &r));
    UT_CHECK(r.count == 1 && r.D == 1 && r.join == 1 && r.jump_rate == 0);
    UT_CHECK(!drift_est_row(&est, 7, &r));
    drift_est_pooled(&est, &pl);
    UT_CHECK(pl.samples == 5 && pl.jumps == 2 && pl.switches == 1);
    drift_est_free(&est);
}

UT_TEST(a_lag_of_tau_pairs_n_t_with_n_t_plus_tau_and_counts_the_events_between)
{
    /* n = 0, 1, 2, ..., 9 with one join per step: at lag 3, every Delta is
     * 3, so D = 1 and Gamma = 0, and join = 1 per MCS; 10 points give 7
     * samples. */
    drift_obs_t path[10];
    drift_cfg_t c = {3, 100.0, 100, 2u, 7u, 2.0};
    drift_row_t r;
    unsigned i;
    for (i = 0; i < 10u; i++) {
        drift_obs_t o = {i, i, 0, 0, (int)i};
        path[i] = o;
    }
    UT_CHECK(drift_est_init(&est, &c) == 0);
    UT_RETURN_IF_FAILED();
    feed(path, 10);
    UT_CHECK(drift_est_row(&est, 0, &r));
    UT_EQ(r.count, 7);
    UT_CHECK(r.D == 1 && r.Gamma == 0 && r.join == 1 && r.leave == 0 && r.n == 3);
    UT_CHECK(r.jump_rate == 0);
    drift_est_free(&est);
}

UT_TEST(errors_are_the_ratio_estimators_over_the_batches_an_empty_one_counting)
{
    /* n = 0, 1, 2, 4, 4, 5 at lag 1, bins of 3, 3 batches of the 5
     * samples: 0 -> 1 and 1 -> 2 (batch 0, bin 0), 2 -> 4 (batch 1, bin 0),
     * 4 -> 4 (batch 1, bin 1), 4 -> 5 (batch 2, bin 1). */
    static const drift_obs_t path[6] = {
        {0, 0, 0, 0, 0}, {1, 0, 0, 0, 0}, {2, 0, 0, 0, 0},
        {4, 0, 0, 0, 0}, {4, 0, 0, 0, 0}, {5, 0, 0, 0, 0},
    };
    drift_cfg_t c = {1, 3.0, 6, 3u, 5u, 9.0};
    drift_row_t r;
    UT_CHECK(drift_est_init(&est, &c) == 0);
    UT_RETURN_IF_FAILED();
    feed(path, 6);
    UT_CHECK(drift_est_row(&est, 0, &r));
    /* Bin 0: Delta 1, 1 (batch 0) and 2 (batch 1), nothing in batch 2:
     * D = 4 / 3; residuals 2 - 8/3, 2 - 4/3, 0: z^2 sum 4/9 + 4/9 = 8/9,
     * se = sqrt(3 / 2 * 8 / 9) / 3 = sqrt(4 / 3) / 3. */
    UT_EQ(r.count, 3);
    UT_CHECK(fabs(r.D - 4.0 / 3) < 1e-15);
    UT_CHECK(fabs(r.D_err - sqrt(4.0 / 3) / 3) < 1e-15);
    /* Bin 1: Delta 0 (batch 1) and 1 (batch 2): D = 1/2, residuals -1/2 and
     * 1/2: se = sqrt(3 / 2 * 1 / 2) / 2. */
    UT_CHECK(drift_est_row(&est, 1, &r));
    UT_CHECK(fabs(r.D_err - sqrt(0.75) / 2) < 1e-15);
    drift_est_free(&est);
}

static const ut_case_t cases[] = {
    UT_CASE(drift_and_gamma_of_a_linear_langevin_path_are_recovered_at_lag_1),
    UT_CASE(drift_and_gamma_of_a_linear_langevin_path_carry_the_exact_finite_lag_bias_at_lag_4),
    UT_CASE(the_papers_drift_and_gamma_are_recovered_from_its_langevin_path_at_lag_1),
    UT_CASE(joins_leaves_jumps_and_switches_are_counted_per_mcs_in_the_bin_of_n_at_its_start),
    UT_CASE(a_lag_of_tau_pairs_n_t_with_n_t_plus_tau_and_counts_the_events_between),
    UT_CASE(errors_are_the_ratio_estimators_over_the_batches_an_empty_one_counting),
};

UT_SUITE(suite_drift, "drift", cases);
