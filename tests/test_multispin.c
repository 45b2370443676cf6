/* test_multispin.c - the multispin engine (core/multispin.h): every slot is
 * the model of docs/model.md, section 1, on its own (host only: doubles,
 * libm, a 270 KB engine state and some 10^8 slot-updates).
 *
 * - The initial lattice of each slot is sca_init's for the slot's
 *   parameters and seed.
 * - The exact law: on L = 2 and 3 a state is each cell's occupancy,
 *   direction and pheromone; the law of the state after k updates is
 *   propagated exactly from the `random` initial condition's law with the
 *   one-update transition built here from docs/model.md (pick a cell with
 *   chance 1/(2L); the first free candidate inside the lattice; move with
 *   chance Q or q by the target's pheromone, deposit, turn at the ends;
 *   then evaporation at the picked cell if it is empty with chance f, all
 *   as prob_t / 2^31). Each slot of a word (slots at different N, f, Q, q,
 *   some unused) is compared, over RUNS independent words (a seed per word
 *   for the picks and the draws' bits, and one per slot for its initial
 *   condition), with its exact law by Pearson's chi-square: cells expecting
 *   fewer than 5 runs are pooled into one (merged with the smallest other
 *   cell while it expects fewer than 5); the test fails when X^2 exceeds
 *   df + 4.75 sqrt(2 df) + 15, an upper-tail chance below about 1e-6, or
 *   when a slot reaches a state of exact chance 0.
 * - Slot independence: a slot's lattice and counters do not change, bit
 *   for bit, when the other slots' parameters, seeds or number change; and
 *   slots in one state, given the shared pick, draw independently (the
 *   number that move, or whose picked empty cell loses its pheromone, is
 *   binomial; the same chi-square threshold).
 * - Statistical equivalence with the sequential engine at 16 points (L =
 *   100; free flow, near the threshold, jammed, dense; f = 0, 0.01, 0.3,
 *   1), and at 8 more (the `pbc` start, and other Q and q): J, v, S and
 *   n_bar within SIGMAS standard errors of the difference.
 *   Each point has MS_SLOTS / points slots in each of WORDS independent words; the
 *   slots of one word share its picks, so their mean is one sample, and the
 *   error comes from the spread over words; the sequential engine runs
 *   WORDS independent seeds per point.
 * - Corner cases: N = 1 and N = 2L - 1, f = 0 and 1, q = 0, unused slots.
 * The seeds are fixed, so a pass is reproducible.
 */
#include <math.h>
#include <stdlib.h>
#include "aj_err.h"
#include "multispin.h"
#include "report.h"
#include "sca.h"
#include "fixture.h"
#include "unit.h"

#define P_095 ((prob_t)2040109466u) /* round(0.95 * 2^31) */
#define P_025 ((prob_t)536870912u)  /* 0.25 */
#define P_030 ((prob_t)644245094u)  /* round(0.3 * 2^31) */
#define P_001 ((prob_t)21474836u)   /* round(0.01 * 2^31) */
#define P_050 ((prob_t)1073741824u) /* 0.5 */
#define P_075 ((prob_t)1610612736u) /* 0.75 */
#define ONE RNG_PROB_ONE

static ms_t ms_a, ms_b;

/* Occupancy, directions of particles and pheromone equal on columns < L. */
static bool same_lattice(const lat_t *a, const lat_t *b, unsigned L)
{
    unsigned y, x;
    for (y = 0; y < 2u; y++)
        for (x = 0; x < L; x++) {
            bool oa = lat_get(a, LAT_OCC, (int)y, (int)x), ob = lat_get(b, LAT_OCC, (int)y, (int)x);
            if (oa != ob)
                return false;
            if (oa && lat_get(a, LAT_DIR, (int)y, (int)x) != lat_get(b, LAT_DIR, (int)y, (int)x))
                return false;
            if (lat_get(a, LAT_PHE, (int)y, (int)x) != lat_get(b, LAT_PHE, (int)y, (int)x))
                return false;
        }
    return true;
}

