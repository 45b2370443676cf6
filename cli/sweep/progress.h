/* progress.h - how far a run of jobs.h has come, on stderr: the points done
 * of all, the seconds elapsed, an estimate of the seconds left. Owns the
 * process's --progress setting and the state of its line.
 *
 * A point is one row: a multispin word counts all its points when it ends.
 * Where the line goes:
 * - stderr a terminal (no --progress): one line redrawn in place after every
 *   item and every second, ended by a newline when the run ends;
 * - stderr anything else (a file, a pipe, a SLURM log): a plain line, ended
 *   by a newline and free of escape codes, every 60 s, and one at the end
 *   when any was printed (a run shorter than a minute prints none);
 * - --progress S: plain lines every S seconds wherever stderr goes, one at
 *   the start and one at the end too.
 * A timer (SIGALRM) draws the lines that fall between items, never while a
 * row is being written to stdout, so a log that holds both streams never
 * has a row cut by a progress line. Only the outermost run of the process
 * that parsed the flags reports: its workers, and a run inside one of its
 * points, are silent. Nothing of it goes to stdout.
 */
#ifndef PROGRESS_H
#define PROGRESS_H

#include <stdbool.h>
#include "cli.h"

/* The longest --progress interval, in seconds. */
#define PROGRESS_MAX_S 3600

/* --progress, the entry of a command's cli table (jobs.h's JOBS_FLAG). */
#define PROGRESS_FLAG                                                                    \
    {"progress", "S", NULL,                                                              \
     "plain progress lines on stderr every S seconds (at most "                          \
     CLI_STR(PROGRESS_MAX_S) "), at the start and at the end (default: a line "         \
     "redrawn on a terminal, else one every 60 s)"}

/* --progress (when the command's tables have it) into the process's
 * setting: AJ_OK, or CLI_EXIT_USAGE with the message printed. */
int progress_parse(const cli_args_t *a);

/* A run of total points starts: true when it reports (the outermost run of
 * the process, total > 0), and then the caller owes progress_end. */
bool progress_start(unsigned total);

/* A row is about to go to stdout: the line on a terminal is cleared when
 * stdout is that terminal too, and no line is drawn until progress_step. */
void progress_hold(void);

/* points more are done (the item's rows are out): the line as the mode
 * says, then lines may be drawn again. */
void progress_step(unsigned points);

/* The run is over (done, or stopped by a failure): the last line as the
 * mode says, the timer off. */
void progress_end(void);

/* In a forked worker: never report (the parent does). */
void progress_worker(void);

#endif
