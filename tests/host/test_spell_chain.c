/* test_spell_chain.c - the spell counter of antjam lifetimes
 * (cli/sweep/lifetimes.c: core/sca/spell.h's rule on n(t) after every MCS,
 * the spells summed by cli/spellstat.h) gives, with either engine, the
 * exact expectations of the SCA's Markov chain (host only: doubles, libm,
 * some 10^7 updates).
 *
 * The exact side (tests/host/lib/spell_law.h): on L = 4 every state the
 * `random` start reaches is enumerated with its one-update transition (pick
 * one of the 8 cells with chance 1/8, then docs/model.md section 1, as
 * exact_chain.h builds it), and the joint law of (lattice state, hysteresis
 * state, whether the current spell began at a change of state) is
 * propagated with the mass times the current spell's age through 8 updates
 * per MCS; at each MCS boundary spell_next applies the rule to n(t) and
 * every counted spell that ends adds its mass to E[count] and its moment
 * to E[sum of lengths]. That gives, over a window of W MCS, for free flow
 * and for the jam E[complete spells] and E[their summed lengths], and
 * E[jam_mcs], the MCS of the window that ended in a jam.
 *
 * On L = 4 n(t) takes at most two values for any N: the occupied columns
 * split into two runs only when columns 1 and 2 are both empty, so N = 2
 * gives n = 0 (a particle at each end) or 2. With the LED's rule (a jam
 * from n >= 3N/4, free flow again from n < N/3) n = 2 starts a jam and
 * n = 0 ends it; free spells last an MCS or two, jams tens of MCS, and a
 * window of 64 MCS holds a few spells. Two cases: f = 0.3 and
 * f = 0, both at Q = 0.95, q = 0.25.
 *
 * The runs: R replicas per case and engine (sequential and rejection-free,
 * each started by scaopt_start, replica r seeded by errbar_replica_seed),
 * each through lifetimes' loop: spell_feed at t = 0 for the initial state,
 * then engine_mcs and spell_feed at t = 1 .. W, each complete spell's length
 * added to its state's spellstat, jam_mcs += the state after each MCS. The
 * per-replica means of each state's count and summed length, and of
 * jam_mcs, must lie within 5 standard errors (from the replicas' spread) of
 * the exact expectations, and each state's pooled mean length (the sum of
 * all replicas' lengths over their count) within 5 delta-method standard
 * errors of E[sum] / E[count]. Counting the first spell too (the same
 * propagation with every spell counted from the start) moves the expected
 * counts, and free flow's pooled mean length, by more than 8 of those
 * errors, so the exclusion of the first spell is what is tested. The seeds
 * are fixed, so a pass is reproducible.
 */
#include <math.h>
#include <string.h>
#include "fixture.h"
#include "sample.h"
#include "scaopt.h"
#include "spell_law.h"
#include "spellstat.h"
#include "sweep/errbar.h"
#include "unit.h"

#define L_CELLS 4u
#define N_PARTICLES 2u
#define SIGMAS 5.0    /* the runs: within this many standard errors */
#define SENSITIVE 8.0 /* the first spell's weight: more than this many */

typedef struct {
    prob_t f;
    unsigned W;    /* MCS of the window */
    unsigned R;    /* replicas per engine */
    uint64_t seed; /* replica 0's seed */
} spell_case_t;

static const spell_case_t cases_[] = {
    {P_030, 64, 8000, 0x5be11f30u},
    {0, 64, 8000, 0x5be11f00u},
};
#define N_CASES (sizeof cases_ / sizeof cases_[0])

static const spell_rule_t led = SPELL_RULE_LED;

/* ---- The exact side ---- */

/* Each case's expectations: [0] as spell_feed counts, [1] with the first
 * spell counted too. */
static sl_expect_t exact_[N_CASES][2];
static bool exact_done_[N_CASES];

static void model_of(const spell_case_t *g, ch_model_t *m)
{
    m->L = (int)L_CELLS;
    m->Q = ch_prob(P_095);
    m->q = ch_prob(P_025);
    m->f = ch_prob(g->f);
}

/* Build case ci's space unless it is the one built last; false (and a
 * failure) when it does not fit. */
static bool space_of(unsigned ci)
{
    static unsigned built = N_CASES;
    ch_model_t m;
    if (built == ci)
        return true;
    built = N_CASES;
    model_of(&cases_[ci], &m);
    if (!sl_space(&m, (int)N_PARTICLES)) {
        UT_FAIL_SOFT("more states than spell_law.h holds");
        return false;
    }
    built = ci;
    return true;
}

