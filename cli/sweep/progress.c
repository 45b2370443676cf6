/* progress.c - the progress line of jobs.c's runs, on stderr. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <signal.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <time.h>
#include <unistd.h>
#include "base/aj_err.h"
#include "cli.h"
#include "sweep/progress.h"
#include "text/fmt.h"

/* The seconds between plain lines without --progress. */
#define PLAIN_S 60u

/* A terminal's line redrawn; plain lines every PLAIN_S; --progress's. */
typedef enum { MODE_TTY, MODE_PLAIN, MODE_FORCED } progress_mode_t;

/* The --progress interval (0: not given), and whether this process is a
 * worker of another. */
static unsigned every_s;
static bool worker;

/* The run that reports. The timer's handler reads these, and draws a line
 * itself, so they are volatile sig_atomic_t; the other fields are set
 * before the timer starts. */
static struct {
    volatile sig_atomic_t active; /* a run reports */
    volatile sig_atomic_t done;   /* its points done */
    volatile sig_atomic_t hold;   /* a row is going to stdout: no line now */
    volatile sig_atomic_t due;    /* a plain line fell due during a hold */
    volatile sig_atomic_t shown;  /* a redrawn line stands on the terminal */
    volatile sig_atomic_t drawn;  /* a line was printed */
    sig_atomic_t total;
    progress_mode_t mode;
    unsigned tick_s;      /* the timer's period */
    bool stdout_tty;      /* stdout is a terminal (the line is cleared for rows) */
    struct timespec t0;
    struct sigaction old; /* SIGALRM's action before the run */
} run;

int progress_parse(const cli_args_t *a)
{
    uint64_t v;
    int err;
    if (!cli_has(a, "progress") || !cli_given(a, "progress"))
        return AJ_OK;
    if ((err = cli_u64(a, "progress", cli_text(a, "progress"), PROGRESS_MAX_S, &v)))
        return err;
    if (v == 0)
        return cli_fail(a, "progress", "at least 1 second between lines (got '0')");
    every_s = (unsigned)v;
    return AJ_OK;
}

/* Milliseconds since the run started. */
static uint64_t elapsed_ms(void)
{
    struct timespec ts;
    int64_t ms;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    ms = (int64_t)(ts.tv_sec - run.t0.tv_sec) * 1000 + (ts.tv_nsec - run.t0.tv_nsec) / 1000000;
    return ms > 0 ? (uint64_t)ms : 0u;
}

/* Write all of s (n bytes) to stderr; what cannot be written is dropped. */
static void put_err(const char *s, unsigned n)
{
    while (n) {
        ssize_t d = write(2, s, n);
        if (d < 0 && errno == EINTR)
            continue;
        if (d <= 0)
            return;
        s += d;
        n -= (unsigned)d;
    }
}

/* The seconds left at the pace so far: ms (total - done) / done, rounded,
 * without overflow for any run that ends. */
static uint64_t left_s(uint64_t ms, uint64_t done, uint64_t total)
{
    uint64_t rest = total - done;
    return (ms / done * rest + ms % done * rest / done + 500u) / 1000u;
}

/* The line: "12/60 points, 65 s elapsed, about 260 s left" (no estimate
 * before the first point or after the last), redrawn in place or plain; a
 * terminal's ends in a newline when last, or at the run's last point. Only
 * async-signal-safe calls: the timer's handler draws it too. */
static void draw(bool last)
{
    char buf[160];
    fmt_buf_t b;
    aj_out_t o;
    uint64_t ms = elapsed_ms(), done = (uint64_t)run.done, total = (uint64_t)run.total;
    bool tty = run.mode == MODE_TTY;
    fmt_buf_init(&b, &o, buf, sizeof buf);
    if (tty)
        fmt_str(&o, "\r\033[K");
    fmt_u64(&o, done);
    fmt_char(&o, '/');
    fmt_u64(&o, total);
    fmt_str(&o, " points, ");
    fmt_u64(&o, (ms + 500u) / 1000u);
    fmt_str(&o, " s elapsed");
    if (done && done < total) {
        fmt_str(&o, ", about ");
        fmt_u64(&o, left_s(ms, done, total));
        fmt_str(&o, " s left");
    }
    last = last || !tty || done == total;
    if (last)
        fmt_char(&o, '\n');
    put_err(buf, b.n);
    run.drawn = 1;
    run.shown = !last && run.stdout_tty;
}

static void on_tick(int sig)
{
    int e = errno;
    (void)sig;
    /* After the last point, only progress_end draws. */
    if (run.active && run.done < run.total) {
        if (run.hold)
            run.due = 1;
        else
            draw(false);
        alarm(run.tick_s);
    }
    errno = e;
}

bool progress_start(unsigned total)
{
    struct sigaction sa;
    if (worker || run.active || total == 0 || total > (unsigned)INT32_MAX)
        return false;
    if (every_s)
        run.mode = MODE_FORCED;
    else
        run.mode = isatty(2) == 1 ? MODE_TTY : MODE_PLAIN;
    run.tick_s = run.mode == MODE_FORCED ? every_s : run.mode == MODE_TTY ? 1u : PLAIN_S;
    run.stdout_tty = isatty(1) == 1;
    run.total = (sig_atomic_t)total;
    run.done = run.hold = run.due = run.shown = run.drawn = 0;
    clock_gettime(CLOCK_MONOTONIC, &run.t0);
    /* What is already in stdout's buffer (the header) goes before any line. */
    fflush(stdout);
    sa.sa_handler = on_tick;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    if (sigaction(SIGALRM, &sa, &run.old) != 0)
        return false;
    run.active = 1;
    if (run.mode == MODE_FORCED)
        draw(false);
    alarm(run.tick_s);
    return true;
}

void progress_hold(void)
{
    run.hold = 1;
    if (run.shown) {
        put_err("\r\033[K", 4);
        run.shown = 0;
    }
}

void progress_step(unsigned points)
{
    run.done = (sig_atomic_t)((unsigned)run.done + points);
    if (run.mode == MODE_TTY || (run.due && run.done < run.total))
        draw(false);
    run.due = 0;
    run.hold = 0;
}

void progress_end(void)
{
    alarm(0);
    run.active = 0;
    sigaction(SIGALRM, &run.old, NULL);
    /* Plain: the last line when the mode asks for it or any was printed;
     * a terminal's: its line of the last point is out, but a run stopped
     * short (a failure) leaves its line standing, ended here. */
    if (run.mode == MODE_TTY ? run.done < run.total && run.drawn
                             : run.mode == MODE_FORCED || run.drawn)
        draw(true);
    run.shown = 0;
}

void progress_worker(void)
{
    worker = true;
    if (run.active) {
        run.active = 0;
        sigaction(SIGALRM, &run.old, NULL);
    }
}
