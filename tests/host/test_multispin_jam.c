/* test_multispin_jam.c - the jam fraction of a multispin word (antjam sweep
 * --jam-fraction, cli/sweep/errbar.c's errbar_run_word): the fraction of the
 * window's MCS after which a slot's n(t) is in a jam by the LED's rule
 * (core/sca/spell.h). Host only (a 400 KB engine state).
 *
 * - Exactly: each slot's jam MCS, over its replicas and batches, are the
 *   rule's on that slot's own n(t), recomputed MCS by MCS from its lattice
 *   (multispin_lattice, cluster_census), never from the engine's census.
 * - Statistically: near the threshold, where the fraction is neither 0 nor
 *   1, a slot's jam fraction is the sequential engine's (errbar_run_point,
 *   the sweep's own code for the scalar engines) within 4 standard errors.
 * The seeds are fixed, so a pass is reproducible.
 */
#include <math.h>
#include "base/aj_err.h"
#include "sca/cluster.h"
#include "sca/multispin.h"
#include "sca/spell.h"
#include "sweep/errbar.h"
#include "fixture.h"
#include "multispin_slots.h"
#include "unit.h"

static const spell_rule_t led = SPELL_RULE_LED;

/* Slot s's n(t) from its lattice alone. */
static unsigned slot_n(const multispin_t *m, unsigned s)
{
    static lattice_t lat;
    cluster_census_t cen;
    multispin_lattice(m, s, &lat);
    cluster_census(&lat, &cen);
    return cen.pbc.count;
}

/* The jam MCS of each of the ns slots p of a word seeded seed, replica r of
 * it (errbar_replica_seed), after burn MCS, in the batches of nb MCS each
 * that make the window of mcs: into jam[b][s] for batch b. */
static void recount(const sca_params_t *p, unsigned ns, uint64_t seed, unsigned r, unsigned burn,
                    unsigned mcs, unsigned nb, uint64_t jam[][MULTISPIN_SLOTS])
{
    static sca_params_t rp[MULTISPIN_SLOTS];
    static bool state[MULTISPIN_SLOTS];
    unsigned s, t, b;
    for (s = 0; s < ns; s++) {
        rp[s] = p[s];
        rp[s].seed = errbar_replica_seed(p[s].seed, r);
    }
    if (multispin_init(&multispin_b, p[0].L, errbar_replica_seed(seed, r), rp, ns) != AJ_OK)
        return;
    for (t = 0; t < burn; t++)
        multispin_mcs(&multispin_b);
    for (s = 0; s < ns; s++) {
        state[s] = spell_next(&led, false, slot_n(&multispin_b, s), p[s].N);
        for (b = 0; b < nb; b++)
            jam[b][s] = 0;
    }
    for (t = 0; t < mcs; t++) {
        multispin_mcs(&multispin_b);
        for (s = 0; s < ns; s++) {
            state[s] = spell_next(&led, state[s], slot_n(&multispin_b, s), p[s].N);
            jam[t / (mcs / nb)][s] += state[s];
        }
    }
}

/* Slots at L = 40 around the threshold (N = 10 .. 24, several f), random and
 * PBC starts (N = 60 has L = 40), the last slots unused. */
static unsigned word_params(sca_params_t *p)
{
    static const prob_t fs[4] = {0, P_001, P_030, ONE};
    unsigned s, ns = MULTISPIN_SLOTS - 5u;
    for (s = 0; s < ns; s++) {
        fixture_params(&p[s], 40, (uint16_t)(s % 8u == 7u ? 60u : 10u + s % 15u), P_095, P_025,
                       fs[s % 4u], 500u + s);
        if (s % 8u == 7u)
            p[s].init = SCA_INIT_PBC;
    }
    return ns;
}

