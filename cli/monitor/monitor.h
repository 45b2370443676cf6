/* monitor.h - antjam monitor's state (cmd_monitor.c opens the line and sends
 * the commands), its input side (monitor_in.c: bytes to lines, each acted on)
 * and its output side (monitor_out.c: the records as text, as CSV, and the
 * live view on a terminal). Owns monitor_state_t and monitor_t.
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
/* "> " at the start of a line is the idle board's prompt only when nothing
 * follows it for this long: what a board said before the port was opened
 * waits in the line's buffer, and there "> " starts every echoed command. */
#define MONITOR_QUIET_MS 100
#define MONITOR_MAX_SEND 32
/* J values the sparkline remembers (it shows as many as the terminal fits). */
#define MONITOR_SPARK 64

/* Where a monitor is (docs/protocol.md, "Recording a run"). One that sends
 * commands starts in MONITOR_PROMPT and takes records only in
 * MONITOR_RUNNING, after its own run's OK running; one that only listens
 * starts in MONITOR_RUNNING and takes whatever run the line carries. */
typedef enum {
    MONITOR_PROMPT,  /* waiting for the idle board's prompt; empty lines ask for it */
    MONITOR_SENT,    /* commands sent one at a time, each waiting for its OK or ERR */
    MONITOR_RUNNING, /* its run's records taken, until the end line */
    MONITOR_ENDED,   /* the end line, or every set-up command answered: exit 0 */
    MONITOR_FAILED   /* said on stderr why: exit 1 */
} monitor_state_t;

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
    unsigned long stale; /* data lines (and bad ones) before the own run began */
    int proto_warned; /* said once that the banner's protocol is not one read here */
    /* where it is, and the commands */
    monitor_state_t state;
    int listen;            /* no commands: any run on the line is taken */
    const char *send[MONITOR_MAX_SEND];
    unsigned nsend, next;  /* next: the command sent or to send */
    int at_prompt;         /* the line so far is "> ": maybe the idle prompt */
    int64_t last_rx;       /* when the last bytes came */
    int64_t nudge_at;      /* when to send the next empty line in MONITOR_PROMPT */
    int64_t prompt_deadline;
    int awaiting;          /* send[next] is sent, its OK or ERR not yet come */
    int missed;            /* a command got no reply within MONITOR_REPLY_MS */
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
} monitor_t;

/* Bytes from the line (monitor_in.c): lines made of them and acted on, until
 * the state is MONITOR_ENDED or MONITOR_FAILED. */
void monitor_feed(monitor_t *m, const char *p, size_t n);
/* MONITOR_ENDED. */
void monitor_end(monitor_t *m);
/* MONITOR_FAILED, after "antjam monitor: " and the printf-style message (and
 * a line end) on stderr; no message for fmt NULL. */
void monitor_fail(monitor_t *m, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* send[next] is done with, answered or not: the next one may go; after the
 * last, set-up commands alone (no run started) end the monitor. */
void monitor_next(monitor_t *m);
/* The exit status of a monitor that has ended or failed. */
int monitor_status(const monitor_t *m);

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
