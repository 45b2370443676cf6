/* statfmt.c - csv rows and plot pairs. */
#include "statfmt.h"
#include "aj_config.h"

static const char end_word[] ANTJAM_ROM = "end";

/* Before a value: "," in csv; " " and "name:" in a plot line (none before
 * the first). */
static void sep(const aj_out_t *o, bool plot, const obs_t *t, bool first)
{
    if (!plot) {
        if (!first)
            fmt_char(o, ',');
        return;
    }
    if (!first)
        fmt_char(o, ' ');
    obs_name(o, t, false);
    fmt_char(o, ':');
}

/* "t" and the brief names of a table's line observables, comma-separated. */
static void header(const aj_out_t *o, const obs_t *table, unsigned n)
{
    unsigned i;
    fmt_char(o, 't');
    for (i = 0; i < n; i++)
        if (obs_in_lines(&table[i])) {
            fmt_char(o, ',');
            obs_name(o, &table[i], false);
        }
    fmt_char(o, '\n');
}

/* The line observables of counts c, with the decimals of a line or of the
 * end line. */
static void sca_values(const aj_out_t *o, const sca_counts_t *c, unsigned N, bool plot,
                       bool end, bool first)
{
    unsigned i;
    for (i = 0; i < OBS_SCA_COUNT; i++) {
        const obs_t *t = &obs_sca[i];
        aj_ratio_t v;
        if (!obs_in_lines(t))
            continue;
        obs_sca_ratio(i, c, N, &v);
        sep(o, plot, t, first);
        fmt_ratio(o, v.num, v.den, obs_decimals(t, end));
        first = false;
    }
    fmt_char(o, '\n');
}

void statfmt_sca_header(const aj_out_t *o)
{
    header(o, obs_sca, OBS_SCA_COUNT);
}

void statfmt_sca_line(report_t *r, const sca_t *s, const aj_out_t *o, bool plot)
{
    sca_counts_t d;
    sca_counts_diff(&d, &s->c, &r->last);
    sca_counts_copy(&r->last, &s->c);
    if (!plot)
        fmt_u64(o, s->t);
    sca_values(o, &d, s->p.N, plot, false, plot);
}

void statfmt_sca_end(const sca_t *s, const aj_out_t *o)
{
    fmt_str_rom(o, end_word);
    sca_values(o, &s->c, s->p.N, false, true, false);
}

static void lgv_values(const aj_out_t *o, const reduced_model_t *m, fx_t n, bool plot, bool end,
                       bool first)
{
    sep(o, plot, &obs_lgv[OBS_LGV_N], first);
    fx_fmt(o, n, obs_decimals(&obs_lgv[OBS_LGV_N], end));
    sep(o, plot, &obs_lgv[OBS_LGV_J], false);
    fx_fmt(o, reduced_flux(m, n), obs_decimals(&obs_lgv[OBS_LGV_J], end));
    fmt_char(o, '\n');
}

void statfmt_lgv_header(const aj_out_t *o)
{
    header(o, obs_lgv, OBS_LGV_COUNT);
}
void statfmt_lgv_line(lgv_report_t *r, const lgv_t *s, const aj_out_t *o, bool plot)
{
    fx_t n = lgv_report_interval(r, s);
    if (!plot)
        fmt_u64(o, s->t);
    lgv_values(o, &s->m, n, plot, false, plot);
}

void statfmt_lgv_end(const lgv_t *s, const aj_out_t *o)
{
    fmt_str_rom(o, end_word);
    lgv_values(o, &s->m, lgv_n_bar(s), false, true, false);
}
