/* test_multispin.c - the multispin engine (core/sca/multispin.h): every slot is
 * the model of docs/model.md, section 1, on its own (host only: a 270 KB
 * engine state and some 10^7 slot-updates). Its bookkeeping and corner cases
 * here; its exact law on tiny lattices in test_multispin_exact.c, the slots'
 * independence and their equivalence with the sequential engine in
 * test_multispin_stats.c.
 *
 * - The initial lattice of each slot is sca_init's for the slot's
 *   parameters and seed; a word refuses a slot of another L or whose
 *   parameters break a rule.
 * - Corner cases: N = 1 and N = 2L - 1, f = 0 and 1, q = 0, unused slots.
 * - The counters: each slot's census is its lattice's, its n_now its
 *   lattice's n(t) from the start on, and the bit-sliced counters stay
 *   exact across their fold.
 * The seeds are fixed, so a pass is reproducible.
 */
#include "base/aj_err.h"
#include "sca/multispin.h"
#include "sca/sca.h"
#include "fixture.h"
#include "multispin_slots.h"
#include "unit.h"

UT_TEST(each_slot_starts_with_the_lattice_sca_init_gives_its_parameters_and_seed)
{
    static sca_params_t p[MULTISPIN_SLOTS];
    static sca_t ref;
    static lattice_t got;
    unsigned s;
    for (s = 0; s < MULTISPIN_SLOTS; s++)
        fixture_params(&p[s], 100, (uint16_t)(1u + (s * 37u) % 199u), P_095, P_025, 0, 1000u + s);
    p[3].N = 180; /* L = (N + 20) / 2 */
    p[3].init = SCA_INIT_PBC;
    p[5].N = 199;
    UT_EQ_INT(multispin_init(&multispin_a, 100, 7u, p, MULTISPIN_SLOTS), AJ_OK);
    for (s = 0; s < MULTISPIN_SLOTS; s++) {
        UT_EQ_INT(sca_init(&ref, &p[s]), AJ_OK);
        multispin_lattice(&multispin_a, s, &got);
        UT_CHECK(slots_same_lattice(&got, &ref.lat, 100));
    }
}

UT_TEST(a_word_refuses_a_slot_whose_L_is_not_the_words_or_whose_parameters_break_a_rule)
{
    static sca_params_t p[2];
    fixture_params(&p[0], 50, 10, P_095, P_025, 0, 1);
    fixture_params(&p[1], 51, 10, P_095, P_025, 0, 1);
    UT_EQ_INT(multispin_init(&multispin_a, 50, 1u, p, 2), AJ_ERR_L);
    p[1].L = 50;
    p[1].N = 100;
    UT_EQ_INT(multispin_init(&multispin_a, 50, 1u, p, 2), AJ_ERR_N);
    UT_EQ_INT(multispin_init(&multispin_a, 50, 1u, p, 0), AJ_ERR_ARG);
    UT_EQ_INT(multispin_init(&multispin_a, 50, 1u, p, MULTISPIN_SLOTS + 1u), AJ_ERR_ARG);
}

/* ---- Corner cases ---- */

static unsigned particles(const lattice_t *lat)
{
    return lattice_particles(lat);
}

UT_TEST(one_particle_and_a_full_lattice_keep_their_particles_and_unused_slots_stay_empty)
{
    static sca_params_t p[MULTISPIN_SLOTS];
    static lattice_t lat;
    unsigned s, n = MULTISPIN_SLOTS - 7u;
    for (s = 0; s < n; s++)
        fixture_params(&p[s], 40, (uint16_t)(s % 2u ? 1u : 79u), P_095, P_025, s % 3u ? ONE : 0, 60u + s);
    UT_EQ_INT(slots_run(&multispin_a, 40, 5u, p, n, 500), AJ_OK);
    for (s = 0; s < MULTISPIN_SLOTS; s++) {
        sca_counts_t c;
        multispin_lattice(&multispin_a, s, &lat);
        multispin_counts(&multispin_a, s, &c);
        if (s < n) {
            UT_EQ(particles(&lat), p[s].N);
            UT_CHECK(c.moves > 0);
            UT_EQ(c.mcs, 500u);
            UT_EQ(c.leaving_events, 0);
            if (p[s].N == 1) {
                UT_CHECK(c.flux_events > 0);
                UT_EQ(c.n_sum, 0); /* one particle is never a cluster */
            }
        } else {
            sca_counts_t z;
            UT_EQ(particles(&lat), 0);
            UT_EQ(lat.w[LATTICE_PHE][0][0] | lat.w[LATTICE_PHE][1][0], 0);
            sca_counts_copy(&z, &c);
            UT_EQ(z.moves + z.flux_events + z.mcs + z.n_sum + z.s_sum, 0);
        }
    }
}

