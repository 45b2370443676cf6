/* test_sca_runs.c - the SCA as a whole: the validation of its parameters,
 * the initial conditions, what an MCS is, and what long runs of updates
 * conserve (docs/model.md section 1), on both engines where the build has
 * the rejection-free one (not ANTJAM_NO_RFREE). The rules update by update
 * are test_sca_rules.c's. No doubles, no big buffers: this suite runs on the
 * smallest boards.
 */
#include "sca_hand.h"

#ifndef ANTJAM_NO_RFREE
/* rfree_init on p starts where sca_init on p left s: the same lattice, PBC and
 * first snapshot, with nothing counted yet. */
static bool rfree_starts_as_s(const sca_params_t *p)
{
    return rfree_init(&hand_rf, p) == AJ_OK && steer_same_lattice(&hand_rf.s.lat, &hand_s.lat) &&
           hand_rf.s.pbc.pbc.count == hand_s.pbc.pbc.count && hand_rf.s.pbc.pbc.start == hand_s.pbc.pbc.start &&
           hand_rf.s.pbc.pbc.end == hand_s.pbc.pbc.end && hand_rf.s.n_now == hand_s.n_now &&
           hand_rf.s.s_now == hand_s.s_now && hand_rf.s.t == 0 && hand_rf.s.c.mcs == 0 && hand_rf.s.c.moves == 0;
}
#endif

/* `mcs` MCS of single updates by `step` on the engine whose state is es,
 * checking after every update: N is conserved, and with f = 1 pheromone only
 * under particles, with f = 0 pheromone never disappears. */
static void checked_updates(sca_t *es, void (*step)(void), uint16_t N, prob_t f, unsigned mcs)
{
    unsigned m, k;
    int i;
    for (m = 0; m < mcs; m++)
        for (k = 0; k < es->cells; k++) {
            lattice_t before;
            if (f == 0)
                before = es->lat;
            step();
            UT_EQ(lattice_particles(&es->lat), N);
            for (i = 0; i < LATTICE_WORDS; i++) {
                if (f >= ONE) {
                    UT_EQ(es->lat.w[LATTICE_PHE][0][i] & ~es->lat.w[LATTICE_OCC][0][i], 0);
                    UT_EQ(es->lat.w[LATTICE_PHE][1][i] & ~es->lat.w[LATTICE_OCC][1][i], 0);
                }
                if (f == 0) {
                    UT_EQ(before.w[LATTICE_PHE][0][i] & ~es->lat.w[LATTICE_PHE][0][i], 0);
                    UT_EQ(before.w[LATTICE_PHE][1][i] & ~es->lat.w[LATTICE_PHE][1][i], 0);
                }
            }
        }
}

static void sequential_update(void)
{
    sca_update(&hand_s);
}

#ifndef ANTJAM_NO_RFREE
static void rejection_free_update(void)
{
    rfree_updates(&hand_rf, 1);
}
#endif

/* A random run of L, N with Q, q, f for `mcs` MCS with those checks: the
 * sequential engine, then the rejection-free one where the build has it. */
static void run_checked(uint16_t L, uint16_t N, prob_t Q, prob_t q, prob_t f, unsigned mcs)
{
    sca_params_t p;
    fixture_params(&p, L, N, Q, q, f, 1000u + N);
    UT_EQ_INT(sca_init(&hand_s, &p), AJ_OK);
    checked_updates(&hand_s, sequential_update, N, f, mcs);
#ifndef ANTJAM_NO_RFREE
    UT_RETURN_IF_FAILED();
    UT_EQ_INT(rfree_init(&hand_rf, &p), AJ_OK);
    checked_updates(&hand_rf.s, rejection_free_update, N, f, mcs);
#endif
}

#define SMALL_L (ANTJAM_MAX_L < 40 ? ANTJAM_MAX_L : 40)

UT_TEST(particles_on_the_smallest_lattice_never_leave_it)
{
    /* L = 2 with three particles, every move certain: 10^4 updates, every
     * bit beyond column 1 stays clear and the count stays 3. */
    sca_params_t p;
    unsigned i;
    sca_params_default(&p);
    p.L = 2;
    p.N = 3;
    p.Q = p.q = ONE;
    p.f = HALF;
    UT_EQ_INT(sca_init(&hand_s, &p), AJ_OK);
    for (i = 0; i < 10000u; i++) {
        sca_update(&hand_s);
        UT_EQ(lattice_particles(&hand_s.lat), 3);
        UT_CHECK(fixture_clear_from(&hand_s.lat, 2));
    }
    UT_CHECK(hand_s.c.moves > 0);
#ifndef ANTJAM_NO_RFREE
    UT_EQ_INT(rfree_init(&hand_rf, &p), AJ_OK);
    for (i = 0; i < 10000u; i++) {
        rfree_updates(&hand_rf, 1);
        UT_EQ(lattice_particles(&hand_rf.s.lat), 3);
        UT_CHECK(fixture_clear_from(&hand_rf.s.lat, 2));
    }
    UT_CHECK(hand_rf.s.c.moves > 0);
#endif
}

