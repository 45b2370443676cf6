/* monitor_out.c - what antjam monitor prints: records as text or CSV, and the
 * live view on a terminal. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <unistd.h>
#include "monitor/monitor.h"

/* "key=value key=value", the form antjam sca prints. */
void monitor_fields_text(const statline_line_t *l, unsigned from, char *out, size_t size)
{
    size_t n = 0;
    unsigned i;
    out[0] = '\0';
    for (i = from; i < l->n && n < size; i++)
        n += (size_t)snprintf(out + n, size - n, "%s%s=%s", i > from ? " " : "", l->key[i],
                              l->val[i]);
}

static unsigned term_cols(void)
{
    struct winsize ws;
    if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0)
        return ws.ws_col;
    return 80;
}

/* The live view, one line redrawn in place: the latest values, a sparkline of
 * J scaled to the range it shows, the bad-line count. */
void monitor_live_draw(monitor_t *m)
{
    static const char *const blocks[8] = {"\u2581", "\u2582", "\u2583", "\u2584",
                                          "\u2585", "\u2586", "\u2587", "\u2588"};
    char tail[40];
    unsigned cols = term_cols(), w, i;
    size_t used;
    double lo, hi;
    snprintf(tail, sizeof tail, "  bad=%lu", m->bad);
    used = strlen(m->last) + strlen(tail) + 2u;
    w = m->nspark < MONITOR_SPARK ? m->nspark : MONITOR_SPARK;
    if (used + w + 1u > cols)
        w = used + 1u < cols ? (unsigned)(cols - 1u - used) : 0u;
    m->live_open = 1;
    fputs("\r\033[K", stdout);
    fputs(m->last[0] ? m->last : "waiting for stats lines", stdout);
    if (w) {
        unsigned first = m->nspark - w;
        lo = hi = m->spark[first % MONITOR_SPARK];
        for (i = first; i < m->nspark; i++) {
            double v = m->spark[i % MONITOR_SPARK];
            lo = v < lo ? v : lo;
            hi = v > hi ? v : hi;
        }
        fputs("  ", stdout);
        for (i = first; i < m->nspark; i++) {
            double v = m->spark[i % MONITOR_SPARK];
            int level = hi > lo ? (int)((v - lo) / (hi - lo) * 7.0 + 0.5) : (hi > 0 ? 3 : 0);
            fputs(blocks[level < 0 ? 0 : level > 7 ? 7 : level], stdout);
        }
    }
    fputs(tail, stdout);
    fflush(stdout);
}

/* End the live line, so that what follows starts on a line of its own. */
void monitor_live_close(monitor_t *m)
{
    if (m->live_open)
        fputc('\n', stdout);
    m->live_open = 0;
}

void monitor_live_record(monitor_t *m, const statline_line_t *l)
{
    /* SCA lines show J, S, n, v; Langevin lines (no S) show n, J. */
    static const char *const sca_keys[] = {"J", "S", "n", "v", NULL};
    static const char *const langevin_keys[] = {"n", "J", NULL};
    const char *const *k = statline_field(l, "S") ? sca_keys : langevin_keys;
    const char *j = statline_field(l, "J");
    size_t n = (size_t)snprintf(m->last, sizeof m->last, "t=%s", l->val[0]);
    for (; *k && n < sizeof m->last; k++) {
        const char *v = statline_field(l, *k);
        if (v)
            n += (size_t)snprintf(m->last + n, sizeof m->last - n, "  %s=%s", *k, v);
    }
    if (j && strcmp(j, "inf") != 0) {
        m->spark[m->nspark % MONITOR_SPARK] = strtod(j, NULL);
        m->nspark++;
        /* keep the index small; the ring only needs it modulo MONITOR_SPARK */
        if (m->nspark >= 2u * MONITOR_SPARK)
            m->nspark -= MONITOR_SPARK;
    }
    monitor_live_draw(m);
}

void monitor_csv_record(monitor_t *m, const statline_line_t *l)
{
    char hdr[STATLINE_MAX_LINE + 1];
    size_t n = 0;
    unsigned i;
    hdr[0] = '\0';
    for (i = 0; i < l->n && n < sizeof hdr; i++)
        n += (size_t)snprintf(hdr + n, sizeof hdr - n, "%s%s", i ? "," : "", l->key[i]);
    if (!m->csv_hdr[0]) {
        memcpy(m->csv_hdr, hdr, sizeof hdr);
        fprintf(m->csv, "%s\n", hdr);
    } else if (strcmp(hdr, m->csv_hdr) != 0) {
        if (!m->csv_warned)
            fprintf(stderr, "antjam monitor: %s: a record with the fields %s, not %s: "
                            "not written\n", m->csv_path, hdr, m->csv_hdr);
        m->csv_warned = 1;
        return;
    }
    for (i = 0; i < l->n; i++)
        fprintf(m->csv, "%s%s", i ? "," : "", l->val[i]);
    fputc('\n', m->csv);
}