UT_TEST(each_slots_jam_mcs_over_two_replicas_are_the_rule_on_its_own_n_t_from_its_lattice)
{
    static const errbar_plan_t pl = {2, 1, 1, true, SPELL_RULE_LED};
    static sca_params_t p[MULTISPIN_SLOTS];
    static sca_counts_t total[MULTISPIN_SLOTS];
    static errbar_acc_t acc[MULTISPIN_SLOTS];
    static uint64_t jam[2][1][MULTISPIN_SLOTS];
    unsigned s, r, ns = word_params(p), jammed = 0, mixed = 0;
    UT_EQ_INT(errbar_run_word(widths_for_lanes(2), 40, 31u, p, ns, 100, 1500, &pl, total, acc), 0);
    for (r = 0; r < 2u; r++)
        recount(p, ns, 31u, r, 100, 1500, 1, jam[r]);
    for (s = 0; s < ns; s++) {
        double f0 = jam[0][0][s] / 1500.0, f1 = jam[1][0][s] / 1500.0;
        UT_EQ(acc[s].jam_mcs, jam[0][0][s] + jam[1][0][s]);
        UT_EQ_INT(acc[s].jam_n, 2);
        /* the standard error of the mean of two: half their difference */
        UT_CHECK(fabs(errbar_jam_se(&acc[s]) - fabs(f0 - f1) / 2.0) < 1e-12);
        jammed += acc[s].jam_mcs == 3000u;
        mixed += acc[s].jam_mcs > 0 && acc[s].jam_mcs < 3000u;
    }
    /* the word holds jammed slots and slots that change state */
    UT_CHECK(jammed >= ns / 12u);
    UT_CHECK(mixed >= ns / 6u);
}

UT_TEST(each_slots_jam_mcs_batch_by_batch_are_the_rule_on_its_own_n_t_from_its_lattice)
{
    static const errbar_plan_t pl = {1, 4, 1, true, SPELL_RULE_LED};
    static sca_params_t p[MULTISPIN_SLOTS];
    static sca_counts_t total[MULTISPIN_SLOTS];
    static errbar_acc_t acc[MULTISPIN_SLOTS];
    static uint64_t jam[4][MULTISPIN_SLOTS];
    unsigned s, b, ns = word_params(p);
    UT_EQ_INT(errbar_run_word(widths_get(64), 40, 32u, p, ns, 0, 2000, &pl, total, acc), 0);
    recount(p, ns, 32u, 0, 0, 2000, 4, jam);
    for (s = 0; s < ns; s++) {
        double mean = 0, m2 = 0, se;
        uint64_t sum = 0;
        for (b = 0; b < 4u; b++) {
            mean += jam[b][s] / 500.0 / 4.0;
            sum += jam[b][s];
        }
        for (b = 0; b < 4u; b++)
            m2 += (jam[b][s] / 500.0 - mean) * (jam[b][s] / 500.0 - mean);
        se = sqrt(m2 / 3.0 / 4.0);
        UT_EQ(acc[s].jam_mcs, sum);
        UT_EQ_INT(acc[s].jam_n, 4);
        UT_CHECK(fabs(errbar_jam_se(&acc[s]) - se) < 1e-12);
    }
}

/* ---- against the sequential engine ---- */

#define EQ_WORDS 8u
#define EQ_RUNS 16u
#define EQ_BURN 500u
#define EQ_MCS 10000u
#define EQ_POINTS 4u

