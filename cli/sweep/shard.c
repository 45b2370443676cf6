/* shard.c - a sweep's parts: their tag, the files merge and --resume read,
 * and merging the parts back in order. */
#define _POSIX_C_SOURCE 200809L
#include "sweep/shard.h"
#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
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

/* What a file that is not a regular one is, for the message. */
static const char *file_kind(mode_t m)
{
    if (S_ISDIR(m))
        return "a directory";
    if (S_ISFIFO(m))
        return "a FIFO or pipe";
    if (S_ISCHR(m) || S_ISBLK(m))
        return "a device";
    if (S_ISSOCK(m))
        return "a socket";
    return "a special file";
}

int shard_open(const char *who, const char *path, bool missing_ok, int *fd, size_t *size)
{
    struct stat st;
    /* O_NONBLOCK: opening a FIFO with no writer does not wait for one. */
    int f = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY);
    if (f < 0) {
        if (missing_ok && errno == ENOENT)
            return -1;
        fprintf(stderr, "%s%s: cannot read it (%s)\n", who, path, strerror(errno));
        return 1;
    }
    if (fstat(f, &st) != 0) {
        fprintf(stderr, "%s%s: cannot read it (%s)\n", who, path, strerror(errno));
        close(f);
        return 1;
    }
    if (!S_ISREG(st.st_mode)) {
        fprintf(stderr, "%s%s: %s, not a regular file (only a regular file is read)\n", who,
                path, file_kind(st.st_mode));
        close(f);
        return 1;
    }
    *fd = f;
    *size = (size_t)st.st_size;
    return 0;
}

int shard_read(const char *who, const char *path, int fd, size_t max, bool line, char **buf,
               size_t *len)
{
    size_t cap = *buf ? *len + 1u : 0;
    for (;;) {
        ssize_t got;
        if (*len > max)
            return 2;
        if (line && *buf && memchr(*buf, '\n', *len))
            return 0;
        if (cap - *len < 2u) {
            /* Doubling, up to one byte past max (and the NUL). */
            size_t want = cap < 32768u ? 65536u : cap * 2u;
            char *nb = realloc(*buf, want = want < max + 2u ? want : max + 2u);
            if (!nb) {
                fprintf(stderr, "%s%s: out of memory\n", who, path);
                return 1;
            }
            *buf = nb;
            (*buf)[*len] = '\0';
            cap = want;
        }
        got = read(fd, *buf + *len, cap - *len - 1u);
        if (got < 0 && errno == EINTR)
            continue;
        if (got < 0) {
            fprintf(stderr, "%s%s: read error (%s)\n", who, path, strerror(errno));
            return 1;
        }
        if (got == 0)
            return 0;
        *len += (size_t)got;
        (*buf)[*len] = '\0';
    }
}

typedef struct {
    const char *path;
    char *text;      /* the whole file, NUL-terminated */
    size_t len;
    shard_t s;
    unsigned items, per, rows;
    char *header;    /* the CSV header line, with its newline */
    char *next;      /* the next row to take */
    unsigned nrows;  /* complete rows after the header */
    unsigned seen;   /* rows checked */
} part_t;

static size_t line_len(const char *s)
{
    const char *e = strchr(s, '\n');
    return e ? (size_t)(e - s) + 1u : strlen(s);
}

/* The rows shard k of m owns in a sweep of items items, per rows each,
 * rows in all. */
static unsigned owned_rows(unsigned items, unsigned per, unsigned rows, unsigned k, unsigned m)
{
    unsigned i, n = 0;
    for (i = k; i < items; i += m)
        n += shard_item_rows(per, rows, i);
    return n;
}

/* The tag line of p's text into p: 0, or 1 after a message. key and *klen
 * get the key (up to its newline). */
static int parse_tag(part_t *p, const char **key, size_t *klen)
{
    const char *q = p->text;
    size_t l;
    if (strncmp(q, TAG, sizeof TAG - 1u)) {
        fprintf(stderr, "antjam merge: %s: not a shard (no '" TAG "k/m ...' first line)\n",
                p->path);
        return 1;
    }
    q += sizeof TAG - 1u;
    if (!whole(&q, SHARD_MAX, &p->s.k) || *q++ != '/' || !whole(&q, SHARD_MAX, &p->s.m) ||
        p->s.k >= p->s.m || strncmp(q, " items=", 7) || (q += 7, !whole(&q, ~0u, &p->items)) ||
        strncmp(q, " per=", 5) || (q += 5, !whole(&q, ~0u, &p->per)) ||
        strncmp(q, " rows=", 6) || (q += 6, !whole(&q, ~0u, &p->rows)) ||
        strncmp(q, " of:", 4)) {
        fprintf(stderr, "antjam merge: %s: its shard tag is damaged\n", p->path);
        return 1;
    }
    *key = q + 4;
    l = line_len(*key);
    if (!l || (*key)[l - 1u] != '\n') {
        fprintf(stderr, "antjam merge: %s: nothing after its shard tag\n", p->path);
        return 1;
    }
    *klen = l - 1u;
    p->header = (char *)*key + l;
    return 0;
}

/* Read part p and check it against its sweep, rebuilt by load into *sw. 0,
 * or 1 after a message. */