UT_TEST(pheromone_sits_only_under_particles_at_f_1_and_never_goes_at_f_0)
{
    static sca_params_t p[MULTISPIN_SLOTS];
    unsigned s, t, y, x;
    for (s = 0; s < MULTISPIN_SLOTS; s++)
        fixture_params(&p[s], 30, (uint16_t)(1u + s % 59u), P_095, P_025, s % 2u ? ONE : 0, 300u + s);
    UT_EQ_INT(multispin_init(&multispin_a, 30, 9u, p, MULTISPIN_SLOTS), AJ_OK);
    for (t = 0; t < 6000; t++) {
        multispin_word_t before[2][32];
        for (y = 0; y < 2u; y++)
            for (x = 0; x < 30u; x++)
                before[y][x] = multispin_get(&multispin_a, LATTICE_PHE, y, x + 1u);
        multispin_update(&multispin_a);
        for (s = 0; s < MULTISPIN_SLOTS; s++)
            for (y = 0; y < 2u; y++)
                for (x = 0; x < 30u; x++) {
                    bool ph = slots_bit(&multispin_a, LATTICE_PHE, s, y, x);
                    if (s % 2u)
                        UT_CHECK(!ph || slots_bit(&multispin_a, LATTICE_OCC, s, y, x));
                    else if (multispin_bit(before[y][x], s))
                        UT_CHECK(ph);
                }
    }
}

UT_TEST(nothing_moves_at_q_0_from_a_lattice_without_pheromone_and_all_moves_at_Q_q_1)
{
    static sca_params_t p[MULTISPIN_SLOTS];
    unsigned s;
    for (s = 0; s < MULTISPIN_SLOTS; s++)
        fixture_params(&p[s], 50, (uint16_t)(1u + (s * 7u) % 99u), s % 2u ? ONE : P_095,
               s % 2u ? ONE : 0, s % 4u < 2u ? 0 : P_030, 40u + s);
    UT_EQ_INT(slots_run(&multispin_a, 50, 11u, p, MULTISPIN_SLOTS, 200), AJ_OK);
    for (s = 0; s < MULTISPIN_SLOTS; s++) {
        sca_counts_t c;
        multispin_counts(&multispin_a, s, &c);
        if (s % 2u == 0)
            UT_EQ(c.moves, 0);
        else
            UT_CHECK(c.moves > 0);
    }
}

UT_TEST(the_census_of_each_slot_is_the_lattice_census_of_its_state)
{
    static sca_params_t p[MULTISPIN_SLOTS];
    static lattice_t lat;
    unsigned s, t;
    for (s = 0; s < MULTISPIN_SLOTS; s++)
        fixture_params(&p[s], 150, (uint16_t)(2u + (s * 13u) % 290u), P_095, P_025, s % 3u ? P_001 : 0,
               800u + s);
    UT_EQ_INT(multispin_init(&multispin_a, 150, 12u, p, MULTISPIN_SLOTS), AJ_OK);
    for (t = 0; t < 20; t++) {
        multispin_reset_counts(&multispin_a);
        multispin_mcs(&multispin_a);
        for (s = 0; s < MULTISPIN_SLOTS; s++) {
            sca_counts_t c;
            cluster_census_t cen;
            uint32_t sn;
            multispin_counts(&multispin_a, s, &c);
            multispin_lattice(&multispin_a, s, &lat);
            cluster_census(&lat, &cen);
            sn = cen.clusters ? (((uint32_t)cen.size_sum << SCA_S_FRAC_BITS) + cen.clusters / 2u) /
                                    cen.clusters
                              : 0;
            UT_EQ(c.mcs, 1);
            UT_EQ(c.n_sum, cen.pbc.count);
            UT_EQ(c.cluster_sum, cen.clusters);
            UT_EQ(c.size_sum, cen.size_sum);
            UT_EQ(c.s_sum, sn);
        }
    }
}

