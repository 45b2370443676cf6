/* test_reduced.c - the reduced model's rules on exact cases, and golden values
 * (computed once on the host) that every target must reproduce bit for bit.
 * Integers only (runs on the boards); test_reduced_host.c checks the model
 * against a long double reference. */
#include "base/aj_err.h"
#include "fixture.h"
#include "reduced/reduced.h"
#include "unit.h"

UT_TEST(c_is_Q_at_f_0_and_q_at_f_1_and_v_follows_f)
{
    reduced_model_t m;
    fixture_reduced(&m, 500, FX_INT(60), 0);
    UT_EQ_INT(m.c, 2 * (fx_t)2040109466u); /* Q = 0.95 as parsed, in Q32 */
    UT_EQ_INT(m.v, m.c);
    UT_EQ_INT(m.alpha_low, 2040109466);
    UT_EQ(m.A, 20u * (uint64_t)m.c);
    fixture_reduced(&m, 500, FX_INT(60), RNG_PROB_ONE);
    UT_EQ_INT(m.c, FX_ONE / 4);
    UT_EQ_INT(m.v, FX_ONE / 4);
    fixture_reduced(&m, 500, FX_INT(60), P_030);
    /* 0.25 + 0.7 * 0.343 = 0.4901, rounded once to Q32. */
    UT_EQ_INT(m.c, 2104963473);
    UT_EQ_INT(m.v, FX_ONE / 4);
}

UT_TEST(reduced_init_refuses_l_n_and_probabilities_out_of_range_and_changes_nothing)
{
    reduced_params_t p;
    reduced_model_t m;
    reduced_params_default(&p);
    fixture_reduced(&m, 7, FX_INT(3), 0);
    p.L = 0;
    UT_EQ_INT(reduced_init(&m, &p), AJ_ERR_RED_L);
    p.L = REDUCED_L_MAX + 1u;
    UT_EQ_INT(reduced_init(&m, &p), AJ_ERR_RED_L);
    p.L = 500;
    p.N = FX_INT(1000);
    UT_EQ_INT(reduced_init(&m, &p), AJ_ERR_RED_N);
    p.N = FX_ONE - 1;
    UT_EQ_INT(reduced_init(&m, &p), AJ_ERR_RED_N);
    p.N = FX_INT(1000) - 1; /* just below 2L is allowed */
    p.f = RNG_PROB_ONE + 1u;
    UT_EQ_INT(reduced_init(&m, &p), AJ_ERR_PROB);
    UT_EQ(m.L, 7u);
    p.f = 0;
    UT_EQ_INT(reduced_init(&m, &p), AJ_OK);
}

UT_TEST(alpha_is_c_over_2_up_to_10_and_the_power_law_above_with_its_jump_at_10)
{
    reduced_model_t m;
    fixture_reduced(&m, 500, FX_INT(60), 0);
    UT_EQ_INT(reduced_alpha(&m, 0), m.alpha_low);
    UT_EQ_INT(reduced_alpha(&m, FX_INT(10)), m.alpha_low);
    /* 20 * 0.95 * 10^-1.85 = 0.26838 just above 10, down from 0.475. */
    UT_EQ_INT(reduced_alpha(&m, FX_INT(10) + 1), 1152692486);
    UT_EQ_INT(reduced_alpha(&m, FX_INT(50)), 58697412);
    UT_CHECK(reduced_alpha(&m, FX_INT(60)) < reduced_alpha(&m, FX_INT(50)));
}

UT_TEST(the_drift_is_reach_minus_alpha_and_equals_minus_alpha_at_n_equal_n)
{
    reduced_model_t m;
    fixture_reduced(&m, 500, FX_INT(60), 0);
    UT_EQ_INT(reduced_drift(&m, 0), -1550483194);
    UT_EQ_INT(reduced_drift(&m, FX_INT(50)), 27201934);
    UT_EQ_INT(reduced_drift(&m, FX_INT(60)), -reduced_alpha(&m, FX_INT(60)));
    UT_EQ_INT(reduced_reach(&m, FX_INT(60)), 0);
    /* 2 * 0.95 * 60 / 1000 = 0.114 at n = 0: */
    UT_EQ_INT(reduced_reach(&m, 0), reduced_drift(&m, 0) + m.alpha_low);
    UT_EQ_INT(reduced_drift(&m, -FX_ONE), reduced_drift(&m, 0)); /* clamped into [0, N] */
}

UT_TEST(the_map_steps_by_the_drift_and_stays_in_0_to_n)
{
    reduced_model_t m;
    fixture_reduced(&m, 500, FX_INT(60), 0);
    UT_EQ_INT(reduced_map(&m, FX_INT(50)), FX_INT(50) + reduced_drift(&m, FX_INT(50)));
    UT_EQ_INT(reduced_map(&m, FX_INT(1) / 10), 0); /* D < -0.1 there: free flow */
    UT_EQ_INT(reduced_map(&m, FX_INT(60)), FX_INT(60) + reduced_drift(&m, FX_INT(60)));
}