/* Bit s of cell (y, x) of a plane, from the words. */
static bool slot_bit(const ms_t *m, int plane, unsigned s, unsigned y, unsigned x)
{
    return (m->w[plane][y][x + 1u] >> s) & 1u;
}

static bool same_counts(const sca_counts_t *a, const sca_counts_t *b)
{
    return a->mcs == b->mcs && a->moves == b->moves && a->flux_events == b->flux_events &&
           a->leaving_events == b->leaving_events && a->n_sum == b->n_sum &&
           a->s_sum == b->s_sum && a->cluster_sum == b->cluster_sum && a->size_sum == b->size_sum;
}

UT_TEST(each_slot_starts_with_the_lattice_sca_init_gives_its_parameters_and_seed)
{
    static sca_params_t p[MS_SLOTS];
    static sca_t ref;
    static lat_t got;
    unsigned s;
    for (s = 0; s < MS_SLOTS; s++)
        fixture_params(&p[s], 100, (uint16_t)(1u + (s * 37u) % 199u), P_095, P_025, 0, 1000u + s);
    p[3].N = 180; /* L = (N + 20) / 2 */
    p[3].init = SCA_INIT_PBC;
    p[5].N = 199;
    UT_EQ_INT(ms_init(&ms_a, 100, 7u, p, MS_SLOTS), AJ_OK);
    for (s = 0; s < MS_SLOTS; s++) {
        UT_EQ_INT(sca_init(&ref, &p[s]), AJ_OK);
        ms_lattice(&ms_a, s, &got);
        UT_CHECK(same_lattice(&got, &ref.lat, 100));
    }
}

UT_TEST(a_word_refuses_a_slot_whose_L_is_not_the_words_or_whose_parameters_break_a_rule)
{
    static sca_params_t p[2];
    fixture_params(&p[0], 50, 10, P_095, P_025, 0, 1);
    fixture_params(&p[1], 51, 10, P_095, P_025, 0, 1);
    UT_EQ_INT(ms_init(&ms_a, 50, 1u, p, 2), AJ_ERR_L);
    p[1].L = 50;
    p[1].N = 100;
    UT_EQ_INT(ms_init(&ms_a, 50, 1u, p, 2), AJ_ERR_N);
    UT_EQ_INT(ms_init(&ms_a, 50, 1u, p, 0), AJ_ERR_ARG);
    UT_EQ_INT(ms_init(&ms_a, 50, 1u, p, MS_SLOTS + 1u), AJ_ERR_ARG);
}

/* ---- The exact law on tiny lattices, from docs/model.md ---- */

/* A cell: bit 0 a particle, bit 1 its direction is rightward (0 on an empty
 * cell), bit 2 pheromone. A state: cell c (lane c / L, column c % L) in
 * bits 3c .. 3c + 2. */
enum { C_OCC = 1, C_RIGHT = 2, C_PHE = 4 };
#define EX_MAX_CELLS 6
#define EX_STATES (1u << (3 * EX_MAX_CELLS))

static unsigned cell_of(unsigned st, unsigned c)
{
    return (st >> (3u * c)) & 7u;
}

static unsigned with_cell(unsigned st, unsigned c, unsigned v)
{
    return (st & ~(7u << (3u * c))) | (v << (3u * c));
}

static double pr(prob_t p)
{
    return (double)p / (double)ONE;
}

