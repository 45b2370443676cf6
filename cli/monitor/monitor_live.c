/* monitor_live.c - antjam monitor's live view when stdout is a terminal,
 * redrawn in place at each record:
 *
 *   t=768  JAM  N=25  bad=0
 *   n   19.5  ▃▄▅▆▇▇█▇▆▆  0..25
 *   J 0.0625  ▅▃▂▁▁▂▃▅▆▇  0..0.1250
 *
 * The first line carries the jam state by the rule of the boards' LED (a jam
 * from 4n >= 3N, over once 3n < N; docs/boards.md), the others one --show
 * field each: its latest value, a sparkline of its recent values, and the
 * range the sparkline spans (from 0, or the least value if below, to N for
 * n, else to the greatest value shown). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <unistd.h>
#include "monitor/monitor.h"

/* The widest line drawn, in columns; and in bytes (each sparkline block is
 * three bytes of UTF-8). */
#define LIVE_COLS 400u
#define LIVE_BYTES (LIVE_COLS + 3u * MONITOR_SPARK + 16u)

static unsigned term_cols(void)
{
    struct winsize ws;
    unsigned c = 80;
    if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0)
        c = ws.ws_col;
    return c > LIVE_COLS ? LIVE_COLS : c;
}

/* Digits after the point in a decimal's text. */
static int decimals(const char *s)
{
    const char *p = strchr(s, '.');
    return p ? (int)strlen(p + 1) : 0;
}

/* A field's value in record l: the field named key, or one scaled for a
 * plotter ("Jx1000": key, "x1" and k zeros, the value times 10^k), scaled
 * back. Its text into out ("" when the record has neither). */
static double field(const statline_line_t *l, const char *key, char *out, size_t size)
{
    size_t kl = strlen(key);
    unsigned i;
    const char *v = statline_field(l, key);
    out[0] = '\0';
    if (v) {
        snprintf(out, size, "%s", v);
        return strtod(v, NULL);
    }
    for (i = 0; i < l->n; i++) {
        const char *k = l->key[i];
        int zeros = 0;
        if (strncmp(k, key, kl) != 0 || strncmp(k + kl, "x1", 2) != 0)
            continue;
        for (k += kl + 2; *k == '0'; k++)
            zeros++;
        if (*k || strcmp(l->val[i], "inf") == 0)
            continue;
        snprintf(out, size, "%.*f", decimals(l->val[i]) + zeros,
                 strtod(l->val[i], NULL) / pow(10.0, zeros));
        return strtod(out, NULL);
    }
    return NAN;
}

/* The jam state after a record's n (its text): by integers, so that
 * 4n = 3N is a jam exactly as on the board. */
static void jam_step(monitor_t *m, const char *n)
{
    unsigned long long num = 0, scale = 1;
    int frac = 0;
    if (!m->have_N || !*n || strcmp(n, "inf") == 0)
        return;
    for (; *n; n++) {
        if (*n == '.') {
            frac = 1;
            continue;
        }
        if (num > 100000000000ull)
            return; /* no run has so many particles */
        num = num * 10u + (unsigned)(*n - '0');
        if (frac)
            scale *= 10u;
    }
    if (4u * num >= 3u * m->N * scale)
        m->jam = 1;
    else if (3u * num < m->N * scale)
        m->jam = 0;
}

void monitor_live_record(monitor_t *m, const statline_line_t *l)
{
    char n[24];
    unsigned i, at = m->nspark % MONITOR_SPARK;
    m->nrec++;
    snprintf(m->t, sizeof m->t, "%s", l->n && strcmp(l->key[0], "t") == 0 ? l->val[0] : "");
    for (i = 0; i < m->nshow; i++)
        m->spark[i][at] = field(l, m->show[i], m->val[i], sizeof m->val[i]);
    m->nspark++;
    /* keep the index small; the rings only need it modulo MONITOR_SPARK */
    if (m->nspark >= 2u * MONITOR_SPARK)
        m->nspark -= MONITOR_SPARK;
    field(l, "n", n, sizeof n);
    jam_step(m, n);
    monitor_live_draw(m);
}

/* A line being built: its bytes and the columns they fill. */
typedef struct {
    char b[LIVE_BYTES];
    size_t len;
    unsigned cols, max;
} line_t;

static void put(line_t *o, const char *s)
{
    for (; *s && o->cols < o->max && o->len + 1 < sizeof o->b; s++, o->cols++)
        o->b[o->len++] = *s;
    o->b[o->len] = '\0';
}

