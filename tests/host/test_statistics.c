/* test_statistics.c - the SCA's long-run averages against what the model
 * predicts exactly, with tolerances derived from the variances (host only:
 * doubles, and some 5 * 10^7 updates).
 *
 * (a) Free flow. A lone particle never meets anything: once its lane holds
 *     pheromone (f = 0, after it has touched both ends), each update moves it
 *     with probability Q / (2L), so in T MCS (2LT updates) its move count M is
 *     exactly Binomial(2LT, Q / (2L)): mean TQ, variance TQ (1 - Q / (2L)).
 *     A round trip is 2(L-1) moves with one flux event (at x = 0), so the
 *     flux count is M / (2(L-1)) to within one event: J = Q / (2(L-1)).
 *     A few particles at low density barely interact, so J is close to
 *     N Q / (2(L-1)) = rho Q L / (L-1); there the error comes from batch means.
 * (b) The f = 1 versus f = 0 time scale (docs/model.md section 1): with f = 1 every
 *     move goes onto a bare cell (probability q), with f = 0 and pheromone
 *     everywhere onto a marked one (probability Q). The chain of states is the
 *     same, only slowed, so v and J scale by exactly Q / q.
 * Tolerances are 5 standard errors (two-sided p < 6e-7 for a normal mean;
 * < 1e-4 for a t with 19 degrees of freedom, the batch-means case); the seeds
 * are fixed, so a pass is reproducible, and a failure means a real bias.
 */
#include <math.h>
#include "base/aj_err.h"
#include "fixture.h"
#include "sca/sca.h"
#include "sample.h"
#include "unit.h"

#define BATCHES 20u
#define SIGMAS 5.0

static sca_t s;

static double prob(prob_t p)
{
    return (double)p / (double)RNG_PROB_ONE;
}

static bool close_enough(const char *what, double got, double want, double sigma)
{
    return sample_within(ut_out(), what, got, want, sigma, SIGMAS, 0);
}

static void start(uint16_t L, uint16_t N, prob_t f, uint64_t seed)
{
    sca_params_t p;
    sca_params_default(&p);
    p.L = L;
    p.N = N;
    p.Q = P_095;
    p.q = P_025;
    p.f = f;
    p.seed = seed;
    if (sca_init(&s, &p) != AJ_OK)
        UT_FAIL_SOFT("sca_init refused");
}

static unsigned pheromone_cells(int lane)
{
    unsigned n = 0;
    int x;
    for (x = 0; x < s.p.L; x++)
        n += lattice_get(&s.lat, LATTICE_PHE, lane, x);
    return n;
}

/* Mean and standard error of the batch values of v and J. */
typedef struct {
    double v, v_se, J, J_se;
} batch_est_t;

/* Measure T MCS (a multiple of BATCHES) in BATCHES batches. */
static void measure(unsigned T, batch_est_t *e)
{
    double v[BATCHES], J[BATCHES];
    unsigned b, m, per = T / BATCHES;
    sca_reset_counts(&s);
    for (b = 0; b < BATCHES; b++) {
        uint64_t moves = s.c.moves, flux = s.c.flux_events;
        for (m = 0; m < per; m++)
            sca_mcs(&s);
        v[b] = (double)(s.c.moves - moves) / ((double)s.p.N * per);
        J[b] = (double)(s.c.flux_events - flux) / per;
    }
    sample_mean_se(v, BATCHES, &e->v, &e->v_se);
    sample_mean_se(J, BATCHES, &e->J, &e->J_se);
}

/* Burn in f = 0 until pheromone covers both lanes (at most `cap` MCS). */
static bool burn_until_covered(unsigned cap)
{
    unsigned m;
    for (m = 0; m < cap; m++) {
        sca_mcs(&s);
        if (pheromone_cells(0) == s.p.L && pheromone_cells(1) == s.p.L)
            return true;
    }
    return false;
}

