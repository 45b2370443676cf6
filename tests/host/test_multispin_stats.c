/* test_multispin_stats.c - the slots of a multispin word (core/sca/multispin.h)
 * are independent models of docs/model.md, section 1, each with the
 * sequential engine's statistics (host only: doubles, libm, a 270 KB engine
 * state and some 10^8 slot-updates).
 *
 * - Slot independence: a slot's lattice and counters do not change, bit
 *   for bit, when the other slots' parameters, seeds or number change; and
 *   slots in one state, given the shared pick, draw independently (the
 *   number that move, or whose picked empty cell loses its pheromone, is
 *   binomial; Pearson's chi-square, pooled as in multispin_slots.h, fails when X^2
 *   exceeds df + 4.75 sqrt(2 df) + 15, an upper-tail chance below about
 *   1e-6).
 * - Statistical equivalence with the sequential engine at 16 points (L =
 *   100; free flow, near the threshold, jammed, dense; f = 0, 0.01, 0.3,
 *   1), and at 8 more (the `pbc` start, and other Q and q): J, v, S and
 *   n_bar within SIGMAS standard errors of the difference.
 *   Each point has MULTISPIN_SLOTS / points slots in each of WORDS independent words; the
 *   slots of one word share its picks, so their mean is one sample, and the
 *   error comes from the spread over words; the sequential engine runs
 *   WORDS independent seeds per point.
 * The seeds are fixed, so a pass is reproducible.
 */
#include <math.h>
#include "base/aj_err.h"
#include "sca/multispin.h"
#include "text/report.h"
#include "sca/sca.h"
#include "fixture.h"
#include "multispin_slots.h"
#include "unit.h"

/* ---- Slot independence ---- */

UT_TEST(a_slots_lattice_and_counters_do_not_change_when_the_other_slots_change)
{
    static sca_params_t pa[MULTISPIN_SLOTS], pb[MULTISPIN_SLOTS];
    static lattice_t la, lb;
    static const unsigned keep[4] = {0, 7, 21, 30};
    unsigned s, t, i, differ = 0;
    for (s = 0; s < MULTISPIN_SLOTS; s++) {
        fixture_params(&pa[s], 64, (uint16_t)(2u + (s * 11u) % 120u), P_095, P_025,
               s % 3u ? P_030 : 0, 500u + s);
        fixture_params(&pb[s], 64, (uint16_t)(1u + (s * 29u) % 127u), s % 2u ? ONE : P_050,
               s % 4u ? P_075 : 0, s % 3u ? ONE : P_001, 900u + s);
    }
    for (i = 0; i < 4; i++)
        pb[keep[i]] = pa[keep[i]];
    UT_EQ_INT(multispin_init(&multispin_a, 64, 42u, pa, MULTISPIN_SLOTS), AJ_OK);
    UT_EQ_INT(multispin_init(&multispin_b, 64, 42u, pb, 31u), AJ_OK);
    for (t = 0; t < 300; t++) {
        multispin_mcs(&multispin_a);
        multispin_mcs(&multispin_b);
    }
    for (t = 0; t < 77; t++) {
        multispin_update(&multispin_a);
        multispin_update(&multispin_b);
    }
    for (i = 0; i < 4; i++) {
        sca_counts_t ca, cb;
        multispin_lattice(&multispin_a, keep[i], &la);
        multispin_lattice(&multispin_b, keep[i], &lb);
        UT_CHECK(slots_same_lattice(&la, &lb, 64));
        multispin_counts(&multispin_a, keep[i], &ca);
        multispin_counts(&multispin_b, keep[i], &cb);
        UT_CHECK(slots_same_counts(&ca, &cb));
        UT_CHECK(ca.moves > 0);
    }
    for (s = 1; s < 31u; s++) {
        multispin_lattice(&multispin_a, s, &la);
        multispin_lattice(&multispin_b, s, &lb);
        differ += !slots_same_lattice(&la, &lb, 64);
    }
    UT_CHECK(differ >= 20u); /* the changed slots did change */
}

/* ---- Slots draw their own bits ---- */

#define BI_WORDS 4000u

/* X^2 of counts[0 .. MULTISPIN_SLOTS] against Binomial(MULTISPIN_SLOTS, pr), pooled
 * tails; true when it passes the threshold of the exact-chain test, with
 * more than min_df degrees of freedom. */
