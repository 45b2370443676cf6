/* statfmt.c - csv rows, plot pairs and view lines. */
#include "text/statfmt.h"
#include "base/aj_config.h"

static const char end_word[] ANTJAM_ROM = "end";

/* Before a value: "," in csv; " " and "name:" in a plot line (none before
 * the first). */
static void sep(const aj_out_t *o, bool plot, const observables_t *t, bool first)
{
    if (!plot) {
        if (!first)
            fmt_char(o, ',');
        return;
    }
    if (!first)
        fmt_char(o, ' ');
    observables_name(o, t, false);
    fmt_char(o, ':');
}

/* "t" and the brief names of a table's line observables, comma-separated. */
static void header(const aj_out_t *o, const observables_t *table, unsigned n)
{
    unsigned i;
    fmt_char(o, 't');
    for (i = 0; i < n; i++)
        if (observables_in_lines(&table[i])) {
            fmt_char(o, ',');
            observables_name(o, &table[i], false);
        }
    fmt_char(o, '\n');
}

/* The line observables of counts c, with the decimals of a line or of the
 * end line. */
static void sca_values(const aj_out_t *o, const sca_counts_t *c, unsigned N, bool plot,
                       bool end, bool first)
{
    unsigned i;
    for (i = 0; i < OBSERVABLES_SCA_COUNT; i++) {
        const observables_t *t = &observables_sca[i];
        aj_ratio_t v;
        if (!observables_in_lines(t))
            continue;
        observables_sca_ratio(i, c, N, &v);
        sep(o, plot, t, first);
        fmt_ratio(o, v.num, v.den, observables_decimals(t, end));
        first = false;
    }
    fmt_char(o, '\n');
}

void statfmt_sca_header(const aj_out_t *o)
{
    header(o, observables_sca, OBSERVABLES_SCA_COUNT);
}

void statfmt_sca_line(report_t *r, const sca_t *s, const aj_out_t *o, bool plot)
{
    sca_counts_t d;
    report_interval(r, s, &d);
    if (!plot)
        fmt_u64(o, s->t);
    sca_values(o, &d, s->p.N, plot, false, plot);
}

void statfmt_sca_end(const sca_t *s, const aj_out_t *o)
{
    fmt_str_rom(o, end_word);
    sca_values(o, &s->c, s->p.N, false, true, false);
}

static void langevin_values(const aj_out_t *o, const reduced_model_t *m, fx_t n, bool plot, bool end,
                       bool first)
{
    sep(o, plot, &observables_langevin[OBSERVABLES_LANGEVIN_N], first);
    fx_fmt(o, n, observables_decimals(&observables_langevin[OBSERVABLES_LANGEVIN_N], end));
    sep(o, plot, &observables_langevin[OBSERVABLES_LANGEVIN_J], false);
    fx_fmt(o, reduced_flux(m, n), observables_decimals(&observables_langevin[OBSERVABLES_LANGEVIN_J], end));
    fmt_char(o, '\n');
}

void statfmt_langevin_header(const aj_out_t *o)
{
    header(o, observables_langevin, OBSERVABLES_LANGEVIN_COUNT);
}
void statfmt_langevin_line(langevin_report_t *r, const langevin_t *s, const aj_out_t *o, bool plot)
{
    fx_t n = langevin_report_interval(r, s);
    if (!plot)
        fmt_u64(o, s->t);
    langevin_values(o, &s->m, n, plot, false, plot);
}

void statfmt_langevin_end(const langevin_t *s, const aj_out_t *o)
{
    fmt_str_rom(o, end_word);
    langevin_values(o, &s->m, langevin_n_bar(s), false, true, false);
}

/* ---- the view ---------------------------------------------------------------- */

/* By column state (lattice_col_t): the character, and the digit of its SGR
 * background colour ESC[4<digit>m (9: the terminal's own background). */
static const char view_char[4] ANTJAM_ROM = {'.', '>', '<', 'X'};
static const char view_sgr[4] ANTJAM_ROM = {'9', '1', '4', '2'};
static const char sgr_start[] ANTJAM_ROM = "\033[4";

static void sgr(const aj_out_t *o, unsigned state)
{
    fmt_str_rom(o, sgr_start);
    fmt_char(o, (char)ANTJAM_ROM_READ_U8(&view_sgr[state]));
    fmt_char(o, 'm');
}

void statfmt_view_cells(const aj_out_t *o, const lattice_t *lat, unsigned cols, bool color)
{
    unsigned L = lat->L, g = 1, x = 0, shown = 0;
    while (g * cols < L)
        g++;
    while (x < L) {
        unsigned state = 0, k;
        for (k = 0; k < g && x < L; k++, x++)
            state |= (unsigned)lattice_column(lat, (int)x);
        if (color && state != shown) {
            sgr(o, state);
            shown = state;
        }
        fmt_char(o, (char)ANTJAM_ROM_READ_U8(&view_char[state]));
    }
    if (shown)
        sgr(o, 0);
}

void statfmt_sca_view(report_t *r, const sca_t *s, const aj_out_t *o, unsigned cols, bool color)
{
    statfmt_view_cells(o, &s->lat, cols, color);
    fmt_char(o, ' ');
    report_line_fields(r, s, o, ~(1u << OBSERVABLES_V));
}
