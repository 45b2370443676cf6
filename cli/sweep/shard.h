/* shard.h - a sweep split into parts that run anywhere and merge back into
 * exactly the bytes of the unsplit run.
 *
 * A sweep's work is a list of items: its points, or with the multispin engine
 * its words of points. Item i writes `per` rows (the last item may write
 * fewer); every row depends only on its item, never on which others ran. The
 * shard k/m (0 <= k < m) runs items k, k + m, k + 2m, ... SLURM's array task
 * id maps onto k directly (--array=0-(m-1), --shard $SLURM_ARRAY_TASK_ID/m).
 *
 * A shard's output starts with one tag line, then the CSV header, then its
 * rows in item order:
 *   # antjam shard 1/3 items=30 per=1 rows=30 of: --rho=0.02:0.3:0.02 --f=0,0.3 ...
 * where items, per and rows describe the whole sweep and the key is every
 * flag that shapes a row, in one fixed form (sweep.h's sweep_key: --mcs 4e1
 * and --mcs 40 give one key), so two shards with equal keys are parts of one
 * sweep. shard_merge rebuilds the sweep from the key, checks the parts and
 * every row against it, and writes the header and every row in the unsplit
 * order, without the tag: the unsplit sweep's bytes.
 */
#ifndef SHARD_H
#define SHARD_H

#include <stdbool.h>
#include <stdio.h>
#include "cli.h"

/* At most this many parts. */
#define SHARD_MAX 100000u

typedef struct {
    unsigned k, m;
} shard_t;

/* "k/m" with 0 <= k < m <= SHARD_MAX, digits only. 0, or -1 with a message
 * for `flag` (e.g. "--shard") in err (errlen bytes). */
int shard_parse(const char *text, shard_t *s, char *err, size_t errlen);

/* Whether shard s runs item i. */
static inline bool shard_has(const shard_t *s, unsigned i)
{
    return i % s->m == s->k;
}

/* The rows item i writes in a sweep of `rows` rows, `per` to an item (the
 * last item may write fewer). */
unsigned shard_item_rows(unsigned per, unsigned rows, unsigned i);

/* The tag line of shard s (ending in "\n") into buf (size bytes); key is
 * sweep_key's, starting with a space. 0, or -1 when it does not fit. */
int shard_tag(char *buf, size_t size, const shard_t *s, unsigned items, unsigned per,
              unsigned rows, const char *key);

/* The longest row merge and --resume take, its newline included (a sweep's
 * rows are far shorter): what bounds the size of a file they read. */
#define SHARD_ROW_MAX 1024u

/* The bytes of a tag line around its key, and the longest tag line merge
 * reads (a key is far shorter: sweep.h's SWEEP_KEY_MAX). */
#define SHARD_TAG_EXTRA 128u
#define SHARD_TAG_MAX (1u << 20)

/* An input of merge or --resume, opened as a regular file: a FIFO, a device
 * (/dev/zero) or a directory could block or never end, and is refused. who
 * starts each message, path follows it ("antjam merge: "). 0 with the open
 * file in *fd and its size in *size; -1 without a message when missing_ok
 * and path does not exist; 1 after a message naming path. */
int shard_open(const char *who, const char *path, bool missing_ok, int *fd, size_t *size);

/* Read fd on into *buf (malloc'd, *len bytes held, kept NUL-terminated)
 * until its end, or with line until *buf holds a newline. 0; 2 (no message)
 * when that would hold more than max bytes; 1 after a message naming path
 * (a read error, no memory). */
int shard_read(const char *who, const char *path, int fd, size_t max, bool line, char **buf,
               size_t *len);

/* The sweep a shard's tag describes, as merge checks a part against it. */
typedef struct {
    const char *key;     /* its key, the canonical form (sweep_key's) */
    const char *header;  /* the CSV header line, with its newline */
    unsigned items, per, rows; /* what the tag must say */
    /* Whether line (len bytes, no newline) can be row r of item i; if
     * not, what differs into why (size bytes). */
    bool (*row_ok)(void *ctx, unsigned i, unsigned r, const char *line, size_t len, char *why,
                   size_t size);
    void *ctx;
} shard_sweep_t;

/* Rebuild the sweep from key (len bytes, the tag's flags) of the shard in
 * path into *sw (valid until the next call). 0, or 1 after a message naming
 * path. */
typedef int (*shard_load_fn)(void *ctx, const char *path, const char *key, size_t len,
                             shard_sweep_t *sw);

/* Read the shards in paths[0 .. n-1] and write the merged sweep to out.
 * Each part's sweep is rebuilt from its tag by load: the tag's counts must
 * be that sweep's, its header and every row's parameter columns those the
 * sweep prints at that place. Refuses, with a message on stderr naming the
 * file and what is wrong and nothing written to out: a file that is not a
 * regular file or not a shard, larger than its part of the sweep can be,
 * shards of different sweeps (keys that differ in their canonical form) or
 * of different splits, a part given twice or missing, a header or a row
 * that is not its sweep's, a shard with rows missing or extra or a last row
 * cut short. 0 on success, 1 on a refusal or a read or write error. */
int shard_merge(const char *const *paths, unsigned n, FILE *out, shard_load_fn load,
                void *ctx);

/* One run of a sweep or of its part, as --resume sees it. */
typedef struct {
    const char *head;  /* what comes before the rows: the tag (a part), the CSV header */
    unsigned items;    /* the items the run has, in the order it prints them */
    unsigned (*rows)(void *ctx, unsigned j);  /* the rows of its j-th item */
    /* Whether line (len bytes, no newline) can be row r of its j-th item:
     * the parameter columns this run would print there; if not, what
     * differs into why (size bytes). */
    bool (*row_ok)(void *ctx, unsigned j, unsigned r, const char *line, size_t len, char *why,
                   size_t size);
    void *ctx;
} shard_run_t;

/* --resume path for the run (cli/sweep/resume.c): path's complete items are
 * kept and the rest of it cut off (a row cut short, a word of the multispin
 * engine with rows missing), and stdout reopened to append to it. *done is
 * the number of items kept; *fresh is true when path was missing, empty, or
 * held only a start of the head (which is then written again: the caller
 * prints it). A path that already holds the whole run is left untouched
 * (read-only too) and stdout as it is: there is nothing to run. Refused,
 * with a message naming path and nothing changed: not a regular file, larger
 * than the run can write, a head that is not this run's, a row whose
 * parameters are not this run's (the flags differ), more rows than the run
 * has; or a read or write error. 0, or 1 after the message. */
int shard_resume(const char *path, const shard_run_t *run, unsigned *done, bool *fresh);

#endif