static bool binomial_fits(const uint32_t *counts, unsigned n, double pr, unsigned min_df)
{
    static double law[MULTISPIN_SLOTS + 1];
    static uint32_t hist[MULTISPIN_SLOTS + 1];
    double x2, c = 1;
    unsigned k, df;
    for (k = 0; k <= MULTISPIN_SLOTS; k++) {
        law[k] = c * pow(pr, (double)k) * pow(1.0 - pr, (double)(MULTISPIN_SLOTS - k));
        c = c * (MULTISPIN_SLOTS - k) / (k + 1.0);
        hist[k] = counts[k];
    }
    if (!slots_chi_square(hist, law, MULTISPIN_SLOTS + 1u, n, &x2, &df))
        return false;
    return df > min_df && x2 <= df + 4.75 * sqrt(2.0 * df) + 15.0;
}

/* Every slot the same: one particle on L = 2, Q = q = f = pr, and every
 * cell marked with pheromone (written into the words). Given the shared
 * pick, the slots' moves (the particle's cell) or evaporations (an empty
 * cell) are then independent Bernoulli(pr) draws. words runs of one update
 * each: the number of slots that moved or lost pheromone against the
 * binomial law and, when pairs is set, how often each pair of slots
 * succeeded together against words pr^2, by X^2 over the pairs (a pair that
 * shared a bit would succeed together more often). */
static bool same_state_draws(prob_t pr, unsigned words, unsigned min_df, bool pairs)
{
    static sca_params_t p[MULTISPIN_SLOTS];
    static uint32_t movers[MULTISPIN_SLOTS + 1], evaps[MULTISPIN_SLOTS + 1], both[MULTISPIN_SLOTS][MULTISPIN_SLOTS];
    double prd = (double)pr / (double)ONE, x2 = 0, e = words * prd * prd;
    const double npairs = MULTISPIN_SLOTS * (MULTISPIN_SLOTS - 1) / 2.0;
    unsigned w, s, t, nm = 0, ne = 0, k;
    for (k = 0; k <= MULTISPIN_SLOTS; k++)
        movers[k] = evaps[k] = 0;
    for (s = 0; s < MULTISPIN_SLOTS; s++)
        for (t = 0; t < MULTISPIN_SLOTS; t++)
            both[s][t] = 0;
    for (w = 0; w < words; w++) {
        unsigned y, x, n = 0, hit[MULTISPIN_SLOTS];
        rng_t pick;
        bool occupied;
        for (s = 0; s < MULTISPIN_SLOTS; s++)
            fixture_params(&p[s], 2, 1, pr, pr, pr, 31u + w);
        if (multispin_init(&multispin_a, 2, rng_derive(32u, w, pr), p, MULTISPIN_SLOTS) != AJ_OK)
            return false;
        for (y = 0; y < 2u; y++)
            for (x = 0; x < 2u; x++)
                multispin_put(&multispin_a, LATTICE_PHE, y, x + 1u, MULTISPIN_ONES);
        /* The cell the update picks (a copy of the pick stream tells), and
         * whether it holds the particle (in every slot alike). */
        pick = multispin_a.pick[0];
        k = rng_below_masked(&pick, multispin_a.cells, multispin_a.cell_mask);
        y = k / 2u;
        x = k % 2u;
        occupied = slots_bit(&multispin_a, LATTICE_OCC, 0, y, x);
        multispin_update(&multispin_a);
        for (s = 0; s < MULTISPIN_SLOTS; s++) {
            bool ok;
            if (occupied) {
                sca_counts_t c;
                multispin_counts(&multispin_a, s, &c);
                ok = c.moves != 0;
            } else {
                ok = !slots_bit(&multispin_a, LATTICE_PHE, s, y, x);
            }
            if (ok)
                hit[n++] = s;
        }
        for (s = 0; s < n; s++)
            for (t = s + 1u; t < n; t++)
                both[hit[s]][hit[t]]++;
        if (occupied) {
            movers[n]++;
            nm++;
        } else {
            evaps[n]++;
            ne++;
        }
    }
    for (s = 0; s < MULTISPIN_SLOTS; s++)
        for (t = s + 1u; t < MULTISPIN_SLOTS; t++)
            x2 += (both[s][t] - e) * (both[s][t] - e) / e;
    return nm > words / 8u && ne > words / 2u && binomial_fits(movers, nm, prd, min_df) &&
           binomial_fits(evaps, ne, prd, min_df) &&
           (!pairs || x2 <= npairs + 4.75 * sqrt(2.0 * npairs) + 15.0);
}

