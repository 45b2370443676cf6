/* test_multispin_exact.c - each slot of a multispin word (core/sca/multispin.h)
 * follows the exact law of the model of docs/model.md, section 1, on tiny
 * lattices (host only: doubles, libm, a 270 KB engine state and some 10^7
 * slot-updates).
 *
 * On L = 2 and 3 a state is each cell's occupancy, direction and pheromone;
 * the law of the state after k updates is propagated exactly from the
 * `random` initial condition's law with the one-update transition built here
 * from docs/model.md (pick a cell with chance 1/(2L); the first free
 * candidate inside the lattice; move with chance Q or q by the target's
 * pheromone, deposit, turn at the ends; then evaporation at the picked cell
 * if it is empty with chance f, all as prob_t / 2^31). Each slot of a word
 * (slots at different N, f, Q, q, some unused) is compared, over RUNS
 * independent words (a seed per word for the picks and the draws' bits, and
 * one per slot for its initial condition), with its exact law by Pearson's
 * chi-square: cells expecting fewer than 5 runs are pooled into one (merged
 * with the smallest other cell while it expects fewer than 5); the test fails
 * when X^2 exceeds df + 4.75 sqrt(2 df) + 15, an upper-tail chance below
 * about 1e-6, or when a slot reaches a state of exact chance 0. An unused
 * slot must stay empty.
 * The seeds are fixed, so a pass is reproducible.
 */
#include <math.h>
#include <stdlib.h>
#include "base/aj_err.h"
#include "sca/multispin.h"
#include "text/report.h"
#include "sca/sca.h"
#include "fixture.h"
#include "multispin_slots.h"
#include "unit.h"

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
 * multispin_lattice would clear a whole lattice_t per call). */
static unsigned slot_state(const multispin_t *m, unsigned s, unsigned L)
{
    unsigned st = 0, c;
    for (c = 0; c < 2u * L; c++) {
        unsigned y = c / L, x = c % L, v = 0;
        if (slots_bit(m, LATTICE_OCC, s, y, x)) {
            v |= C_OCC;
            if (slots_bit(m, LATTICE_DIR, s, y, x))
                v |= C_RIGHT;
        }
        if (slots_bit(m, LATTICE_PHE, s, y, x))
            v |= C_PHE;
        st = with_cell(st, c, v);
    }
    return st;
}

#define EX_RUNS 40000u

static void exact_case(unsigned L, unsigned k, unsigned nslots, uint64_t base)
{
    static sca_params_t p[MULTISPIN_SLOTS];
    static const prob_t fs[4] = {0, P_030, ONE, P_001};
    static const prob_t Qs[4][2] = {{P_095, P_025}, {ONE, 0}, {P_050, P_075}, {P_030, ONE}};
    unsigned ns = 1u << (6u * L), s, r, fails = 0;
    uint32_t *codes = malloc(sizeof(uint32_t) * EX_RUNS * MULTISPIN_SLOTS);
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
        if (multispin_init(&multispin_a, (uint16_t)L, rng_derive(base + 1u, r, 0), p, nslots) != AJ_OK) {
            UT_FAIL_SOFT("multispin_init refused the word");
            goto done;
        }
        for (s = 0; s < k; s++)
            multispin_update(&multispin_a);
        for (s = 0; s < MULTISPIN_SLOTS; s++)
            codes[(size_t)r * MULTISPIN_SLOTS + s] = slot_state(&multispin_a, s, L);
    }
    for (s = 0; s < MULTISPIN_SLOTS; s++) {
        double x2 = 0;
        unsigned df = 0, st;
        for (st = 0; st < ns; st++)
            hist[st] = 0;
        for (r = 0; r < EX_RUNS; r++)
            hist[codes[(size_t)r * MULTISPIN_SLOTS + s]]++;
        if (s >= nslots) { /* an unused slot stays empty */
            if (hist[0] != EX_RUNS)
                fails++;
            continue;
        }
        ex_law(L, &p[s], k, law, tmp);
        if (!slots_chi_square(hist, law, ns, EX_RUNS, &x2, &df) ||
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
    exact_case(2, 9, MULTISPIN_SLOTS - 5u, 2026121501u);
}

UT_TEST(each_slot_follows_the_exact_chain_on_L_3_after_k_updates)
{
    exact_case(3, 7, MULTISPIN_SLOTS - 3u, 2026121502u);
}

static const ut_case_t cases[] = {
    UT_CASE(each_slot_follows_the_exact_chain_on_L_2_after_k_updates),
    UT_CASE(each_slot_follows_the_exact_chain_on_L_3_after_k_updates),
};
UT_SUITE(suite_multispin_exact, "multispin_exact", cases);
