/* shard.c - a sweep's parts: their tag and key, merging them back in order,
 * and resuming a run that stopped. */
#define _POSIX_C_SOURCE 200809L
#include "sweep/shard.h"
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

#define TAG "# antjam shard "

/* A whole number of digits only into *v (at most max). */
static bool whole(const char **p, unsigned max, unsigned *v)
{
    const char *s = *p;
    unsigned long long n = 0;
    if (*s < '0' || *s > '9')
        return false;
    while (*s >= '0' && *s <= '9') {
        n = n * 10u + (unsigned)(*s++ - '0');
        if (n > max)
            return false;
    }
    *v = (unsigned)n;
    *p = s;
    return true;
}

int shard_parse(const char *text, shard_t *s, char *err, size_t errlen)
{
    const char *p = text;
    unsigned k, m;
    if (!whole(&p, SHARD_MAX, &k) || *p++ != '/' || !whole(&p, SHARD_MAX, &m) || *p) {
        snprintf(err, errlen, "want k/m, whole numbers with 0 <= k < m <= %u (got '%.40s')",
                 SHARD_MAX, text);
        return -1;
    }
    if (m < 1u || k >= m) {
        snprintf(err, errlen, "k must be below m, from 0 (got '%.40s')", text);
        return -1;
    }
    s->k = k;
    s->m = m;
    return 0;
}

unsigned shard_item_rows(unsigned per, unsigned rows, unsigned i)
{
    unsigned first = i * per;
    if (first >= rows)
        return 0;
    return rows - first < per ? rows - first : per;
}

int shard_tag(char *buf, size_t size, const shard_t *s, unsigned items, unsigned per,
              unsigned rows, const char *key)
{
    int n = snprintf(buf, size, TAG "%u/%u items=%u per=%u rows=%u of:%s\n", s->k, s->m, items,
                     per, rows, key);
    return n < 0 || (size_t)n >= size ? -1 : 0;
}

typedef struct {
    const char *path;
    char *text;      /* the whole file */
    shard_t s;
    unsigned items, per, rows;
    const char *key; /* in text, up to its newline */
    size_t key_len;
    char *header;    /* the CSV header line, with its newline */
    char *next;      /* the next row to take */
    unsigned nrows;  /* complete rows after the header */
} part_t;

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    char *buf = NULL;
    size_t len = 0, cap = 0, got;
    if (!f)
        return NULL;
    do {
        if (cap - len < 65536u) {
            char *nb = realloc(buf, cap = cap * 2u + 65536u);
            if (!nb) {
                free(buf);
                fclose(f);
                return NULL;
            }
            buf = nb;
        }
        got = fread(buf + len, 1, cap - len - 1u, f);
        len += got;
    } while (got);
    if (ferror(f)) {
        free(buf);
        fclose(f);
        return NULL;
    }
    fclose(f);
    buf[len] = '\0';
    return buf;
}

static size_t line_len(const char *s)
{
    const char *e = strchr(s, '\n');
    return e ? (size_t)(e - s) + 1u : strlen(s);
}

/* Read and check one part on its own. 0, or 1 after a message. */
static int read_part(part_t *p)
{
    const char *q;
    char *r;
    p->text = slurp(p->path);
    if (!p->text) {
        fprintf(stderr, "antjam merge: %s: cannot read it\n", p->path);
        return 1;
    }
    q = p->text;
    if (strncmp(q, TAG, sizeof TAG - 1u)) {
        fprintf(stderr, "antjam merge: %s: not a shard (no '" TAG "k/m ...' first line)\n",
                p->path);
        return 1;
    }
    q += sizeof TAG - 1u;
    if (!whole(&q, SHARD_MAX, &p->s.k) || *q++ != '/' || !whole(&q, SHARD_MAX, &p->s.m) ||
        p->s.k >= p->s.m || strncmp(q, " items=", 7) || (q += 7, !whole(&q, ~0u, &p->items)) ||
        strncmp(q, " per=", 5) || (q += 5, !whole(&q, ~0u, &p->per)) || !p->per ||
        strncmp(q, " rows=", 6) || (q += 6, !whole(&q, ~0u, &p->rows)) ||
        strncmp(q, " of:", 4) || p->rows > (unsigned long long)p->items * p->per ||
        (p->items && p->rows <= (unsigned long long)(p->items - 1u) * p->per)) {
        fprintf(stderr, "antjam merge: %s: its shard tag is damaged\n", p->path);
        return 1;
    }
    p->key = q + 4;
    p->key_len = line_len(p->key);
    if (!p->key_len || p->key[p->key_len - 1u] != '\n') {
        fprintf(stderr, "antjam merge: %s: nothing after its shard tag\n", p->path);
        return 1;
    }
    p->header = (char *)p->key + p->key_len;
    if (!*p->header || p->header[line_len(p->header) - 1u] != '\n') {
        fprintf(stderr, "antjam merge: %s: no CSV header after its shard tag\n", p->path);
        return 1;
    }
    p->next = p->header + line_len(p->header);
    p->nrows = 0;
    for (r = p->next; *r; r += line_len(r)) {
        if (r[line_len(r) - 1u] != '\n') {
            fprintf(stderr, "antjam merge: %s: its last row is cut short (an interrupted run:"
                            " rerun that shard, or resume it)\n", p->path);
            return 1;
        }
        p->nrows++;
    }
    return 0;
}