/* next[st'] += w * chance(st -> st') for one update of the chain. */
static void ex_step(unsigned L, const sca_params_t *p, unsigned st, double w, double *next)
{
    unsigned c, cells = 2u * L;
    for (c = 0; c < cells; c++) {
        double wc = w / cells;
        unsigned v = cell_of(st, c), y = c / L, x = c % L;
        if (v & C_OCC) {
            int d = (v & C_RIGHT) ? 1 : -1, k;
            int cy[5], cx[5];
            bool found = false;
            cy[0] = (int)y, cx[0] = (int)x + d;
            cy[1] = 1 - (int)y, cx[1] = (int)x + d;
            cy[2] = 1 - (int)y, cx[2] = (int)x;
            cy[3] = 1 - (int)y, cx[3] = (int)x - d;
            cy[4] = (int)y, cx[4] = (int)x - d;
            for (k = 0; k < 5 && !found; k++) {
                unsigned tc, tv, nst, nv;
                double pm;
                bool right = d > 0;
                if (cx[k] < 0 || cx[k] >= (int)L)
                    continue;
                tc = (unsigned)cy[k] * L + (unsigned)cx[k];
                tv = cell_of(st, tc);
                if (tv & C_OCC)
                    continue;
                found = true;
                pm = pr((tv & C_PHE) ? p->Q : p->q);
                next[st] += wc * (1.0 - pm);
                if (right && cx[k] == (int)L - 1)
                    right = false;
                else if (!right && cx[k] == 0)
                    right = true;
                nst = with_cell(st, tc, C_OCC | C_PHE | (right ? C_RIGHT : 0u));
                nv = v & C_PHE; /* c after the move: empty, its pheromone */
                if (nv) {
                    next[with_cell(nst, c, C_PHE)] += wc * pm * (1.0 - pr(p->f));
                    next[with_cell(nst, c, 0)] += wc * pm * pr(p->f);
                } else {
                    next[with_cell(nst, c, 0)] += wc * pm;
                }
            }
            if (!found)
                next[st] += wc;
        } else if (v & C_PHE) {
            next[st] += wc * (1.0 - pr(p->f));
            next[with_cell(st, c, 0)] += wc * pr(p->f);
        } else {
            next[st] += wc;
        }
    }
}

static unsigned popcount_u(unsigned m)
{
    unsigned n = 0;
    while (m) {
        n += m & 1u;
        m >>= 1;
    }
    return n;
}

/* The exact law after k updates from the `random` initial condition. */
static void ex_law(unsigned L, const sca_params_t *p, unsigned k, double *law, double *tmp)
{
    unsigned cells = 2u * L, ns = 1u << (3u * cells), occ, dirs, i, st;
    double ways = 0;
    for (st = 0; st < ns; st++)
        law[st] = 0;
    for (occ = 0; occ < (1u << cells); occ++)
        if (popcount_u(occ) == p->N)
            ways++;
    for (occ = 0; occ < (1u << cells); occ++) {
        if (popcount_u(occ) != p->N)
            continue;
        for (dirs = 0; dirs < (1u << cells); dirs++) {
            unsigned c;
            if (dirs & ~occ)
                continue;
            st = 0;
            for (c = 0; c < cells; c++)
                if (occ & (1u << c))
                    st = with_cell(st, c, C_OCC | ((dirs >> c) & 1u ? C_RIGHT : 0u));
            law[st] += 1.0 / ways / (double)(1u << p->N);
        }
    }
    for (i = 0; i < k; i++) {
        for (st = 0; st < ns; st++)
            tmp[st] = 0;
        for (st = 0; st < ns; st++)
            if (law[st] > 0)
                ex_step(L, p, st, law[st], tmp);
        for (st = 0; st < ns; st++)
            law[st] = tmp[st];
    }
}

/* Slot s's state as a state code of the exact chain (read from the words:
 * ms_lattice would clear a whole lat_t per call). */
static unsigned slot_state(const ms_t *m, unsigned s, unsigned L)
{
    unsigned st = 0, c;
    for (c = 0; c < 2u * L; c++) {
        unsigned y = c / L, x = c % L, v = 0;
        if (slot_bit(m, LAT_OCC, s, y, x)) {
            v |= C_OCC;
            if (slot_bit(m, LAT_DIR, s, y, x))
                v |= C_RIGHT;
        }
        if (slot_bit(m, LAT_PHE, s, y, x))
            v |= C_PHE;
        st = with_cell(st, c, v);
    }
    return st;
}