UT_TEST(slots_in_the_same_state_draw_independent_bits_so_their_moves_and_evaporations_are_binomial)
{
    /* 1/2: settled by the first plane. 2^-7: settled past the planes every
     * draw compares (bits 30 .. 25 of p are 0, so a slot succeeds only when
     * its top MULTISPIN_FIRST bits of u are 0 and bit 24 is too), in the
     * planes compared while a slot is tied. */
    UT_CHECK(same_state_draws(RNG_PROB_HALF, 4u * BI_WORDS, 5u, false));
    UT_CHECK(same_state_draws((prob_t)1 << 24, 100u * BI_WORDS, 3u, true));
}

/* ---- Statistical equivalence with the sequential engine ---- */

#define EQ_L 100u
#define EQ_MCS 3000u
#define WORDS 16u
#define SIGMAS 4.0
enum { O_J, O_V, O_S, O_N, O_OBS };

static void observe(const sca_counts_t *c, unsigned N, double *o)
{
    aj_ratio_t r;
    sca_J(c, &r);
    o[O_J] = (double)r.num / (double)r.den;
    sca_v(c, N, &r);
    o[O_V] = (double)r.num / (double)r.den;
    sca_S(c, &r);
    o[O_S] = (double)r.num / (double)r.den;
    sca_n_bar(c, &r);
    o[O_N] = (double)r.num / (double)r.den;
}

typedef struct {
    uint16_t N;
    prob_t Q, q, f;
    sca_init_t init;
} eq_point_t;

/* npts points (npts divides MULTISPIN_SLOTS), each in MULTISPIN_SLOTS / npts slots of
 * every word, against the sequential engine; the number of comparisons
 * beyond SIGMAS. */
static unsigned equiv(const eq_point_t *pts, unsigned npts, unsigned mcs, uint64_t base)
{
    static sca_params_t p[MULTISPIN_SLOTS];
    static sca_t seq;
    static double sm[MULTISPIN_SLOTS][O_OBS][2], ss[MULTISPIN_SLOTS][O_OBS][2]; /* sums, sums of squares */
    static const char *names[O_OBS] = {"J", "v", "S", "n_bar"};
    unsigned w, s, pt, o, t, bad = 0, copies = MULTISPIN_SLOTS / npts;
    for (pt = 0; pt < npts; pt++)
        for (o = 0; o < O_OBS; o++)
            sm[pt][o][0] = sm[pt][o][1] = ss[pt][o][0] = ss[pt][o][1] = 0;
    for (w = 0; w < WORDS; w++) {
        double acc[MULTISPIN_SLOTS][O_OBS];
        for (s = 0; s < MULTISPIN_SLOTS; s++) {
            const eq_point_t *e = &pts[s % npts];
            fixture_params(&p[s], EQ_L, e->N, e->Q, e->q, e->f, rng_derive(base, w, s));
            p[s].init = e->init;
        }
        if (slots_run(&multispin_a, EQ_L, rng_derive(base + 1u, w, 0), p, MULTISPIN_SLOTS, mcs) != AJ_OK)
            return 1000;
        for (pt = 0; pt < npts; pt++)
            for (o = 0; o < O_OBS; o++)
                acc[pt][o] = 0;
        for (s = 0; s < MULTISPIN_SLOTS; s++) {
            sca_counts_t c;
            double ob[O_OBS];
            multispin_counts(&multispin_a, s, &c);
            if (c.mcs != mcs)
                return 1000;
            observe(&c, p[s].N, ob);
            for (o = 0; o < O_OBS; o++)
                acc[s % npts][o] += ob[o] / copies;
        }
        for (pt = 0; pt < npts; pt++)
            for (o = 0; o < O_OBS; o++) {
                sm[pt][o][0] += acc[pt][o];
                sm[pt][o][1] += acc[pt][o] * acc[pt][o];
            }
        for (pt = 0; pt < npts; pt++) {
            double ob[O_OBS];
            const eq_point_t *e = &pts[pt];
            fixture_params(&p[0], EQ_L, e->N, e->Q, e->q, e->f, rng_derive(base + 2u, w, pt));
            p[0].init = e->init;
            if (sca_init(&seq, &p[0]) != AJ_OK)
                return 1000;
            for (t = 0; t < mcs; t++)
                sca_mcs(&seq);
            observe(&seq.c, p[0].N, ob);
            for (o = 0; o < O_OBS; o++) {
                ss[pt][o][0] += ob[o];
                ss[pt][o][1] += ob[o] * ob[o];
            }
        }
    }
    for (pt = 0; pt < npts; pt++)
        for (o = 0; o < O_OBS; o++) {
            double ma = sm[pt][o][0] / WORDS, mb = ss[pt][o][0] / WORDS;
            double va = (sm[pt][o][1] / WORDS - ma * ma) * WORDS / (WORDS - 1.0);
            double vb = (ss[pt][o][1] / WORDS - mb * mb) * WORDS / (WORDS - 1.0);
            double se = sqrt((va > 0 ? va : 0) / WORDS + (vb > 0 ? vb : 0) / WORDS);
            double z = se > 0 ? fabs(ma - mb) / se : (fabs(ma - mb) > 1e-12 ? 1e9 : 0);
            if (z > SIGMAS) {
                bad++;
                fmt_str(ut_out(), "  N=");
                fmt_u64(ut_out(), pts[pt].N);
                fmt_str(ut_out(), " f=");
                fmt_ratio_trim(ut_out(), pts[pt].f, ONE, 4);
                fmt_str(ut_out(), pts[pt].init == SCA_INIT_PBC ? " pbc " : " random ");
                fmt_str(ut_out(), names[o]);
                fmt_str(ut_out(), ": |difference| / se = ");
                fmt_ratio(ut_out(), (uint64_t)(z * 100.0 + 0.5), 100u, 2);
                fmt_char(ut_out(), '\n');
            }
        }
    return bad;
}

