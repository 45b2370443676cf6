/* suites.c - the list of suites the runners walk. */
#include "suites.h"

const ut_suite_t *const all_suites[] = {
    &suite_rng,        &suite_fmt,          &suite_parse,
    &suite_lattice,    &suite_cluster,      &suite_sca_rules,
    &suite_observables, &suite_differential, &suite_statistics,
};
const unsigned all_suites_n = sizeof all_suites / sizeof all_suites[0];
