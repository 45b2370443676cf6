/* test_langevin_stats.c - long Langevin runs against exact answers. Host only
 * (doubles, 8 * 10^7 steps in all, a few seconds).
 *
 * (a) Ornstein-Uhlenbeck: with the drift replaced by -k (n - m) (the test
 *     hook), the stationary variance is Gamma / k. Euler-Maruyama's own
 *     stationary variance is Gamma / (k (1 - k dt / 2)), 0.5% more for
 *     k dt = 0.01, and the run of 10^7 steps (5 * 10^5 time units, 10^5
 *     relaxation times) has a standard error of 0.45% (the correlation time
 *     of n^2 is 1 / (2k), so about 10^5 independent samples). The walls are
 *     450 standard deviations away.
 * (b) With dt = 0.05, the long-run n_bar equals the exact stationary mean
 *     (reduced_stationary) up to a bias of order dt and the statistical error:
 *     measured spreads over seeds were 0.3% (a jam at f = 0), 0.5% (f = 1)
 *     and 1% (the bistable point over 4 * 10^7 steps, where n hops between
 *     free flow and the jam); the tolerance is 2%. The free-flow state
 *     itself is left out: next to the wall at 0, reflected Euler-Maruyama
 *     is biased by about 0.36 dt relative (1.8% at dt = 0.05).
 */
#include <math.h>
#include "reduced/langevin.h"
#include "reduced/reduced.h"
#include "unit.h"

#define Q32 4294967296.0

static langevin_t s;

static double fx(fx_t x)
{
    return (double)x / Q32;
}

UT_TEST(with_drift_minus_k_n_the_stationary_variance_is_gamma_over_k_within_2_percent)
{
    langevin_params_t p;
    double sum = 0, sum2 = 0, n = 1e7, mean, var, k = 0.2;
    unsigned i;
    langevin_params_default(&p);
    p.model.L = 500;
    p.model.N = FX_INT(999);
    p.dt = fx_from_e9(50000000u); /* 0.05 */
    p.ou_k = FX_ONE / 5;          /* k = 0.2 */
    p.ou_m = FX_INT(500);
    p.seed = 41;
    UT_CHECK(langevin_init(&s, &p) == 0);
    s.n = p.ou_m; /* start at the centre: no transient */
    for (i = 0; i < 10000000u; i++) {
        double x;
        langevin_run(&s, 1);
        x = fx(s.n) - 500;
        sum += x;
        sum2 += x * x;
    }
    mean = sum / n;
    var = sum2 / n - mean * mean;
    UT_CHECK(fabs(var / (fx(p.gamma) / k) - 1) < 0.02);
}

/* n_bar of a long run against the exact stationary mean, within 2%. */
static bool matches(uint32_t L, unsigned N, prob_t f, uint64_t gamma_e9, uint64_t steps)
{
    langevin_params_t p;
    reduced_model_t m;
    reduced_stat_t st;
    double rel;
    langevin_params_default(&p);
    p.model.L = L;
    p.model.N = FX_INT(N);
    p.model.f = f;
    p.gamma = fx_from_e9(gamma_e9);
    p.dt = fx_from_e9(50000000u);
    if (langevin_init(&s, &p) != 0 || reduced_init(&m, &p.model) != 0 ||
        reduced_stationary(&m, p.gamma, &st) != 0)
        return false;
    langevin_run(&s, steps);
    rel = fx(langevin_n_bar(&s)) / fx(st.n_bar) - 1;
    if (fabs(rel) < 0.02)
        return true;
    fmt_str(ut_out(), "  Langevin n_bar ");
    fx_fmt(ut_out(), langevin_n_bar(&s), 6);
    fmt_str(ut_out(), ", stationary ");
    fx_fmt(ut_out(), st.n_bar, 6);
    fmt_char(ut_out(), '\n');
    return false;
}

UT_TEST(at_a_jam_with_f_0_the_langevin_mean_matches_the_stationary_mean_within_2_percent)
{
    /* L = 500, N = 100, Gamma = 0.245: n_bar = 90.39 */
    UT_CHECK(matches(500, 100, 0, 245000000u, 10000000u));
}

UT_TEST(at_a_jam_with_f_1_the_langevin_mean_matches_the_stationary_mean_within_2_percent)
{
    /* L = 500, N = 200, Gamma = 0.245: n_bar = 183.70 */
    UT_CHECK(matches(500, 200, RNG_PROB_ONE, 245000000u, 20000000u));
}

UT_TEST(at_a_bistable_point_the_langevin_mean_matches_the_stationary_mean_within_2_percent)
{
    /* L = 100, N = 35, f = 0: the map has free flow at 0, an unstable point
     * at 10.5 and a stable jam at 32.3; with Gamma = 2 the density is
     * bimodal (p(10.5) / p(0) = 0.40, p(32.3) / p(0) = 0.74) and n hops
     * between the two often enough: n_bar = 17.80. */
    reduced_model_t m;
    reduced_params_t p;
    reduced_fp_t fp[REDUCED_FP_MAX];
    unsigned k;
    reduced_params_default(&p);
    p.L = 100;
    p.N = FX_INT(35);
    UT_CHECK(reduced_init(&m, &p) == 0);
    reduced_fixed_points(&m, fp, &k);
    UT_CHECK(k == 3 && fp[0].stab == REDUCED_FREE_FLOW && fp[2].stab == REDUCED_STABLE);
    UT_CHECK(matches(100, 35, 0, 2000000000u, 40000000u));
}

static const ut_case_t cases[] = {
    UT_CASE(with_drift_minus_k_n_the_stationary_variance_is_gamma_over_k_within_2_percent),
    UT_CASE(at_a_jam_with_f_0_the_langevin_mean_matches_the_stationary_mean_within_2_percent),
    UT_CASE(at_a_jam_with_f_1_the_langevin_mean_matches_the_stationary_mean_within_2_percent),
    UT_CASE(at_a_bistable_point_the_langevin_mean_matches_the_stationary_mean_within_2_percent),
};
UT_SUITE(suite_langevin_stats, "langevin_stats", cases);
