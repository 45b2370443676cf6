/* statline_plot.c - plot lines (docs/protocol.md, format plot): what the
 * Arduino IDE's Serial Plotter reads, so no checksum. Two forms are read:
 * label:value pairs, each line naming its values, which the console sends;
 * and a header of labels alone as the first line of a run, then lines of
 * bare values in the header's order. The labels are the keys, whatever they
 * say ("J", "Jx1000"); nothing is assumed about which a board sends. */
#include <string.h>
#include "monitor/statline_priv.h"

/* Between the pieces of a plot line: one space, tab or comma. */
static int is_sep(char c)
{
    return c == ' ' || c == '\t' || c == ',';
}

/* Cut s at every separator into tok[]; the number of pieces (empty ones
 * included), or 0 when there are more than STATLINE_MAX_FIELDS. */
static unsigned cut(char *s, char **tok)
{
    unsigned n = 0;
    for (;;) {
        if (n == STATLINE_MAX_FIELDS)
            return 0;
        tok[n++] = s;
        while (*s && !is_sep(*s))
            s++;
        if (!*s)
            return n;
        *s++ = '\0';
    }
}

/* A header's label starts with a letter: "t J v S n" is one, an echoed
 * "set mcs 200" is not. */
static int label_ok(const char *s)
{
    return ((*s >= 'A' && *s <= 'Z') || (*s >= 'a' && *s <= 'z')) && statline_key_ok(s);
}

/* Labels alone, at least two: kept in the state for the rows that follow. */
static statline_kind_t header(statline_state_t *st, statline_line_t *out, size_t len, char **tok,
                              unsigned n)
{
    unsigned i;
    if (n < 2)
        return statline_reject(out);
    for (i = 0; i < n; i++)
        if (!label_ok(tok[i]))
            return statline_reject(out);
    if (statline_duplicate((const char *const *)tok, n))
        return statline_reject(out);
    return statline_keep_header(st, out, len, tok, n, 1);
}

statline_kind_t statline_plot(statline_state_t *st, statline_line_t *out, size_t len,
                              int after_running)
{
    char *tok[STATLINE_MAX_FIELDS];
    unsigned n = cut(out->buf, tok), i;
    if (n == 0)
        return statline_reject(out);
    if (!strchr(tok[0], ':')) {
        if (after_running)
            return header(st, out, len, tok, n);
        /* Bare values: a row under the plot header. */
        if (!st->plot_hdr || n != st->ncols)
            return statline_reject(out);
        for (i = 0; i < n; i++) {
            if (!statline_decimal_ok(tok[i]))
                return statline_reject(out);
            out->key[i] = st->hdr + st->col[i];
            out->val[i] = tok[i];
        }
        out->n = n;
        return out->kind = STATLINE_PLOT;
    }
    for (i = 0; i < n; i++) {
        char *colon = strchr(tok[i], ':');
        if (!colon)
            return statline_reject(out);
        *colon = '\0';
        out->key[i] = tok[i];
        out->val[i] = colon + 1;
        if (!statline_key_ok(out->key[i]) || !statline_decimal_ok(out->val[i]))
            return statline_reject(out);
    }
    if (statline_duplicate(out->key, n))
        return statline_reject(out);
    out->n = n;
    return out->kind = STATLINE_PLOT;
}
