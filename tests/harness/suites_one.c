/* suites_one.c - a suite list of one, ONLY_SUITE (set with -D), for boards
 * whose flash holds one suite at a time (the uno runs one image per suite). */
#include "suites.h"

#ifndef ONLY_SUITE
#error "build suites_one.c with -DONLY_SUITE=suite_<name>"
#endif

extern const ut_suite_t ONLY_SUITE;
const ut_suite_t *const all_suites[] = {&ONLY_SUITE};
const unsigned all_suites_n = 1;
