/* suites.h - every test suite, in the order they run. */
#ifndef SUITES_H
#define SUITES_H

#include "unit.h"

extern const ut_suite_t suite_rng;
extern const ut_suite_t suite_fmt;
extern const ut_suite_t suite_parse;
extern const ut_suite_t suite_lattice;
extern const ut_suite_t suite_cluster;
extern const ut_suite_t suite_sca_rules;
extern const ut_suite_t suite_sca_runs;
extern const ut_suite_t suite_sca_pheromone;
extern const ut_suite_t suite_observables;
extern const ut_suite_t suite_report;
extern const ut_suite_t suite_rfree;
extern const ut_suite_t suite_invariants;
extern const ut_suite_t suite_console;
extern const ut_suite_t suite_console_set;
extern const ut_suite_t suite_console_run;
extern const ut_suite_t suite_console_view;
extern const ut_suite_t suite_differential;
extern const ut_suite_t suite_statistics;
extern const ut_suite_t suite_fixmath;
extern const ut_suite_t suite_normal;
extern const ut_suite_t suite_reduced;
extern const ut_suite_t suite_langevin;
extern const ut_suite_t suite_fixmath_libm;
extern const ut_suite_t suite_normal_stats;
extern const ut_suite_t suite_reduced_host;
extern const ut_suite_t suite_langevin_stats;
extern const ut_suite_t suite_fit;
extern const ut_suite_t suite_errbar;
extern const ut_suite_t suite_statline;
extern const ut_suite_t suite_options;
extern const ut_suite_t suite_exact_chain;
extern const ut_suite_t suite_exact_sequential;
extern const ut_suite_t suite_exact_reference;
extern const ut_suite_t suite_exact_rfree;
extern const ut_suite_t suite_engine_equiv;
extern const ut_suite_t suite_multispin;
extern const ut_suite_t suite_multispin_exact;
extern const ut_suite_t suite_multispin_stats;

extern const ut_suite_t *const all_suites[];
extern const unsigned all_suites_n;

#endif
