/* unit.c - the test runner. */
#include "unit.h"

static const aj_out_t *out;
static const char *current;
static bool failed;

const aj_out_t *ut_out(void)
{
    return out;
}

bool ut_failed(void)
{
    return failed;
}

/* Print a UT_ROM_STR string. */
static void put_rom(const char *s)
{
    char c;
    while ((c = UT_ROM_BYTE(s++)) != '\0')
        fmt_char(out, c);
}

static void fail_head(const char *file, int line, const char *what)
{
    failed = true;
    put_rom(file);
    fmt_char(out, ':');
    fmt_u64(out, (uint64_t)line);
    fmt_str(out, ": ");
    put_rom(current);
    fmt_str(out, ": ");
    put_rom(what);
}

void ut_fail(const char *file, int line, const char *what)
{
    fail_head(file, line, what);
    fmt_char(out, '\n');
}

/* v as unsigned, or when sign as the int64_t whose bits it holds (int64_t is
 * two's complement; read through a union, which C99 defines). */
static void put_num(uint64_t v, bool sign)
{
    union {
        uint64_t u;
        int64_t i;
    } n;
    n.u = v;
    if (sign)
        fmt_i64(out, n.i);
    else
        fmt_u64(out, v);
}

static void fail_got_want(const char *file, int line, const char *what, uint64_t got,
                          uint64_t want, bool sign)
{
    fail_head(file, line, what);
    fmt_str(out, " (got ");
    put_num(got, sign);
    fmt_str(out, ", want ");
    put_num(want, sign);
    fmt_str(out, ")\n");
}

void ut_fail_u64(const char *file, int line, const char *what, uint64_t got, uint64_t want)
{
    fail_got_want(file, line, what, got, want, false);
}

void ut_fail_i64(const char *file, int line, const char *what, int64_t got, int64_t want)
{
    fail_got_want(file, line, what, (uint64_t)got, (uint64_t)want, true);
}

bool ut_eq_u64(const char *file, int line, const char *what, uint64_t got, uint64_t want)
{
    if (got == want)
        return true;
    ut_fail_u64(file, line, what, got, want);
    return false;
}

bool ut_eq_i64(const char *file, int line, const char *what, int64_t got, int64_t want)
{
    if (got == want)
        return true;
    ut_fail_i64(file, line, what, got, want);
    return false;
}

bool ut_eq_str(const char *file, int line, const char *what, const char *got, const char *want)
{
    const char *a = got, *b = want;
    while (*a && *a == *b) {
        a++;
        b++;
    }
    if (*a == *b)
        return true;
    fail_head(file, line, what);
    fmt_str(out, " (got \"");
    fmt_str(out, got);
    fmt_str(out, "\", want \"");
    fmt_str(out, want);
    fmt_str(out, "\")\n");
    return false;
}

/* true when the UT_ROM_STR string s contains the RAM string sub. */
static bool contains(const char *s, const char *sub)
{
    const char *a, *b;
    for (; UT_ROM_BYTE(s); s++) {
        for (a = s, b = sub; UT_ROM_BYTE(a) && *b && UT_ROM_BYTE(a) == *b; a++, b++)
            ;
        if (!*b)
            return true;
    }
    return !*sub;
}

unsigned ut_run(const ut_suite_t *const *suites, unsigned nsuites, const aj_out_t *o,
                const char *filter)
{
    unsigned s, i, passed = 0, nfailed = 0;
    out = o;
    for (s = 0; s < nsuites; s++) {
        const ut_suite_t *su = suites[s];
        for (i = 0; i < su->n; i++) {
            const ut_case_t *c = &su->cases[i];
            if (filter && !contains(su->name, filter) && !contains(c->name, filter))
                continue;
            current = c->name;
            failed = false;
            c->fn();
            if (failed)
                nfailed++;
            else
                passed++;
        }
    }
    fmt_u64(o, passed);
    fmt_str(o, " passed, ");
    fmt_u64(o, nfailed);
    fmt_str(o, " failed\n");
    return nfailed;
}
