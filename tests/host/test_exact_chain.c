/* test_exact_chain.c - every engine runs the Markov chain of docs/model.md
 * section 1, checked exactly on lattices small enough to enumerate (host only:
 * doubles, libm, and some 10^7 updates).
 *
 * On L = 2, 3 and 4 a state is each cell's occupancy, its particle's
 * direction and its pheromone: 6 values per cell. On L <= 3 every particle
 * is in the one run of columns, so L = 4 is where a cluster can split and a
 * leaving event can happen. The
 * one-update transition law is built here straight from docs/model.md (pick a
 * cell with chance 1/(2L); the first free candidate in the priority order;
 * move with chance Q or q by the target's pheromone, deposit, turn at the
 * ends, count flux and leaving events; then evaporation at the picked cell if
 * it is empty), with the probabilities the engines use (prob_t / 2^31), and
 * the exact law of the state after k updates is propagated from the start:
 * the `random` initial condition's law (N distinct cells uniformly, each
 * direction with chance 1/2, no pheromone) or a fixed state written into the
 * engine's lattice.
 *
 * Each engine (sequential, naive reference, rejection-free) then runs many
 * independent times (one seed per run) for k updates, some through whole
 * MCS first (the snapshots must not change the state, and a rejection-free
 * skip must stop at every MCS boundary), some in pieces: one suite per
 * engine, test_exact_sequential.c, test_exact_reference.c and
 * test_exact_rfree.c, through chain_runs.h and chain_agree.h. The histogram
 * of the final states is compared with the exact law by Pearson's
 * chi-square: cells expecting fewer than 5 runs are pooled into one (with
 * the smallest of the others until it expects 5), and the test fails when
 * the upper-tail p-value of X^2 with (bins - 1) degrees of freedom is below
 * 1e-6: X^2 above about df + 4.75 sqrt(2 df) + 15 (182 for df = 100, 1227
 * for df = 1000). A state the chain cannot reach fails at once. The mean
 * counts of moves, flux events and leaving events, and of n(t) and S(t)
 * summed over the snapshots, must lie within 5 standard errors (from the
 * runs' spread) of their exact expectations.
 *
 * This suite checks the exact laws themselves and the chi-square tail.
 * The seeds are fixed, so a pass is reproducible.
 */
#include <math.h>
#include <stddef.h>
#include "chain_agree.h"
#include "chain_runs.h"
#include "chi2_tail.h"
#include "exact_chain.h"
#include "unit.h"

UT_TEST(the_exact_law_keeps_its_mass_and_the_particle_number)
{
    unsigned ci;
    for (ci = 0; ci < CHAIN_N_CFGS; ci++) {
        const chain_cfg_t *g = &chain_cfgs[ci];
        const kept_t *k = chain_exact(ci);
        double mass = 0;
        uint32_t i;
        UT_CHECK(k != NULL);
        for (i = k->first; i < k->first + k->n; i++) {
            ch_state_t t;
            ch_from_index(&t, g->L, chain_pool_key[i]);
            UT_EQ(ch_particles_of(&t), g->N);
            mass += chain_pool_p[i];
        }
        UT_CHECK(fabs(mass - 1) < 1e-12);
    }
}

UT_TEST(leaving_events_happen_on_L_4_so_the_counts_are_tested)
{
    unsigned ci;
    double most = 0;
    for (ci = 0; ci < CHAIN_N_CFGS; ci++) {
        const kept_t *k = chain_exact(ci);
        UT_CHECK(k != NULL);
        if (chain_cfgs[ci].L <= 3)
            UT_CHECK(k->e.leaving == 0);
        else if (k->e.leaving > most)
            most = k->e.leaving;
    }
    UT_CHECK(most > 0.05);
}

/* The chi-square tail in closed form: erfc(sqrt(x / 2)) for df = 1, and
 * the sum of e^(-x/2) (x/2)^j / j! over j < df / 2 for an even df. */
static double chi2_upper_closed(double x, unsigned df)
{
    double sum = 0;
    unsigned j;
    if (df == 1)
        return erfc(sqrt(x / 2));
    for (j = 0; j < df / 2; j++)
        sum += exp(-x / 2 + j * log(x / 2) - lgamma(j + 1.0));
    return sum;
}

UT_TEST(the_chi_square_tail_agrees_with_its_closed_forms)
{
    static const unsigned dfs[] = {1, 2, 10, 100, 1000, 4000};
    unsigned i, j;
    for (i = 0; i < sizeof dfs / sizeof dfs[0]; i++)
        for (j = 0; j < 8; j++) {
            /* From well below the mean to past the 1e-6 quantile. */
            double x = dfs[i] * (0.5 + 0.25 * j) + 6.0 * j, want = chi2_upper_closed(x, dfs[i]);
            UT_CHECK(fabs(chi2_upper(x, dfs[i]) - want) <= 1e-9 * want + 1e-13);
        }
}

static const ut_case_t cases[] = {
    UT_CASE(the_exact_law_keeps_its_mass_and_the_particle_number),
    UT_CASE(leaving_events_happen_on_L_4_so_the_counts_are_tested),
    UT_CASE(the_chi_square_tail_agrees_with_its_closed_forms),
};
UT_SUITE(suite_exact_chain, "exact_chain", cases);
