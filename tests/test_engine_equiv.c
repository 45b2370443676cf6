/* test_engine_equiv.c - the sequential and the rejection-free engines give
 * the same observables in distribution (host only: doubles, and some 10^9
 * elementary updates).
 *
 * The two engines draw from different streams, so they agree in law, not in
 * bytes. At each point below (free flow, near the threshold, jammed; f = 0,
 * 0.01, 0.3, 1; the `random` and the `pbc` initial conditions) each engine
 * runs SEEDS independent times (seeds of its own, so the two samples are
 * independent) for the point's window, measured from t = 0 as the paper does.
 * The rejection-free engine runs by events alone (RF_EVENTS_ONLY), so that
 * its own path is what is compared whatever its default policy would choose
 * here; switching between events and sweeping is the exact-chain test's.
 * Each run gives J, v, S, n_bar and T_leaving through report.h, as the CLI
 * prints them. For every observable the two engines' means over their runs
 * must agree within SIGMAS standard errors of the difference,
 * sqrt(se_seq^2 + se_rf^2), each se the spread of that engine's runs over
 * sqrt(SEEDS). T_leaving is infinite in a run without leaving events; where
 * any run of either engine has none, the leaving rate (events per MCS, its
 * inverse) is compared instead, which is the same question asked finitely.
 *
 * With 16 runs a side, |difference| / se is close to a t law with about 30
 * degrees of freedom: one comparison in about 2600 exceeds 4 by chance, so
 * the suite's 85 comparisons (observables are correlated, so fewer in effect)
 * pass for the same chain with a chance of about 97%. The seeds are fixed,
 * so a pass is reproducible.
 */
#include <math.h>
#include "aj_err.h"
#include "engine.h"
#include "report.h"
#include "rng.h"
#include "sample.h"
#include "unit.h"

#define P_001 ((prob_t)21474836u)  /* round(0.01 * 2^31) */
#define P_030 ((prob_t)644245094u) /* round(0.3 * 2^31) */
#define ONE RNG_PROB_ONE
#define SEEDS 16u
#define SIGMAS 4.0
#define SEED_BASE 20260917u

typedef struct {
    uint16_t L, N;
    prob_t f;
    sca_init_t init;
    uint32_t mcs; /* the window, from t = 0 */
} point_t;


static const char *const obs_names[OBS_SCA_COUNT] = {"J", "v", "S", "n_bar", "T_leaving"};

static eng_t eng;

static double ratio_of(const aj_ratio_t *r)
{
    return r->den ? (double)r->num / (double)r->den : 0.0;
}

/* One run's observables; *left: its leaving events. */
static int run_once(const point_t *pt, eng_kind_t kind, uint64_t seed, double *obs,
                    uint64_t *left)
{
    sca_params_t p;
    const sca_counts_t *c;
    aj_ratio_t r;
    uint32_t m;
    int err;
    sca_params_default(&p);
    p.L = pt->L;
    p.N = pt->N;
    p.f = pt->f;
    p.init = pt->init;
    p.seed = seed;
    err = eng_init(&eng, kind, &p);
    if (err)
        return err;
    if (kind == ENG_REJECTION_FREE)
        rf_set_policy(&eng.rf, RF_EVENTS_ONLY);
    for (m = 0; m < pt->mcs; m++)
        eng_mcs(&eng);
    c = &eng_sca(&eng)->c;
    sca_J(c, &r);
    obs[OBS_J] = ratio_of(&r);
    sca_v(c, pt->N, &r);
    obs[OBS_V] = ratio_of(&r);
    sca_S(c, &r);
    obs[OBS_S] = ratio_of(&r);
    sca_n_bar(c, &r);
    obs[OBS_N] = ratio_of(&r);
    sca_T_leaving(c, &r);
    obs[OBS_T] = ratio_of(&r); /* 0 when undefined; replaced below */
    *left = c->leaving_events;
    return AJ_OK;
}

static void show_point(const point_t *pt)
{
    const aj_out_t *o = ut_out();
    fmt_str(o, "  L=");
    fmt_u64(o, pt->L);
    fmt_str(o, " N=");
    fmt_u64(o, pt->N);
    fmt_str(o, " f=");
    fmt_ratio_trim(o, pt->f, RNG_PROB_ONE, 4);
    fmt_str(o, pt->init == SCA_INIT_PBC ? " init=pbc" : " init=random");
    fmt_str(o, " mcs=");
    fmt_u64(o, pt->mcs);
}

/* Both engines at pt, SEEDS runs each (pi names the point in the seeds):
 * true when every observable agrees; the disagreements are printed. */
