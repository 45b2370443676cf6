/* cli.c - table-driven flags, usage from the table, one-line errors. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "base/aj_err.h"
#include "cli.h"
#include "text/parse.h"
#include "port.h"

static const cli_flag_t help_flag = {"help", NULL, NULL, "print this help and exit"};

static int find(const cli_args_t *a, const char *name, size_t len)
{
    unsigned i;
    for (i = 0; i < a->n; i++)
        if (strlen(a->flag[i]->name) == len && strncmp(a->flag[i]->name, name, len) == 0)
            return (int)i;
    return -1;
}

/* The index of a flag the code asks for by name: a name missing from the
 * tables is a bug in the harness, not bad input. */
static unsigned must_find(const cli_args_t *a, const char *name)
{
    int i = find(a, name, strlen(name));
    if (i < 0) {
        fprintf(stderr, "antjam %s: internal error: no flag --%s\n", a->cmd->name, name);
        port_exit(CLI_EXIT_FAIL);
    }
    return (unsigned)i;
}

static void gather(cli_args_t *a, const cli_cmd_t *cmd)
{
    const cli_flag_t *const *t;
    const cli_flag_t *f;
    a->cmd = cmd;
    a->n = 0;
    for (t = cmd->tables; *t; t++)
        for (f = *t; f->name; f++) {
            if (a->n == CLI_MAX_FLAGS) {
                fprintf(stderr, "antjam %s: internal error: more than %d flags\n", cmd->name,
                        CLI_MAX_FLAGS);
                port_exit(CLI_EXIT_FAIL);
            }
            a->flag[a->n] = f;
            a->val[a->n++] = NULL;
        }
}

int cli_fail(const cli_args_t *a, const char *name, const char *fmt, ...)
{
    va_list ap;
    char *msg;
    int n;
    fprintf(stderr, "antjam %s: ", a->cmd->name);
    if (name)
        fprintf(stderr, "--%s: ", name);
    va_start(ap, fmt);
    n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    msg = n > 0 ? malloc((size_t)n + 1u) : NULL;
    if (msg) {
        va_start(ap, fmt);
        vsnprintf(msg, (size_t)n + 1u, fmt, ap);
        va_end(ap);
        if ((unsigned)n <= CLI_MSG_MAX)
            fputs(msg, stderr);
        else /* a huge argument quoted: its start, its end (the limit), not all */
            fprintf(stderr, "%.*s[... %u characters ...]%s", (int)(CLI_MSG_MAX / 2u), msg,
                    (unsigned)n - CLI_MSG_MAX * 3u / 4u, msg + n - CLI_MSG_MAX / 4u);
        free(msg);
    }
    fputc('\n', stderr);
    return CLI_EXIT_USAGE;
}

int cli_parse(cli_args_t *a, const cli_cmd_t *cmd, int argc, char **argv)
{
    aj_out_t out = {port_put, NULL};
    int i;
    gather(a, cmd);
    /* --help wins wherever it stands, so "antjam sca --f 2 --help" helps. */
    for (i = 0; i < argc; i++)
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            cli_usage(cmd, &out);
            return CLI_HELP;
        }
    for (i = 0; i < argc; i++) {
        const char *w = argv[i], *name, *eq;
        size_t len;
        int k;
        if (strncmp(w, "--", 2) != 0)
            return cli_fail(a, NULL, "unexpected argument '%s' (flags are --name value)", w);
        name = w + 2;
        eq = strchr(name, '=');
        len = eq ? (size_t)(eq - name) : strlen(name);
        k = find(a, name, len);
        if (k < 0)
            return cli_fail(a, NULL, "%.*s: unknown flag (antjam %s --help lists them)",
                            (int)(len + 2), w, cmd->name);
        if (a->val[k])
            return cli_fail(a, a->flag[k]->name, "given twice");
        if (!a->flag[k]->arg) {
            if (eq)
                return cli_fail(a, a->flag[k]->name, "takes no value (got '%s')", eq + 1);
            a->val[k] = "";
        } else if (eq) {
            a->val[k] = eq + 1;
        } else if (i + 1 < argc && strncmp(argv[i + 1], "--", 2) != 0) {
            a->val[k] = argv[++i];
        } else {
            return cli_fail(a, a->flag[k]->name, "missing value (--%s %s)", a->flag[k]->name,
                            a->flag[k]->arg);
        }
    }
    return CLI_OK;
}

/* "--name arg", the left column of the usage. */
static unsigned left(const cli_flag_t *f, const aj_out_t *o)
{
    unsigned n = 2u + (unsigned)strlen(f->name);
    if (o) {
        fmt_str(o, "--");
        fmt_str(o, f->name);
    }
    if (f->arg) {
        n += 1u + (unsigned)strlen(f->arg);
        if (o) {
            fmt_char(o, ' ');
            fmt_str(o, f->arg);
        }
    }
    return n;
}

