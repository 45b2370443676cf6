/* monitor_in.c - what antjam monitor takes from the line: bytes into lines
 * (CR LF, and a CR or LF alone on a CR LF line as a cut), each line parsed
 * (statline.h) and acted on as the monitor's state says (monitor_state_t):
 * a record printed and kept, the end line, the echo of the command sent and
 * then its OK or ERR, the end of a run whose end line was lost, a board that
 * started again, a banner of a protocol it cannot read. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "monitor/monitor.h"

void monitor_end(monitor_t *m)
{
    m->state = MONITOR_ENDED;
}

void monitor_leave(monitor_t *m, monitor_state_t to)
{
    if (m->run_on && m->can_send && !m->gone && m->state < MONITOR_STOPPING) {
        m->then = to;
        m->state = MONITOR_STOPPING;
        m->awaiting = 0; /* a reply still due comes before stop's echo: ignored */
        m->stop_sent = 0;
    } else {
        m->state = to;
    }
}

void monitor_fail(monitor_t *m, const char *fmt, ...)
{
    if (fmt) {
        va_list ap;
        monitor_live_close(m);
        fputs("antjam monitor: ", stderr);
        va_start(ap, fmt);
        vfprintf(stderr, fmt, ap);
        va_end(ap);
        fputc('\n', stderr);
    }
    if (m->state == MONITOR_STOPPING)
        m->state = MONITOR_FAILED;
    else
        monitor_leave(m, MONITOR_FAILED);
}

int monitor_status(const monitor_t *m)
{
    return m->state == MONITOR_ENDED ? CLI_OK : CLI_EXIT_FAIL;
}

void monitor_next(monitor_t *m)
{
    m->awaiting = 0;
    m->next++;
    /* Set-up commands alone: done once the last has its reply. */
    if (m->state == MONITOR_SENT && m->next == m->nsend) {
        if (m->missed)
            monitor_fail(m, NULL); /* the missing reply was said when it was due */
        else
            monitor_end(m);
    }
}

/* The own run's lines are data: in MONITOR_RUNNING, and while stopping a run
 * to end the recording (--duration). Before its OK running they are another
 * run's (the end of one that was going when the port was opened): counted
 * as such, never taken. */
static int ours(monitor_t *m)
{
    if (m->state == MONITOR_RUNNING ||
        (m->state == MONITOR_STOPPING && m->then == MONITOR_ENDED))
        return 1;
    if (m->state < MONITOR_RUNNING)
        m->stale++;
    return 0;
}

/* What the user's command says of the board's format, once it has its OK. */
static void note_format(monitor_t *m, const char *cmd)
{
    const char *s = cmd;
    if (monitor_word(s, "reset")) {
        m->format_plot = 0;
        return;
    }
    if (!monitor_word(s, "set"))
        return;
    while (*s == ' ')
        s++;
    s += 3;
    while (*s == ' ')
        s++;
    if (strncmp(s, "format ", 7) != 0)
        return;
    for (s += 7; *s == ' '; s++)
        ;
    m->format_plot = strncmp(s, "plot", 4) == 0 && (s[4] == '\0' || s[4] == ' ');
}

/* "OK", "OK stopped", "ERR 7 busy": a reply as it came, for a message. */
static void reply_text(const statline_line_t *l, char *out, size_t size)
{
    if (l->kind == STATLINE_ERR)
        snprintf(out, size, "ERR %u %s", l->code, l->text);
    else
        snprintf(out, size, "OK%s%s", l->text[0] ? " " : "", l->text);
}

/* The reply to the stop sent on leaving. */
static void stopped(monitor_t *m, const statline_line_t *l)
{
    char r[STATLINE_MAX_LINE + 8];
    reply_text(l, r, sizeof r);
    m->run_on = 0;
    if (m->then == MONITOR_FAILED) {
        monitor_live_close(m);
        fprintf(stderr, "antjam monitor: %s: stop sent to end the run it started: %s\n", m->dev,
                r);
        m->state = MONITOR_FAILED;
    } else if (l->kind == STATLINE_ERR) {
        monitor_fail(m, "'stop': %s", r);
    } else if (m->got_end || m->plot_run) {
        monitor_end(m);
    } else {
        monitor_fail(m, "%s: the run ended (%s) with no end line read: it was corrupted or lost",
                     m->dev, r);
    }
}

