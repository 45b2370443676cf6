/* report.h - the SCA's stats line and summary as text, and the observables
 * derived from its counters. Owns report_t.
 *
 * A stats line covers the MCS since the previous line (report_t remembers the
 * counters then), so a jam forming or dissolving shows as it happens:
 *   t=1000 J=0.0712 v=0.9311 S=2.43 n=3.1
 * t: MCS since the start; J: flux events per MCS; v: moves per particle per MCS;
 * S: mean cluster size in columns; n: mean particles in the PBC.
 * The summary covers the whole measurement window, with the raw counts:
 *   end mcs=10000 J=0.071234 v=0.931100 S=2.4312 n_bar=3.12 T_leaving=12.5 ...
 * Every number is an exact ratio of integers rounded half up (fmt.h), so the
 * host and every board print the same bytes. Names and decimals come from
 * observables.h's table.
 */
#ifndef REPORT_H
#define REPORT_H

#include "text/fmt.h"
#include "text/observables.h"
#include "sca/sca.h"

/* The counters a stats line's observables need (J, v, S, n: not the
 * leaving events or the cluster sums), at the previous stats line. */
typedef struct {
    uint64_t mcs, moves, flux_events, n_sum, s_sum;
} report_t;

/* Start counting intervals from the counters as they are now. */
void report_start(report_t *r, const sca_t *s);

/* The counters since the previous stats line into d (the ones a stats line
 * needs; the others 0), and start the next interval from now: what each
 * format's stats line does first (report_line, statfmt.h's rows). */
void report_interval(report_t *r, const sca_t *s, sca_counts_t *d);

/* Print one stats line (ending in "\n") for the MCS since the last one. */
void report_line(report_t *r, const sca_t *s, const aj_out_t *o);

/* The same line with only the observables whose bit (1u << OBSERVABLES_J, ...) is
 * set in fields: the view format's t, J, S and n (statfmt.h). */
void report_line_fields(report_t *r, const sca_t *s, const aj_out_t *o, unsigned fields);

/* Print the summary line of the window (ending in "\n"). */
void report_summary(const sca_t *s, const aj_out_t *o);

#endif