UT_TEST(particle_number_is_conserved_over_long_runs)
{
    run_checked(SMALL_L, 1, HALF, HALF, HALF, 300);
    UT_RETURN_IF_FAILED();
    run_checked(SMALL_L, SMALL_L / 4, 2040109466u, 536870912u, 644245094u, 300);
    UT_RETURN_IF_FAILED();
    run_checked(SMALL_L, (uint16_t)(2 * SMALL_L - 1), ONE, ONE, HALF, 300);
}

UT_TEST(with_f_1_pheromone_only_ever_sits_under_particles)
{
    run_checked(SMALL_L, SMALL_L / 2, 2040109466u, 536870912u, ONE, 300);
    UT_RETURN_IF_FAILED();
    run_checked(SMALL_L, (uint16_t)(3 * SMALL_L / 2), ONE, ONE, ONE, 200);
}

UT_TEST(with_f_0_pheromone_is_never_removed)
{
    run_checked(SMALL_L, SMALL_L / 3, 2040109466u, 536870912u, 0, 300);
}

UT_TEST(validation_names_the_first_broken_rule)
{
    sca_params_t p;
    sca_params_default(&p);
    p.L = 10;
    p.N = 5;
    UT_EQ_INT(sca_validate(&p), AJ_OK);
    p.L = 1;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_L);
    p.L = ANTJAM_MAX_L + 1;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_L);
    p.L = ANTJAM_MAX_L;
    UT_EQ_INT(sca_validate(&p), AJ_OK);
    p.L = 10;
    p.N = 0;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_N);
    p.N = 20; /* 2L */
    UT_EQ_INT(sca_validate(&p), AJ_ERR_N);
    p.N = 19; /* 2L - 1 */
    UT_EQ_INT(sca_validate(&p), AJ_OK);
    p.Q = ONE + 1u;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_PROB);
    p.Q = ONE;
    UT_EQ_INT(sca_validate(&p), AJ_OK);
    p.q = ONE + 1u;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_PROB);
    p.q = 0;
    p.f = 0xFFFFFFFFu;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_PROB);
    p.f = ONE;
    UT_EQ_INT(sca_validate(&p), AJ_OK);
    p.init = (sca_init_t)7;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_INIT);
    p.init = SCA_INIT_PBC;
    p.N = 5;
    p.L = 12;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_PBC_N);
    p.N = 4; /* L = (4 + 20) / 2 = 12 */
    UT_EQ_INT(sca_validate(&p), AJ_OK);
    p.L = 13;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_PBC_L);
    p.L = 11;
    UT_EQ_INT(sca_validate(&p), AJ_ERR_PBC_L);
    p.N = 6; /* L = 13 */
    p.L = 13;
    UT_EQ_INT(sca_validate(&p), AJ_OK);
}

UT_TEST(sca_init_leaves_the_state_untouched_on_an_error)
{
    static const uint16_t bad_L[] = {1, 10, 10, 10, 12};
    static const uint16_t bad_N[] = {1, 0, 20, 5, 5};
    sca_params_t p;
    unsigned k, i;
    for (k = 0; k < 6; k++) {
        unsigned char *b = (unsigned char *)&hand_s;
        sca_params_default(&p);
        if (k < 5) {
            p.L = bad_L[k];
            p.N = bad_N[k];
            if (k == 3)
                p.f = ONE + 1u;
            if (k == 4)
                p.init = SCA_INIT_PBC;
        } else {
            p.L = 10;
            p.N = 5;
            p.init = (sca_init_t)2;
        }
        for (i = 0; i < sizeof hand_s; i++)
            b[i] = (unsigned char)(i * 7u + 1u);
        UT_CHECK(sca_init(&hand_s, &p) != AJ_OK);
        for (i = 0; i < sizeof hand_s; i++)
            UT_EQ(b[i], (unsigned char)(i * 7u + 1u));
#ifndef ANTJAM_NO_RFREE
        /* rfree_init refuses the same and leaves the whole rfree_t as it was. */
        b = (unsigned char *)&hand_rf;
        for (i = 0; i < sizeof hand_rf; i++)
            b[i] = (unsigned char)(i * 5u + 3u);
        UT_CHECK(rfree_init(&hand_rf, &p) != AJ_OK);
        for (i = 0; i < sizeof hand_rf; i++)
            UT_EQ(b[i], (unsigned char)(i * 5u + 3u));
#endif
    }
}

