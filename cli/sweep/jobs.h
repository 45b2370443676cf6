/* jobs.h - run the points of a sweep in K forked worker processes and print
 * their output in point order, so the result never depends on K.
 *
 * Each point writes exactly one line. Worker j runs points j, j + K, j + 2K, ...
 * and writes their lines to its own pipe; the parent reads one line from worker
 * i % K for point i = 0, 1, ..., which cannot deadlock: the line it waits for
 * is always the oldest unread line of a worker that has nothing else to wait on.
 */
#ifndef JOBS_H
#define JOBS_H

#include "cli.h"
#include "sweep/progress.h"
#include "text/fmt.h"

/* The most worker processes. */
#define JOBS_MAX 256u

/* --jobs and --progress, the entries of a command's cli table. */
#define JOBS_FLAG                                                                        \
    {"jobs", "K", "1", "run the points in K processes (rows identical to --jobs 1)"},    \
    PROGRESS_FLAG

/* --jobs into *k: 1 .. JOBS_MAX, and --progress into the setting of this
 * process's runs (progress.h); or CLI_EXIT_USAGE with the message printed. */
int jobs_count(const cli_args_t *a, unsigned *k);

/* The work of one point: write its line (ending in "\n") to o. */
typedef void (*jobs_point_fn)(void *ctx, unsigned i, const aj_out_t *o);

/* Run points 0 .. n-1 with k workers (k <= 1: in this process) and print
 * their lines to stdout through port_putc in order. Returns 0, or 1 after a
 * message on stderr when a worker failed. */
int jobs_run(unsigned n, unsigned k, jobs_point_fn point, void *ctx);

/* The longest line a hook sees whole (longer lines reach stdout whole, the
 * hook their first JOBS_LINE_MAX - 1 bytes). */
#define JOBS_LINE_MAX 1024

/* Called in the printing process with point i's line, after it was printed. */
typedef void (*jobs_line_fn)(void *ctx, unsigned i, const char *line);

/* jobs_run, calling hook (if not NULL) with every line in point order. Both
 * report their progress on stderr (progress.h), a line a point. */
int jobs_run_lines(unsigned n, unsigned k, jobs_point_fn point, void *ctx, jobs_line_fn hook);

/* The lines item i writes (at least 1). */
typedef unsigned (*jobs_rows_fn)(void *ctx, unsigned i);

/* jobs_run for items that write rows(ctx, i) lines each (a word of the
 * multispin engine, one row per slot): the lines of item i, in its order,
 * come before item i + 1's, whatever k. Its progress counts the lines, the
 * points: an item's all at once, when it ends. */
int jobs_run_rows(unsigned n, unsigned k, jobs_point_fn point, void *ctx, jobs_rows_fn rows);

/* A task of jobs_map: task i's result, size bytes, into out. */
typedef void (*jobs_task_fn)(void *ctx, unsigned i, void *out);

/* Its result, in the calling process, in task order. */
typedef void (*jobs_result_fn)(void *ctx, unsigned i, const void *res);

/* Run tasks 0 .. n-1 in k forked workers (k <= 1 or n <= 1: in this
 * process), worker j the tasks j, j + k, ...; each result of size bytes
 * comes back through the worker's pipe, and done sees them in task order, so
 * what it makes of them never depends on k. Its progress counts the tasks
 * as points (progress.h: only an outermost run reports, so the replicas of
 * a sweep's point never do). Returns 0, or 1 after a message on stderr when
 * a worker failed. */
int jobs_map(unsigned n, unsigned k, jobs_task_fn task, jobs_result_fn done, void *ctx,
             size_t size);

#endif
