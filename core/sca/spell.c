/* spell.c - the hysteresis rule of free flow and the jam, and its spells. */
#include "sca/spell.h"

bool spell_rule_ok(const spell_rule_t *r)
{
    if (r->up_den < 1u || r->up_den > SPELL_DEN_MAX || r->down_den < 1u ||
        r->down_den > SPELL_DEN_MAX)
        return false;
    /* 0 < down < up <= 1: down_num / down_den < up_num / up_den. */
    return r->down_num > 0u && r->up_num <= r->up_den &&
           (uint32_t)r->down_num * r->up_den < (uint32_t)r->up_num * r->down_den;
}

bool spell_next(const spell_rule_t *r, bool jam, uint64_t n, uint64_t N)
{
    if (n * r->up_den >= N * r->up_num)
        return true;
    if (n * r->down_den < N * r->down_num)
        return false;
    return jam;
}

void spell_init(spell_t *s, const spell_rule_t *r)
{
    /* field by field: a struct assignment may become a memcpy call */
    s->rule.up_num = r->up_num;
    s->rule.up_den = r->up_den;
    s->rule.down_num = r->down_num;
    s->rule.down_den = r->down_den;
    s->start = 0;
    s->jam = false;
    s->begun = false;
    s->counted = false;
}

spell_kind_t spell_feed(spell_t *s, uint64_t t, uint64_t n, uint64_t N, uint64_t *len)
{
    bool was = s->jam, counted = s->counted;
    if (!s->begun) {
        s->jam = spell_next(&s->rule, false, n, N);
        s->start = t;
        s->begun = true;
        return SPELL_NONE;
    }
    s->jam = spell_next(&s->rule, was, n, N);
    if (s->jam == was)
        return SPELL_NONE;
    *len = t - s->start;
    s->start = t;
    s->counted = true;
    if (!counted)
        return SPELL_NONE;
    return was ? SPELL_JAM : SPELL_FREE;
}