UT_TEST(pbc_start_fills_m_middle_columns_with_the_left_half_rightward)
{
    /* N = 6: L = 13, m = 3, x0 = 5: columns 5, 6, 7 full; i < 1 rightward.
     * N = 20: L = 20, m = 10, x0 = 5: columns 5 .. 14; i < 5 rightward. */
    static const uint16_t Ns[] = {6, 20};
    sca_params_t p;
    unsigned k;
    int x, y;
    for (k = 0; k < 2; k++) {
        int m = Ns[k] / 2, L = (Ns[k] + 20) / 2, x0 = (L - m) / 2;
        rng_t fresh;
        if (L > ANTJAM_MAX_L)
            continue;
        sca_params_default(&p);
        p.init = SCA_INIT_PBC;
        p.N = Ns[k];
        p.L = (uint16_t)L;
        UT_EQ_INT(sca_init(&hand_s, &p), AJ_OK);
        for (x = 0; x < L; x++)
            for (y = 0; y < 2; y++) {
                bool in = x >= x0 && x < x0 + m;
                UT_EQ(lattice_get(&hand_s.lat, LATTICE_OCC, y, x), in);
                UT_CHECK(!lattice_get(&hand_s.lat, LATTICE_PHE, y, x));
                if (in)
                    UT_EQ(lattice_get(&hand_s.lat, LATTICE_DIR, y, x), x - x0 < m / 2);
            }
        /* No draw: the stream is as seeded. */
        rng_seed(&fresh, p.seed);
        UT_CHECK(fixture_same_rng(&hand_s.rng, &fresh));
        /* The tracker starts on the block. */
        UT_EQ(hand_s.pbc.pbc.count, Ns[k]);
        UT_EQ_INT(hand_s.pbc.pbc.start, x0);
        UT_EQ(hand_s.n_now, Ns[k]);
        RFREE_CHECK(rfree_starts_as_s(&p));
    }
}

UT_TEST(random_start_places_N_particles_on_distinct_cells_without_pheromone)
{
    sca_params_t p;
    int i;
    sca_params_default(&p);
    p.L = SMALL_L;
    p.N = (uint16_t)(2 * SMALL_L - 1);
    p.seed = 8;
    UT_EQ_INT(sca_init(&hand_s, &p), AJ_OK);
    UT_EQ(lattice_particles(&hand_s.lat), p.N);
    for (i = 0; i < LATTICE_WORDS; i++)
        UT_CHECK(!hand_s.lat.w[LATTICE_PHE][0][i] && !hand_s.lat.w[LATTICE_PHE][1][i]);
    UT_EQ(hand_s.c.moves, 0);
    UT_EQ(hand_s.c.mcs, 0);
    UT_EQ(hand_s.t, 0);
    RFREE_CHECK(rfree_starts_as_s(&p));
}

UT_TEST(an_mcs_is_2L_updates_then_one_snapshot)
{
    sca_params_t p;
    sca_t *a = &hand_s;
    static sca_t b;
    unsigned k;
    sca_params_default(&p);
    p.L = SMALL_L;
    p.N = SMALL_L / 2;
    UT_EQ_INT(sca_init(a, &p), AJ_OK);
    UT_EQ_INT(sca_init(&b, &p), AJ_OK);
    sca_mcs(a);
    for (k = 0; k < 2u * SMALL_L; k++)
        sca_update(&b);
    UT_CHECK(fixture_same_rng(&a->rng, &b.rng));
    UT_CHECK(steer_same_lattice(&a->lat, &b.lat));
    UT_EQ(a->t, 1);
    UT_EQ(a->c.mcs, 1);
    UT_EQ(b.c.mcs, 0);
#ifndef ANTJAM_NO_RFREE
    {
        /* rfree_mcs is rfree_updates(rf, 2L), then the snapshot (by events: the
         * default policy may switch to sweeping at the boundary). */
        lattice_t after;
        rng_t r;
        UT_EQ_INT(rfree_init(&hand_rf, &p), AJ_OK);
        rfree_set_policy(&hand_rf, RFREE_EVENTS_ONLY);
        rfree_mcs(&hand_rf);
        UT_EQ(hand_rf.s.t, 1);
        UT_EQ(hand_rf.s.c.mcs, 1);
        after = hand_rf.s.lat;
        r = hand_rf.s.rng;
        UT_EQ_INT(rfree_init(&hand_rf, &p), AJ_OK);
        rfree_updates(&hand_rf, 2u * SMALL_L);
        UT_CHECK(fixture_same_rng(&hand_rf.s.rng, &r));
        UT_CHECK(steer_same_lattice(&hand_rf.s.lat, &after));
        UT_EQ(hand_rf.s.c.mcs, 0);
    }
#endif
}

