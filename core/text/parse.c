/* parse.c - decimal text to exact fixed point. */
#include "text/parse.h"
#include "base/aj_err.h"
#include "base/u64.h"

#define KEEP_DIGITS 19 /* the mantissa keeps 19 digits: below 1e18 it takes one more */
#define EXP_CAP 100000L                  /* exponents beyond this are all alike */

static bool is_digit(char c)
{
    return c >= '0' && c <= '9';
}

int parse_fixed(const char *s, unsigned scale, uint64_t max, bool whole, uint64_t *out)
{
    uint64_t mant = 0;
    long exp10 = (long)scale, e = 0;
    unsigned digits = 0; /* mant's, without leading zeros: mant < 10^digits */
    unsigned next = 0; /* the first digit below the mantissa's last one */
    bool more = false; /* a nonzero digit below `next` */
    bool neg = false, any = false, point = false, eneg = false, edig = false;
    bool dropped = false; /* digits beyond 19 were seen */

    if (!s || scale > 18)
        return AJ_ERR_ARG;
    if (*s == '-') {
        neg = true;
        s++;
    }
    for (; is_digit(*s) || *s == '.'; s++) {
        unsigned d;
        if (*s == '.') {
            if (point)
                return AJ_ERR_SYNTAX;
            point = true;
            continue;
        }
        any = true;
        d = (unsigned)(*s - '0');
        if (digits < KEEP_DIGITS) {
            if (digits || d)
                digits++;
            u64_mul_add(&mant, 10u, d);
            if (point)
                exp10--;
        } else {
            if (!point)
                exp10++;
            if (!dropped)
                next = d;
            else if (d != 0)
                more = true;
            dropped = true;
        }
    }
    if (!any)
        return AJ_ERR_SYNTAX;
    if (*s == 'e' || *s == 'E') {
        s++;
        if (*s == '+' || *s == '-')
            eneg = *s++ == '-';
        for (; is_digit(*s); s++) {
            edig = true;
            if (e < EXP_CAP)
                e = e * 10 + (*s - '0');
        }
        if (!edig)
            return AJ_ERR_SYNTAX;
    }
    if (*s != '\0')
        return AJ_ERR_SYNTAX;
    exp10 += eneg ? -e : e;

    if (digits == 0) {
        *out = 0; /* zero, also "-0" and "0e999", is never out of range */
        return AJ_OK;
    }
    if (neg)
        return AJ_ERR_RANGE;
    if (exp10 > 0 && dropped)
        return AJ_ERR_RANGE; /* more than 19 digits before the point: >= 1e19 */
    for (; exp10 > 0; exp10--)
        if (u64_mul_add(&mant, 10u, 0))
            return AJ_ERR_RANGE;
    for (; exp10 < 0; exp10++) {
        more = more || next != 0;
        if (digits == 0) { /* what is left is below a tenth of the last place */
            next = 0;
            break;
        }
        digits--;
        next = u64_div(&mant, 10u);
    }
    if (next || more) {
        if (whole)
            return AJ_ERR_NOT_INT;
        more = true; /* x is above mant */
    }
    /* The range is x's, before the rounding: above max when mant is, or
     * when mant is max and digits below it are not all 0. */
    if (mant + more > max)
        return AJ_ERR_RANGE;
    if (next >= 5)
        u64_mul_add(&mant, 1u, 1u);
    *out = mant;
    return AJ_OK;
}

int parse_u64(const char *s, uint64_t max, uint64_t *out)
{
    return parse_fixed(s, 0, max, true, out);
}

int parse_prob(const char *s, prob_t *out)
{
    uint64_t v;
    int err = parse_fixed(s, 9, 1000000000u, false, &v);
    if (err)
        return err == AJ_ERR_RANGE ? AJ_ERR_PROB : err;
    *out = parse_prob_of_e9(v);
    return AJ_OK;
}

prob_t parse_prob_of_e9(uint64_t v)
{
    return (prob_t)((v * RNG_PROB_ONE + 500000000u) / 1000000000u);
}

uint64_t parse_prob_e9(prob_t p)
{
    return ((uint64_t)p * 1000000000u + RNG_PROB_ONE / 2u) / RNG_PROB_ONE;
}