UT_TEST(each_slot_gives_the_sequential_engines_J_v_S_and_n_bar_at_16_points)
{
    static const uint16_t Ns[4] = {8, 24, 60, 150};
    static const prob_t fs[4] = {0, P_001, P_030, ONE};
    eq_point_t pts[16];
    unsigned pt;
    for (pt = 0; pt < 16; pt++) {
        pts[pt].N = Ns[pt / 4u];
        pts[pt].Q = P_095;
        pts[pt].q = P_025;
        pts[pt].f = fs[pt % 4u];
        pts[pt].init = SCA_INIT_RANDOM;
    }
    UT_EQ(equiv(pts, 16, EQ_MCS, 77u), 0);
}

UT_TEST(slots_from_the_pbc_start_and_at_other_Q_and_q_give_the_sequential_engines_observables)
{
    static const prob_t fs[4] = {0, P_001, P_030, ONE};
    static const prob_t Qq[4][2] = {{P_050, P_075}, {ONE, P_030}, {P_075, 0}, {P_030, ONE}};
    eq_point_t pts[8];
    unsigned pt;
    for (pt = 0; pt < 4; pt++) {
        pts[pt].N = 180; /* L = (N + 20) / 2 */
        pts[pt].Q = P_095;
        pts[pt].q = P_025;
        pts[pt].f = fs[pt];
        pts[pt].init = SCA_INIT_PBC;
        pts[pt + 4u].N = 40;
        pts[pt + 4u].Q = Qq[pt][0];
        pts[pt + 4u].q = Qq[pt][1];
        pts[pt + 4u].f = fs[3u - pt];
        pts[pt + 4u].init = SCA_INIT_RANDOM;
    }
    UT_EQ(equiv(pts, 8, EQ_MCS / 2u, 177u), 0);
}

static const ut_case_t cases[] = {
    UT_CASE(a_slots_lattice_and_counters_do_not_change_when_the_other_slots_change),
    UT_CASE(slots_in_the_same_state_draw_independent_bits_so_their_moves_and_evaporations_are_binomial),
    UT_CASE(each_slot_gives_the_sequential_engines_J_v_S_and_n_bar_at_16_points),
    UT_CASE(slots_from_the_pbc_start_and_at_other_Q_and_q_give_the_sequential_engines_observables),
};
UT_SUITE(suite_multispin_stats, "multispin_stats", cases);
