/* spellopt.c - --up and --down, fractions of N. */
#include <string.h>
#include "base/aj_err.h"
#include "spellopt.h"
#include "text/parse.h"

/* SPELL_DEN_MAX as a message prints it. */
#define DEN_MAX_TEXT "10000"
typedef char spellopt_den_max_text[SPELL_DEN_MAX == 10000u ? 1 : -1];

static unsigned gcd(unsigned a, unsigned b)
{
    while (b) {
        unsigned t = a % b;
        a = b;
        b = t;
    }
    return a;
}

/* One fraction, 0 < x <= 1, reduced. */
static int fraction(const cli_args_t *a, const char *name, uint16_t *num, uint16_t *den)
{
    const char *text = cli_text(a, name), *slash = strchr(text, '/');
    uint64_t p, q = 10000u;
    unsigned g;
    if (slash) {
        char part[CLI_ITEM_MAX];
        size_t len = (size_t)(slash - text);
        if (len >= sizeof part)
            return cli_fail(a, name, "a fraction a/b or a decimal (got '%s')", text);
        memcpy(part, text, len);
        part[len] = '\0';
        if (parse_u64(part, SPELL_DEN_MAX, &p) != AJ_OK ||
            parse_u64(slash + 1, SPELL_DEN_MAX, &q) != AJ_OK || q == 0)
            return cli_fail(a, name, "a fraction a/b of whole numbers, b 1 .. " DEN_MAX_TEXT
                                     " (got '%s')", text);
    } else if (parse_fixed(text, 4, 10000u, true, &p) != AJ_OK) {
        return cli_fail(a, name, "a fraction a/b or a decimal of at most 4 places in (0, 1] "
                                 "(got '%s')", text);
    }
    if (p == 0 || p > q)
        return cli_fail(a, name, "a fraction of N above 0 and at most 1 (got '%s')", text);
    g = gcd((unsigned)p, (unsigned)q);
    *num = (uint16_t)(p / g);
    *den = (uint16_t)(q / g);
    return AJ_OK;
}

int spellopt_parse(const cli_args_t *a, spell_rule_t *r)
{
    int err;
    if ((err = fraction(a, "up", &r->up_num, &r->up_den)) ||
        (err = fraction(a, "down", &r->down_num, &r->down_den)))
        return err;
    if (!spell_rule_ok(r))
        return cli_fail(a, "down", "must be below --up (got '%s' and --up '%s')",
                        cli_text(a, "down"), cli_text(a, "up"));
    return AJ_OK;
}

void spellopt_put(const aj_out_t *o, unsigned num, unsigned den)
{
    fmt_u64(o, num);
    if (den != 1u) {
        fmt_char(o, '/');
        fmt_u64(o, den);
    }
}
