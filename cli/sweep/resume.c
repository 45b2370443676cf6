/* resume.c - --resume: a stopped sweep's file checked against the run, its
 * incomplete end cut off, and the run carried on where it stopped. */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>
#include "sweep/shard.h"

#define WHO "antjam sweep: --resume "

/* Whether the first len bytes of text are a start of head. */
static bool head_start(const char *text, size_t len, const char *head)
{
    return len <= strlen(head) && memcmp(text, head, len) == 0;
}

/* The line at s (up to end), its newline included when it has one. */
static size_t line_at(const char *s, const char *end)
{
    const char *e = memchr(s, '\n', (size_t)(end - s));
    return e ? (size_t)(e - s) + 1u : (size_t)(end - s);
}

/* Check text (len bytes) against the run; the bytes to keep into *keep. */
static int resume_scan(const char *path, const char *text, size_t len, const shard_run_t *run,
                       unsigned *done, size_t *keep)
{
    size_t hl = strlen(run->head);
    const char *q, *end = text + len;
    unsigned j, r, nr, row = 0;
    *done = 0;
    *keep = 0;
    if (len < hl ? !head_start(text, len, run->head) : memcmp(text, run->head, hl) != 0) {
        fprintf(stderr, WHO "%s: its first lines are not this sweep's (other flags, or another"
                            " file)\n", path);
        return 1;
    }
    if (len < hl)
        return 0;
    q = text + hl;
    *keep = hl;
    for (j = 0; j < run->items; j++) {
        nr = run->rows(run->ctx, j);
        for (r = 0; r < nr; r++) {
            size_t l = line_at(q, end);
            if (!l || q[l - 1u] != '\n')
                return 0; /* the item is incomplete: it runs again */
            char why[200];
            if (!run->row_ok(run->ctx, j, r, q, l - 1u, why, sizeof why)) {
                fprintf(stderr, WHO "%s: row %u after the header is not this sweep's (other"
                                    " flags?): %s\n", path, row + 1u, why);
                return 1;
            }
            q += l;
            row++;
        }
        *keep = (size_t)(q - text);
        ++*done;
    }
    if (q < end) {
        fprintf(stderr, WHO "%s: it has more rows than this sweep\n", path);
        return 1;
    }
    return 0;
}

int shard_resume(const char *path, const shard_run_t *run, unsigned *done, bool *fresh)
{
    char *text = NULL;
    size_t size, len = 0, keep, max = strlen(run->head); /* len: the bytes read */
    unsigned j;
    FILE *f;
    int fd, st = shard_open(WHO, path, true, &fd, &size);
    *done = 0;
    *fresh = true;
    if (st < 0) {
        /* A new file: the whole run goes into it. */
        if (!freopen(path, "wb", stdout)) {
            fprintf(stderr, WHO "%s: cannot create it\n", path);
            return 1;
        }
        return 0;
    }
    if (st)
        return 1;
    /* No more than the run writes is read: a larger file is another's. */
    for (j = 0; j < run->items; j++)
        max += (size_t)run->rows(run->ctx, j) * SHARD_ROW_MAX;
    st = size > max ? 2 : shard_read(WHO, path, fd, max, false, &text, &len);
    close(fd);
    if (st == 2)
        fprintf(stderr, WHO "%s: larger than this sweep writes (at most %zu bytes): not this"
                            " sweep's file\n", path, max);
    /* A NUL byte (a crash can leave a run of them) ends what can be kept. */
    if (st || resume_scan(path, text, strlen(text), run, done, &keep)) {
        free(text);
        return 1;
    }
    free(text);
    *fresh = keep < strlen(run->head);
    if (*fresh)
        keep = 0;
    else if (*done == run->items && keep == len)
        return 0; /* the whole run is there: nothing to write, the file untouched */
    if (keep < len) {
        /* Cut what runs again; rows complete but of an incomplete item too. */
        f = fopen(path, "r+b");
        if (!f || ftruncate(fileno(f), (off_t)keep) != 0) {
            fprintf(stderr, WHO "%s: cannot cut its last, incomplete rows\n", path);
            if (f)
                fclose(f);
            return 1;
        }
        fclose(f);
    }
    if (!freopen(path, "ab", stdout)) {
        fprintf(stderr, WHO "%s: cannot append to it\n", path);
        return 1;
    }
    return 0;
}