/* The model's fixed points are the n want ones, each with its stability. */
static void fixed_points_are(const reduced_model_t *m, const reduced_fp_t *want, unsigned n)
{
    reduced_fp_t fp[REDUCED_FP_MAX];
    unsigned k, i;
    reduced_fixed_points(m, fp, &k);
    UT_EQ(k, n);
    for (i = 0; i < n; i++) {
        UT_EQ_INT(fp[i].n, want[i].n);
        UT_EQ(fp[i].stab, want[i].stab);
    }
}

UT_TEST(the_fixed_points_at_n_60_are_free_flow_and_an_unstable_and_a_stable_pair)
{
    static const reduced_fp_t want[] = {
        {0, REDUCED_FREE_FLOW},
        {INT64_C(83395831167), REDUCED_UNSTABLE}, /* 19.4171 */
        {INT64_C(232462192410), REDUCED_STABLE},  /* 54.1243 */
    };
    reduced_model_t m;
    fixture_reduced(&m, 500, FX_INT(60), 0);
    fixed_points_are(&m, want, 3);
}

UT_TEST(between_the_two_stable_branches_a_root_below_10_is_found_and_the_jump_is_skipped)
{
    /* f = 0, N = 255: D(0) > 0 > D(10-) gives a stable root near 6.67, and
     * D jumps from negative to positive at 10: no root there. */
    static const reduced_fp_t want[] = {
        {INT64_C(28633114959), REDUCED_STABLE},
        {INT64_C(1094084255690), REDUCED_STABLE},
    };
    reduced_model_t m;
    fixture_reduced(&m, 500, FX_INT(255), 0);
    fixed_points_are(&m, want, 2);
}

UT_TEST(the_saddle_node_points_are_the_golden_ones_and_f_1_overlaps_f_0)
{
    reduced_model_t m;
    fx_t Nc, nc, Nc1, nc1;
    fixture_reduced(&m, 500, FX_INT(60), 0);
    UT_CHECK(reduced_saddle_node(&m, &Nc, &nc));
    UT_EQ_INT(Nc, INT64_C(205617823472)); /* 47.8741 */
    UT_EQ_INT(nc, INT64_C(134279055935)); /* 31.2643 */
    /* f = 1 scales c and v alike (both q), so D has the same roots. */
    fixture_reduced(&m, 500, FX_INT(60), RNG_PROB_ONE);
    UT_CHECK(reduced_saddle_node(&m, &Nc1, &nc1));
    UT_EQ_INT(Nc1, Nc);
    UT_EQ_INT(nc1, nc);
    fixture_reduced(&m, 500, FX_INT(60), P_030);
    UT_CHECK(reduced_saddle_node(&m, &Nc, &nc));
    UT_EQ_INT(Nc, INT64_C(259620871181)); /* 60.4477 */
    UT_EQ_INT(nc, INT64_C(169822944206)); /* 39.5400 */
}

UT_TEST(the_flux_is_v_times_the_free_particles_over_2l)
{
    reduced_model_t m;
    fixture_reduced(&m, 500, FX_INT(60), 0);
    /* 0.95 * (60 - 50) / 1000 = 0.0095 */
    UT_EQ_INT(reduced_flux(&m, FX_INT(50)), (fx_t)((m.v * 10 + 500) / 1000));
    UT_EQ_INT(reduced_flux(&m, FX_INT(60)), 0);
}

UT_TEST(the_potential_is_the_golden_one_at_a_small_case)
{
    reduced_model_t m;
    fixture_reduced(&m, 50, FX_INT(20), P_030);
    UT_EQ_INT(reduced_potential_q40(&m, 0), 0);
    UT_EQ_INT(reduced_potential_q40(&m, FX_INT(7)), INT64_C(-1229449399794));
    UT_EQ_INT(reduced_potential_q40(&m, FX_INT(13) + 12345), INT64_C(-2030346410302));
}

static const ut_case_t cases[] = {
    UT_CASE(c_is_Q_at_f_0_and_q_at_f_1_and_v_follows_f),
    UT_CASE(reduced_init_refuses_l_n_and_probabilities_out_of_range_and_changes_nothing),
    UT_CASE(alpha_is_c_over_2_up_to_10_and_the_power_law_above_with_its_jump_at_10),
    UT_CASE(the_drift_is_reach_minus_alpha_and_equals_minus_alpha_at_n_equal_n),
    UT_CASE(the_map_steps_by_the_drift_and_stays_in_0_to_n),
    UT_CASE(the_fixed_points_at_n_60_are_free_flow_and_an_unstable_and_a_stable_pair),
    UT_CASE(between_the_two_stable_branches_a_root_below_10_is_found_and_the_jump_is_skipped),
    UT_CASE(the_saddle_node_points_are_the_golden_ones_and_f_1_overlaps_f_0),
    UT_CASE(the_flux_is_v_times_the_free_particles_over_2l),
    UT_CASE(the_potential_is_the_golden_one_at_a_small_case),
};
UT_SUITE(suite_reduced, "reduced", cases);
