/* test_exact_reference.c - the naive reference engine (tests/host/lib/ref_engine.h),
 * by single updates and by whole MCS and the rest, has after k updates of
 * each configuration of chain_runs.h the exact law of docs/model.md section 1
 * (host only: doubles, libm, and some 10^7 updates per test). The method is
 * in test_exact_chain.c's header, the comparison in chain_agree.h.
 * The seeds are fixed, so a pass is reproducible.
 */
#include "chain_agree.h"
#include "chain_runs.h"
#include "unit.h"

UT_TEST(the_reference_engine_after_k_updates_has_the_exact_chain_s_law)
{
    chain_check_engine(CHAIN_REF, BY_UPDATES);
}

UT_TEST(the_reference_engine_after_whole_mcs_and_the_rest_has_the_exact_chain_s_law)
{
    chain_check_engine(CHAIN_REF, BY_MCS);
}

static const ut_case_t cases[] = {
    UT_CASE(the_reference_engine_after_k_updates_has_the_exact_chain_s_law),
    UT_CASE(the_reference_engine_after_whole_mcs_and_the_rest_has_the_exact_chain_s_law),
};
UT_SUITE(suite_exact_reference, "exact_reference", cases);