static bool engines_agree(const point_t *pt, unsigned pi)
{
    static const eng_kind_t kinds[2] = {ENG_SEQUENTIAL, ENG_REJECTION_FREE};
    double obs[2][OBS_SCA_COUNT][SEEDS];
    uint64_t left[2][SEEDS];
    bool ok = true, every_run_left = true;
    unsigned e, j, o;
    for (e = 0; e < 2; e++)
        for (j = 0; j < SEEDS; j++) {
            double one[OBS_SCA_COUNT];
            uint64_t seed = rng_derive(SEED_BASE, pi, (uint64_t)kinds[e] * SEEDS + j);
            if (run_once(pt, kinds[e], seed, one, &left[e][j]) != AJ_OK) {
                show_point(pt);
                fmt_char(ut_out(), '\n');
                UT_FAIL_SOFT("eng_init refused the point");
                return false;
            }
            for (o = 0; o < OBS_SCA_COUNT; o++)
                obs[e][o][j] = one[o];
            every_run_left = every_run_left && left[e][j] > 0;
        }
    /* Without a leaving event in some run: leaving events per MCS. */
    if (!every_run_left)
        for (e = 0; e < 2; e++)
            for (j = 0; j < SEEDS; j++)
                obs[e][OBS_T][j] = (double)left[e][j] / pt->mcs;
    for (o = 0; o < OBS_SCA_COUNT; o++) {
        double m[2], se[2], diff, tol;
        for (e = 0; e < 2; e++)
            sample_mean_se(obs[e][o], SEEDS, &m[e], &se[e]);
        diff = m[1] - m[0];
        tol = SIGMAS * sqrt(se[0] * se[0] + se[1] * se[1]);
        if (fabs(diff) <= tol + 1e-12 * (fabs(m[0]) + fabs(m[1])))
            continue;
        ok = false;
        show_point(pt);
        fmt_str(ut_out(), ": ");
        fmt_str(ut_out(), o == OBS_T && !every_run_left ? "leaving rate" : obs_names[o]);
        sample_show(ut_out(), " ", "sequential", m[0]);
        sample_show(ut_out(), " ", "se", se[0]);
        sample_show(ut_out(), " ", "rejection-free", m[1]);
        sample_show(ut_out(), " ", "se", se[1]);
        if (tol > 0)
            sample_show(ut_out(), " ", "z", diff / (tol / SIGMAS));
        fmt_char(ut_out(), '\n');
    }
    return ok;
}

static void all_agree(const point_t *pts, unsigned n, unsigned first_index)
{
    unsigned i, bad = 0;
    UT_CHECK(eng_available(ENG_REJECTION_FREE));
    for (i = 0; i < n; i++)
        bad += !engines_agree(&pts[i], first_index + i);
    if (bad)
        UT_FAIL("an observable differs between the engines by more than 4 standard errors");
}

#define RND SCA_INIT_RANDOM
#define PBC SCA_INIT_PBC
#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

/* L = 100: rho = 0.05 flows freely at every f. */
static const point_t free_flow[] = {
    {100, 10, 0, RND, 20000},
    {100, 10, P_001, RND, 20000},
    {100, 10, P_030, RND, 20000},
    {100, 10, ONE, RND, 20000},
};

/* Around the threshold (N_c of the reduced model is 27 for f = 0 and 33 for
 * f = 0.3 at L = 100): jams form and dissolve within the window. */
static const point_t near_threshold[] = {
    {100, 30, 0, RND, 20000},
    {100, 25, P_001, RND, 20000},
    {100, 35, P_030, RND, 20000},
    {100, 30, ONE, RND, 20000},
};

/* rho = 0.3: a jam forms early and holds. */
static const point_t jammed[] = {
    {100, 60, 0, RND, 16000},
    {100, 60, P_001, RND, 16000},
    {100, 60, P_030, RND, 16000},
    {100, 60, ONE, RND, 16000},
};

/* The `pbc` start (L = (N + 20) / 2): a formed jam that holds or melts. */
static const point_t pbc_start[] = {
    {20, 20, P_030, PBC, 20000},
    {30, 40, 0, PBC, 20000},
    {40, 60, P_001, PBC, 20000},
    {50, 80, P_030, PBC, 20000},
    {60, 100, ONE, PBC, 20000},
};

UT_TEST(free_flow_observables_agree_between_the_sequential_and_rejection_free_engines)
{
    all_agree(free_flow, N_OF(free_flow), 0);
}

UT_TEST(near_threshold_observables_agree_between_the_sequential_and_rejection_free_engines)
{
    all_agree(near_threshold, N_OF(near_threshold), 10);
}

UT_TEST(jammed_observables_agree_between_the_sequential_and_rejection_free_engines)
{
    all_agree(jammed, N_OF(jammed), 20);
}

UT_TEST(pbc_start_observables_agree_between_the_sequential_and_rejection_free_engines)
{
    all_agree(pbc_start, N_OF(pbc_start), 30);
}

static const ut_case_t cases[] = {
    UT_CASE(free_flow_observables_agree_between_the_sequential_and_rejection_free_engines),
    UT_CASE(near_threshold_observables_agree_between_the_sequential_and_rejection_free_engines),
    UT_CASE(jammed_observables_agree_between_the_sequential_and_rejection_free_engines),
    UT_CASE(pbc_start_observables_agree_between_the_sequential_and_rejection_free_engines),
};
UT_SUITE(suite_engine_equiv, "engine_equiv", cases);