/* The len bytes of word after column `col`, on the next line (indented to
 * `indent`) when they would reach column 80. Returns the column reached. */
static unsigned put_word(const char *word, unsigned len, unsigned col, unsigned indent,
                         const aj_out_t *o)
{
    unsigned i;
    if (col > indent && col + 1u + len > 79u) {
        fmt_char(o, '\n');
        for (col = 0; col < indent; col++)
            fmt_char(o, ' ');
    } else if (col > indent) {
        fmt_char(o, ' ');
        col++;
    }
    for (i = 0; i < len; i++)
        fmt_char(o, word[i]);
    return col + len;
}

/* Words of text after column `col`, wrapped before column 80 onto lines
 * indented to `indent`. Returns the column reached. */
static unsigned wrap(const char *text, unsigned col, unsigned indent, const aj_out_t *o)
{
    while (*text) {
        unsigned len = 0;
        while (text[len] && text[len] != ' ')
            len++;
        col = put_word(text, len, col, indent, o);
        text += len;
        while (*text == ' ')
            text++;
    }
    return col;
}

static void usage_line(const cli_flag_t *f, unsigned width, const aj_out_t *o)
{
    unsigned n, indent = width + 4u;
    fmt_str(o, "  ");
    n = 2u + left(f, o);
    while (n < indent) {
        fmt_char(o, ' ');
        n++;
    }
    n = wrap(f->help, n, indent, o);
    if (f->def) {
        /* "(default x)" kept whole on one line, which it does not pass */
        char buf[CLI_ITEM_MAX + 16u];
        size_t d = strlen(f->def);
        if (d > CLI_ITEM_MAX)
            d = CLI_ITEM_MAX;
        memcpy(buf, "(default ", 9u);
        memcpy(buf + 9, f->def, d);
        buf[9 + d] = ')';
        n = put_word(buf, (unsigned)(10u + d), n, indent, o);
    }
    fmt_char(o, '\n');
}

void cli_usage(const cli_cmd_t *cmd, const aj_out_t *o)
{
    const cli_flag_t *const *t;
    const cli_flag_t *f;
    unsigned width = left(&help_flag, NULL);
    for (t = cmd->tables; *t; t++)
        for (f = *t; f->name; f++)
            if (left(f, NULL) > width)
                width = left(f, NULL);
    fmt_str(o, "usage: antjam ");
    fmt_str(o, cmd->name);
    fmt_char(o, ' ');
    fmt_str(o, cmd->synopsis);
    fmt_str(o, "\n\n");
    fmt_str(o, cmd->about);
    fmt_str(o, "\nflags (--name value or --name=value):\n");
    for (t = cmd->tables; *t; t++)
        for (f = *t; f->name; f++)
            usage_line(f, width, o);
    usage_line(&help_flag, width, o);
    if (cmd->notes) {
        fmt_char(o, '\n');
        fmt_str(o, cmd->notes);
    }
}

bool cli_given(const cli_args_t *a, const char *name)
{
    return a->val[must_find(a, name)] != NULL;
}

bool cli_has(const cli_args_t *a, const char *name)
{
    return find(a, name, strlen(name)) >= 0;
}

const char *cli_text(const cli_args_t *a, const char *name)
{
    unsigned i = must_find(a, name);
    return a->val[i] ? a->val[i] : a->flag[i]->def;
}

static int parse_error(const cli_args_t *a, const char *name, const char *text, int err,
                       uint64_t max)
{
    const char *t = text;
    while (*t == ' ' || *t == '\t')
        t++;
    if (err == AJ_ERR_RANGE && *t == '-')
        return cli_fail(a, name, "%s (got '%s'; it cannot be negative)", aj_strerror(err), text);
    /* UINT64_MAX is no flag's own limit: the caller checks that and says it. */
    if (err == AJ_ERR_RANGE && max != UINT64_MAX)
        return cli_fail(a, name, "%s (got '%s'; at most %llu)", aj_strerror(err), text,
                        (unsigned long long)max);
    return cli_fail(a, name, "%s (got '%s')", aj_strerror(err), text);
}

int cli_seed(const cli_args_t *a, const char *name, uint64_t *seed)
{
    return cli_u64(a, name, cli_text(a, name), CLI_SEED_MAX, seed);
}

int cli_u64(const cli_args_t *a, const char *name, const char *text, uint64_t max,
            uint64_t *out)
{
    int err = parse_u64(text, max, out);
    return err ? parse_error(a, name, text, err, max) : AJ_OK;
}

