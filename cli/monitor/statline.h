/* statline.h - one received line of the antjam serial protocol (docs/protocol.md,
 * versions 1 and 2), classified and checked: stats records (text key=value, csv
 * rows, or the fields of a view line after its picture), plot lines,
 * the end-of-run line, the csv header, the banner, replies, echoed commands, and
 * lines whose checksum fails: version 2's "*hhhh" CRC-16 (core/text/cksum.h), or
 * version 1's "*hh" XOR for a board whose banner says protocol=1. Owns
 * statline_kind_t, statline_line_t and statline_state_t.
 *
 * No allocation, no I/O, no floating point: the parser copies the line into a
 * caller-placed statline_line_t and keeps every number as its decimal text, so that
 * whatever bytes arrive it reads and writes only inside the two structs (it has
 * a libFuzzer target, tests/fuzz/fuzz_statline.c). A line is accepted only when
 * its checksum holds and every field has the documented form; nothing is
 * guessed or repaired.
 */
#ifndef STATLINE_H
#define STATLINE_H

#include <stddef.h>

/* The longest line kept, line end excluded. A board's longest line (a view
 * line in colour, with a colour change at each of its 64 characters) is
 * under 450 bytes; a longer one is not a protocol line. */
#define STATLINE_MAX_LINE 511
/* The protocol version read until a banner names one: the one this antjam's
 * console speaks (CONSOLE_PROTOCOL in core/console/console.h). */
#define STATLINE_PROTOCOL 2
/* The most fields (or csv columns) in one line. */
#define STATLINE_MAX_FIELDS 16

typedef enum {
    STATLINE_BLANK,   /* an empty line */
    STATLINE_RECORD,  /* a stats line, "t=...", a csv row or a view line, checksum good */
    STATLINE_END,     /* the end-of-run line, "end ..." or a csv "end,..." row, checksum good */
    STATLINE_HEADER,  /* a csv header "t,...", checksum good */
    STATLINE_BANNER,  /* "antjam <version> key=value ..." */
    STATLINE_OK,      /* "OK" or "OK <word>" */
    STATLINE_ERR,     /* "ERR <code> <message>" */
    STATLINE_ECHO,    /* the prompt "> " and whatever follows it (a typed command) */
    STATLINE_BAD_SUM, /* ends in the checksum's form ("*hhhh", version 1: "*hh", in
                   uppercase hex digits) with a value that does not match */
    STATLINE_PLOT,    /* a plot line, which has no checksum: label:value pairs
                   ("J:0.1000 v:0.9360 S:2.80 n:4.9"), or bare values under a
                   plot header */
    STATLINE_PLOT_HEADER, /* labels alone ("J v S n"), as the first line after
                   "OK running": the names of the plot lines' values */
    STATLINE_OTHER    /* anything else: malformed, too long, unprintable, a csv row
                   without its header */
} statline_kind_t;

/* A parsed line. key[i] and val[i] are NUL-terminated; they point into buf,
 * except the keys of csv rows, which point into the statline_state_t's header: use
 * them before the next statline_parse with that state. */
typedef struct {
    statline_kind_t kind;
    /* STATLINE_RECORD, STATLINE_END, STATLINE_HEADER, STATLINE_BANNER, STATLINE_PLOT,
     * STATLINE_PLOT_HEADER: the fields. A record's first key is "t" with a
     * whole number; an end line's fields follow the word "end" (for a csv end
     * row: every column but t); a header has keys only (val[i] is ""); the
     * banner's first field is version=<version>; a plot line's keys are its
     * labels, whatever they are (it has no t unless a label says t). */
    unsigned n;
    const char *key[STATLINE_MAX_FIELDS];
    const char *val[STATLINE_MAX_FIELDS];
    /* STATLINE_OK: the word after "OK" ("" for none); STATLINE_ERR: the message; STATLINE_ECHO:
     * the text after the prompt. "" for the other kinds. */
    const char *text;
    /* STATLINE_ERR: the error code. */
    unsigned code;
    char buf[STATLINE_MAX_LINE + 1];
} statline_line_t;

/* What a stream of lines has said so far: the protocol version of its last
 * banner, and the csv or plot header of the current run. A header lasts until
 * the run's end line (a plot header: its OK done or OK stopped, plot format
 * having no end line) or a new banner (a reset board). */
typedef struct {
    /* How the checksum is read: 2 (STATLINE_PROTOCOL, until a banner says
     * otherwise), 1 after a banner with protocol=1, 0 after a banner with a
     * version this parser does not know (then no line is taken for data). A
     * banner without a protocol field leaves it as it is. */
    unsigned proto;
    unsigned ncols;                    /* 0: no header */
    unsigned char plot_hdr;            /* the header is a plot header: its rows are bare values */
    unsigned char after_running;       /* the last line was "OK running": a plot header may come */
    unsigned short col[STATLINE_MAX_FIELDS]; /* where each column's name starts in hdr */
    char hdr[STATLINE_MAX_LINE + 1];         /* the names, NUL-separated */
} statline_state_t;

/* A fresh stream, read as version STATLINE_PROTOCOL. */
void statline_init(statline_state_t *st);

/* The XOR of n bytes: version 1's checksum. */
unsigned statline_xor(const char *s, size_t n);

/* Classify line[0 .. len-1] (the line end already removed; any bytes at all)
 * into *out, updating *st on a header, an end line, a banner, "OK running" and
 * the OK that ends a plot run. Returns out->kind. */
statline_kind_t statline_parse(statline_state_t *st, const char *line, size_t len, statline_line_t *out);

/* The value of field `key` in a record or end line, or NULL. */
const char *statline_field(const statline_line_t *l, const char *key);

#endif
