/* report.c - stats lines and summaries from the SCA's counters. */
#include "report.h"

/* " name=value" for observable `which` of the counters c. */
static void field(const aj_out_t *o, unsigned which, const sca_counts_t *c, unsigned N, bool end)
{
    const obs_t *t = &obs_sca[which];
    aj_ratio_t v;
    obs_sca_ratio(which, c, N, &v);
    fmt_char(o, ' ');
    obs_name(o, t, end);
    fmt_char(o, '=');
    fmt_ratio(o, v.num, v.den, obs_decimals(t, end));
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

void report_line_fields(report_t *r, const sca_t *s, const aj_out_t *o, unsigned fields)
{
    sca_counts_t d;
    unsigned i;
    sca_counts_diff(&d, &s->c, &r->last);
    sca_counts_copy(&r->last, &s->c);
    fmt_str(o, "t=");
    fmt_u64(o, s->t);
    for (i = 0; i < OBS_SCA_COUNT; i++)
        if (obs_in_lines(&obs_sca[i]) && (fields >> i & 1u))
            field(o, i, &d, s->p.N, false);
    fmt_char(o, '\n');
}

void report_line(report_t *r, const sca_t *s, const aj_out_t *o)
{
    report_line_fields(r, s, o, ~0u);
}

void report_summary(const sca_t *s, const aj_out_t *o)
{
    unsigned i;
    fmt_str(o, "end");
    count(o, "mcs", s->c.mcs);
    for (i = 0; i < OBS_SCA_COUNT; i++)
        field(o, i, &s->c, s->p.N, true);
    count(o, "flux_events", s->c.flux_events);
    count(o, "moves", s->c.moves);
    count(o, "leaving_events", s->c.leaving_events);
    fmt_char(o, '\n');
}