UT_TEST(lone_particle_moves_at_rate_Q_and_gives_J_equal_Q_over_2_L_minus_1)
{
    const uint16_t L = 20;
    const unsigned T = 200000u;
    unsigned m, lane;
    double Q = prob(P_095), mean_M, sd_M, J, sd_J;
    start(L, 1, 0, 2024);
    UT_RETURN_IF_FAILED();
    /* Burn-in: at rate >= q = 0.25 moves per MCS it touches both ends
     * within about 4 * 3L MCS; then its whole lane holds pheromone. */
    for (m = 0; m < 400u; m++)
        sca_mcs(&s);
    lane = lattice_get(&s.lat, LATTICE_OCC, 0, lattice_next_occ(&s.lat, 0)) ? 0 : 1;
    UT_EQ(pheromone_cells((int)lane), L);
    sca_reset_counts(&s);
    for (m = 0; m < T; m++)
        sca_mcs(&s);
    /* M ~ Binomial(2LT, Q / 2L). */
    mean_M = T * Q;
    sd_M = sqrt(T * Q * (1.0 - Q / (2.0 * L)));
    UT_CHECK(close_enough("moves", (double)s.c.moves, mean_M, sd_M));
    /* Flux = M / (2(L-1)) to within one event. */
    J = (double)s.c.flux_events / T;
    sd_J = sd_M / (2.0 * (L - 1)) / T;
    UT_CHECK(fabs(J - Q / (2.0 * (L - 1))) <= SIGMAS * sd_J + 1.0 / T);
}

UT_TEST(low_density_flux_is_rho_Q_L_over_L_minus_1)
{
    /* N = 4 on 2 x 100 cells (rho = 0.02), f = 0, after pheromone covers the
     * lattice. v is exactly Q in law: 3 other particles can never fill all
     * five candidates, and every target holds pheromone, so each update moves
     * a particle with probability N Q / (2L): moves ~ Binomial(2LT, NQ / 2L).
     * J is only close to N Q / (2(L-1)): a side or backward step on meeting
     * another particle does not advance. Such meetings are rare, so the gap
     * stays well inside the batch-means error. */
    const uint16_t L = 100, N = 4;
    const unsigned T = 100000u;
    unsigned m;
    batch_est_t e;
    double Q = prob(P_095), rho = N / (2.0 * L), p = N * Q / (2.0 * L);
    start(L, N, 0, 77);
    UT_RETURN_IF_FAILED();
    UT_CHECK(burn_until_covered(50000u));
    for (m = 0; m < 1000u; m++)
        sca_mcs(&s);
    measure(T, &e);
    UT_CHECK(close_enough("J", e.J, rho * Q * L / (L - 1), e.J_se));
    UT_CHECK(close_enough("moves", (double)s.c.moves, 2.0 * L * T * p,
                          sqrt(2.0 * L * T * p * (1.0 - p))));
}

UT_TEST(f_0_and_f_1_differ_by_the_time_scale_Q_over_q_at_low_density)
{
    /* Two independent runs, L = 50, N = 6 (rho = 0.06). The ratio's relative
     * error is the two relative errors added in quadrature. */
    const uint16_t L = 50, N = 6;
    unsigned m;
    batch_est_t e0, e1;
    double ratio = prob(P_095) / prob(P_025), r, r_se;
    start(L, N, 0, 31);
    UT_RETURN_IF_FAILED();
    UT_CHECK(burn_until_covered(20000u));
    for (m = 0; m < 1000u; m++)
        sca_mcs(&s);
    measure(60000u, &e0);
    start(L, N, RNG_PROB_ONE, 32);
    UT_RETURN_IF_FAILED();
    for (m = 0; m < 2000u; m++)
        sca_mcs(&s);
    measure(160000u, &e1);

    r = e0.v / e1.v;
    r_se = r * sqrt((e0.v_se / e0.v) * (e0.v_se / e0.v) + (e1.v_se / e1.v) * (e1.v_se / e1.v));
    UT_CHECK(close_enough("v(f=0) / v(f=1)", r, ratio, r_se));
    r = e0.J / e1.J;
    r_se = r * sqrt((e0.J_se / e0.J) * (e0.J_se / e0.J) + (e1.J_se / e1.J) * (e1.J_se / e1.J));
    UT_CHECK(close_enough("J(f=0) / J(f=1)", r, ratio, r_se));
}

static const ut_case_t cases[] = {
    UT_CASE(lone_particle_moves_at_rate_Q_and_gives_J_equal_Q_over_2_L_minus_1),
    UT_CASE(low_density_flux_is_rho_Q_L_over_L_minus_1),
    UT_CASE(f_0_and_f_1_differ_by_the_time_scale_Q_over_q_at_low_density),
};
UT_SUITE(suite_statistics, "statistics", cases);