UT_TEST(each_slots_n_now_is_its_lattices_path_blocking_cluster_after_init_and_every_MCS)
{
    static sca_params_t p[MULTISPIN_SLOTS];
    static lattice_t lat;
    unsigned s, t, n = MULTISPIN_SLOTS - 3u;
    /* random starts and PBC starts (L = (N + 20) / 2 = 60: N = 100), up to
     * the full lattice; the last 3 slots unused */
    for (s = 0; s < n; s++) {
        fixture_params(&p[s], 60, (uint16_t)(s % 4u ? 1u + (s * 11u) % 119u : 100u), P_095, P_025,
                       s % 3u ? P_001 : ONE, 900u + s);
        if (s % 4u == 0)
            p[s].init = SCA_INIT_PBC;
    }
    UT_EQ_INT(multispin_init(&multispin_a, 60, 14u, p, n), AJ_OK);
    for (t = 0; t <= 30; t++) {
        if (t)
            multispin_mcs(&multispin_a);
        for (s = 0; s < MULTISPIN_SLOTS; s++) {
            cluster_census_t cen;
            multispin_lattice(&multispin_a, s, &lat);
            cluster_census(&lat, &cen);
            UT_EQ(multispin_a.n_now[s], s < n ? cen.pbc.count : 0u);
        }
    }
    /* the census at init counts nothing */
    {
        sca_counts_t c;
        UT_EQ_INT(multispin_init(&multispin_a, 60, 14u, p, n), AJ_OK);
        multispin_counts(&multispin_a, 0, &c);
        UT_EQ(c.mcs + c.n_sum + c.s_sum + c.cluster_sum + c.size_sum, 0);
    }
}

UT_TEST(counters_stay_exact_across_the_fold_of_the_bit_sliced_counters)
{
    static sca_params_t p[MULTISPIN_SLOTS];
    unsigned s;
    uint32_t t;
    sca_counts_t c;
    /* Q = q = 1, N = 1 on L = 2: the particle moves at every pick of its
     * cell, and it always has a free target. */
    for (s = 0; s < MULTISPIN_SLOTS; s++)
        fixture_params(&p[s], 2, 1, ONE, ONE, 0, 70u + s);
    UT_EQ_INT(multispin_init(&multispin_a, 2, 13u, p, MULTISPIN_SLOTS), AJ_OK);
    for (t = 0; t < 200000u; t++)
        multispin_update(&multispin_a);
    for (s = 0; s < MULTISPIN_SLOTS; s++) {
        multispin_counts(&multispin_a, s, &c);
        /* each update picks the particle's cell with chance 1/4 */
        UT_CHECK(c.moves > 48000u && c.moves < 52000u);
    }
    multispin_counts(&multispin_a, 0, &c);
    multispin_mcs(&multispin_a);
    {
        sca_counts_t d;
        multispin_counts(&multispin_a, 0, &d);
        UT_CHECK(d.moves >= c.moves && d.moves <= c.moves + 4u);
    }
}

static const ut_case_t cases[] = {
    UT_CASE(each_slot_starts_with_the_lattice_sca_init_gives_its_parameters_and_seed),
    UT_CASE(a_word_refuses_a_slot_whose_L_is_not_the_words_or_whose_parameters_break_a_rule),
    UT_CASE(one_particle_and_a_full_lattice_keep_their_particles_and_unused_slots_stay_empty),
    UT_CASE(pheromone_sits_only_under_particles_at_f_1_and_never_goes_at_f_0),
    UT_CASE(nothing_moves_at_q_0_from_a_lattice_without_pheromone_and_all_moves_at_Q_q_1),
    UT_CASE(the_census_of_each_slot_is_the_lattice_census_of_its_state),
    UT_CASE(each_slots_n_now_is_its_lattices_path_blocking_cluster_after_init_and_every_MCS),
    UT_CASE(counters_stay_exact_across_the_fold_of_the_bit_sliced_counters),
};
UT_SUITE(suite_multispin, "multispin", cases);
