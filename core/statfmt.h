/* statfmt.h - the console's other two stats formats (docs/protocol.md):
 * csv rows under a header, and the label:value pairs of the Arduino IDE's
 * Serial Plotter, for the SCA and for the Langevin model. The text format is
 * report.h's and langevin.h's own lines; checksums are cksum.h's business.
 *
 * Every value has the decimals of the text lines, so a csv row holds the same
 * digits as the text line of the same interval:
 *   SCA       t,J,v,S,n         200,0.1000,0.9360,2.80,4.9
 *             end row           end,0.075000,0.766333,2.7855,5.170
 *             plot              J:0.1000 v:0.9360 S:2.80 n:4.9
 *   Langevin  t,n,J             2000,52.31,0.0217
 *             end row           end,52.284631,0.021744
 *             plot              n:52.31 J:0.0217
 * A row or plot line covers the MCS (steps) since the previous one, exactly
 * like report_line and lgv_report_line, and shares their interval state.
 */
#ifndef STATFMT_H
#define STATFMT_H

#include <stdbool.h>
#include "langevin.h"
#include "observables.h"
#include "report.h"

/* The csv header line. */
void statfmt_sca_header(const aj_out_t *o);
void statfmt_lgv_header(const aj_out_t *o);

/* One csv row (plot = false) or plot line (plot = true) for the interval
 * since the last one, ending in "\n". */
void statfmt_sca_line(report_t *r, const sca_t *s, const aj_out_t *o, bool plot);
void statfmt_lgv_line(lgv_report_t *r, const lgv_t *s, const aj_out_t *o, bool plot);

/* The csv end row: the whole run, in the header's order (without t). */
void statfmt_sca_end(const sca_t *s, const aj_out_t *o);
void statfmt_lgv_end(const lgv_t *s, const aj_out_t *o);

#endif
