/* suites.c - the list of suites the runners walk. Host-only suites (and the
 * files behind them, HOST_ONLY_TEST_SRC in the Makefile) are left out of a
 * board build (ANTJAM_BOARD). */
#include "suites.h"

const ut_suite_t *const all_suites[] = {
    &suite_rng,
    &suite_fmt,
    &suite_parse,
    &suite_lattice,
    &suite_cluster,
    &suite_sca_rules,
    &suite_sca_runs,
    &suite_sca_pheromone,
    &suite_observables,
    &suite_report,
#ifndef ANTJAM_NO_RFREE
    &suite_rfree,
#endif
    &suite_invariants,
    &suite_console,
    &suite_console_set,
    &suite_console_run,
    &suite_console_view,
    &suite_fixmath,
    &suite_normal,
    &suite_reduced,
    &suite_langevin,
#ifndef ANTJAM_BOARD
    &suite_differential,
    &suite_statistics,
    &suite_fixmath_libm,
    &suite_normal_stats,
    &suite_reduced_host,
    &suite_langevin_stats,
    &suite_fit,
    &suite_errbar,
    &suite_statline,
    &suite_options,
    &suite_exact_chain,
    &suite_exact_sequential,
    &suite_exact_reference,
    &suite_exact_rfree,
    &suite_engine_equiv,
    &suite_multispin,
    &suite_multispin_exact,
    &suite_multispin_stats,
#endif
};
const unsigned all_suites_n = sizeof all_suites / sizeof all_suites[0];
