/* unit.h - antjam's test harness: small, freestanding, the same on the host
 * and on the boards. A test is a void function whose name says the rule it
 * checks; a failed check prints "file:line: test_name: what failed" and ends
 * that test. The run ends with the line "N passed, N failed".
 */
#ifndef UNIT_H
#define UNIT_H

#include <stdbool.h>
#include <stdint.h>
#include "text/fmt.h"

/* Strings the harness prints (test names, file names, failed expressions)
 * live in flash on AVR, where RAM is 2 KiB and literals would be copied into
 * it: UT_ROM_STR places one there, and the runner reads it back byte by byte
 * (UT_ROM_BYTE).
 * Elsewhere they are ordinary strings. */
#ifdef __AVR__
#include <avr/pgmspace.h>
#define UT_ROM_STR(s) (__extension__({ static const char ut_s_[] PROGMEM = (s); &ut_s_[0]; }))
#define UT_ROM_ATTR PROGMEM
#define UT_ROM_BYTE(p) ((char)pgm_read_byte(p))
#else
#define UT_ROM_STR(s) (s)
#define UT_ROM_ATTR
#define UT_ROM_BYTE(p) (*(p))
#endif

typedef struct {
    const char *name;
    void (*fn)(void);
} ut_case_t;

typedef struct {
    const char *name; /* a UT_ROM_STR string */
    const ut_case_t *cases;
    unsigned n;
} ut_suite_t;

/* Define a test: UT_TEST(name_that_states_the_rule) { ... }, and list it in
 * its suite's table with UT_CASE(name). */
#define UT_TEST(fn)                                              \
    static const char fn##_ut_name_[] UT_ROM_ATTR = #fn;         \
    static void fn(void)
#define UT_CASE(fn) {fn##_ut_name_, fn}
/* A suite: the test table `cases` under `name`; test_<name>.c defines
 * suite_<name>. A build runs the suite of every such file it links (the
 * Makefile's SUITES, tests/harness/suites.c), and which it links is decided in the
 * Makefile alone: tests/unit/ on every board, tests/host/ on the host only,
 * and a board's BOARD_TEST_EXCLUDE (docs/testing.md). */
#define UT_SUITE(var, name, cases)                                  \
    static const char var##_ut_name_[] UT_ROM_ATTR = name;            \
    const ut_suite_t var = {var##_ut_name_, cases, sizeof(cases) / sizeof(cases[0])}

/* Record a failure of the running test (the UT_ macros call these; the
 * strings are UT_ROM_STR strings). */
void ut_fail(const char *file, int line, const char *what);
void ut_fail_u64(const char *file, int line, const char *what, uint64_t got, uint64_t want);
void ut_fail_i64(const char *file, int line, const char *what, int64_t got, int64_t want);
/* true once the running test has failed (for checks inside helpers). */
bool ut_failed(void);

/* Out of line, so that each check costs a call, not a comparison of 64-bit
 * values inlined (that matters on AVR): true when the check holds. */
bool ut_eq_u64(const char *file, int line, const char *what, uint64_t got, uint64_t want);
bool ut_eq_i64(const char *file, int line, const char *what, int64_t got, int64_t want);
/* got and want (both in RAM) the same text; on a failure both are printed. */
bool ut_eq_str(const char *file, int line, const char *what, const char *got, const char *want);

/* Fail the running test with a message (a string literal) and end it. */
#define UT_FAIL(msg)                                          \
    do {                                                      \
        ut_fail(UT_ROM_STR(__FILE__), __LINE__, UT_ROM_STR(msg)); \
        return;                                               \
    } while (0)

/* The same, for use inside helpers that go on (check UT_RETURN_IF_FAILED). */
#define UT_FAIL_SOFT(msg) ut_fail(UT_ROM_STR(__FILE__), __LINE__, UT_ROM_STR(msg))

#define UT_CHECK(c)                                                   \
    do {                                                              \
        if (!(c)) {                                                   \
            ut_fail(UT_ROM_STR(__FILE__), __LINE__, UT_ROM_STR(#c));  \
            return;                                                   \
        }                                                             \
    } while (0)

/* got == want by eq (ut_eq_u64, ut_eq_i64, ut_eq_str), what the expression
 * as written (stringified by the check itself, before its names expand). */
#define UT_EQ_BY_(eq, what, got, want)                                      \
    do {                                                                    \
        if (!eq(UT_ROM_STR(__FILE__), __LINE__, UT_ROM_STR(what), got, want)) \
            return;                                                         \
    } while (0)

#define UT_EQ(got, want) UT_EQ_BY_(ut_eq_u64, #got " == " #want, (uint64_t)(got), (uint64_t)(want))
#define UT_EQ_INT(got, want) UT_EQ_BY_(ut_eq_i64, #got " == " #want, (int64_t)(got), (int64_t)(want))
#define UT_EQ_STR(got, want) UT_EQ_BY_(ut_eq_str, #got " == " #want, (got), (want))

/* Stop the running test if a helper it called has already failed. */
#define UT_RETURN_IF_FAILED() \
    do {                      \
        if (ut_failed())      \
            return;           \
    } while (0)

/* Run every suite, or only the tests
 * whose suite or test name contains filter (NULL: all). Prints failures and the
 * closing line to o; returns the number of failed tests. */
unsigned ut_run(const ut_suite_t *const *suites, unsigned nsuites, const aj_out_t *o,
                const char *filter);

/* The output the running tests print extra detail to (valid during ut_run). */
const aj_out_t *ut_out(void);

#endif
