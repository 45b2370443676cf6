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
 * where items, per and rows describe the whole sweep and the key is its
 * every output-changing flag (so two shards with equal keys are parts of one
 * sweep). shard_merge checks the parts and writes the header and every row
 * in the unsplit order, without the tag: the unsplit sweep's bytes.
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
 * shard_key's, starting with a space. 0, or -1 when it does not fit. */
int shard_tag(char *buf, size_t size, const shard_t *s, unsigned items, unsigned per,
              unsigned rows, const char *key);

/* Read the shards in paths[0 .. n-1] and write the merged sweep to out.
 * Refuses, with a message on stderr naming the file and what is wrong and
 * nothing written to out: a file that is not a shard, shards of different
 * sweeps or of different splits, a part given twice or missing, a header
 * that differs, a shard with rows missing or extra or a last row cut short.
 * 0 on success, 1 on a refusal or a read or write error. */
int shard_merge(const char *const *paths, unsigned n, FILE *out);

/* The key of a sweep: " --name=value" for every flag of a's tables that
 * has a value (given or its default), in table order, but the flags named
 * in skip (NULL ends it: those that change no output byte, such as --jobs),
 * into buf (size bytes, NUL-terminated). Two runs with equal keys print the
 * same rows. A control character in a value prints as '?' (the key is one
 * line). 0, or -1 when it does not fit. */
int shard_key(const cli_args_t *a, const char *const *skip, char *buf, size_t size);

/* One run of a sweep or of its part, as --resume sees it. */
typedef struct {
    const char *head;  /* what comes before the rows: the tag (a part), the CSV header */
    unsigned items;    /* the items the run has, in the order it prints them */
    unsigned (*rows)(void *ctx, unsigned j);  /* the rows of its j-th item */
    /* Whether line (len bytes, no newline) can be row r of its j-th item:
     * the parameter columns this run would print there. */
    bool (*row_ok)(void *ctx, unsigned j, unsigned r, const char *line, size_t len);
    void *ctx;
} shard_run_t;

/* --resume path for the run: path's complete items are kept and the rest
 * of it cut off (a row cut short, a word of the multispin engine with rows
 * missing), and stdout reopened to append to it. *done is the number of
 * items kept; *fresh is true when path was missing, empty, or held only a
 * start of the head (which is then written again: the caller prints it).
 * Refused, with a message naming path and nothing changed: a head that is
 * not this run's, a row whose parameters are not this run's (the flags
 * differ), more rows than the run has; or a read or write error. 0, or 1
 * after the message. */
int shard_resume(const char *path, const shard_run_t *run, unsigned *done, bool *fresh);

#endif
