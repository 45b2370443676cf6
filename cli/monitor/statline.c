/* statline.c - the protocol's lines, checked byte by byte (docs/protocol.md);
 * plot lines, which have no checksum, in statline_plot.c. */
#include <string.h>
#include "text/cksum.h"
#include "monitor/statline_priv.h"

void statline_init(statline_state_t *st)
{
    st->proto = STATLINE_PROTOCOL;
    st->ncols = 0;
    st->plot_hdr = 0;
    st->after_running = 0;
    st->hdr[0] = '\0';
}

unsigned statline_xor(const char *s, size_t n)
{
    unsigned x = 0;
    while (n--)
        x ^= (unsigned char)*s++;
    return x;
}

static int is_digit(char c)
{
    return c >= '0' && c <= '9';
}

static int is_key_char(char c)
{
    return is_digit(c) || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
}

/* Only uppercase: the protocol prints them so, and "*4f" is then no checksum. */
static int hex_value(char c)
{
    if (is_digit(c))
        return c - '0';
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}

static int printable(const char *s, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        if ((unsigned char)s[i] < 0x20 || (unsigned char)s[i] > 0x7E)
            return 0;
    return 1;
}

/* Whether s is not empty and each of its characters is ok. */
static int all_of(const char *s, int (*ok)(char))
{
    if (!*s)
        return 0;
    for (; *s; s++)
        if (!ok(*s))
            return 0;
    return 1;
}

int statline_key_ok(const char *s)
{
    return all_of(s, is_key_char);
}

static int valid_whole(const char *s)
{
    return all_of(s, is_digit);
}

/* What fmt_ratio prints: digits with an optional fraction, or "inf" (a ratio
 * over zero). The grammar's value rule admits more ("1.2.3"); no board sends
 * that, so it is refused rather than guessed at. */
int statline_decimal_ok(const char *s)
{
    if (strcmp(s, "inf") == 0)
        return 1;
    if (!is_digit(*s))
        return 0;
    while (is_digit(*s))
        s++;
    if (*s == '.') {
        s++;
        if (!is_digit(*s))
            return 0;
        while (is_digit(*s))
            s++;
    }
    return *s == '\0';
}

/* Cut s at every sep into tok[]; returns the number of pieces (empty ones
 * included), or 0 when there are more than max. */
static unsigned split(char *s, char sep, char **tok, unsigned max)
{
    unsigned n = 0;
    for (;;) {
        char *e = strchr(s, sep);
        if (n == max)
            return 0;
        tok[n++] = s;
        if (!e)
            return n;
        *e = '\0';
        s = e + 1;
    }
}

int statline_duplicate(const char *const *key, unsigned n)
{
    unsigned i, j;
    for (i = 0; i < n; i++)
        for (j = i + 1; j < n; j++)
            if (strcmp(key[i], key[j]) == 0)
                return 1;
    return 0;
}

statline_kind_t statline_reject(statline_line_t *out)
{
    out->n = 0;
    out->text = "";
    out->code = 0;
    return out->kind = STATLINE_OTHER;
}

/* Tokens i0 .. n-1 as key=value fields of out, each key valid and each
 * value a decimal (decimal) or any non-empty text; false when one is not. */
static bool kv_fields(statline_line_t *out, char *const *tok, unsigned i0, unsigned n, bool decimal)
{
    unsigned i;
    for (i = i0; i < n; i++) {
        char *eq = strchr(tok[i], '=');
        if (!eq)
            return false;
        *eq = '\0';
        out->key[i] = tok[i];
        out->val[i] = eq + 1;
        if (!statline_key_ok(out->key[i]) ||
            !(decimal ? statline_decimal_ok(out->val[i]) : *out->val[i] != 0))
            return false;
    }
    return true;
}

/* "key=value key=value ...": the fields of a text stats line or end line. */
static statline_kind_t text_fields(statline_line_t *out, char *s, statline_kind_t kind)
{
    char *tok[STATLINE_MAX_FIELDS];
    unsigned n = split(s, ' ', tok, STATLINE_MAX_FIELDS);
    if (n == 0 || !kv_fields(out, tok, 0, n, true))
        return statline_reject(out);
    out->n = n;
    if (statline_duplicate(out->key, n))
        return statline_reject(out);
    if (kind == STATLINE_RECORD &&
        (n < 2 || strcmp(out->key[0], "t") != 0 || !valid_whole(out->val[0])))
        return statline_reject(out);
    return out->kind = kind;
}

