/* statfmt.c - csv rows, plot pairs and view lines. */
#include "text/statfmt.h"
#include "base/aj_config.h"
#include "base/u64.h"

static const char end_word[] ANTJAM_ROM = "end";

/* The powers of ten that a plot line scales the SCA's line observables by,
 * so that one axis shows them all: J (0 .. 0.3 flux events per MCS) per
 * 1000 MCS, v (0 .. 1) per 100 particles, S and n as they are. The
 * Langevin model's J the same. */
static const uint8_t plot_pow[OBSERVABLES_SCA_COUNT] ANTJAM_ROM = {3, 2, 0, 0, 0};
#define PLOT_POW_LANGEVIN_J 3u

/* Before a value: "," in csv; " " and "name:" in a plot line (none before
 * the first), where a value scaled by 10^k has "x1" and k zeros after its
 * name ("Jx1000:") and *num is multiplied by 10^k. Returns the decimals
 * the value gives up for it: k in a plot line, else 0. */
static unsigned sep(const aj_out_t *o, bool plot, const observables_t *t, bool first, unsigned k,
                    uint64_t *num)
{
    unsigned z;
    if (!plot) {
        if (!first)
            fmt_char(o, ',');
        return 0;
    }
    if (!first)
        fmt_char(o, ' ');
    observables_name(o, t, false);
    if (k) {
        fmt_char(o, 'x');
        fmt_char(o, '1');
    }
    for (z = k; z; z--) {
        fmt_char(o, '0');
        u64_mul_add(num, 10u, 0u);
    }
    fmt_char(o, ':');
    return k;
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
    unsigned i, k;
    for (i = 0; i < OBSERVABLES_SCA_COUNT; i++) {
        const observables_t *t = &observables_sca[i];
        aj_ratio_t v;
        if (!observables_in_lines(t))
            continue;
        observables_sca_ratio(i, c, N, &v);
        k = sep(o, plot, t, first, ANTJAM_ROM_READ_U8(&plot_pow[i]), &v.num);
        fmt_ratio(o, v.num, v.den, observables_decimals(t, end) - k);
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
    const observables_t *t = &observables_langevin[OBSERVABLES_LANGEVIN_N];
    fx_t j = reduced_flux(m, n);
    unsigned k;
    sep(o, plot, t, first, 0, 0);
    fx_fmt(o, n, observables_decimals(t, end));
    t = &observables_langevin[OBSERVABLES_LANGEVIN_J];
    k = sep(o, plot, t, false, PLOT_POW_LANGEVIN_J, (uint64_t *)(void *)&j);
    fx_fmt(o, j, observables_decimals(t, end) - k);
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