/* Bytes that take no column (an SGR sequence). */
static void put_escape(line_t *o, const char *s)
{
    size_t n = strlen(s);
    if (o->len + n + 1 < sizeof o->b) {
        memcpy(o->b + o->len, s, n + 1);
        o->len += n;
    }
}

static void status_line(const monitor_t *m, line_t *o)
{
    char s[64];
    if (!m->nrec) {
        put(o, "waiting for stats lines");
    } else {
        if (m->t[0])
            snprintf(s, sizeof s, "t=%s  ", m->t);
        else
            snprintf(s, sizeof s, "line %lu  ", m->nrec);
        put(o, s);
        if (!m->have_N) {
            put(o, "jam state: N not known");
        } else if (m->jam && o->cols + 3 <= o->max) {
            put_escape(o, "\033[7m"); /* reverse video: seen at a glance */
            put(o, "JAM");
            put_escape(o, "\033[27m");
        } else {
            put(o, m->jam ? "JAM" : "free");
        }
    }
    if (m->have_N) {
        snprintf(s, sizeof s, "  N=%lu", m->N);
        put(o, s);
    }
    snprintf(s, sizeof s, "  bad=%lu", m->bad);
    put(o, s);
}

static void field_line(const monitor_t *m, unsigned f, unsigned width, line_t *o)
{
    static const char *const blocks[8] = {"\u2581", "\u2582", "\u2583", "\u2584",
                                          "\u2585", "\u2586", "\u2587", "\u2588"};
    char head[64], scale[64];
    unsigned count = m->nspark < MONITOR_SPARK ? m->nspark : MONITOR_SPARK, first, i, w;
    const char *v = m->val[f][0] ? m->val[f] : "-";
    double lo = 0.0, hi = 0.0;
    int d = decimals(v), any = 0;
    first = m->nspark - count;
    for (i = first; i < m->nspark; i++) {
        double x = m->spark[f][i % MONITOR_SPARK];
        if (isnan(x))
            continue;
        lo = x < lo ? x : lo;
        hi = !any || x > hi ? x : hi;
        any = 1;
    }
    if (hi < 0.0)
        hi = 0.0;
    snprintf(head, sizeof head, "%-*s %8s  ", (int)width, m->show[f], v);
    if (strcmp(m->show[f], "n") == 0 && m->have_N) {
        hi = (double)m->N; /* n is at most N: the sparkline shows how near */
        snprintf(scale, sizeof scale, "  %.*f..%lu", lo < 0.0 ? d : 0, lo, m->N);
    } else if (any && lo < 0.0)
        snprintf(scale, sizeof scale, "  %.*f..%.*f", d, lo, d, hi);
    else if (any)
        snprintf(scale, sizeof scale, "  0..%.*f", d, hi);
    else
        scale[0] = '\0';
    put(o, head);
    w = o->cols + strlen(scale) < o->max ? o->max - o->cols - (unsigned)strlen(scale) : 0;
    if (count > w)
        first = m->nspark - w;
    for (i = first; i < m->nspark; i++) {
        double x = m->spark[f][i % MONITOR_SPARK];
        int level = hi > lo ? (int)((x - lo) / (hi - lo) * 7.0 + 0.5) : 0;
        if (isnan(x)) {
            put(o, " ");
            continue;
        }
        put_escape(o, blocks[level < 0 ? 0 : level > 7 ? 7 : level]);
        o->cols++;
    }
    put(o, scale);
}

void monitor_live_draw(monitor_t *m)
{
    static line_t lines[1 + MONITOR_MAX_SHOW];
    unsigned cols = term_cols(), k = 1 + m->nshow, i, width = 1;
    for (i = 0; i < m->nshow; i++)
        if (strlen(m->show[i]) > width)
            width = (unsigned)strlen(m->show[i]);
    for (i = 0; i < k; i++) {
        lines[i].len = 0;
        lines[i].cols = 0;
        lines[i].max = cols > 1 ? cols - 1 : 1; /* no line may wrap: the redraw counts lines */
        lines[i].b[0] = '\0';
        if (i == 0)
            status_line(m, &lines[0]);
        else
            field_line(m, i - 1, width, &lines[i]);
    }
    /* Back to the first line of the view on the screen, then each line anew. */
    if (m->live_lines > 1)
        printf("\r\033[%uA", m->live_lines - 1);
    for (i = 0; i < k; i++) {
        fputs("\r\033[K", stdout);
        fputs(lines[i].b, stdout);
        if (i + 1 < k)
            fputc('\n', stdout);
    }
    m->live_lines = k;
    fflush(stdout);
}

void monitor_live_close(monitor_t *m)
{
    if (m->live_lines)
        fputc('\n', stdout);
    m->live_lines = 0;
}