/* The rows shard k of the split of p owns. */
static unsigned owned_rows(const part_t *p, unsigned k)
{
    unsigned i, n = 0;
    for (i = k; i < p->items; i += p->s.m)
        n += shard_item_rows(p->per, p->rows, i);
    return n;
}

static int check_parts(part_t *pt, unsigned n)
{
    unsigned i, j, m = pt[0].s.m;
    for (i = 0; i < n; i++) {
        const part_t *a = &pt[0], *b = &pt[i];
        unsigned want;
        if (b->s.m != m || b->items != a->items || b->per != a->per || b->rows != a->rows ||
            b->key_len != a->key_len || memcmp(b->key, a->key, a->key_len)) {
            fprintf(stderr, "antjam merge: %s and %s are shards of different sweeps (or of"
                            " different splits)\n", a->path, b->path);
            return 1;
        }
        if (line_len(b->header) != line_len(a->header) ||
            memcmp(b->header, a->header, line_len(a->header))) {
            fprintf(stderr, "antjam merge: %s and %s have different CSV headers\n", a->path,
                    b->path);
            return 1;
        }
        for (j = 0; j < i; j++)
            if (pt[j].s.k == b->s.k) {
                fprintf(stderr, "antjam merge: shard %u/%u is given twice: %s and %s\n", b->s.k,
                        m, pt[j].path, b->path);
                return 1;
            }
        want = owned_rows(b, b->s.k);
        if (b->nrows != want) {
            fprintf(stderr, "antjam merge: %s: %u rows, but shard %u/%u of this sweep has %u"
                            " (%s)\n", b->path, b->nrows, b->s.k, m, want,
                    b->nrows < want ? "a run cut short: rerun or resume it" : "rows extra");
            return 1;
        }
    }
    for (i = 0; i < m; i++) {
        for (j = 0; j < n && pt[j].s.k != i; j++)
            ;
        if (j == n) {
            fprintf(stderr, "antjam merge: shard %u/%u is missing (%u of %u given)\n", i, m, n, m);
            return 1;
        }
    }
    return 0;
}

int shard_merge(const char *const *paths, unsigned n, FILE *out)
{
    part_t *pt = calloc(n ? n : 1u, sizeof *pt);
    part_t **by_k = NULL;
    unsigned i, r;
    int st = 1;
    if (!pt || !n) {
        fprintf(stderr, "antjam merge: %s\n", n ? "out of memory" : "no shard given");
        free(pt);
        return 1;
    }
    for (i = 0; i < n; i++) {
        pt[i].path = paths[i];
        if (read_part(&pt[i]))
            goto done;
    }
    if (check_parts(pt, n))
        goto done;
    by_k = calloc(pt[0].s.m, sizeof *by_k);
    if (!by_k) {
        fprintf(stderr, "antjam merge: out of memory\n");
        goto done;
    }
    for (i = 0; i < n; i++)
        by_k[pt[i].s.k] = &pt[i];
    fwrite(pt[0].header, 1, line_len(pt[0].header), out);
    for (i = 0; i < pt[0].items; i++) {
        part_t *p = by_k[i % pt[0].s.m];
        for (r = shard_item_rows(p->per, p->rows, i); r; r--) {
            size_t len = line_len(p->next);
            fwrite(p->next, 1, len, out);
            p->next += len;
        }
    }
    if (fflush(out) || ferror(out)) {
        fprintf(stderr, "antjam merge: write error\n");
        goto done;
    }
    st = 0;
done:
    for (i = 0; i < n; i++)
        free(pt[i].text);
    free(pt);
    free(by_k);
    return st;
}

