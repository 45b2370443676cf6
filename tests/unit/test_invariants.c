/* test_invariants.c - the rules of invariant.h hold at every MCS of the
 * scalar engines on small lattices of every kind (the long version is
 * `make soak`, tests/soak/soak.c). Runs on every board: L <= 40. */
#include "base/aj_err.h"
#include "fixture.h"
#include "text/fmt.h"
#include "invariant.h"
#include "unit.h"

#define ONE RNG_PROB_ONE

static const struct {
    uint16_t L, N;
    prob_t f;
    uint8_t init;
} cfgs[] = {
    {2, 1, 0, SCA_INIT_RANDOM},      {2, 3, P_030, SCA_INIT_RANDOM},
    {7, 4, ONE, SCA_INIT_RANDOM},    {7, 13, 0, SCA_INIT_RANDOM},
    {40, 6, P_030, SCA_INIT_RANDOM}, {40, 30, 0, SCA_INIT_RANDOM},
    {40, 60, ONE, SCA_INIT_RANDOM},  {16, 12, 0, SCA_INIT_PBC},
    {16, 12, P_030, SCA_INIT_PBC},   {30, 40, ONE, SCA_INIT_PBC},
};
#define MCS 300u

static inv_t iv;
static sca_t seq;

static void params_of(sca_params_t *p, unsigned i)
{
    fixture_params(p, cfgs[i].L, cfgs[i].N, P_095, P_025, cfgs[i].f, 40u + i);
    p->init = (sca_init_t)cfgs[i].init;
}

/* Report a broken rule with the configuration and the MCS it broke at. */
static bool holds(const char *err, unsigned i, uint64_t t)
{
    if (!err)
        return true;
    fmt_str(ut_out(), "  configuration ");
    fmt_u64(ut_out(), i);
    fmt_str(ut_out(), ", t = ");
    fmt_u64(ut_out(), t);
    fmt_str(ut_out(), ": ");
    fmt_str(ut_out(), err);
    fmt_char(ut_out(), '\n');
    UT_FAIL_SOFT("an invariant of invariant.h");
    return false;
}

UT_TEST(the_sequential_engine_keeps_every_invariant_at_every_mcs)
{
    unsigned i, k;
    for (i = 0; i < sizeof cfgs / sizeof cfgs[0]; i++) {
        sca_params_t p;
        params_of(&p, i);
        UT_EQ_INT(sca_init(&seq, &p), AJ_OK);
        if (!holds(inv_start(&iv, &seq.lat, p.N, p.f, &seq.c, seq.t), i, 0))
            return;
        for (k = 0; k < MCS; k++) {
            sca_mcs_updates(&seq);
            if (!holds(inv_sca_tracker(&seq), i, seq.t))
                return;
            sca_mcs_end(&seq);
            if (!holds(inv_step(&iv, &seq.lat, &seq.c, seq.t), i, seq.t) ||
                !holds(inv_sca_snapshot(&seq), i, seq.t))
                return;
        }
    }
}

#ifndef ANTJAM_NO_RFREE
static rfree_t rf;

UT_TEST(the_rejection_free_engine_keeps_every_invariant_at_every_mcs_by_events_and_switching)
{
    unsigned i, k, pol;
    for (pol = 0; pol < 2; pol++)
        for (i = 0; i < sizeof cfgs / sizeof cfgs[0]; i++) {
            sca_params_t p;
            params_of(&p, i);
            UT_EQ_INT(rfree_init(&rf, &p), AJ_OK);
            rfree_set_policy(&rf, pol ? RFREE_FLIP : RFREE_EVENTS_ONLY);
            if (!holds(inv_start(&iv, &rf.s.lat, p.N, p.f, &rf.s.c, rf.s.t), i, 0))
                return;
            for (k = 0; k < MCS; k++) {
                rfree_mcs_updates(&rf);
                if (!holds(inv_sca_tracker(&rf.s), i, rf.s.t) ||
                    !holds(inv_rfree_classes(&rf), i, rf.s.t))
                    return;
                rfree_mcs_end(&rf);
                if (!holds(inv_step(&iv, &rf.s.lat, &rf.s.c, rf.s.t), i, rf.s.t) ||
                    !holds(inv_sca_snapshot(&rf.s), i, rf.s.t))
                    return;
            }
        }
}
#endif

UT_TEST(the_checks_see_a_direction_bit_on_an_empty_cell_and_a_lost_particle)
{
    sca_params_t p;
    params_of(&p, 5);
    UT_EQ_INT(sca_init(&seq, &p), AJ_OK);
    UT_CHECK(inv_start(&iv, &seq.lat, p.N, p.f, &seq.c, seq.t) == NULL);
    /* An empty cell of lane 0 with its direction bit set. */
    {
        int x = 0;
        while (lattice_get(&seq.lat, LATTICE_OCC, 0, x))
            x++;
        lattice_set(&seq.lat, LATTICE_DIR, 0, x);
        UT_CHECK(inv_lattice(&iv, &seq.lat) != NULL);
        lattice_clr(&seq.lat, LATTICE_DIR, 0, x);
        UT_CHECK(inv_lattice(&iv, &seq.lat) == NULL);
        lattice_set(&seq.lat, LATTICE_OCC, 0, x); /* a particle from nowhere */
        UT_CHECK(inv_lattice(&iv, &seq.lat) != NULL);
    }
}

static const ut_case_t cases[] = {
    UT_CASE(the_sequential_engine_keeps_every_invariant_at_every_mcs),
#ifndef ANTJAM_NO_RFREE
    UT_CASE(the_rejection_free_engine_keeps_every_invariant_at_every_mcs_by_events_and_switching),
#endif
    UT_CASE(the_checks_see_a_direction_bit_on_an_empty_cell_and_a_lost_particle),
};
UT_SUITE(suite_invariants, "invariants", cases);