/* "t,J,v,S,n": kept in the state, so the rows that follow can be read. */
static statline_kind_t csv_header(statline_state_t *st, statline_line_t *out, size_t len)
{
    char *tok[STATLINE_MAX_FIELDS];
    unsigned n = split(out->buf, ',', tok, STATLINE_MAX_FIELDS), i;
    if (n < 2 || strcmp(tok[0], "t") != 0)
        return statline_reject(out);
    for (i = 0; i < n; i++)
        if (!statline_key_ok(tok[i]))
            return statline_reject(out);
    if (statline_duplicate((const char *const *)tok, n))
        return statline_reject(out);
    return statline_keep_header(st, out, len, tok, n, 0);
}

statline_kind_t statline_keep_header(statline_state_t *st, statline_line_t *out, size_t len,
                                     char **tok, unsigned n, int plot)
{
    unsigned i;
    memcpy(st->hdr, out->buf, len + 1);
    for (i = 0; i < n; i++) {
        st->col[i] = (unsigned short)(tok[i] - out->buf);
        out->key[i] = st->hdr + st->col[i];
        out->val[i] = "";
    }
    st->ncols = n;
    st->plot_hdr = plot;
    out->n = n;
    return out->kind = plot ? STATLINE_PLOT_HEADER : STATLINE_HEADER;
}

/* A csv row under the current header: "200,0.1000,..." or "end,0.075,...". */
static statline_kind_t csv_row(statline_state_t *st, statline_line_t *out, statline_kind_t kind)
{
    char *tok[STATLINE_MAX_FIELDS];
    unsigned n, i, first;
    if (st->ncols == 0 || st->plot_hdr)
        return statline_reject(out);
    n = split(out->buf, ',', tok, STATLINE_MAX_FIELDS);
    if (n != st->ncols)
        return statline_reject(out);
    if (kind == STATLINE_RECORD ? !valid_whole(tok[0]) : strcmp(tok[0], "end") != 0)
        return statline_reject(out);
    for (i = 1; i < n; i++)
        if (!statline_decimal_ok(tok[i]))
            return statline_reject(out);
    /* The end row's t column holds the word "end", not a time. */
    first = kind == STATLINE_END ? 1u : 0u;
    for (i = first; i < n; i++) {
        out->key[i - first] = st->hdr + st->col[i];
        out->val[i - first] = tok[i];
    }
    out->n = n - first;
    if (kind == STATLINE_END)
        st->ncols = 0;
    return out->kind = kind;
}

/* The picture in front of a view line's fields (docs/protocol.md, format
 * view): column characters and the SGR colour sequences ESC [ digits m, then
 * one space. Returns where the fields start, or NULL when s has no picture. */
static char *skip_view(char *s)
{
    char *p = s;
    for (;;) {
        if (*p == '.' || *p == '>' || *p == '<' || *p == 'X') {
            p++;
        } else if (p[0] == '\033' && p[1] == '[') {
            p += 2;
            while (is_digit(*p))
                p++;
            if (*p++ != 'm')
                return NULL;
        } else {
            break;
        }
    }
    return p != s && *p == ' ' ? p + 1 : NULL;
}

/* A line whose checksum held: it must be data, in full. */
static statline_kind_t data_line(statline_state_t *st, statline_line_t *out, size_t len)
{
    char *b = out->buf, *f;
    statline_kind_t k;
    /* A view line: its fields are a text stats line's, after the picture. */
    if ((f = skip_view(b)) != NULL) {
        if (!printable(f, len - (size_t)(f - b)) || strncmp(f, "t=", 2) != 0)
            return statline_reject(out);
        return text_fields(out, f, STATLINE_RECORD);
    }
    if (!printable(b, len))
        return statline_reject(out);
    if (strncmp(b, "t=", 2) == 0)
        return text_fields(out, b, STATLINE_RECORD);
    if (strncmp(b, "end ", 4) == 0) {
        k = text_fields(out, b + 4, STATLINE_END);
        if (k == STATLINE_END)
            st->ncols = 0;
        return k;
    }
    if (strncmp(b, "t,", 2) == 0)
        return csv_header(st, out, len);
    if (strncmp(b, "end,", 4) == 0)
        return csv_row(st, out, STATLINE_END);
    if (is_digit(b[0]))
        return csv_row(st, out, STATLINE_RECORD);
    return statline_reject(out);
}

