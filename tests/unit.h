/* unit.h - antjam's test harness: small, freestanding, the same on the host
 * and on the boards. A test is a void function whose name says the rule it
 * checks; a failed check prints "file:line: test_name: what failed" and ends
 * that test. The run ends with the line "N passed, N failed".
 */
#ifndef UNIT_H
#define UNIT_H

#include <stdbool.h>
#include <stdint.h>
#include "fmt.h"

typedef struct {
    const char *name;
    void (*fn)(void);
} ut_case_t;

typedef struct {
    const char *name;
    const ut_case_t *cases;
    unsigned n;
    bool host_only; /* too big or too slow for the smallest boards */
} ut_suite_t;

#define UT_CASE(fn) {#fn, fn}
#define UT_SUITE(var, name, cases, host_only) \
    const ut_suite_t var = {name, cases, sizeof(cases) / sizeof(cases[0]), host_only}

/* Record a failure of the running test (the UT_ macros call these). */
void ut_fail(const char *file, int line, const char *what);
void ut_fail_u64(const char *file, int line, const char *what, uint64_t got, uint64_t want);
void ut_fail_i64(const char *file, int line, const char *what, int64_t got, int64_t want);
/* true once the running test has failed (for checks inside helpers). */
bool ut_failed(void);

#define UT_CHECK(c)                                  \
    do {                                             \
        if (!(c)) {                                  \
            ut_fail(__FILE__, __LINE__, #c);         \
            return;                                  \
        }                                            \
    } while (0)

#define UT_EQ(got, want)                                                              \
    do {                                                                              \
        uint64_t ut_g_ = (uint64_t)(got), ut_w_ = (uint64_t)(want);                   \
        if (ut_g_ != ut_w_) {                                                         \
            ut_fail_u64(__FILE__, __LINE__, #got " == " #want, ut_g_, ut_w_);         \
            return;                                                                   \
        }                                                                             \
    } while (0)

#define UT_EQ_INT(got, want)                                                          \
    do {                                                                              \
        int64_t ut_g_ = (int64_t)(got), ut_w_ = (int64_t)(want);                      \
        if (ut_g_ != ut_w_) {                                                         \
            ut_fail_i64(__FILE__, __LINE__, #got " == " #want, ut_g_, ut_w_);         \
            return;                                                                   \
        }                                                                             \
    } while (0)

/* Stop the running test if a helper it called has already failed. */
#define UT_RETURN_IF_FAILED() \
    do {                      \
        if (ut_failed())      \
            return;           \
    } while (0)

/* Run every suite (host_only ones only when with_host_only), or only the tests
 * whose suite or test name contains filter (NULL: all). Prints failures and the
 * closing line to o; returns the number of failed tests. */
unsigned ut_run(const ut_suite_t *const *suites, unsigned nsuites, const aj_out_t *o,
                const char *filter, bool with_host_only);

/* The output the running tests print extra detail to (valid during ut_run). */
const aj_out_t *ut_out(void);

#endif
