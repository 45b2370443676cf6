/* csvline.h - one line of a CSV file the host program reads back (a drift
 * table, a leaving run): cut at its commas into fields in place, and a
 * field as a number. No quoting: antjam's own CSV has none. Owns
 * csvline_t.
 */
#ifndef CSVLINE_H
#define CSVLINE_H

#include <stdbool.h>

#define CSVLINE_LEN 4096
#define CSVLINE_FIELDS 64u
#define CSVLINE_FIELDS_TEXT "64"

typedef struct {
    char buf[CSVLINE_LEN];     /* the line, its commas and line end cut to '\0' */
    char *f[CSVLINE_FIELDS];   /* the fields, into buf */
    unsigned nf;               /* how many */
} csvline_t;

/* Cut l->buf at its commas (and its line end) into fields; false when there
 * are more than CSVLINE_FIELDS. */
bool csvline_split(csvline_t *l);

/* A copy of text up to its line end into l->buf, then cut; false when it is
 * CSVLINE_LEN characters or longer, or has more than CSVLINE_FIELDS fields. */
bool csvline_copy(csvline_t *l, const char *text);

/* A whole field as a finite double: no blank before it, nothing after. */
bool csvline_number(const char *s, double *v);

#endif
