/* report.c - stats lines and summaries from the SCA's counters. */
#include "report.h"

static void ratio(aj_ratio_t *r, uint64_t num, uint64_t den)
{
    r->num = num;
    r->den = den;
}

void sca_J(const sca_counts_t *c, aj_ratio_t *r)
{
    ratio(r, c->flux_events, c->mcs);
}

void sca_v(const sca_counts_t *c, unsigned N, aj_ratio_t *r)
{
    ratio(r, c->moves, c->mcs * N);
}

void sca_S(const sca_counts_t *c, aj_ratio_t *r)
{
    ratio(r, c->s_sum, c->mcs << SCA_S_FRAC_BITS);
}

void sca_n_bar(const sca_counts_t *c, aj_ratio_t *r)
{
    ratio(r, c->n_sum, c->mcs);
}

void sca_T_leaving(const sca_counts_t *c, aj_ratio_t *r)
{
    ratio(r, c->mcs, c->leaving_events);
}

/* " name=value" for one observable of the counters c. */
enum { OBS_J, OBS_V, OBS_S, OBS_N, OBS_T };
static void field(const aj_out_t *o, const char *name, int which, const sca_counts_t *c,
                  unsigned N, unsigned decimals)
{
    aj_ratio_t v;
    switch (which) {
    case OBS_J: sca_J(c, &v); break;
    case OBS_V: sca_v(c, N, &v); break;
    case OBS_S: sca_S(c, &v); break;
    case OBS_N: sca_n_bar(c, &v); break;
    default: sca_T_leaving(c, &v); break;
    }
    fmt_char(o, ' ');
    fmt_str(o, name);
    fmt_char(o, '=');
    fmt_ratio(o, v.num, v.den, decimals);
}
static void count(const aj_out_t *o, const char *name, uint64_t v)
{
    fmt_char(o, ' ');
    fmt_str(o, name);
    fmt_char(o, '=');
    fmt_u64(o, v);
}

void report_start(report_t *r, const sca_t *s)
{
    sca_counts_copy(&r->last, &s->c);
}

void report_line(report_t *r, const sca_t *s, const aj_out_t *o)
{
    sca_counts_t d;
    sca_counts_diff(&d, &s->c, &r->last);
    sca_counts_copy(&r->last, &s->c);
    fmt_str(o, "t=");
    fmt_u64(o, s->t);
    field(o, "J", OBS_J, &d, s->p.N, 4);
    field(o, "v", OBS_V, &d, s->p.N, 4);
    field(o, "S", OBS_S, &d, s->p.N, 2);
    field(o, "n", OBS_N, &d, s->p.N, 1);
    fmt_char(o, '\n');
}

void report_summary(const sca_t *s, const aj_out_t *o)
{
    fmt_str(o, "end");
    count(o, "mcs", s->c.mcs);
    field(o, "J", OBS_J, &s->c, s->p.N, 6);
    field(o, "v", OBS_V, &s->c, s->p.N, 6);
    field(o, "S", OBS_S, &s->c, s->p.N, 4);
    field(o, "n_bar", OBS_N, &s->c, s->p.N, 3);
    field(o, "T_leaving", OBS_T, &s->c, s->p.N, 3);
    count(o, "flux_events", s->c.flux_events);
    count(o, "moves", s->c.moves);
    count(o, "leaving_events", s->c.leaving_events);
    fmt_char(o, '\n');
}