/* Pearson's X^2 of hist (runs samples) against law, pooled as the header
 * says; false when a state of chance 0 was seen. */
static bool chi_square(const uint32_t *hist, const double *law, unsigned ns, unsigned runs,
                       double *x2, unsigned *df)
{
    double pool_e = 0, pool_o = 0, sum = 0, small_e = 1e300, small_o = 0;
    unsigned bins = 0, st;
    for (st = 0; st < ns; st++) {
        double e = law[st] * runs;
        if (hist[st] && law[st] <= 0)
            return false;
        if (e >= 5.0) {
            sum += (hist[st] - e) * (hist[st] - e) / e;
            bins++;
            if (e < small_e)
                small_e = e, small_o = hist[st];
        } else {
            pool_e += e;
            pool_o += hist[st];
        }
    }
    if (pool_e > 0 && pool_e < 5.0 && bins > 0) {
        /* merge the pool with the smallest cell */
        sum -= (small_o - small_e) * (small_o - small_e) / small_e;
        pool_e += small_e;
        pool_o += small_o;
        bins--;
    }
    if (pool_e > 0) {
        sum += (pool_o - pool_e) * (pool_o - pool_e) / pool_e;
        bins++;
    }
    *x2 = sum;
    *df = bins > 1 ? bins - 1u : 0u;
    return true;
}

#define EX_RUNS 40000u

static void exact_case(unsigned L, unsigned k, unsigned nslots, uint64_t base)
{
    static sca_params_t p[MS_SLOTS];
    static const prob_t fs[4] = {0, P_030, ONE, P_001};
    static const prob_t Qs[4][2] = {{P_095, P_025}, {ONE, 0}, {P_050, P_075}, {P_030, ONE}};
    unsigned ns = 1u << (6u * L), s, r, fails = 0;
    uint32_t *codes = malloc(sizeof(uint32_t) * EX_RUNS * MS_SLOTS);
    uint32_t *hist = malloc(sizeof(uint32_t) * ns);
    double *law = malloc(sizeof(double) * ns), *tmp = malloc(sizeof(double) * ns);
    double worst = 0;
    if (!codes || !hist || !law || !tmp) {
        UT_FAIL_SOFT("out of memory");
        goto done;
    }
    for (r = 0; r < EX_RUNS; r++) {
        for (s = 0; s < nslots; s++) {
            unsigned iN = s % (2u * L - 1u), iF = (s / 2u) % 4u, iQ = (s / 5u) % 4u;
            fixture_params(&p[s], (uint16_t)L, (uint16_t)(1u + iN), Qs[iQ][0], Qs[iQ][1], fs[iF],
                   rng_derive(base, r, s));
        }
        if (ms_init(&ms_a, (uint16_t)L, rng_derive(base + 1u, r, 0), p, nslots) != AJ_OK) {
            UT_FAIL_SOFT("ms_init refused the word");
            goto done;
        }
        for (s = 0; s < k; s++)
            ms_update(&ms_a);
        for (s = 0; s < MS_SLOTS; s++)
            codes[(size_t)r * MS_SLOTS + s] = slot_state(&ms_a, s, L);
    }
    for (s = 0; s < MS_SLOTS; s++) {
        double x2 = 0;
        unsigned df = 0, st;
        for (st = 0; st < ns; st++)
            hist[st] = 0;
        for (r = 0; r < EX_RUNS; r++)
            hist[codes[(size_t)r * MS_SLOTS + s]]++;
        if (s >= nslots) { /* an unused slot stays empty */
            if (hist[0] != EX_RUNS)
                fails++;
            continue;
        }
        ex_law(L, &p[s], k, law, tmp);
        if (!chi_square(hist, law, ns, EX_RUNS, &x2, &df) ||
            x2 > df + 4.75 * sqrt(2.0 * df) + 15.0) {
            fails++;
            fmt_str(ut_out(), "  slot ");
            fmt_u64(ut_out(), s);
            fmt_str(ut_out(), ": X^2 too large or an impossible state\n");
        }
        if (df && (x2 - df) / sqrt(2.0 * df) > worst)
            worst = (x2 - df) / sqrt(2.0 * df);
    }
    fmt_str(ut_out(), "  L=");
    fmt_u64(ut_out(), L);
    fmt_str(ut_out(), ": largest (X^2 - df) / sqrt(2 df) over the slots ");
    fmt_ratio(ut_out(), (uint64_t)(worst * 100.0 + 0.5), 100u, 2);
    fmt_char(ut_out(), '\n');
    if (fails)
        UT_FAIL_SOFT("a slot's state law differs from the exact chain's");
done:
    free(codes);
    free(hist);
    free(law);
    free(tmp);
}

