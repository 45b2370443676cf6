/* monitor.h - antjam monitor's state (cmd_monitor.c opens the line and sends
 * the commands), its input side (monitor_in.c: bytes to lines, each acted on)
 * and its output side (monitor_out.c: the records as text, as CSV, and the
 * live view on a terminal). Owns monitor_t.
 */
#ifndef MONITOR_H
#define MONITOR_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <termios.h>
#include "monitor/statline.h"

/* How long a command may wait for its OK or ERR. A board replies between two
 * MCS; the slowest (the uno under simavr) takes well under a second for one. */
#define MONITOR_REPLY_MS 5000
/* Before the first --send, the board's prompt is awaited: opening a real
 * Uno's port resets it, and its bootloader takes what arrives in the first
 * second or so. An empty line asks an idle board for its banner and prompt
 * again (one that had sent them before the port was open): the first after
 * MONITOR_NUDGE_FIRST_MS, then one every MONITOR_NUDGE_MS, until MONITOR_PROMPT_MS,
 * after which the commands go anyway. */
#define MONITOR_NUDGE_FIRST_MS 250
#define MONITOR_NUDGE_MS 1000
#define MONITOR_PROMPT_MS 10000
#define MONITOR_MAX_SEND 32
/* J values the sparkline remembers (it shows as many as the terminal fits). */
#define MONITOR_SPARK 64

typedef struct {
    const char *dev;
    int fd;
    int tty_saved;
    struct termios saved;
    /* the line being received */
    char buf[STATLINE_MAX_LINE + 1];
    size_t len; /* STATLINE_MAX_LINE + 1: too long, the rest is dropped */
    int cr;     /* the last byte was CR: an LF right after it ends nothing */
    int crlf;   /* a CR LF pair has come: this line's lines end in CR LF */
    int cut;    /* the line being received follows a CR or LF that came alone
                   on a CR LF line: a byte turned into a line end cut a line
                   there, and this is the rest of it */
    statline_state_t st;
    statline_line_t line;
    unsigned long accepted, bad, other;
    int proto_warned; /* said once that the banner's protocol is not one read here */
    /* commands */
    const char *send[MONITOR_MAX_SEND];
    unsigned nsend, next;
    int prompted;          /* the board's prompt has come: commands may go */
    int64_t nudge_at;      /* when to send the next empty line while it has not */
    int64_t prompt_deadline;
    int awaiting;
    int64_t reply_deadline;
    /* output */
    FILE *csv;
    const char *csv_path;
    char csv_hdr[STATLINE_MAX_LINE + 1]; /* the CSV's header line, "" until the first record */
    int csv_warned;
    int live;
    int live_open; /* the live line is on the screen, without its line end */
    char last[STATLINE_MAX_LINE + 1]; /* the latest record as text, for the live view */
    double spark[MONITOR_SPARK];
    unsigned nspark;
    /* the end */
    int done;
    int status;
} monitor_t;

/* Bytes from the line (monitor_in.c): lines made of them and acted on, until
 * the end line, an ERR or the end of the commands sets done. */
void monitor_feed(monitor_t *m, const char *p, size_t n);
/* The run is over, with this exit status. */
void monitor_finish(monitor_t *m, int status);

/* "key=value key=value" from field `from` on, the form antjam sca prints. */
void monitor_fields_text(const statline_line_t *l, unsigned from, char *out, size_t size);

/* The live view, one line redrawn in place: the latest values, a sparkline of
 * J scaled to the range it shows, the bad-line count. */
void monitor_live_draw(monitor_t *m);

/* End the live line, so that what follows starts on a line of its own. */
void monitor_live_close(monitor_t *m);

/* A record into the live view (its values, J into the sparkline), redrawn. */
void monitor_live_record(monitor_t *m, const statline_line_t *l);

/* A record as a CSV row under the header of the first; a record with other
 * fields is not written (one warning on stderr). */
void monitor_csv_record(monitor_t *m, const statline_line_t *l);

#endif
