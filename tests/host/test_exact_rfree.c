/* test_exact_rfree.c - the rejection-free engine (core/sca/rfree.h) has after k
 * updates of each configuration of chain_runs.h the exact law of
 * docs/model.md section 1: by events alone (single calls, whole MCS and the
 * rest, updates in pieces), switching at every MCS boundary, and by its
 * default policy (host only: doubles, libm, and some 10^7 updates per test).
 * The method is in test_exact_chain.c's header, the comparison in
 * chain_agree.h.
 * The seeds are fixed, so a pass is reproducible.
 */
#include "chain_agree.h"
#include "chain_runs.h"
#include "unit.h"

UT_TEST(the_rejection_free_engine_after_k_updates_has_the_exact_chain_s_law)
{
    chain_check_engine(CHAIN_RFREE, BY_UPDATES);
}

UT_TEST(the_rejection_free_engine_after_whole_mcs_and_the_rest_has_the_exact_chain_s_law)
{
    chain_check_engine(CHAIN_RFREE, BY_MCS);
}

UT_TEST(the_rejection_free_engine_with_updates_in_pieces_has_the_exact_chain_s_law)
{
    chain_check_engine(CHAIN_RFREE, BY_PIECES);
}

UT_TEST(the_rejection_free_engine_switching_at_every_mcs_has_the_exact_chain_s_law)
{
    chain_check_engine(CHAIN_RFREE_FLIP, BY_MCS);
}

UT_TEST(the_rejection_free_engine_by_its_default_policy_has_the_exact_chain_s_law)
{
    chain_check_engine(CHAIN_RFREE_AUTO, BY_MCS);
}

static const ut_case_t cases[] = {
    UT_CASE(the_rejection_free_engine_after_k_updates_has_the_exact_chain_s_law),
    UT_CASE(the_rejection_free_engine_after_whole_mcs_and_the_rest_has_the_exact_chain_s_law),
    UT_CASE(the_rejection_free_engine_with_updates_in_pieces_has_the_exact_chain_s_law),
    UT_CASE(the_rejection_free_engine_switching_at_every_mcs_has_the_exact_chain_s_law),
    UT_CASE(the_rejection_free_engine_by_its_default_policy_has_the_exact_chain_s_law),
};
UT_SUITE(suite_exact_rfree, "exact_rfree", cases);