UT_TEST(each_slot_follows_the_exact_chain_on_L_2_after_k_updates)
{
    exact_case(2, 9, MS_SLOTS - 5u, 2026121501u);
}

UT_TEST(each_slot_follows_the_exact_chain_on_L_3_after_k_updates)
{
    exact_case(3, 7, MS_SLOTS - 3u, 2026121502u);
}

/* ---- Slot independence ---- */

UT_TEST(a_slots_lattice_and_counters_do_not_change_when_the_other_slots_change)
{
    static sca_params_t pa[MS_SLOTS], pb[MS_SLOTS];
    static lat_t la, lb;
    static const unsigned keep[4] = {0, 7, 21, 30};
    unsigned s, t, i, differ = 0;
    for (s = 0; s < MS_SLOTS; s++) {
        fixture_params(&pa[s], 64, (uint16_t)(2u + (s * 11u) % 120u), P_095, P_025,
               s % 3u ? P_030 : 0, 500u + s);
        fixture_params(&pb[s], 64, (uint16_t)(1u + (s * 29u) % 127u), s % 2u ? ONE : P_050,
               s % 4u ? P_075 : 0, s % 3u ? ONE : P_001, 900u + s);
    }
    for (i = 0; i < 4; i++)
        pb[keep[i]] = pa[keep[i]];
    UT_EQ_INT(ms_init(&ms_a, 64, 42u, pa, MS_SLOTS), AJ_OK);
    UT_EQ_INT(ms_init(&ms_b, 64, 42u, pb, 31u), AJ_OK);
    for (t = 0; t < 300; t++) {
        ms_mcs(&ms_a);
        ms_mcs(&ms_b);
    }
    for (t = 0; t < 77; t++) {
        ms_update(&ms_a);
        ms_update(&ms_b);
    }
    for (i = 0; i < 4; i++) {
        sca_counts_t ca, cb;
        ms_lattice(&ms_a, keep[i], &la);
        ms_lattice(&ms_b, keep[i], &lb);
        UT_CHECK(same_lattice(&la, &lb, 64));
        ms_counts(&ms_a, keep[i], &ca);
        ms_counts(&ms_b, keep[i], &cb);
        UT_CHECK(same_counts(&ca, &cb));
        UT_CHECK(ca.moves > 0);
    }
    for (s = 1; s < 31u; s++) {
        ms_lattice(&ms_a, s, &la);
        ms_lattice(&ms_b, s, &lb);
        differ += !same_lattice(&la, &lb, 64);
    }
    UT_CHECK(differ >= 20u); /* the changed slots did change */
}

/* ---- Slots draw their own bits ---- */

#define BI_WORDS 4000u

/* X^2 of counts[0 .. MS_SLOTS] against Binomial(MS_SLOTS, 1/2), pooled
 * tails; true when it passes the threshold of the exact-chain test. */
