/* spellstat.c - the spells of one state, summed. */
#include <math.h>
#include "spellstat.h"

void spellstat_clear(spellstat_t *s)
{
    s->count = s->sum = 0;
    s->sum2.hi = s->sum2.lo = 0;
}

void spellstat_add(spellstat_t *s, uint64_t len)
{
    fx_u128_t sq;
    fx_umul128(len, len, &sq);
    fx_u128_add(&s->sum2, &s->sum2, &sq);
    s->sum += len;
    s->count++;
}

void spellstat_merge(spellstat_t *s, const spellstat_t *t)
{
    fx_u128_add(&s->sum2, &s->sum2, &t->sum2);
    s->sum += t->sum;
    s->count += t->count;
}

double spellstat_mean(const spellstat_t *s, double unit)
{
    return s->count ? (double)s->sum / (double)s->count * unit : NAN;
}

double spellstat_err(const spellstat_t *s, double unit)
{
    fx_u128_t a, b, sq;
    double n = (double)s->count, d;
    if (s->count < 2u)
        return NAN;
    if (s->sum >> 42) {
        double mean = (double)s->sum / n;
        d = ldexp((double)s->sum2.hi, 64) + (double)s->sum2.lo - n * mean * mean;
        return sqrt(d > 0 ? d / (n - 1) / n : 0) * unit;
    }
    /* n sum2 - sum^2 = n (n - 1) var, exactly: n <= sum (a spell lasts a
     * step or more) and sum2 <= sum^2, so n sum2 <= sum^3 < 2^126 */
    fx_umul128(s->count, s->sum2.lo, &a);
    fx_umul128(s->count, s->sum2.hi, &b);
    b.hi = b.lo;
    b.lo = 0;
    fx_u128_add(&a, &a, &b);
    fx_umul128(s->sum, s->sum, &sq);
    fx_u128_sub(&a, &a, &sq);
    d = ldexp((double)a.hi, 64) + (double)a.lo;
    return sqrt(d / (n * (n - 1)) / n) * unit;
}
