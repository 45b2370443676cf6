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
 *   # antjam shard 1/3 items=30 per=1 rows=30 of: <the sweep's key>
 * where items, per and rows describe the whole sweep and the key is its
 * every output-changing flag (so two shards with equal keys are parts of one
 * sweep). shard_merge checks the parts and writes the header and every row
 * in the unsplit order, without the tag: the unsplit sweep's bytes.
 */
#ifndef SHARD_H
#define SHARD_H

#include <stdbool.h>
#include <stdio.h>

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

/* The tag line of shard s (ending in "\n"). */
void shard_write_tag(FILE *out, const shard_t *s, unsigned items, unsigned per, unsigned rows,
                     const char *key);

/* Read the shards in paths[0 .. n-1] and write the merged sweep to out.
 * Refuses, with a message on stderr naming the file and what is wrong and
 * nothing written to out: a file that is not a shard, shards of different
 * sweeps or of different splits, a part given twice or missing, a header
 * that differs, a shard with rows missing or extra or a last row cut short.
 * 0 on success, 1 on a refusal or a read or write error. */
int shard_merge(const char *const *paths, unsigned n, FILE *out);

#endif
