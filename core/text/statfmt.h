/* statfmt.h - the console's other stats formats (docs/protocol.md): csv
 * rows under a header, the label:value pairs of the Arduino IDE's Serial
 * Plotter, for the SCA and for the Langevin model, and the SCA's live
 * space-time view. The text format is report.h's and langevin.h's own lines;
 * checksums are cksum.h's business.
 *
 * Every value has the digits of the text lines, so a csv row or a plot line
 * holds the same digits as the text line of the same interval; a plot line
 * scales J by 1000 and v by 100 (labels Jx1000, vx100) so that a plotter
 * draws every value on one axis:
 *   SCA       t,J,v,S,n         200,0.1000,0.9360,2.80,4.9
 *             end row           end,0.075000,0.766333,2.7855,5.170
 *             plot              Jx1000:100.0 vx100:93.60 S:2.80 n:4.9
 *             view              ..>>X<<...<. t=200 J=0.1000 S=2.80 n=4.9
 *   Langevin  t,n,J             2000,52.31,0.0217
 *             end row           end,52.284631,0.021744
 *             plot              n:52.31 Jx1000:21.7
 * A row or plot line covers the MCS (steps) since the previous one, exactly
 * like report_line and langevin_report_line, and shares their interval state.
 */
#ifndef STATFMT_H
#define STATFMT_H

#include <stdbool.h>
#include "reduced/langevin.h"
#include "sca/lattice.h"
#include "text/observables.h"
#include "text/report.h"

/* The csv header line. */
void statfmt_sca_header(const aj_out_t *o);
void statfmt_langevin_header(const aj_out_t *o);

/* One csv row (plot = false) or plot line (plot = true) for the interval
 * since the last one, ending in "\n". */
void statfmt_sca_line(report_t *r, const sca_t *s, const aj_out_t *o, bool plot);
void statfmt_langevin_line(langevin_report_t *r, const langevin_t *s, const aj_out_t *o, bool plot);

/* The csv end row: the whole run, in the header's order (without t). */
void statfmt_sca_end(const sca_t *s, const aj_out_t *o);
void statfmt_langevin_end(const langevin_t *s, const aj_out_t *o);

/* The view line: one character per column of the lattice as it is now,
 * then " t=.. J=.. S=.. n=.." for the interval since the last line (the text
 * line's values, without v), ending in "\n". A column's character is its
 * state (lattice.h, the paper's Fig. 5): '.' empty, '>' rightward particles
 * only, '<' leftward only, 'X' both. A lattice wider than cols shows
 * g = ceil(L / cols) columns per character (the last one the rest), each the
 * union of their states: 'X' when the group holds particles of both
 * directions. With color, an ANSI SGR sequence before each change of state
 * paints the background as Fig. 5 colours it: ESC[41m red for rightward
 * only, ESC[44m blue for leftward only, ESC[42m green for both, ESC[49m (the
 * terminal's own background) for empty, and after the last character when
 * that is not empty. */
void statfmt_sca_view(report_t *r, const sca_t *s, const aj_out_t *o, unsigned cols, bool color);

/* The picture alone, without the line end: what statfmt_sca_view prints first. */
void statfmt_view_cells(const aj_out_t *o, const lattice_t *lat, unsigned cols, bool color);

#endif
