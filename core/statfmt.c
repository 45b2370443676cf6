/* statfmt.c - csv rows and plot pairs. */
#include "statfmt.h"
#include "aj_config.h"

static const char sca_header[] AJ_ROM = "t,J,v,S,n\n";
static const char lgv_header[] AJ_ROM = "t,n,J\n";
static const char end_word[] AJ_ROM = "end";

/* Before a value: "," in csv; " " and "label:" in a plot line (none before
 * the first). */
static void sep(const aj_out_t *o, bool plot, char label, bool first)
{
    if (!plot) {
        if (!first)
            fmt_char(o, ',');
        return;
    }
    if (!first)
        fmt_char(o, ' ');
    fmt_char(o, label);
    fmt_char(o, ':');
}

/* J v S n of counts c, with the decimals of a line or of the end line. */
static void sca_values(const aj_out_t *o, const sca_counts_t *c, unsigned N, bool plot,
                       bool end, bool first)
{
    aj_ratio_t v;
    sca_J(c, &v);
    sep(o, plot, 'J', first);
    fmt_ratio(o, v.num, v.den, end ? 6 : 4);
    sca_v(c, N, &v);
    sep(o, plot, 'v', false);
    fmt_ratio(o, v.num, v.den, end ? 6 : 4);
    sca_S(c, &v);
    sep(o, plot, 'S', false);
    fmt_ratio(o, v.num, v.den, end ? 4 : 2);
    sca_n_bar(c, &v);
    sep(o, plot, 'n', false);
    fmt_ratio(o, v.num, v.den, end ? 3 : 1);
    fmt_char(o, '\n');
}

void sfmt_sca_header(const aj_out_t *o)
{
    fmt_str_rom(o, sca_header);
}

void sfmt_sca_line(report_t *r, const sca_t *s, const aj_out_t *o, bool plot)
{
    sca_counts_t d;
    sca_counts_diff(&d, &s->c, &r->last);
    sca_counts_copy(&r->last, &s->c);
    if (!plot)
        fmt_u64(o, s->t);
    sca_values(o, &d, s->p.N, plot, false, plot);
}

void sfmt_sca_end(const sca_t *s, const aj_out_t *o)
{
    fmt_str_rom(o, end_word);
    sca_values(o, &s->c, s->p.N, false, true, false);
}

static void lgv_values(const aj_out_t *o, const red_model_t *m, fx_t n, bool plot, bool end,
                       bool first)
{
    sep(o, plot, 'n', first);
    lgv_fmt_fx(o, n, end ? 6 : 2);
    sep(o, plot, 'J', false);
    lgv_fmt_fx(o, red_flux(m, n), end ? 6 : 4);
    fmt_char(o, '\n');
}

void sfmt_lgv_header(const aj_out_t *o)
{
    fmt_str_rom(o, lgv_header);
}

void sfmt_lgv_line(lgv_report_t *r, const lgv_t *s, const aj_out_t *o, bool plot)
{
    fx_t n = lgv_report_interval(r, s);
    if (!plot)
        fmt_u64(o, s->t);
    lgv_values(o, &s->m, n, plot, false, plot);
}

void sfmt_lgv_end(const lgv_t *s, const aj_out_t *o)
{
    fmt_str_rom(o, end_word);
    lgv_values(o, &s->m, lgv_n_bar(s), false, true, false);
}