/* sca_mcs_updates, whichever loop a build makes it with (the host's byte per
 * cell, the uno's assembly), is 2L updates by sca_update: the same draws,
 * lattice, tracker and counts, MCS after MCS, at points that take each of
 * its paths: sparse and crowded, f = 0, 0 < f < 1 and f = 1, Q = 1 and
 * q = 0 (no draw for a move), lane lengths that are not a multiple of a
 * word, the pbc start, and the smallest lattice. */
UT_TEST(an_mcs_of_updates_is_2L_single_updates_at_every_kind_of_point)
{
    static const struct {
        uint16_t L, N;
        prob_t Q, q, f;
        uint8_t pbc;
    } pts[] = {
        {64, 20, 2040109466u, 536870912u, 0, 0},
        {64, 90, 2040109466u, 536870912u, 644245094u, 0},
        {37, 30, 2040109466u, 536870912u, ONE, 0},
        {9, 10, ONE, 536870912u, 21474836u, 0},
        {23, 12, 2040109466u, 0, 644245094u, 0},
        {2, 3, HALF, HALF, 644245094u, 0},
        {40, 60, 2040109466u, 536870912u, 0, 1},
    };
    static sca_t b;
    sca_t *a = &hand_s;
    unsigned i, m, k;
    for (i = 0; i < sizeof pts / sizeof pts[0]; i++) {
        sca_params_t p;
        sca_params_default(&p);
        p.L = pts[i].L <= ANTJAM_MAX_L ? pts[i].L : ANTJAM_MAX_L;
        p.N = pts[i].N < 2u * p.L ? pts[i].N : (uint16_t)(p.L / 2u + 1u);
        p.Q = pts[i].Q;
        p.q = pts[i].q;
        p.f = pts[i].f;
        p.seed = 77u + i;
        if (pts[i].pbc) {
            p.init = SCA_INIT_PBC;
            p.N = (uint16_t)(2u * p.L - 20u);
        }
        UT_EQ_INT(sca_init(a, &p), AJ_OK);
        UT_EQ_INT(sca_init(&b, &p), AJ_OK);
        for (m = 0; m < 40; m++) {
            sca_mcs_updates(a);
            for (k = 0; k < 2u * p.L; k++)
                sca_update(&b);
            UT_CHECK(fixture_same_rng(&a->rng, &b.rng));
            UT_CHECK(steer_same_lattice(&a->lat, &b.lat));
            UT_EQ(a->c.moves, b.c.moves);
            UT_EQ(a->c.flux_events, b.c.flux_events);
            UT_EQ(a->c.leaving_events, b.c.leaving_events);
            UT_EQ(a->pbc.pbc.count, b.pbc.pbc.count);
            UT_EQ_INT(a->pbc.pbc.start, b.pbc.pbc.start);
            UT_EQ_INT(a->pbc.pbc.end, b.pbc.pbc.end);
            sca_mcs_end(a);
            sca_mcs_end(&b);
        }
        if (p.q)
            UT_CHECK(a->c.moves > 0); /* q = 0: nothing ever moves from a start without pheromone */
    }
}

static const ut_case_t cases[] = {
    UT_CASE(particles_on_the_smallest_lattice_never_leave_it),
    UT_CASE(particle_number_is_conserved_over_long_runs),
    UT_CASE(with_f_1_pheromone_only_ever_sits_under_particles),
    UT_CASE(with_f_0_pheromone_is_never_removed),
    UT_CASE(validation_names_the_first_broken_rule),
    UT_CASE(sca_init_leaves_the_state_untouched_on_an_error),
    UT_CASE(pbc_start_fills_m_middle_columns_with_the_left_half_rightward),
    UT_CASE(random_start_places_N_particles_on_distinct_cells_without_pheromone),
    UT_CASE(an_mcs_is_2L_updates_then_one_snapshot),
    UT_CASE(an_mcs_of_updates_is_2L_single_updates_at_every_kind_of_point),
};
UT_SUITE(suite_sca_runs, "sca_runs", cases);
