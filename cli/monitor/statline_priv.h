/* statline_priv.h - what the protocol parser's two files share (statline.c:
 * checksummed lines, replies, the banner; statline_plot.c: plot lines): the
 * form of a key and of a value, and the verdict for a line that is neither.
 * Not for the parser's users, who see statline.h alone.
 */
#ifndef STATLINE_PRIV_H
#define STATLINE_PRIV_H

#include <stddef.h>
#include "monitor/statline.h"

/* A key: one or more of A-Z, a-z, 0-9 and _. */
int statline_key_ok(const char *s);
/* A value as fmt_ratio prints it: digits with an optional fraction, or "inf". */
int statline_decimal_ok(const char *s);
/* Whether two of the n keys are the same. */
int statline_duplicate(const char *const *key, unsigned n);
/* A header of n keys (tok, pointers into out->buf of len bytes) kept in st
 * for the rows that follow, and out as that header: a csv header, or with
 * plot a plot header. */
statline_kind_t statline_keep_header(statline_state_t *st, statline_line_t *out, size_t len,
                                     char **tok, unsigned n, int plot);
/* out as STATLINE_OTHER, with no fields. */
statline_kind_t statline_reject(statline_line_t *out);

/* out->buf[0 .. len-1] (printable, no checksum) as a plot line or, when
 * after_running (the line before was "OK running"), a plot header; else
 * STATLINE_OTHER. */
statline_kind_t statline_plot(statline_state_t *st, statline_line_t *out, size_t len,
                              int after_running);

#endif
