/* test_langevin.c - the integrator's rules on exact cases, and the golden text
 * of a short run that every target must print byte for byte. Integers only
 * (runs on the boards); test_langevin_stats.c checks long runs against the
 * exact stationary answers. */
#include "base/aj_err.h"
#include "reduced/langevin.h"
#include "reduced/normal.h"
#include "unit.h"

static langevin_t s;

UT_TEST(reflection_folds_any_n_into_0_to_n_as_repeated_mirrors_at_the_walls)
{
    /* {n, folded into [0, 10]}: 23 -> -3 -> 3, -17 -> 17 -> 3. */
    static const int8_t cases[8][2] = {{3, 3},   {-3, 3}, {12, 8}, {20, 0},
                                       {23, 3},  {-17, 3}, {10, 10}, {0, 0}};
    unsigned i;
    for (i = 0; i < 8; i++)
        UT_EQ_INT(langevin_reflect(FX_INT(cases[i][0]), FX_INT(10)), FX_INT(cases[i][1]));
}

UT_TEST(langevin_init_refuses_bad_gamma_dt_and_n_and_starts_n_in_1_to_n)
{
    langevin_params_t p;
    langevin_params_default(&p);
    p.gamma = 0;
    UT_EQ_INT(langevin_init(&s, &p), AJ_ERR_GAMMA);
    p.gamma = FX_INT(1001);
    UT_EQ_INT(langevin_init(&s, &p), AJ_ERR_GAMMA);
    /* The least Gamma is 0.001 as a parameter parses to it. */
    UT_EQ_INT(LANGEVIN_GAMMA_MIN, fx_from_e9(1000000u));
    p.gamma = LANGEVIN_GAMMA_MIN - 1;
    UT_EQ_INT(langevin_init(&s, &p), AJ_ERR_GAMMA);
    p.gamma = LANGEVIN_GAMMA_MIN;
    UT_EQ_INT(langevin_init(&s, &p), AJ_OK);
    langevin_params_default(&p);
    p.dt = 0;
    UT_EQ_INT(langevin_init(&s, &p), AJ_ERR_DT);
    p.dt = FX_INT(101);
    UT_EQ_INT(langevin_init(&s, &p), AJ_ERR_DT);
    langevin_params_default(&p);
    p.model.N = FX_INT(1000);
    UT_EQ_INT(langevin_init(&s, &p), AJ_ERR_RED_N);
    p.model.N = FX_INT(100);
    UT_EQ_INT(langevin_init(&s, &p), AJ_OK);
    UT_EQ_INT(s.n, INT64_C(172110408462)); /* 40.07, from the first two outputs */
    UT_CHECK(s.n >= FX_ONE && s.n <= FX_INT(100));
    UT_EQ(s.t, 0u);
    UT_EQ_INT(langevin_n_bar(&s), 0);
}

/* Whether `count` steps of langevin_run each give n + drift dt + sqrt(2 Gamma dt) g,
 * reflected, with the drift D(n) or the hook's -k (n - m). */
static bool steps_follow_the_rule(const langevin_params_t *p, unsigned count)
{
    fx_t sdev = fx_sqrt(2 * fx_mul(p->gamma, p->dt));
    unsigned i;
    if (langevin_init(&s, p) != AJ_OK || s.sdev != sdev)
        return false;
    for (i = 0; i < count; i++) {
        fx_t n0 = s.n, d, want;
        rng_t g = s.rng;
        d = p->ou_k ? -fx_mul(p->ou_k, n0 - p->ou_m) : reduced_drift(&s.m, n0);
        want = langevin_reflect(n0 + fx_mul(d, p->dt) + fx_mul(sdev, normal_draw(&g)), p->model.N);
        langevin_run(&s, 1);
        if (s.n != want)
            return false;
    }
    return s.t == count;
}

UT_TEST(a_step_is_n_plus_drift_times_dt_plus_the_noise_then_reflected)
{
    langevin_params_t p;
    langevin_params_default(&p);
    p.model.N = FX_INT(100);
    p.dt = FX_ONE / 4;
    UT_CHECK(steps_follow_the_rule(&p, 20));
    p.model.N = FX_INT(3); /* walls close by: reflections happen */
    p.dt = FX_INT(2);
    UT_CHECK(steps_follow_the_rule(&p, 20));
}

UT_TEST(the_ornstein_uhlenbeck_hook_replaces_the_drift_by_minus_k_times_n_minus_m)
{
    langevin_params_t p;
    langevin_params_default(&p);
    p.model.N = FX_INT(100);
    p.ou_k = FX_ONE / 5;
    p.ou_m = FX_INT(50);
    UT_CHECK(steps_follow_the_rule(&p, 5));
}

UT_TEST(the_sum_of_n_is_exact_and_n_bar_is_it_over_the_steps)
{
    langevin_params_t p;
    fx_u128_t sum = {0, 0};
    unsigned i;
    langevin_params_default(&p);
    p.model.N = FX_INT(100);
    UT_EQ_INT(langevin_init(&s, &p), AJ_OK);
    for (i = 0; i < 30; i++) {
        langevin_run(&s, 1);
        fx_u128_add64(&sum, (uint64_t)s.n);
    }
    UT_EQ(s.sum.hi, sum.hi);
    UT_EQ(s.sum.lo, sum.lo);
    UT_EQ_INT(langevin_n_bar(&s), (fx_t)fx_udiv128_round(&sum, 30));
    UT_EQ_INT(langevin_J(&s), reduced_flux(&s.m, langevin_n_bar(&s)));
}

UT_TEST(a_short_run_prints_the_golden_stats_lines_and_summary_on_every_target)
{
    static const char *const want[5] = {
        "t=50 n=42.60 J=0.0545\n", "t=100 n=45.84 J=0.0515\n", "t=150 n=47.35 J=0.0500\n",
        "t=200 n=42.66 J=0.0545\n", "end steps=200 n_bar=44.613368 J=0.052617\n"};
    langevin_params_t p;
    langevin_report_t rep;
    char buf[200];
    fmt_buf_t out;
    aj_out_t o;
    unsigned i;
    langevin_params_default(&p);
    p.model.N = FX_INT(100);
    UT_EQ_INT(langevin_init(&s, &p), AJ_OK);
    langevin_report_start(&rep, &s);
    for (i = 0; i < 5; i++) {
        fmt_buf_init(&out, &o, buf, sizeof buf);
        if (i < 4) {
            langevin_run(&s, 50);
            langevin_report_line(&rep, &s, &o);
        } else {
            langevin_report_summary(&s, &o);
        }
        UT_EQ_STR(buf, want[i]);
    }
}

static const ut_case_t cases[] = {
    UT_CASE(reflection_folds_any_n_into_0_to_n_as_repeated_mirrors_at_the_walls),
    UT_CASE(langevin_init_refuses_bad_gamma_dt_and_n_and_starts_n_in_1_to_n),
    UT_CASE(a_step_is_n_plus_drift_times_dt_plus_the_noise_then_reflected),
    UT_CASE(the_ornstein_uhlenbeck_hook_replaces_the_drift_by_minus_k_times_n_minus_m),
    UT_CASE(the_sum_of_n_is_exact_and_n_bar_is_it_over_the_steps),
    UT_CASE(a_short_run_prints_the_golden_stats_lines_and_summary_on_every_target),
};
UT_SUITE(suite_langevin, "langevin", cases);