/* Case ci's expectations, computed on first use; NULL on a failure. */
static const sl_expect_t *exact(unsigned ci)
{
    if (exact_done_[ci])
        return exact_[ci];
    if (!space_of(ci))
        return NULL;
    sl_window(&led, (int)N_PARTICLES, cases_[ci].W, false, &exact_[ci][0]);
    sl_window(&led, (int)N_PARTICLES, cases_[ci].W, true, &exact_[ci][1]);
    exact_done_[ci] = true;
    return exact_[ci];
}

/* ---- The runs ---- */

/* Sums over the replicas of each state's count c and summed length s, of
 * their squares and products, and of jam_mcs; the spells pooled. */
typedef struct {
    double c[2], c2[2], s[2], s2[2], cs[2], j, j2;
    spellstat_t pooled[2];
} runs_t;

static runs_t runs_[ENGINE_KINDS][N_CASES];
static bool runs_done_[ENGINE_KINDS][N_CASES];

/* One replica as lt_run makes it, added to r. */
static void one_replica(engine_t *e, const scaopt_t *pt, unsigned W, runs_t *r)
{
    const sca_t *s = engine_sca(e);
    spellstat_t st[2];
    spell_t sp;
    uint64_t t, len, jam = 0;
    unsigned k;
    scaopt_start(e, pt);
    spellstat_clear(&st[0]);
    spellstat_clear(&st[1]);
    spell_init(&sp, &led);
    spell_feed(&sp, 0, s->n_now, pt->p.N, &len); /* the initial state: no spell ends */
    for (t = 1; t <= W; t++) {
        engine_mcs(e);
        switch (spell_feed(&sp, t, s->n_now, pt->p.N, &len)) {
        case SPELL_FREE: spellstat_add(&st[0], len); break;
        case SPELL_JAM: spellstat_add(&st[1], len); break;
        default: break;
        }
        jam += sp.jam;
    }
    for (k = 0; k < 2u; k++) {
        double c = (double)st[k].count, sum = (double)st[k].sum;
        r->c[k] += c;
        r->c2[k] += c * c;
        r->s[k] += sum;
        r->s2[k] += sum * sum;
        r->cs[k] += c * sum;
        spellstat_merge(&r->pooled[k], &st[k]);
    }
    r->j += (double)jam;
    r->j2 += (double)jam * (double)jam;
}

/* Case ci's R replicas of engine kind, made on first use. */
static const runs_t *runs(engine_kind_t kind, unsigned ci)
{
    static engine_t e; /* off the stack */
    const spell_case_t *g = &cases_[ci];
    runs_t *r = &runs_[kind][ci];
    scaopt_t pt;
    unsigned rep;
    if (runs_done_[kind][ci])
        return r;
    memset(r, 0, sizeof *r);
    spellstat_clear(&r->pooled[0]);
    spellstat_clear(&r->pooled[1]);
    memset(&pt, 0, sizeof pt);
    fixture_params(&pt.p, L_CELLS, N_PARTICLES, P_095, P_025, g->f, g->seed);
    pt.p.init = SCA_INIT_RANDOM;
    pt.engine = kind;
    pt.mcs = g->W;
    pt.burn = 0;
    for (rep = 0; rep < g->R; rep++) {
        pt.p.seed = errbar_replica_seed(g->seed, rep);
        one_replica(&e, &pt, g->W, r);
    }
    runs_done_[kind][ci] = true;
    return r;
}

/* The standard error of a per-replica mean from the sums of x and x^2. */
static double mean_se(double sum, double sum_sq, unsigned n)
{
    double mean = sum / n, var = (sum_sq - n * mean * mean) / (n - 1.0);
    return sqrt(var > 0 ? var / n : 0);
}

/* The delta-method standard error of state k's pooled mean length
 * sum s / sum c: from the spread of s_i - mean * c_i over the replicas. */
static double pooled_se(const runs_t *r, unsigned k, unsigned n)
{
    double mean = r->s[k] / r->c[k], cbar = r->c[k] / n;
    double d2 = r->s2[k] - 2 * mean * r->cs[k] + mean * mean * r->c2[k];
    return sqrt((d2 > 0 ? d2 : 0) / (n - 1.0) / n) / cbar;
}

static void show_case(engine_kind_t kind, unsigned ci)
{
    const aj_out_t *o = ut_out();
    fmt_str(o, "  ");
    fmt_str(o, engine_name(kind));
    fmt_str(o, " engine, case ");
    fmt_u64(o, ci);
    fmt_char(o, '\n');
}

/* Engine kind's replicas against the exact expectations, every case; a soft
 * failure for each disagreement. */