int shard_key(const cli_args_t *a, const char *const *skip, char *buf, size_t size)
{
    size_t len = 0;
    unsigned i;
    buf[0] = '\0';
    for (i = 0; i < a->n; i++) {
        const char *name = a->flag[i]->name, *v = cli_text(a, name);
        const char *const *k;
        int n;
        for (k = skip; *k && strcmp(*k, name); k++)
            ;
        if (*k || !v)
            continue;
        n = snprintf(buf + len, size - len, a->flag[i]->arg ? " --%s=%s" : " --%s", name, v);
        if (n < 0 || (size_t)n >= size - len)
            return -1;
        for (; *(buf + len); len++)
            if ((unsigned char)buf[len] < 0x20u || buf[len] == 0x7f)
                buf[len] = '?';
    }
    return 0;
}

/* Whether the first len bytes of text are a start of head. */
static bool head_start(const char *text, size_t len, const char *head)
{
    return len <= strlen(head) && memcmp(text, head, len) == 0;
}

/* Check what path holds against the run; the bytes to keep into *keep. */
static int resume_scan(const char *path, const char *text, const shard_run_t *run,
                       unsigned *done, size_t *keep)
{
    size_t hl = strlen(run->head), len = strlen(text);
    const char *q;
    unsigned j, r, nr, row = 0;
    *done = 0;
    *keep = 0;
    if (len < hl) {
        if (head_start(text, len, run->head))
            return 0;
        fprintf(stderr, "antjam sweep: --resume %s: its first lines are not this sweep's"
                        " (other flags, or another file)\n", path);
        return 1;
    }
    if (memcmp(text, run->head, hl)) {
        fprintf(stderr, "antjam sweep: --resume %s: its first lines are not this sweep's"
                        " (other flags, or another file)\n", path);
        return 1;
    }
    q = text + hl;
    *keep = hl;
    for (j = 0; j < run->items; j++) {
        nr = run->rows(run->ctx, j);
        for (r = 0; r < nr; r++) {
            size_t l = line_len(q);
            if (!l || q[l - 1u] != '\n')
                return 0; /* the item is incomplete: it runs again */
            if (!run->row_ok(run->ctx, j, r, q, l - 1u)) {
                fprintf(stderr, "antjam sweep: --resume %s: row %u after the header is not"
                                " this sweep's (other flags?): %.*s\n",
                        path, row + 1u, (int)(l - 1u < 60u ? l - 1u : 60u), q);
                return 1;
            }
            q += l;
            row++;
        }
        *keep = (size_t)(q - text);
        ++*done;
    }
    if (*q) {
        fprintf(stderr, "antjam sweep: --resume %s: it has more rows than this sweep\n", path);
        return 1;
    }
    return 0;
}

int shard_resume(const char *path, const shard_run_t *run, unsigned *done, bool *fresh)
{
    FILE *f = fopen(path, "rb");
    char *text;
    size_t keep;
    *done = 0;
    *fresh = true;
    if (!f) {
        /* A new file: the whole run goes into it. */
        if (!freopen(path, "wb", stdout)) {
            fprintf(stderr, "antjam sweep: --resume %s: cannot create it\n", path);
            return 1;
        }
        return 0;
    }
    fclose(f);
    if (!(text = slurp(path))) {
        fprintf(stderr, "antjam sweep: --resume %s: cannot read it\n", path);
        return 1;
    }
    if (resume_scan(path, text, run, done, &keep)) {
        free(text);
        return 1;
    }
    *fresh = keep < strlen(run->head);
    if (*fresh)
        keep = 0;
    if (keep < strlen(text)) {
        /* Cut what runs again; rows complete but of an incomplete item too. */
        f = fopen(path, "r+b");
        if (!f || ftruncate(fileno(f), (off_t)keep) != 0) {
            fprintf(stderr, "antjam sweep: --resume %s: cannot cut its last, incomplete"
                            " rows\n", path);
            if (f)
                fclose(f);
            free(text);
            return 1;
        }
        fclose(f);
    }
    free(text);
    if (!freopen(path, "ab", stdout)) {
        fprintf(stderr, "antjam sweep: --resume %s: cannot append to it\n", path);
        return 1;
    }
    return 0;
}
