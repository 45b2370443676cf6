/* monitor.h - antjam monitor's state (cmd_monitor.c reads the flags and
 * opens the line), what it does in time (monitor_run.c: the prompt awaited,
 * commands sent one at a time, the run it started stopped when it leaves),
 * what it does with each line (monitor_in.c), and what it prints
 * (monitor_out.c: records as text and CSV; monitor_live.c: the live view on
 * a terminal). Owns monitor_state_t and monitor_t.
 */
#ifndef MONITOR_H
#define MONITOR_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <termios.h>
#include "monitor/statline.h"

/* How long a command may wait for its OK or ERR. A board replies between two
 * MCS; the slowest (the uno under simavr) takes well under a second for one.
 * The stop sent on leaving waits as long. */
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
/* Values each sparkline of the live view remembers (it shows as many as the
 * terminal fits), and the most fields it shows (--show). */
#define MONITOR_SPARK 64
#define MONITOR_MAX_SHOW 4

/* Where a monitor is (docs/protocol.md, "Recording a run"). One that sends
 * commands starts in MONITOR_PROMPT and takes records only in
 * MONITOR_RUNNING, after its own run's OK running; one that only listens
 * starts in MONITOR_RUNNING and takes whatever run the line carries. */
typedef enum {
    MONITOR_PROMPT,   /* waiting for the idle board's prompt; empty lines ask for it */
    MONITOR_SENT,     /* commands sent one at a time, each waiting for its OK or ERR */
    MONITOR_RUNNING,  /* its run's records taken, until the end line */
    MONITOR_STOPPING, /* leaving while its run may still go on: stop sent, its reply
                         awaited (MONITOR_REPLY_MS at most); then `then` */
    MONITOR_ENDED,    /* the end line, or every set-up command answered: exit 0 */
    MONITOR_FAILED    /* said on stderr why: exit 1 */
} monitor_state_t;

typedef struct {
    const char *dev;
    int fd;
    int tty_saved;
    struct termios saved;
    int can_send; /* the line is open for writing (there are commands) */
    int gone;     /* the device closed: nothing more can be sent */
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
    monitor_state_t then;  /* in MONITOR_STOPPING: where it goes once stop has its reply */
    int listen;            /* no commands: any run on the line is taken */
    const char *send[MONITOR_MAX_SEND];
    unsigned nsend, next;  /* next: the command sent or to send */
    int at_prompt;         /* the line so far is "> ": maybe the idle prompt */
    int64_t last_rx;       /* when the last bytes came */
    int64_t nudge_at;      /* when to send the next empty line in MONITOR_PROMPT */
    int64_t prompt_deadline;
    /* the command whose reply is awaited: send[next], or one of the monitor's
       own (the show before a run on a terminal, the stop on leaving) */
    int awaiting;
    const char *cmd;
    int own;               /* cmd is the monitor's own: its reply is not the user's */
    int echoed;            /* cmd's echo has come: the next OK or ERR is its reply */
    int missed;            /* a command got no reply within MONITOR_REPLY_MS */
    int64_t reply_deadline;
    int asked_show;        /* the own show before the next run has been sent */
    int stop_sent;         /* in MONITOR_STOPPING */
    /* its run */
    int run_on;     /* a run it started may be going: its run or demo was sent,
                       and no end of that run has been read */
    int format_plot; /* the board's format is plot, as far as its commands say */
    int plot_run;   /* its run is in plot format: no end line, OK done ends it */
    int got_end;    /* in MONITOR_STOPPING: its run's end line was taken */
    int64_t duration_ms, leave_at; /* --duration, and when it is up (0: not yet set) */
    unsigned long N; /* the run's particles (show's N=, the demo's), for the jam state */
    int have_N;
    /* output */
    FILE *csv;
    const char *csv_path;
    char csv_hdr[STATLINE_MAX_LINE + 1]; /* the CSV's header line, "" until the first record */
    int csv_warned;
    /* the live view */
    int live;
    unsigned live_lines; /* lines of the view on the screen, the cursor at the end of the last */
    const char *show[MONITOR_MAX_SHOW]; /* --show: the fields drawn */
    unsigned nshow;
    unsigned long nrec;  /* records taken */
    char t[24];          /* the latest record's t ("" for plot lines, which have none) */
    char val[MONITOR_MAX_SHOW][24];
    double spark[MONITOR_MAX_SHOW][MONITOR_SPARK];
    unsigned nspark;     /* values in each ring (its index, modulo MONITOR_SPARK) */
    int jam;             /* the jam state, by the LED's rule on the records' n */
} monitor_t;

/* The loop (monitor_run.c): reads the line, sends the commands and steps the
 * state as time goes, until MONITOR_ENDED or MONITOR_FAILED; timeout_ms 0
 * waits for ever. SIGINT, SIGTERM and SIGHUP end it (after stopping its
 * run) once monitor_catch_signals has been called. */
void monitor_run(monitor_t *m, int64_t timeout_ms, const char *timeout_text);
void monitor_catch_signals(void);
/* Now, in milliseconds of the monotonic clock. */
int64_t monitor_now_ms(void);

/* Whether command cmd's first word is w ("run", "stop", ...). */
int monitor_word(const char *cmd, const char *w);

/* Bytes from the line (monitor_in.c): lines made of them and acted on, until
 * the state is MONITOR_ENDED or MONITOR_FAILED. */
void monitor_feed(monitor_t *m, const char *p, size_t n);
/* MONITOR_ENDED. */
void monitor_end(monitor_t *m);
/* Leave for `to` (MONITOR_ENDED or MONITOR_FAILED): at once, or first
 * through MONITOR_STOPPING when a run it started may still be going. */
void monitor_leave(monitor_t *m, monitor_state_t to);
/* "antjam monitor: ", the printf-style message and a line end on stderr (no
 * message for fmt NULL), then monitor_leave(MONITOR_FAILED); in
 * MONITOR_STOPPING straight to MONITOR_FAILED. */
void monitor_fail(monitor_t *m, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* send[next] is done with, answered or not: the next one may go; after the
 * last, set-up commands alone (no run started) end the monitor. */
void monitor_next(monitor_t *m);
/* The exit status of a monitor that has ended or failed. */
int monitor_status(const monitor_t *m);

/* "key=value key=value" from field `from` on, the form antjam sca prints. */
void monitor_fields_text(const statline_line_t *l, unsigned from, char *out, size_t size);

/* A record as a CSV row under the header of the first; a record with other
 * fields is not written (one warning on stderr). */
void monitor_csv_record(monitor_t *m, const statline_line_t *l);

/* The live view (monitor_live.c), redrawn in place: a line with t, the jam
 * state and the bad-line count, then one per --show field with its latest
 * value, a sparkline of its recent values and the scale the sparkline spans. */
void monitor_live_draw(monitor_t *m);

/* End the live view, so that what follows starts on a line of its own. */
void monitor_live_close(monitor_t *m);

/* A record into the live view (its values into the sparklines, n into the
 * jam state), redrawn. */
void monitor_live_record(monitor_t *m, const statline_line_t *l);

#endif
