/* suites.c - the list of suites the runners walk: suite_<name> of every
 * test_<name>.c the build links, named by the Makefile in UT_SUITES
 * (X(name) X(name) ...). Which files a build links is decided there alone:
 * tests/unit/ on every board, tests/host/ (suites too large or slow for a
 * board) on the host only, and a board's BOARD_TEST_EXCLUDE (suites of
 * features it leaves out). */
#include "suites.h"

#ifndef UT_SUITES
#error "build suites.c with -DUT_SUITES='X(name) ...' (the Makefile's SUITES)"
#endif

#define X(name) extern const ut_suite_t suite_##name;
UT_SUITES
#undef X

#define X(name) &suite_##name,
const ut_suite_t *const all_suites[] = {UT_SUITES};
#undef X
const unsigned all_suites_n = sizeof all_suites / sizeof all_suites[0];
