/* suites.h - the suites a test runner walks (tests/harness/suites.c). */
#ifndef SUITES_H
#define SUITES_H

#include "unit.h"

extern const ut_suite_t *const all_suites[];
extern const unsigned all_suites_n;

#endif