/* The OK or ERR that came after the echo of the command awaited: its reply. */
static void paired(monitor_t *m, const statline_line_t *l)
{
    m->awaiting = 0;
    if (m->own) {
        if (m->state == MONITOR_STOPPING)
            stopped(m, l);
        return; /* the own show: its N= line was read on the way */
    }
    if (l->kind == STATLINE_ERR) {
        if (monitor_word(m->cmd, "run") || monitor_word(m->cmd, "demo"))
            m->run_on = 0;
        monitor_fail(m, "'%s': ERR %u %s", m->cmd, l->code, l->text);
        return;
    }
    note_format(m, m->cmd);
    if (m->state == MONITOR_SENT && strcmp(l->text, "running") == 0) {
        m->state = MONITOR_RUNNING;
        /* The demo's format is its own: its lines say whether they are plot. */
        m->plot_run = monitor_word(m->cmd, "run") && m->format_plot;
    }
    monitor_next(m);
}

static void on_reply(monitor_t *m, const statline_line_t *l)
{
    int over = l->kind == STATLINE_OK &&
               (strcmp(l->text, "done") == 0 || strcmp(l->text, "stopped") == 0);
    char r[STATLINE_MAX_LINE + 8];
    if (m->state == MONITOR_PROMPT)
        return; /* nothing has been sent: a reply to someone else */
    if (m->awaiting && m->echoed) {
        paired(m, l);
    } else if (m->awaiting) {
        /* Before the command's echo: the reply to another line (an earlier
         * command's, one from another terminal), or an earlier run's end. */
    } else if (l->kind == STATLINE_ERR && m->state == MONITOR_RUNNING) {
        monitor_fail(m, "%s: ERR %u %s", m->dev, l->code, l->text);
        return;
    }
    if (!over || m->state >= MONITOR_ENDED)
        return;
    if (m->state == MONITOR_STOPPING) {
        m->run_on = 0; /* it ended on its own; stop's own reply is still to come */
        return;
    }
    if (m->state != MONITOR_RUNNING)
        return;
    m->run_on = 0;
    /* The end line comes before these: here it came corrupted, or not at
     * all. A plot run has none: OK done is its end. */
    if (m->plot_run) {
        monitor_end(m);
        return;
    }
    reply_text(l, r, sizeof r);
    monitor_fail(m, "%s: the run ended (%s) with no end line read: it was corrupted or lost",
                 m->dev, r);
}

/* A banner is a board that started again (or its answer to an empty line
 * sent while waiting for its prompt, which may come just after the prompt):
 * whatever was set before it is gone, and so is a run. */
static void on_banner(monitor_t *m)
{
    if (m->listen || m->state == MONITOR_PROMPT)
        return;
    if (m->state == MONITOR_SENT && m->next == 0)
        return;
    m->run_on = 0;
    if (m->state == MONITOR_SENT)
        monitor_fail(m, "%s: the board started again (its banner came) after '%s': what was "
                        "set is lost", m->dev, m->send[m->next - 1]);
    else if (m->state == MONITOR_RUNNING || m->then == MONITOR_ENDED)
        monitor_fail(m, "%s: the board started again (its banner came) during the run: the "
                        "recording ends there, without the end line", m->dev);
    else
        monitor_fail(m, "%s: the board started again (its banner came) before the reply to "
                        "'stop'", m->dev);
}

/* "> " at the start of a line: the board is idle, or (in MONITOR_PROMPT)
 * may be: the prompt is taken once nothing has followed it for a while. */
static void on_prompt(monitor_t *m)
{
    if (m->state == MONITOR_PROMPT) {
        m->at_prompt = 1;
    } else if (m->state == MONITOR_RUNNING && !m->listen) {
        m->run_on = 0;
        if (m->plot_run)
            monitor_end(m);
        else
            monitor_fail(m, "%s: the board's prompt came (the run is over) with no end line "
                            "read: it was corrupted or lost", m->dev);
    }
}

/* Whether the line received is the echo of the command awaited: the
 * command itself, after any prompts ("> set mcs 200" when idle, "stop"
 * while a run streams). */
static int is_echo(const monitor_t *m)
{
    const char *b = m->buf;
    size_t n = m->len, c = strlen(m->cmd);
    while (n >= 2 && b[0] == '>' && b[1] == ' ') {
        b += 2;
        n -= 2;
    }
    return n == c && memcmp(b, m->cmd, c) == 0;
}

/* show's "N=<whole>" line: the particles of the run to come. */
static void note_n(monitor_t *m)
{
    unsigned long n = 0;
    size_t i;
    if (m->len < 3 || m->len > 12 || m->buf[0] != 'N' || m->buf[1] != '=')
        return;
    for (i = 2; i < m->len; i++) {
        if (m->buf[i] < '0' || m->buf[i] > '9')
            return;
        n = n * 10u + (unsigned long)(m->buf[i] - '0');
    }
    m->N = n;
    m->have_N = n > 0;
}