/* "antjam 0.1.0 board=uno clock=16000000 max_l=500 protocol=2" */
static statline_kind_t banner(statline_state_t *st, statline_line_t *out)
{
    char *tok[STATLINE_MAX_FIELDS];
    char *s = out->buf + 7; /* after "antjam " */
    unsigned n = split(s, ' ', tok, STATLINE_MAX_FIELDS);
    const char *v;
    if (n < 2)
        return statline_reject(out);
    for (v = tok[0]; *v; v++)
        if (!is_key_char(*v) && *v != '.' && *v != '-' && *v != '+')
            return statline_reject(out);
    if (!*tok[0])
        return statline_reject(out);
    out->key[0] = "version";
    out->val[0] = tok[0];
    if (!kv_fields(out, tok, 1, n, false))
        return statline_reject(out);
    out->n = n;
    st->ncols = 0; /* a board that starts again starts without a header */
    if ((v = statline_field(out, "protocol")) != NULL)
        st->proto = strcmp(v, "1") == 0 ? 1u : strcmp(v, "2") == 0 ? 2u : 0u;
    return out->kind = STATLINE_BANNER;
}

/* Lines without a checksum: replies, the banner and plot lines, all
 * printable text. */
static statline_kind_t plain_line(statline_state_t *st, statline_line_t *out, size_t len,
                                  int after_running)
{
    char *b = out->buf;
    if (!printable(b, len))
        return statline_reject(out);
    if (strcmp(b, "OK") == 0) {
        out->text = "";
        return out->kind = STATLINE_OK;
    }
    if (strncmp(b, "OK ", 3) == 0) {
        out->text = b + 3;
        if (!*out->text || strchr(out->text, ' '))
            return statline_reject(out);
        if (strcmp(out->text, "running") == 0)
            st->after_running = 1;
        /* A plot run has no end line: its header lasts until the run ends. */
        if (st->plot_hdr && (strcmp(out->text, "done") == 0 || strcmp(out->text, "stopped") == 0))
            st->ncols = 0;
        return out->kind = STATLINE_OK;
    }
    if (strncmp(b, "ERR ", 4) == 0) {
        const char *s = b + 4;
        unsigned code = 0, digits = 0;
        while (is_digit(*s) && digits < 3) {
            code = code * 10u + (unsigned)(*s++ - '0');
            digits++;
        }
        if (digits == 0 || *s != ' ' || !s[1])
            return statline_reject(out);
        out->code = code;
        out->text = s + 1;
        return out->kind = STATLINE_ERR;
    }
    if (strncmp(b, "antjam ", 7) == 0)
        return banner(st, out);
    return statline_plot(st, out, len, after_running);
}

/* The checksum's hex digits: 4 in version 2, 2 in version 1, none in a
 * version not known here. */
static size_t digits(const statline_state_t *st)
{
    return st->proto == 2 ? 4u : st->proto == 1 ? 2u : 0u;
}

/* Whether the line ends in "*" and the checksum's digits, and their value. */
static int has_sum(const statline_state_t *st, const char *line, size_t len, unsigned *sum)
{
    size_t d = digits(st), i;
    if (d == 0 || len < d + 1u || line[len - d - 1u] != '*')
        return 0;
    *sum = 0;
    for (i = len - d; i < len; i++) {
        if (hex_value(line[i]) < 0)
            return 0;
        *sum = *sum * 16u + (unsigned)hex_value(line[i]);
    }
    return 1;
}

statline_kind_t statline_parse(statline_state_t *st, const char *line, size_t len, statline_line_t *out)
{
    size_t body;
    unsigned sum;
    int after_running = st->after_running;
    st->after_running = 0; /* only the line right after OK running */
    out->n = 0;
    out->text = "";
    out->code = 0;
    out->buf[0] = '\0';
    if (len == 0)
        return out->kind = STATLINE_BLANK;
    if (len > STATLINE_MAX_LINE)
        return out->kind = STATLINE_OTHER;
    memcpy(out->buf, line, len);
    out->buf[len] = '\0';
    /* The prompt comes first: what a person types may end in anything. */
    if (line[0] == '>' && (len == 1 || line[1] == ' ')) {
        const char *t = out->buf;
        if (!printable(t, len))
            return statline_reject(out);
        while (t[0] == '>' && (t[1] == ' ' || t[1] == '\0'))
            t += t[1] ? 2 : 1;
        out->text = t;
        return out->kind = STATLINE_ECHO;
    }
    if (has_sum(st, line, len, &sum)) {
        body = len - 1u - digits(st);
        if ((st->proto == 1 ? statline_xor(line, body) : cksum_crc(line, (unsigned)body)) != sum) {
            out->buf[0] = '\0';
            return out->kind = STATLINE_BAD_SUM;
        }
        out->buf[body] = '\0';
        return data_line(st, out, body);
    }
    return plain_line(st, out, len, after_running);
}

const char *statline_field(const statline_line_t *l, const char *key)
{
    unsigned i;
    for (i = 0; i < l->n; i++)
        if (strcmp(l->key[i], key) == 0)
            return l->val[i];
    return NULL;
}
