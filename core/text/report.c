/* report.c - stats lines and summaries from the SCA's counters. */
#include "text/report.h"
#include <stddef.h>
#include "base/aj_config.h"
#include "base/aj_util.h"

/* " name=value" for observable `which` of the counters c. */
static void field(const aj_out_t *o, unsigned which, const sca_counts_t *c, unsigned N, bool end)
{
    const observables_t *t = &observables_sca[which];
    aj_ratio_t v;
    observables_sca_ratio(which, c, N, &v);
    fmt_char(o, ' ');
    observables_name(o, t, end);
    fmt_char(o, '=');
    fmt_ratio(o, v.num, v.den, observables_decimals(t, end));
}

static const char s_t[] ANTJAM_ROM = "t=";
static const char s_end[] ANTJAM_ROM = "end";
static const char s_mcs[] ANTJAM_ROM = "mcs";
static const char s_flux[] ANTJAM_ROM = "flux_events";
static const char s_moves[] ANTJAM_ROM = "moves";
static const char s_leaving[] ANTJAM_ROM = "leaving_events";

/* " name=v", name an ANTJAM_ROM string. */
static void count(const aj_out_t *o, const char *name, uint64_t v)
{
    fmt_char(o, ' ');
    fmt_str_rom(o, name);
    fmt_char(o, '=');
    fmt_u64(o, v);
}

/* Both the start and each interval: now into r, and now - r into d when
 * d is not NULL. */
AJ_NOINLINE static void take(uint64_t *last, const uint64_t *now, uint64_t *d)
{
    if (d)
        *d = *now - *last;
    *last = *now;
}

static void mark(report_t *r, const sca_t *s, sca_counts_t *d)
{
    take(&r->mcs, &s->c.mcs, d ? &d->mcs : NULL);
    take(&r->moves, &s->c.moves, d ? &d->moves : NULL);
    take(&r->flux_events, &s->c.flux_events, d ? &d->flux_events : NULL);
    take(&r->n_sum, &s->c.n_sum, d ? &d->n_sum : NULL);
    take(&r->s_sum, &s->c.s_sum, d ? &d->s_sum : NULL);
}

void report_start(report_t *r, const sca_t *s)
{
    mark(r, s, NULL);
}

void report_interval(report_t *r, const sca_t *s, sca_counts_t *d)
{
    d->leaving_events = 0;
#ifndef ANTJAM_NO_RECORD
    d->cluster_sum = d->size_sum = d->joining_events = 0;
#endif
    mark(r, s, d);
}

void report_line_fields(report_t *r, const sca_t *s, const aj_out_t *o, unsigned fields)
{
    sca_counts_t d;
    unsigned i;
    report_interval(r, s, &d);
    fmt_str_rom(o, s_t);
    fmt_u64(o, s->t);
    for (i = 0; i < OBSERVABLES_SCA_COUNT; i++)
        if (observables_in_lines(&observables_sca[i]) && (fields >> i & 1u))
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
    fmt_str_rom(o, s_end);
    count(o, s_mcs, s->c.mcs);
    for (i = 0; i < OBSERVABLES_SCA_COUNT; i++)
        field(o, i, &s->c, s->p.N, true);
    count(o, s_flux, s->c.flux_events);
    count(o, s_moves, s->c.moves);
    count(o, s_leaving, s->c.leaving_events);
    fmt_char(o, '\n');
}
