/* test_engine_equiv.c - the sequential and the rejection-free engines give
 * the same observables in distribution (host only: doubles, and some 10^9
 * elementary updates).
 *
 * The two engines draw from different streams, so they agree in law, not in
 * bytes. At each point below (free flow, near the threshold, jammed; f = 0,
 * 0.01, 0.3, 1; the `random` and the `pbc` initial conditions) each engine
 * runs SEEDS independent times (seeds of its own, so the two samples are
 * independent) for the point's window, measured from t = 0 as the paper does.
 * The rejection-free engine runs by events alone (RFREE_EVENTS_ONLY), so that
 * its own path is what is compared whatever its default policy would choose
 * here; switching between events and sweeping is the exact-chain test's.
 * Each run gives J, v, S, n_bar and T_leaving by errbar_observables
 * (cli/sweep/errbar.c), as the sweep computes them. For every observable the two
 * engines' means over their runs must agree within SIGMAS standard errors
 * of the difference, sqrt(se_seq^2 + se_rf^2), each se the spread of that
 * engine's runs over sqrt(SEEDS). T_leaving is infinite in a run without leaving events; where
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
#include "sweep/errbar.h"
#include "base/aj_err.h"
#include "sca/engine.h"
#include "base/rng.h"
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


static const char *const observables_names[ERRBAR_OBS] = {"J", "v", "S", "n_bar", "T_leaving"};

static engine_t eng;

/* One run's observables; *left: its leaving events. */
static int run_once(const point_t *pt, engine_kind_t kind, uint64_t seed, double *obs,
                    uint64_t *left)
{
    sca_params_t p;
    const sca_counts_t *c;
    uint32_t m;
    int err;
    sca_params_default(&p);
    p.L = pt->L;
    p.N = pt->N;
    p.f = pt->f;
    p.init = pt->init;
    p.seed = seed;
    err = engine_init(&eng, kind, &p);
    if (err)
        return err;
    if (kind == ENGINE_RFREE)
        rfree_set_policy(&eng.rf, RFREE_EVENTS_ONLY);
    for (m = 0; m < pt->mcs; m++)
        engine_mcs(&eng);
    c = &engine_sca(&eng)->c;
    /* as the sweep computes them (cli/sweep/errbar.c): T_leaving NaN without a
     * leaving event, replaced below */
    errbar_observables(c, pt->N, obs);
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
    static const engine_kind_t kinds[2] = {ENGINE_SEQUENTIAL, ENGINE_RFREE};
    double obs[2][ERRBAR_OBS][SEEDS];
    uint64_t left[2][SEEDS];
    bool ok = true, every_run_left = true;
    unsigned e, j, o;
    for (e = 0; e < 2; e++)
        for (j = 0; j < SEEDS; j++) {
            double one[ERRBAR_OBS];
            uint64_t seed = rng_derive(SEED_BASE, pi, (uint64_t)kinds[e] * SEEDS + j);
            if (run_once(pt, kinds[e], seed, one, &left[e][j]) != AJ_OK) {
                show_point(pt);
                fmt_char(ut_out(), '\n');
                UT_FAIL_SOFT("engine_init refused the point");
                return false;
            }
            for (o = 0; o < ERRBAR_OBS; o++)
                obs[e][o][j] = one[o];
            every_run_left = every_run_left && left[e][j] > 0;
        }
    /* Without a leaving event in some run: leaving events per MCS. */
    if (!every_run_left)
        for (e = 0; e < 2; e++)
            for (j = 0; j < SEEDS; j++)
                obs[e][ERRBAR_T][j] = (double)left[e][j] / pt->mcs;
    for (o = 0; o < ERRBAR_OBS; o++) {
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
        fmt_str(ut_out(), o == ERRBAR_T && !every_run_left ? "leaving rate" : observables_names[o]);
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
    UT_CHECK(engine_available(ENGINE_RFREE));
    for (i = 0; i < n; i++)
        bad += !engines_agree(&pts[i], first_index + i);
    if (bad)
        UT_FAIL("an observable differs between the engines by more than 4 standard errors");
}

#define RND SCA_INIT_RANDOM
#define PBC SCA_INIT_PBC
#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

/* A row of points at L = 100 from the random start: N at each f of
 * row_f, the same window. */
static const prob_t row_f[4] = {0, P_001, P_030, ONE};
typedef struct {
    uint16_t N[4];
    uint32_t mcs;
} row_t;

/* rho = 0.05 flows freely at every f. */
static const row_t free_flow = {{10, 10, 10, 10}, 20000};

/* Around the threshold (N_c of the reduced model is 27 for f = 0 and 33 for
 * f = 0.3 at L = 100): jams form and dissolve within the window. */
static const row_t near_threshold = {{30, 25, 35, 30}, 20000};

/* rho = 0.3: a jam forms early and holds. */
static const row_t jammed = {{60, 60, 60, 60}, 16000};

static void row_agrees(const row_t *row, unsigned first_index)
{
    point_t pts[4];
    unsigned i;
    for (i = 0; i < 4; i++) {
        pts[i].L = 100;
        pts[i].N = row->N[i];
        pts[i].f = row_f[i];
        pts[i].init = RND;
        pts[i].mcs = row->mcs;
    }
    all_agree(pts, 4, first_index);
}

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
    row_agrees(&free_flow, 0);
}

UT_TEST(near_threshold_observables_agree_between_the_sequential_and_rejection_free_engines)
{
    row_agrees(&near_threshold, 10);
}

UT_TEST(jammed_observables_agree_between_the_sequential_and_rejection_free_engines)
{
    row_agrees(&jammed, 20);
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
