/* monitor_in.c - what antjam monitor takes from the line: bytes into lines
 * (CR LF, and a CR or LF alone on a CR LF line as a cut), each line parsed
 * (statline.h) and acted on as the monitor's state says (monitor_state_t):
 * a record printed and kept, the end line, a command's OK or ERR, the end
 * of a run whose end line was lost, a board that started again, a banner of
 * a protocol it cannot read. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "monitor/monitor.h"

void monitor_end(monitor_t *m)
{
    m->state = MONITOR_ENDED;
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
    m->state = MONITOR_FAILED;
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

/* The own run's lines are data; before its OK running they are another
 * run's (the end of one that was going when the port was opened): counted
 * as such, never taken. */
static int ours(monitor_t *m)
{
    if (m->state == MONITOR_RUNNING)
        return 1;
    m->stale++;
    return 0;
}

static void on_ok(monitor_t *m, const char *word)
{
    int run_over = strcmp(word, "done") == 0 || strcmp(word, "stopped") == 0;
    if (m->state == MONITOR_PROMPT)
        return; /* nothing has been sent: a reply to someone else */
    if (m->awaiting) {
        if (m->state == MONITOR_SENT && strcmp(word, "running") == 0)
            m->state = MONITOR_RUNNING;
        monitor_next(m);
    }
    /* The end line comes before these: here it came corrupted, or not at all. */
    if (m->state == MONITOR_RUNNING && run_over)
        monitor_fail(m, "%s: the run ended (OK %s) with no end line read: it was corrupted "
                        "or lost", m->dev, word);
}

static void on_err(monitor_t *m, const statline_line_t *l)
{
    if (m->state == MONITOR_PROMPT)
        return; /* nothing has been sent: a reply to someone else */
    if (m->awaiting)
        monitor_fail(m, "'%s': ERR %u %s", m->send[m->next], l->code, l->text);
    else
        monitor_fail(m, "%s: ERR %u %s", m->dev, l->code, l->text);
}

/* A banner is a board that started again (or its answer to an empty line
 * sent while waiting for its prompt, which may come just after the prompt):
 * whatever was set before it is gone, and so is a run. */
static void on_banner(monitor_t *m)
{
    if (m->listen || m->state == MONITOR_PROMPT)
        return;
    if (m->state == MONITOR_SENT && m->next > 0)
        monitor_fail(m, "%s: the board started again (its banner came) after '%s': what was "
                        "set is lost", m->dev, m->send[m->next - 1]);
    else if (m->state == MONITOR_RUNNING)
        monitor_fail(m, "%s: the board started again (its banner came) during the run: the "
                        "recording ends there, without the end line", m->dev);
}

/* "> " at the start of a line: the board is idle, or (in MONITOR_PROMPT)
 * may be: the prompt is taken once nothing has followed it for a while. */
static void on_prompt(monitor_t *m)
{
    if (m->state == MONITOR_PROMPT)
        m->at_prompt = 1;
    else if (m->state == MONITOR_RUNNING && !m->listen)
        monitor_fail(m, "%s: the board's prompt came (the run is over) with no end line "
                        "read: it was corrupted or lost", m->dev);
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
    if (m->cut && (k == STATLINE_RECORD || k == STATLINE_END || k == STATLINE_HEADER)) {
        m->st = before;
        k = STATLINE_BAD_SUM;
    }
    switch (k) {
    case STATLINE_RECORD:
        if (!ours(m))
            break;
        m->accepted++;
        if (m->csv)
            monitor_csv_record(m, l);
        if (m->live) {
            monitor_live_record(m, l);
        } else {
            monitor_fields_text(l, 0, text, sizeof text);
            printf("%s\n", text);
        }
        break;
    case STATLINE_HEADER:
        if (ours(m))
            m->accepted++;
        break;
    case STATLINE_END:
        if (!ours(m))
            break;
        m->accepted++;
        monitor_live_close(m);
        monitor_fields_text(l, 0, text, sizeof text);
        printf("end %s\n", text);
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
        on_ok(m, l->text);
        break;
    case STATLINE_ERR:
        on_err(m, l);
        break;
    case STATLINE_OTHER:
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
