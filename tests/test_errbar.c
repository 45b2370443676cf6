/* test_errbar.c - the sweep's error bars (cli/errbar.h) against the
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
 * Z = 3.9 (two-sided 1e-4; 10 checks: a 0.1% chance that a right answer
 * fails at some seed). Batches that are too short for the correlation time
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
 * - T_leaving of one run is a ratio MCS / events with a long tail (a run
 *   with few leaving events), so its sample variance is itself too noisy for
 *   this bound (ratios 0.1 and 0.008 at N = 100, L = 60): not checked here.
 */
#include <math.h>
#include "../cli/errbar.h"
#include "fixture.h"
#include "fmt.h"
#include "unit.h"


#define KA 32u   /* seeds for sigma^2 */
#define KB 32u   /* seeds for the error bars */
#define R 4u     /* replicas per group */
#define B 10u    /* batches per run */
#define Z 3.9

static sca_t s;

/* One run from seed: burn MCS of burn-in, then a window of B batches of
 * batch MCS; whole[] gets the window's observables, per[b][] each batch's. */
static void run(const sca_params_t *p0, uint64_t seed, unsigned burn, unsigned batch,
                double whole[EB_OBS], double per[B][EB_OBS])
{
    sca_params_t p = *p0;
    sca_counts_t then, d;
    unsigned b, k;
    p.seed = seed;
    if (sca_init(&s, &p) != 0) {
        UT_FAIL_SOFT("sca_init refused the test's point");
        return;
    }
    for (k = 0; k < burn; k++)
        sca_mcs(&s);
    sca_reset_counts(&s);
    for (b = 0; b < B; b++) {
        sca_counts_copy(&then, &s.c);
        for (k = 0; k < batch; k++)
            sca_mcs(&s);
        sca_counts_diff(&d, &s.c, &then);
        eb_observables(&d, p.N, per[b]);
    }
    eb_observables(&s.c, p.N, whole);
}

static bool agree(const char *what, int obs, double var, double want, unsigned d1, unsigned d2)
{
    static const char *const names[EB_OBS] = {"J", "v", "S", "n_bar", "T_leaving"};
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
    static double whole[EB_OBS], per[B][EB_OBS];
    eb_acc_t a, grp, bat, grp_var, bat_var;
    unsigned i, j, b, fails = 0;
    eb_clear(&a);
    for (i = 0; i < KA; i++) {
        run(p, 1000u + i, burn, batch, whole, per);
        eb_add(&a, whole);
    }
    /* Set B: mean over runs of B se_batch^2 and over groups of R se_rep^2,
     * kept as the mean field of an accumulator. */
    eb_clear(&grp_var);
    eb_clear(&bat_var);
    eb_clear(&grp);
    for (i = 0; i < KB; i++) {
        double v[EB_OBS];
        run(p, 5000u + i, burn, batch, whole, per);
        eb_add(&grp, whole);
        eb_clear(&bat);
        for (b = 0; b < B; b++)
            eb_add(&bat, per[b]);
        for (j = 0; j < EB_OBS; j++) {
            double se = eb_se(&bat, (int)j);
            v[j] = se * se; /* the window's variance, from its batches */
        }
        eb_add(&bat_var, v);
        if (grp.n[EB_J] == R) {
            for (j = 0; j < EB_OBS; j++) {
                double se = eb_se(&grp, (int)j);
                v[j] = R * se * se;
            }
            eb_add(&grp_var, v);
            eb_clear(&grp);
        }
    }
    for (j = 0; j < nobs; j++) {
        int o = obs[j];
        double sa = eb_se(&a, o), var_a = sa * sa * a.n[o]; /* one run's variance */
        if (!agree("replicas", o, grp_var.mean[o], var_a, (KB / R) * (R - 1u), a.n[o] - 1u))
            fails++;
        if (!agree("batches", o, bat_var.mean[o], var_a, KB * (B - 1u), a.n[o] - 1u) &&
            !(o == EB_J && j_one_sided &&
              bat_var.mean[o] > var_a)) /* conservative: see the top */
            fails++;
    }
    if (fails)
        UT_FAIL_SOFT("an error bar disagrees with the spread of independent seeds");
}

UT_TEST(replica_and_batch_errors_agree_with_the_spread_of_seeds_in_free_flow)
{
    sca_params_t p;
    static const int obs[] = {EB_J, EB_V, EB_S, EB_N};
    fixture_params(&p, 100, 20, P_095, P_025, P_030, 1);
    point(&p, 500u, 4000u, obs, 4, true);
}

UT_TEST(replica_and_batch_errors_agree_with_the_spread_of_seeds_for_a_pbc)
{
    sca_params_t p;
    static const int obs[] = {EB_N};
    fixture_params(&p, 60, 100, P_095, P_025, P_030, 1);
    p.init = SCA_INIT_PBC;
    point(&p, 200u, 1000u, obs, 1, false);
}

static const ut_case_t cases[] = {
    UT_CASE(replica_and_batch_errors_agree_with_the_spread_of_seeds_in_free_flow),
    UT_CASE(replica_and_batch_errors_agree_with_the_spread_of_seeds_for_a_pbc),
};
UT_SUITE(suite_errbar, "errbar", cases);
