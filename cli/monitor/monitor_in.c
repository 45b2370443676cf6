/* monitor_in.c - what antjam monitor takes from the line: bytes into lines
 * (CR LF, and a CR or LF alone on a CR LF line as a cut), each line parsed
 * (statline.h) and acted on: a record printed and kept, the end line, a
 * command's OK or ERR, a banner of a protocol it cannot read. */
#include <stdio.h>
#include "cli.h"
#include "monitor/monitor.h"

void monitor_finish(monitor_t *m, int status)
{
    m->done = 1;
    m->status = status;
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
        m->accepted++;
        break;
    case STATLINE_END:
        m->accepted++;
        monitor_live_close(m);
        monitor_fields_text(l, 0, text, sizeof text);
        printf("end %s\n", text);
        monitor_finish(m, CLI_OK);
        break;
    case STATLINE_BAD_SUM:
        m->bad++;
        if (m->live)
            monitor_live_draw(m);
        break;
    case STATLINE_OK:
        if (m->awaiting) {
            m->awaiting = 0;
            m->next++;
        }
        break;
    case STATLINE_ERR:
        monitor_live_close(m);
        if (m->awaiting)
            fprintf(stderr, "antjam monitor: '%s': ERR %u %s\n", m->send[m->next], l->code,
                    l->text);
        else
            fprintf(stderr, "antjam monitor: %s: ERR %u %s\n", m->dev, l->code, l->text);
        monitor_finish(m, CLI_EXIT_FAIL);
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
        break;
    case STATLINE_BLANK:
    case STATLINE_ECHO:
        break;
    }
}

void monitor_feed(monitor_t *m, const char *p, size_t n)
{
    size_t i;
    for (i = 0; i < n && !m->done; i++) {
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
        if (c == '\r' || c == '\n') {
            on_line(m);
            m->cut = c == '\n' && m->crlf;
            m->len = 0;
        } else if (m->len <= STATLINE_MAX_LINE) {
            m->buf[m->len++] = c;
            /* The idle prompt "> " at the start of a line: the board listens. */
            if (m->len == 2 && m->buf[0] == '>' && m->buf[1] == ' ')
                m->prompted = 1;
        }
    }
}