static void check_engine(engine_kind_t kind)
{
    static const char *const count_name[2] = {"free spells", "jam spells"};
    static const char *const sum_name[2] = {"free lengths summed", "jam lengths summed"};
    static const char *const mean_name[2] = {"free pooled mean", "jam pooled mean"};
    unsigned ci, k;
    for (ci = 0; ci < N_CASES; ci++) {
        const sl_expect_t *x = exact(ci);
        const runs_t *r;
        unsigned n = cases_[ci].R;
        bool ok = true;
        if (!x)
            return;
        r = runs(kind, ci);
        for (k = 0; k < 2u; k++) {
            ok &= sample_within(ut_out(), count_name[k], r->c[k] / n, x->count[k],
                                mean_se(r->c[k], r->c2[k], n), SIGMAS, 1e-12);
            ok &= sample_within(ut_out(), sum_name[k], r->s[k] / n, x->sum[k],
                                mean_se(r->s[k], r->s2[k], n), SIGMAS, 1e-12);
            ok &= sample_within(ut_out(), mean_name[k], spellstat_mean(&r->pooled[k], 1.0),
                                x->sum[k] / x->count[k], pooled_se(r, k, n), SIGMAS, 1e-12);
        }
        ok &= sample_within(ut_out(), "jam_mcs", r->j / n, x->jam_mcs, mean_se(r->j, r->j2, n),
                            SIGMAS, 1e-12);
        if (!ok) {
            show_case(kind, ci);
            UT_FAIL_SOFT("the spells' means disagree with the exact chain's");
        }
    }
}

UT_TEST(the_exact_spell_law_keeps_its_mass_and_one_mcs_completes_no_spell)
{
    unsigned ci, k;
    for (ci = 0; ci < N_CASES; ci++) {
        const sl_expect_t *x = exact(ci);
        sl_expect_t one, one_first;
        UT_CHECK(x != NULL);
        UT_CHECK(fabs(x[0].mass - 1) < 1e-12 && fabs(x[1].mass - 1) < 1e-12);
        UT_CHECK(fabs(x[0].jam_mcs - x[1].jam_mcs) < 1e-9 && x[0].jam_mcs < cases_[ci].W);
        for (k = 0; k < 2u; k++)
            /* Every spell lasts at least one MCS; the first one's end is a
             * change of state the counted spells do not include. */
            UT_CHECK(x[0].sum[k] >= x[0].count[k] && x[1].count[k] > x[0].count[k]);
        /* One MCS: a change at t = 1 ends the first spell, never counted. */
        UT_CHECK(space_of(ci));
        sl_window(&led, (int)N_PARTICLES, 1, false, &one);
        sl_window(&led, (int)N_PARTICLES, 1, true, &one_first);
        for (k = 0; k < 2u; k++) {
            UT_CHECK(one.count[k] == 0 && one.sum[k] == 0);
            UT_CHECK(one_first.sum[k] == one_first.count[k]);
        }
        UT_CHECK(one_first.count[0] > 0 && one_first.count[1] > 0);
    }
}

UT_TEST(the_sequential_engine_s_spells_have_the_exact_chain_s_expectations)
{
    check_engine(ENGINE_SEQUENTIAL);
}

UT_TEST(the_rejection_free_engine_s_spells_have_the_exact_chain_s_expectations)
{
    check_engine(ENGINE_RFREE);
}

UT_TEST(counting_the_first_spell_would_move_the_means_by_more_than_8_errors)
{
    unsigned ci, k;
    for (ci = 0; ci < N_CASES; ci++) {
        const sl_expect_t *x = exact(ci);
        const runs_t *r;
        unsigned n = cases_[ci].R;
        UT_CHECK(x != NULL);
        r = runs(ENGINE_SEQUENTIAL, ci);
        for (k = 0; k < 2u; k++) {
            double se = mean_se(r->c[k], r->c2[k], n);
            /* A window holds a few spells of each state. */
            UT_CHECK(x[0].count[k] > 0.4);
            UT_CHECK(x[1].count[k] - x[0].count[k] > SENSITIVE * se);
        }
        UT_CHECK(fabs(x[1].sum[0] / x[1].count[0] - x[0].sum[0] / x[0].count[0]) >
                 SENSITIVE * pooled_se(r, 0, n));
    }
}

static const ut_case_t cases[] = {
    UT_CASE(the_exact_spell_law_keeps_its_mass_and_one_mcs_completes_no_spell),
    UT_CASE(the_sequential_engine_s_spells_have_the_exact_chain_s_expectations),
    UT_CASE(the_rejection_free_engine_s_spells_have_the_exact_chain_s_expectations),
    UT_CASE(counting_the_first_spell_would_move_the_means_by_more_than_8_errors),
};
UT_SUITE(suite_spell_chain, "spell_chain", cases);