UT_TEST(near_the_threshold_a_slots_jam_fraction_is_the_sequential_engines)
{
    static const errbar_plan_t pl = {1, 1, 1, true, SPELL_RULE_LED};
    static const uint16_t Ns[EQ_POINTS] = {16, 18, 18, 18};
    static const prob_t fs[EQ_POINTS] = {0, 0, P_050, ONE};
    static sca_params_t p[MULTISPIN_SLOTS];
    static sca_counts_t total[MULTISPIN_SLOTS];
    static errbar_acc_t acc[MULTISPIN_SLOTS];
    static engine_t e;
    double sm[EQ_POINTS][2] = {{0}}, ss[EQ_POINTS][2] = {{0}};
    unsigned w, s, pt, bad = 0, copies = MULTISPIN_SLOTS / EQ_POINTS;
    for (w = 0; w < EQ_WORDS; w++) {
        double a[EQ_POINTS] = {0};
        for (s = 0; s < MULTISPIN_SLOTS; s++)
            fixture_params(&p[s], 40, Ns[s % EQ_POINTS], P_095, P_025, fs[s % EQ_POINTS],
                           rng_derive(61u, w, s));
        UT_EQ_INT(errbar_run_word(widths_get(64), 40, rng_derive(62u, w, 0), p, MULTISPIN_SLOTS,
                                  EQ_BURN, EQ_MCS, &pl, total, acc), 0);
        for (s = 0; s < MULTISPIN_SLOTS; s++)
            a[s % EQ_POINTS] += (double)acc[s].jam_mcs / EQ_MCS / copies;
        for (pt = 0; pt < EQ_POINTS; pt++) {
            sm[pt][0] += a[pt];
            sm[pt][1] += a[pt] * a[pt];
        }
    }
    for (pt = 0; pt < EQ_POINTS; pt++)
        for (w = 0; w < EQ_RUNS; w++) {
            scaopt_t o = {0};
            sca_counts_t c;
            errbar_acc_t one;
            double x;
            fixture_params(&o.p, 40, Ns[pt], P_095, P_025, fs[pt], rng_derive(63u, w, pt));
            o.engine = ENGINE_SEQUENTIAL;
            o.burn = EQ_BURN;
            o.mcs = EQ_MCS;
            errbar_run_point(&e, &o, &pl, &c, &one);
            x = (double)one.jam_mcs / EQ_MCS;
            ss[pt][0] += x;
            ss[pt][1] += x * x;
        }
    for (pt = 0; pt < EQ_POINTS; pt++) {
        double ma = sm[pt][0] / EQ_WORDS, mb = ss[pt][0] / EQ_RUNS;
        double va = (sm[pt][1] / EQ_WORDS - ma * ma) * EQ_WORDS / (EQ_WORDS - 1.0);
        double vb = (ss[pt][1] / EQ_RUNS - mb * mb) * EQ_RUNS / (EQ_RUNS - 1.0);
        double se = sqrt((va > 0 ? va : 0) / EQ_WORDS + (vb > 0 ? vb : 0) / EQ_RUNS);
        double z = se > 0 ? fabs(ma - mb) / se : 1e9;
        fmt_str(ut_out(), "  N=");
        fmt_u64(ut_out(), Ns[pt]);
        fmt_str(ut_out(), " f=");
        fmt_ratio_trim(ut_out(), fs[pt], ONE, 4);
        fmt_str(ut_out(), ": multispin ");
        fmt_ratio(ut_out(), (uint64_t)(ma * 1e4 + 0.5), 10000u, 4);
        fmt_str(ut_out(), ", sequential ");
        fmt_ratio(ut_out(), (uint64_t)(mb * 1e4 + 0.5), 10000u, 4);
        fmt_str(ut_out(), ", |difference| / se = ");
        fmt_ratio(ut_out(), (uint64_t)(z * 100.0 + 0.5), 100u, 2);
        fmt_char(ut_out(), '\n');
        /* the points must be near the threshold, where a wrong n(t) shows */
        UT_CHECK(mb > 0.03 && mb < 0.6);
        bad += z > 4.0;
    }
    UT_EQ(bad, 0);
}

static const ut_case_t cases[] = {
    UT_CASE(each_slots_jam_mcs_over_two_replicas_are_the_rule_on_its_own_n_t_from_its_lattice),
    UT_CASE(each_slots_jam_mcs_batch_by_batch_are_the_rule_on_its_own_n_t_from_its_lattice),
    UT_CASE(near_the_threshold_a_slots_jam_fraction_is_the_sequential_engines),
};
UT_SUITE(suite_multispin_jam, "multispin_jam", cases);