/* A record of its run: counted, and printed, written and drawn. */
static void record(monitor_t *m, const statline_line_t *l)
{
    char text[STATLINE_MAX_LINE + 8];
    m->accepted++;
    if (m->csv)
        monitor_csv_record(m, l);
    if (m->live) {
        monitor_live_record(m, l);
    } else {
        monitor_fields_text(l, 0, text, sizeof text);
        printf("%s\n", text);
    }
}

static void on_line(monitor_t *m)
{
    statline_state_t before;
    statline_line_t *l = &m->line;
    char text[STATLINE_MAX_LINE + 8];
    statline_kind_t k;
    if (m->cut)
        before = m->st;
    k = statline_parse(&m->st, m->buf, m->len, l);
    /* The rest of a cut line may look like a line of its own (a view line
     * cut in its picture) but is no data, whatever its checksum says. */
    if (m->cut && (k == STATLINE_RECORD || k == STATLINE_END || k == STATLINE_HEADER ||
                   k == STATLINE_PLOT || k == STATLINE_PLOT_HEADER)) {
        m->st = before;
        k = STATLINE_BAD_SUM;
    }
    if (m->awaiting && !m->echoed && is_echo(m)) {
        m->echoed = 1;
        return;
    }
    switch (k) {
    case STATLINE_PLOT:
        if (!ours(m))
            break;
        m->plot_run = 1;
        record(m, l);
        break;
    case STATLINE_RECORD:
        if (ours(m))
            record(m, l);
        break;
    case STATLINE_HEADER:
    case STATLINE_PLOT_HEADER:
        if (ours(m))
            m->accepted++;
        break;
    case STATLINE_END:
        if (m->state == MONITOR_STOPPING)
            m->run_on = 0;
        if (!ours(m))
            break;
        m->accepted++;
        m->run_on = 0;
        monitor_live_close(m);
        monitor_fields_text(l, 0, text, sizeof text);
        printf("end %s\n", text);
        if (m->state == MONITOR_STOPPING)
            m->got_end = 1; /* the stop's reply is still to come */
        else
            monitor_end(m);
        break;
    case STATLINE_BAD_SUM:
        if (!ours(m))
            break;
        m->bad++;
        if (m->live)
            monitor_live_draw(m);
        break;
    case STATLINE_OK:
    case STATLINE_ERR:
        on_reply(m, l);
        break;
    case STATLINE_OTHER:
        note_n(m);
        /* While a command's reply is awaited, its text (help, show, status)
         * comes before the OK: that is the console talking, not noise. */
        if (!m->awaiting)
            m->other++;
        break;
    case STATLINE_BANNER:
        if (m->st.proto == 0 && !m->proto_warned) {
            monitor_live_close(m);
            fprintf(stderr, "antjam monitor: %s: the board speaks protocol=%s, which this "
                            "monitor cannot read (it reads 1 and 2): no line is taken for "
                            "data\n", m->dev, statline_field(l, "protocol"));
            m->proto_warned = 1;
        }
        on_banner(m);
        break;
    case STATLINE_BLANK:
    case STATLINE_ECHO:
        break;
    }
    /* A board streaming a run carries out stop, status and reset at once:
     * such a first command need not wait for a prompt that comes only when
     * the run is over. */
    if (m->state == MONITOR_PROMPT && m->next < m->nsend &&
        (k == STATLINE_RECORD || k == STATLINE_END || k == STATLINE_BAD_SUM ||
         k == STATLINE_PLOT) &&
        (monitor_word(m->send[m->next], "stop") || monitor_word(m->send[m->next], "status") ||
         monitor_word(m->send[m->next], "reset")))
        m->state = MONITOR_SENT;
}

void monitor_feed(monitor_t *m, const char *p, size_t n)
{
    size_t i;
    for (i = 0; i < n && m->state < MONITOR_ENDED; i++) {
        char c = p[i];
        if (c == '\n' && m->cr) { /* the LF of a CR LF pair */
            m->cr = 0;
            m->crlf = 1;
            continue;
        }
        /* On a line whose lines end in CR LF, as a board's do, a CR or LF
         * alone is a corrupted byte: what follows it, up to the next line
         * end, is the rest of a line. A CR was alone if no LF came next. */
        if (m->cr && m->crlf)
            m->cut = 1;
        m->cr = c == '\r';
        m->at_prompt = 0; /* something followed the "> " */
        if (c == '\r' || c == '\n') {
            on_line(m);
            m->cut = c == '\n' && m->crlf;
            m->len = 0;
        } else if (m->len <= STATLINE_MAX_LINE) {
            m->buf[m->len++] = c;
            if (m->len == 2 && m->buf[0] == '>' && m->buf[1] == ' ')
                on_prompt(m);
        }
    }
}