static bool binomial_fits(const uint32_t *counts, unsigned n)
{
    static double law[MS_SLOTS + 1];
    static uint32_t hist[MS_SLOTS + 1];
    double x2, c = 1;
    unsigned k, df;
    for (k = 0; k <= MS_SLOTS; k++) {
        law[k] = c * ldexp(1.0, -(int)MS_SLOTS);
        c = c * (MS_SLOTS - k) / (k + 1.0);
        hist[k] = counts[k];
    }
    if (!chi_square(hist, law, MS_SLOTS + 1u, n, &x2, &df))
        return false;
    return df > 5u && x2 <= df + 4.75 * sqrt(2.0 * df) + 15.0;
}

UT_TEST(slots_in_the_same_state_draw_independent_bits_so_their_moves_and_evaporations_are_binomial)
{
    static sca_params_t p[MS_SLOTS];
    static uint32_t movers[MS_SLOTS + 1], evaps[MS_SLOTS + 1];
    unsigned w, s, nm = 0, ne = 0, k;
    for (k = 0; k <= MS_SLOTS; k++)
        movers[k] = evaps[k] = 0;
    /* Every slot the same: one particle on L = 2, Q = q = f = 1/2, and every
     * cell marked with pheromone (written into the words). Given the shared
     * pick, the slots' moves (the particle's cell) or evaporations (an
     * empty cell) are then independent Bernoulli(1/2) draws. */
    for (w = 0; w < 4u * BI_WORDS; w++) {
        unsigned y, x, n = 0;
        sca_counts_t c;
        for (s = 0; s < MS_SLOTS; s++)
            fixture_params(&p[s], 2, 1, P_050, P_050, P_050, 31u + w);
        UT_EQ_INT(ms_init(&ms_a, 2, rng_derive(32u, w, 0), p, MS_SLOTS), AJ_OK);
        for (y = 0; y < 2u; y++)
            for (x = 0; x < 2u; x++)
                ms_a.w[LAT_PHE][y][x + 1u] = (ms_word_t)~(ms_word_t)0;
        ms_update(&ms_a);
        for (s = 0; s < MS_SLOTS; s++) {
            ms_counts(&ms_a, s, &c);
            n += (unsigned)c.moves;
        }
        if (n) {
            movers[n]++;
            nm++;
        } else { /* an empty cell was picked (or, with chance 2^-64, none moved) */
            unsigned gone = 0;
            for (y = 0; y < 2u; y++)
                for (x = 0; x < 2u; x++)
                    for (s = 0; s < MS_SLOTS; s++)
                        gone += !slot_bit(&ms_a, LAT_PHE, s, y, x);
            evaps[gone]++;
            ne++;
        }
    }
    UT_CHECK(nm > BI_WORDS / 2u && ne > BI_WORDS);
    UT_CHECK(binomial_fits(movers, nm));
    UT_CHECK(binomial_fits(evaps, ne));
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

/* npts points (npts divides MS_SLOTS), each in MS_SLOTS / npts slots of
 * every word, against the sequential engine; the number of comparisons
 * beyond SIGMAS. */
static unsigned equiv(const eq_point_t *pts, unsigned npts, unsigned mcs, uint64_t base)
{
    static sca_params_t p[MS_SLOTS];
    static sca_t seq;
    static double sm[MS_SLOTS][O_OBS][2], ss[MS_SLOTS][O_OBS][2]; /* sums, sums of squares */
    static const char *names[O_OBS] = {"J", "v", "S", "n_bar"};
    unsigned w, s, pt, o, t, bad = 0, copies = MS_SLOTS / npts;
    for (pt = 0; pt < npts; pt++)
        for (o = 0; o < O_OBS; o++)
            sm[pt][o][0] = sm[pt][o][1] = ss[pt][o][0] = ss[pt][o][1] = 0;
    for (w = 0; w < WORDS; w++) {
        double acc[MS_SLOTS][O_OBS];
        for (s = 0; s < MS_SLOTS; s++) {
            const eq_point_t *e = &pts[s % npts];
            fixture_params(&p[s], EQ_L, e->N, e->Q, e->q, e->f, rng_derive(base, w, s));
            p[s].init = e->init;
        }
        if (ms_init(&ms_a, EQ_L, rng_derive(base + 1u, w, 0), p, MS_SLOTS) != AJ_OK)
            return 1000;
        for (t = 0; t < mcs; t++)
            ms_mcs(&ms_a);
        for (pt = 0; pt < npts; pt++)
            for (o = 0; o < O_OBS; o++)
                acc[pt][o] = 0;
        for (s = 0; s < MS_SLOTS; s++) {
            sca_counts_t c;
            double ob[O_OBS];
            ms_counts(&ms_a, s, &c);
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

/* ---- Corner cases ---- */

static unsigned particles(const lat_t *lat)
{
    return lat_particles(lat);
}

UT_TEST(one_particle_and_a_full_lattice_keep_their_particles_and_unused_slots_stay_empty)
{
    static sca_params_t p[MS_SLOTS];
    static lat_t lat;
    unsigned s, t, n = MS_SLOTS - 7u;
    for (s = 0; s < n; s++)
        fixture_params(&p[s], 40, (uint16_t)(s % 2u ? 1u : 79u), P_095, P_025, s % 3u ? ONE : 0, 60u + s);
    UT_EQ_INT(ms_init(&ms_a, 40, 5u, p, n), AJ_OK);
    for (t = 0; t < 500; t++)
        ms_mcs(&ms_a);
    for (s = 0; s < MS_SLOTS; s++) {
        sca_counts_t c;
        ms_lattice(&ms_a, s, &lat);
        ms_counts(&ms_a, s, &c);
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
            UT_EQ(lat.w[LAT_PHE][0][0] | lat.w[LAT_PHE][1][0], 0);
            sca_counts_copy(&z, &c);
            UT_EQ(z.moves + z.flux_events + z.mcs + z.n_sum + z.s_sum, 0);
        }
    }
}

UT_TEST(pheromone_sits_only_under_particles_at_f_1_and_never_goes_at_f_0)
{
    static sca_params_t p[MS_SLOTS];
    unsigned s, t, y, x;
    for (s = 0; s < MS_SLOTS; s++)
        fixture_params(&p[s], 30, (uint16_t)(1u + s % 59u), P_095, P_025, s % 2u ? ONE : 0, 300u + s);
    UT_EQ_INT(ms_init(&ms_a, 30, 9u, p, MS_SLOTS), AJ_OK);
    for (t = 0; t < 6000; t++) {
        ms_word_t before[2][32];
        for (y = 0; y < 2u; y++)
            for (x = 0; x < 30u; x++)
                before[y][x] = ms_a.w[LAT_PHE][y][x + 1u];
        ms_update(&ms_a);
        for (s = 0; s < MS_SLOTS; s++)
            for (y = 0; y < 2u; y++)
                for (x = 0; x < 30u; x++) {
                    bool ph = slot_bit(&ms_a, LAT_PHE, s, y, x);
                    if (s % 2u)
                        UT_CHECK(!ph || slot_bit(&ms_a, LAT_OCC, s, y, x));
                    else if ((before[y][x] >> s) & 1u)
                        UT_CHECK(ph);
                }
    }
}

UT_TEST(nothing_moves_at_q_0_from_a_lattice_without_pheromone_and_all_moves_at_Q_q_1)
{
    static sca_params_t p[MS_SLOTS];
    unsigned s, t;
    for (s = 0; s < MS_SLOTS; s++)
        fixture_params(&p[s], 50, (uint16_t)(1u + (s * 7u) % 99u), s % 2u ? ONE : P_095,
               s % 2u ? ONE : 0, s % 4u < 2u ? 0 : P_030, 40u + s);
    UT_EQ_INT(ms_init(&ms_a, 50, 11u, p, MS_SLOTS), AJ_OK);
    for (t = 0; t < 200; t++)
        ms_mcs(&ms_a);
    for (s = 0; s < MS_SLOTS; s++) {
        sca_counts_t c;
        ms_counts(&ms_a, s, &c);
        if (s % 2u == 0)
            UT_EQ(c.moves, 0);
        else
            UT_CHECK(c.moves > 0);
    }
}

UT_TEST(the_census_of_each_slot_is_the_lattice_census_of_its_state)
{
    static sca_params_t p[MS_SLOTS];
    static lat_t lat;
    unsigned s, t;
    for (s = 0; s < MS_SLOTS; s++)
        fixture_params(&p[s], 150, (uint16_t)(2u + (s * 13u) % 290u), P_095, P_025, s % 3u ? P_001 : 0,
               800u + s);
    UT_EQ_INT(ms_init(&ms_a, 150, 12u, p, MS_SLOTS), AJ_OK);
    for (t = 0; t < 20; t++) {
        ms_reset_counts(&ms_a);
        ms_mcs(&ms_a);
        for (s = 0; s < MS_SLOTS; s++) {
            sca_counts_t c;
            clu_census_t cen;
            uint32_t sn;
            ms_counts(&ms_a, s, &c);
            ms_lattice(&ms_a, s, &lat);
            clu_census(&lat, &cen);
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

UT_TEST(counters_stay_exact_across_the_fold_of_the_bit_sliced_counters)
{
    static sca_params_t p[MS_SLOTS];
    unsigned s;
    uint32_t t;
    sca_counts_t c;
    /* Q = q = 1, N = 1 on L = 2: the particle moves at every pick of its
     * cell, and it always has a free target. */
    for (s = 0; s < MS_SLOTS; s++)
        fixture_params(&p[s], 2, 1, ONE, ONE, 0, 70u + s);
    UT_EQ_INT(ms_init(&ms_a, 2, 13u, p, MS_SLOTS), AJ_OK);
    for (t = 0; t < 200000u; t++)
        ms_update(&ms_a);
    for (s = 0; s < MS_SLOTS; s++) {
        ms_counts(&ms_a, s, &c);
        /* each update picks the particle's cell with chance 1/4 */
        UT_CHECK(c.moves > 48000u && c.moves < 52000u);
    }
    ms_counts(&ms_a, 0, &c);
    ms_mcs(&ms_a);
    {
        sca_counts_t d;
        ms_counts(&ms_a, 0, &d);
        UT_CHECK(d.moves >= c.moves && d.moves <= c.moves + 4u);
    }
}

static const ut_case_t cases[] = {
    UT_CASE(each_slot_starts_with_the_lattice_sca_init_gives_its_parameters_and_seed),
    UT_CASE(a_word_refuses_a_slot_whose_L_is_not_the_words_or_whose_parameters_break_a_rule),
    UT_CASE(each_slot_follows_the_exact_chain_on_L_2_after_k_updates),
    UT_CASE(each_slot_follows_the_exact_chain_on_L_3_after_k_updates),
    UT_CASE(a_slots_lattice_and_counters_do_not_change_when_the_other_slots_change),
    UT_CASE(slots_in_the_same_state_draw_independent_bits_so_their_moves_and_evaporations_are_binomial),
    UT_CASE(each_slot_gives_the_sequential_engines_J_v_S_and_n_bar_at_16_points),
    UT_CASE(slots_from_the_pbc_start_and_at_other_Q_and_q_give_the_sequential_engines_observables),
    UT_CASE(one_particle_and_a_full_lattice_keep_their_particles_and_unused_slots_stay_empty),
    UT_CASE(pheromone_sits_only_under_particles_at_f_1_and_never_goes_at_f_0),
    UT_CASE(nothing_moves_at_q_0_from_a_lattice_without_pheromone_and_all_moves_at_Q_q_1),
    UT_CASE(the_census_of_each_slot_is_the_lattice_census_of_its_state),
    UT_CASE(counters_stay_exact_across_the_fold_of_the_bit_sliced_counters),
};
UT_SUITE(suite_multispin, "multispin", cases, true);
