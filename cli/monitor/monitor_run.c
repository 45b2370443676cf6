/* monitor_run.c - antjam monitor in time: the line read as it comes, the
 * prompt awaited, the commands sent one at a time (with the monitor's own:
 * a show before a run when the live view needs N, a stop when it leaves
 * while its run goes on), and the steps that time brings: replies overdue,
 * --timeout, --duration, a signal. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "console/console.h"
#include "monitor/monitor.h"
#include "monitor/tty.h"

static volatile sig_atomic_t interrupted;

static void on_signal(int sig)
{
    (void)sig;
    interrupted = 1;
}

void monitor_catch_signals(void)
{
    tty_catch_signals(on_signal);
}

int64_t monitor_now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000 + ts.tv_nsec / 1000000;
}

int monitor_word(const char *cmd, const char *w)
{
    size_t n = strlen(w);
    while (*cmd == ' ')
        cmd++;
    return strncmp(cmd, w, n) == 0 && (cmd[n] == '\0' || cmd[n] == ' ');
}

/* cmd and CR LF to the board ("" for an empty line); 0, or -1 when it is gone. */
static int send_line(monitor_t *m, const char *cmd)
{
    char out[STATLINE_MAX_LINE + 3];
    size_t len = (size_t)snprintf(out, sizeof out, "%s\r\n", cmd), off = 0;
    int64_t give_up = monitor_now_ms() + MONITOR_REPLY_MS;
    if (len >= sizeof out)
        len = sizeof out - 1;
    while (off < len) {
        ssize_t w = write(m->fd, out + off, len - off);
        if (w > 0) {
            off += (size_t)w;
        } else if (w < 0 && (errno == EAGAIN || errno == EINTR) && monitor_now_ms() < give_up) {
            struct pollfd pfd = {m->fd, POLLOUT, 0};
            poll(&pfd, 1, 100);
        } else {
            return -1;
        }
    }
    return 0;
}

/* What the monitor waits for in its state, for a message: "prompt". */
static const char *awaited(const monitor_t *m, char *buf, size_t size)
{
    if (m->state == MONITOR_PROMPT)
        return "prompt";
    if (m->awaiting) {
        snprintf(buf, size, "reply to '%s'", m->cmd);
        return buf;
    }
    return "end line";
}

static void closed(monitor_t *m)
{
    char what[CONSOLE_LINE_MAX + 20];
    m->gone = 1;
    monitor_fail(m, "%s: device closed before the %s", m->dev, awaited(m, what, sizeof what));
}

/* The step of MONITOR_PROMPT that time brings: the prompt taken once quiet,
 * the commands sent anyway after MONITOR_PROMPT_MS, an empty line to ask. */
static void prompt_step(monitor_t *m, int64_t now)
{
    if (m->at_prompt && now - m->last_rx >= MONITOR_QUIET_MS) {
        m->state = MONITOR_SENT;
    } else if (now >= m->prompt_deadline) {
        monitor_live_close(m);
        fprintf(stderr, "antjam monitor: %s: no prompt within %d s; sending anyway\n", m->dev,
                MONITOR_PROMPT_MS / 1000);
        m->state = MONITOR_SENT;
    } else if (!m->at_prompt && now >= m->nudge_at) {
        if (send_line(m, "") != 0)
            closed(m);
        m->nudge_at = now + MONITOR_NUDGE_MS;
    }
}

/* The next line to send, if one is due: the stop of leaving, the own show
 * before a run (on a terminal, for the run's N), or send[next]. */
static void send_next(monitor_t *m, int64_t now)
{
    const char *c = NULL;
    int own = 0;
    if (m->awaiting)
        return;
    if (m->state == MONITOR_STOPPING) {
        if (m->stop_sent)
            return;
        c = "stop";
        own = 1;
        m->stop_sent = 1;
    } else if ((m->state == MONITOR_SENT || m->state == MONITOR_RUNNING) && m->next < m->nsend) {
        c = m->send[m->next];
        if (m->live && !m->asked_show && monitor_word(c, "run")) {
            c = "show";
            own = 1;
            m->asked_show = 1;
        }
    }
    if (!c)
        return;
    if (send_line(m, c) != 0) {
        closed(m);
        return;
    }
    if (!own && (monitor_word(c, "run") || monitor_word(c, "demo"))) {
        m->run_on = 1;
        m->asked_show = 0; /* a later run asks again */
        if (monitor_word(c, "demo")) {
            m->N = CONSOLE_DEMO_N; /* the demo's particles, whatever show said */
            m->have_N = 1;
        }
    }
    m->awaiting = 1;
    m->cmd = c;
    m->own = own;
    m->echoed = 0;
    m->reply_deadline = now + MONITOR_REPLY_MS;
}