static int read_part(part_t *p, shard_load_fn load, void *ctx, shard_sweep_t *sw)
{
    const char *key;
    size_t size, klen, max, hl;
    unsigned owned;
    char *r;
    int fd, st = shard_open("antjam merge: ", p->path, false, &fd, &size);
    if (st)
        return 1;
    /* The tag first, then no more than the rows of its part can be. */
    st = shard_read("antjam merge: ", p->path, fd, SHARD_TAG_MAX, true, &p->text, &p->len);
    if (st == 2)
        fprintf(stderr, "antjam merge: %s: not a shard (no shard tag line in its first %u"
                        " bytes)\n", p->path, SHARD_TAG_MAX);
    if (st || !p->text || parse_tag(p, &key, &klen) || load(ctx, p->path, key, klen, sw)) {
        close(fd);
        return 1;
    }
    if (p->items != sw->items || p->per != sw->per || p->rows != sw->rows) {
        fprintf(stderr, "antjam merge: %s: its shard tag says items=%u per=%u rows=%u, but"
                        " its sweep has items=%u per=%u rows=%u (a damaged tag)\n", p->path,
                p->items, p->per, p->rows, sw->items, sw->per, sw->rows);
        close(fd);
        return 1;
    }
    hl = (size_t)(p->header - p->text);
    owned = owned_rows(sw->items, sw->per, sw->rows, p->s.k, p->s.m);
    max = hl + strlen(sw->header) + (size_t)owned * SHARD_ROW_MAX;
    st = size > max ? 2 : shard_read("antjam merge: ", p->path, fd, max, false, &p->text, &p->len);
    close(fd);
    if (st == 2)
        fprintf(stderr, "antjam merge: %s: larger than shard %u/%u of its sweep can be (%u"
                        " rows, at most %zu bytes)\n", p->path, p->s.k, p->s.m, owned, max);
    if (st)
        return 1;
    p->header = p->text + hl;
    if (strlen(p->text) != p->len) {
        fprintf(stderr, "antjam merge: %s: it holds a NUL byte (a damaged file)\n", p->path);
        return 1;
    }
    if (strncmp(p->header, sw->header, strlen(sw->header))) {
        fprintf(stderr, "antjam merge: %s: its CSV header is not its sweep's\n", p->path);
        return 1;
    }
    p->next = p->header + strlen(sw->header);
    p->nrows = 0;
    for (r = p->next; *r; r += line_len(r)) {
        if (r[line_len(r) - 1u] != '\n') {
            fprintf(stderr, "antjam merge: %s: its last row is cut short (an interrupted run:"
                            " rerun that shard, or resume it)\n", p->path);
            return 1;
        }
        p->nrows++;
    }
    if (p->nrows != owned) {
        fprintf(stderr, "antjam merge: %s: %u rows, but shard %u/%u of this sweep has %u"
                        " (%s)\n", p->path, p->nrows, p->s.k, p->s.m, owned,
                p->nrows < owned ? "a run cut short: rerun or resume it" : "rows extra");
        return 1;
    }
    return 0;
}

/* Every row of every part against the sweep, in the unsplit order: 0, or 1
 * after a message. */
static int check_rows(part_t *const *by_k, const shard_sweep_t *sw)
{
    unsigned i, r, m = by_k[0]->s.m;
    for (i = 0; i < sw->items; i++) {
        part_t *p = by_k[i % m];
        const char *q = p->next;
        for (r = 0; r < shard_item_rows(sw->per, sw->rows, i); r++) {
            size_t l = line_len(q);
            char why[200];
            if (!sw->row_ok(sw->ctx, i, r, q, l - 1u, why, sizeof why)) {
                fprintf(stderr, "antjam merge: %s: row %u after its header is not the row its"
                                " sweep has there (moved or edited): %s\n", p->path,
                        p->seen + 1u, why);
                return 1;
            }
            q += l;
            p->seen++;
        }
        p->next = (char *)q;
    }
    return 0;
}

int shard_merge(const char *const *paths, unsigned n, FILE *out, shard_load_fn load,
                void *ctx)
{
    part_t *pt = calloc(n ? n : 1u, sizeof *pt);
    part_t **by_k = NULL;
    shard_sweep_t sw;
    char *key0 = NULL;
    unsigned i, m, given = 0;
    int st = 1;
    if (!pt || !n) {
        fprintf(stderr, "antjam merge: %s\n", n ? "out of memory" : "no shard given");
        free(pt);
        return 1;
    }
    for (i = 0; i < n; i++) {
        pt[i].path = paths[i];
        if (read_part(&pt[i], load, ctx, &sw))
            goto done;
        if (i == 0 && (!(key0 = strdup(sw.key)) ||
                       !(by_k = calloc(pt[0].s.m, sizeof *by_k)))) {
            fprintf(stderr, "antjam merge: out of memory\n");
            goto done;
        }
        if (pt[i].s.m != pt[0].s.m || strcmp(sw.key, key0)) {
            fprintf(stderr, "antjam merge: %s and %s are shards of different sweeps (or of"
                            " different splits)\n", pt[0].path, pt[i].path);
            goto done;
        }
        if (by_k[pt[i].s.k]) {
            fprintf(stderr, "antjam merge: shard %u/%u is given twice: %s and %s\n",
                    pt[i].s.k, pt[0].s.m, by_k[pt[i].s.k]->path, pt[i].path);
            goto done;
        }
        by_k[pt[i].s.k] = &pt[i];
        given++;
    }
    m = pt[0].s.m;
    for (i = 0; i < m && by_k[i]; i++)
        ;
    if (i < m) {
        fprintf(stderr, "antjam merge: shard %u/%u is missing (%u of %u given)\n", i, m, given,
                m);
        goto done;
    }
    if (check_rows(by_k, &sw))
        goto done;
    fputs(sw.header, out);
    for (i = 0; i < m; i++)
        by_k[i]->next = by_k[i]->header + strlen(sw.header);
    for (i = 0; i < sw.items; i++) {
        part_t *p = by_k[i % m];
        unsigned r;
        for (r = shard_item_rows(sw.per, sw.rows, i); r; r--) {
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
    free(key0);
    return st;
}
