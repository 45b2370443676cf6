/* observables.h - every observable antjam prints, one table per model: its
 * names and its decimals in each format. Every printer walks these tables
 * (report.h's stats line and summary, statfmt.h's csv rows and plot lines,
 * langevin.h's lines, the host's CSV and JSON), so a name or a number of
 * decimals is written once, here. How each SCA observable is derived from
 * the counters is sca_J and friends (sca.h, beside the counters), indexed
 * by the same order in observables_sca_ratio.
 *
 * The formats (docs/protocol.md):
 *   stats line    t=1000 J=0.0712 v=0.9311 S=2.43 n=3.1        brief, dec_line
 *   summary       end mcs=.. J=0.071234 .. n_bar=3.120 ..       full, dec_end
 *   csv           t,J,v,S,n / 200,0.1000,... / end,0.075000,... brief, both
 *   plot          J:0.1000 v:0.9360 S:2.80 n:4.9                brief, dec_line
 * An observable with an empty brief name (T_leaving) is in the summary only.
 */
#ifndef OBSERVABLES_H
#define OBSERVABLES_H

#include <stdbool.h>
#include <stdint.h>
#include "base/aj_config.h"
#include "text/fmt.h"
#include "sca/sca.h"

typedef struct {
    char brief[2];    /* in stats lines, csv and plot lines ("": not there) */
    char full[10];    /* in summaries, and the host's CSV and JSON */
    uint8_t dec_line; /* decimals in a stats line, a csv row, a plot line */
    uint8_t dec_end;  /* decimals in a summary and a csv end row */
} observables_t;

/* The SCA's, in the order every format prints them. */
enum { OBSERVABLES_J, OBSERVABLES_V, OBSERVABLES_S, OBSERVABLES_N, OBSERVABLES_T, OBSERVABLES_SCA_COUNT };
extern const observables_t observables_sca[OBSERVABLES_SCA_COUNT];

/* The Langevin model's: n (the PBC size) and J (its flux). */
enum { OBSERVABLES_LANGEVIN_N, OBSERVABLES_LANGEVIN_J, OBSERVABLES_LANGEVIN_COUNT };
extern const observables_t observables_langevin[OBSERVABLES_LANGEVIN_COUNT];

/* The table's fields (the tables live in ANTJAM_ROM: flash on AVR). */
static inline unsigned observables_decimals(const observables_t *t, bool end)
{
    return ANTJAM_ROM_READ_U8(end ? &t->dec_end : &t->dec_line);
}
static inline bool observables_in_lines(const observables_t *t)
{
    return ANTJAM_ROM_READ_U8(&t->brief[0]) != '\0';
}
static inline void observables_name(const aj_out_t *o, const observables_t *t, bool full)
{
    fmt_str_rom(o, full ? t->full : t->brief);
}

/* SCA observable `which` (OBSERVABLES_J ..) of the counters c of a window with N
 * particles, by sca_J and friends. */
void observables_sca_ratio(unsigned which, const sca_counts_t *c, unsigned N, aj_ratio_t *r);

#endif