int cli_fixed(const cli_args_t *a, const char *name, const char *text, unsigned scale,
              uint64_t max, uint64_t *out)
{
    int err = parse_fixed(text, scale, max, false, out);
    uint64_t one = 1;
    unsigned i;
    if (err != AJ_ERR_RANGE || *text == '-') /* a negative: parse_error says so */
        return err ? parse_error(a, name, text, err, max) : AJ_OK;
    /* The maximum in the flag's own units, not in units of 10^-scale. */
    for (i = 0; i < scale; i++)
        one *= 10u;
    if (max % one == 0)
        return cli_fail(a, name, "%s (got '%s'; at most %llu)", aj_strerror(err), text,
                        (unsigned long long)(max / one));
    return cli_fail(a, name, "%s (got '%s'; at most %llu.%0*llu)", aj_strerror(err), text,
                    (unsigned long long)(max / one), (int)scale,
                    (unsigned long long)(max % one));
}

int cli_prob(const cli_args_t *a, const char *name, const char *text, prob_t *out)
{
    int err = parse_prob(text, out);
    return err ? parse_error(a, name, text, err, 0) : AJ_OK;
}

int cli_list_next(const char **pos, char *buf, unsigned size)
{
    const char *s = *pos, *end;
    size_t len;
    if (!s)
        return 0;
    end = strchr(s, ',');
    len = end ? (size_t)(end - s) : strlen(s);
    *pos = end ? end + 1 : NULL;
    if (len + 1u > size)
        return -1;
    memcpy(buf, s, len);
    buf[len] = '\0';
    return 1;
}

int cli_every(const cli_args_t *a, uint64_t n, uint64_t *every)
{
    if (cli_given(a, "every"))
        return cli_u64(a, "every", cli_text(a, "every"), UINT64_MAX, every);
    *every = n / 10u ? n / 10u : 1u;
    return AJ_OK;
}

int cli_list(const cli_args_t *a, const char *name, cli_item_fn each, void *ctx)
{
    const char *pos = cli_text(a, name);
    char item[CLI_ITEM_MAX];
    int got, err;
    while ((got = cli_list_next(&pos, item, sizeof item)) != 0) {
        if (got < 0)
            return cli_fail(a, name, "a list item is longer than %u characters",
                            CLI_ITEM_MAX - 1u);
        if ((err = each(a, name, item, ctx)))
            return err;
    }
    return AJ_OK;
}

/* text[0 .. len-1] into buf, a part of a:b:step. */
static int part(const cli_args_t *a, const char *name, char *buf, const char *text, size_t len)
{
    if (len >= CLI_ITEM_MAX)
        return cli_fail(a, name, "a part is longer than %u characters", CLI_ITEM_MAX - 1u);
    memcpy(buf, text, len);
    buf[len] = '\0';
    return AJ_OK;
}

int cli_range(const cli_args_t *a, const char *name, const char *text, cli_value_fn value,
              uint64_t v[3])
{
    const char *c1 = strchr(text, ':'), *c2 = c1 ? strchr(c1 + 1, ':') : NULL;
    char parts[3][CLI_ITEM_MAX];
    unsigned np = c1 ? 3u : 1u, i;
    int err;
    if ((c1 && !c2) || (c2 && strchr(c2 + 1, ':')))
        return cli_fail(a, name, "give a or a:b:step (got '%s')", text);
    if (!c1)
        err = part(a, name, parts[0], text, strlen(text));
    else if (!(err = part(a, name, parts[0], text, (size_t)(c1 - text))) &&
             !(err = part(a, name, parts[1], c1 + 1, (size_t)(c2 - c1 - 1))))
        err = part(a, name, parts[2], c2 + 1, strlen(c2 + 1));
    if (err)
        return err;
    for (i = 0; i < np; i++)
        if ((err = value(a, name, parts[i], &v[i])))
            return err;
    if (np == 1) {
        v[1] = v[0];
        v[2] = 1;
    }
    if (v[2] == 0)
        return cli_fail(a, name, "the step must be above 0 (got '%s')", parts[2]);
    if (v[1] < v[0])
        return cli_fail(a, name, "the range is empty, b < a (got '%s')", text);
    if ((v[1] - v[0]) / v[2] >= CLI_RANGE_MAX)
        return cli_fail(a, name, "the range has %llu values, at most %u (got '%s')",
                        (unsigned long long)((v[1] - v[0]) / v[2]) + 1u, CLI_RANGE_MAX, text);
    return AJ_OK;
}

typedef struct {
    prob_t *out;
    unsigned max, *n;
} prob_list_t;

static int prob_item(const cli_args_t *a, const char *name, const char *item, void *ctx)
{
    prob_list_t *l = ctx;
    int err;
    if (*l->n == l->max)
        return cli_fail(a, name, "more than %u values", l->max);
    if ((err = cli_prob(a, name, item, &l->out[*l->n])))
        return err;
    (*l->n)++;
    return AJ_OK;
}

int cli_prob_list(const cli_args_t *a, const char *name, prob_t *out, unsigned max,
                  unsigned *n)
{
    prob_list_t l;
    l.out = out;
    l.max = max;
    l.n = n;
    *n = 0;
    return cli_list(a, name, prob_item, &l);
}

void cli_put_file(void *ctx, char c)
{
    putc((unsigned char)c, (FILE *)ctx);
}