/* A reply that did not come in time. */
static void overdue(monitor_t *m)
{
    if (m->state == MONITOR_STOPPING) {
        monitor_fail(m, "%s: no reply to 'stop' within %d s: the run it started may still be "
                        "going", m->dev, MONITOR_REPLY_MS / 1000);
    } else if (m->own) {
        m->awaiting = 0; /* the own show: the view goes without N */
    } else {
        monitor_live_close(m);
        fprintf(stderr, "antjam monitor: no reply to '%s' within %d s\n", m->cmd,
                MONITOR_REPLY_MS / 1000);
        m->missed = 1;
        monitor_next(m);
    }
}

/* How long poll may wait before time brings a step (at least 0), or -1:
 * for ever. */
static int64_t next_wait(const monitor_t *m, int64_t now, int64_t deadline)
{
    int64_t due = -1;
    if (m->awaiting)
        due = m->reply_deadline;
    if (m->state == MONITOR_PROMPT) {
        due = m->at_prompt ? m->last_rx + MONITOR_QUIET_MS : m->nudge_at;
        if (m->prompt_deadline < due)
            due = m->prompt_deadline;
    }
    if (m->leave_at && m->state == MONITOR_RUNNING && (due < 0 || m->leave_at < due))
        due = m->leave_at;
    if (deadline && m->state != MONITOR_STOPPING && (due < 0 || deadline < due))
        due = deadline;
    return due < 0 ? -1 : due > now ? due - now : 0;
}

/* The steps that time and signals bring, before the line is read again. */
static void time_step(monitor_t *m, int64_t now, int64_t deadline, const char *timeout_text)
{
    if (interrupted) {
        interrupted = 0;
        if (m->state == MONITOR_STOPPING)
            monitor_fail(m, "interrupted again: not waiting for the reply to 'stop'");
        else
            monitor_fail(m, "interrupted");
        return;
    }
    if (m->state == MONITOR_PROMPT)
        prompt_step(m, now);
    if (m->state < MONITOR_ENDED)
        send_next(m, now);
    if (m->state < MONITOR_ENDED && m->awaiting && now >= m->reply_deadline) {
        overdue(m);
        return;
    }
    /* --duration: from the own run's OK running (or, listening, from the start). */
    if (m->duration_ms && m->state == MONITOR_RUNNING) {
        if (!m->leave_at)
            m->leave_at = now + m->duration_ms;
        else if (now >= m->leave_at)
            monitor_leave(m, MONITOR_ENDED);
    }
    if (deadline && now >= deadline && m->state < MONITOR_STOPPING) {
        char what[CONSOLE_LINE_MAX + 20];
        monitor_fail(m, "%s: timeout: no %s within %s s", m->dev, awaited(m, what, sizeof what),
                     timeout_text);
    }
}

void monitor_run(monitor_t *m, int64_t timeout_ms, const char *timeout_text)
{
    int64_t deadline = timeout_ms ? monitor_now_ms() + timeout_ms : 0;
    char chunk[512];
    while (m->state < MONITOR_ENDED) {
        struct pollfd pfd = {m->fd, POLLIN, 0};
        int64_t now = monitor_now_ms(), wait;
        ssize_t r;
        monitor_state_t was = m->state;
        time_step(m, now, deadline, timeout_text);
        if (m->state >= MONITOR_ENDED)
            break;
        /* A step that changed the state may have more to do at once (the
         * stop to send on leaving, the first command once the prompt came). */
        if (m->state != was)
            continue;
        wait = next_wait(m, now, deadline);
        if (poll(&pfd, 1, wait < 0 ? -1 : (int)(wait > 60000 ? 60000 : wait)) < 0) {
            if (errno == EINTR)
                continue;
            closed(m);
            continue;
        }
        if (!pfd.revents)
            continue;
        /* Read what is there even on a hangup: a board's last lines may be
         * waiting behind it. Then EOF or EIO says it is gone. */
        r = read(m->fd, chunk, sizeof chunk);
        if (r > 0) {
            m->last_rx = monitor_now_ms();
            monitor_feed(m, chunk, (size_t)r);
        } else if (r == 0 || (errno != EAGAIN && errno != EINTR)) {
            closed(m);
        }
    }
}
