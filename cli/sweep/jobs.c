/* jobs.c - forked workers with one pipe each, read back in point order. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif
#include "base/aj_err.h"
#include "cli.h"
#include "sweep/jobs.h"
#include "sweep/progress.h"
#include "port.h"

int jobs_count(const cli_args_t *a, unsigned *k)
{
    uint64_t v;
    int err = cli_u64(a, "jobs", cli_text(a, "jobs"), JOBS_MAX, &v);
    if (err)
        return err;
    if (v == 0)
        return cli_fail(a, "jobs", "at least 1 process is needed (got '0')");
    *k = (unsigned)v;
    return progress_parse(a);
}

static void worker(unsigned j, unsigned n, unsigned k, int fd, jobs_point_fn point, void *ctx)
{
    FILE *f = fdopen(fd, "w");
    aj_out_t o;
    unsigned i;
    if (!f)
        _exit(1);
    o.put = cli_put_file;
    o.ctx = f;
    for (i = j; i < n; i += k) {
        point(ctx, i, &o);
        /* Each point's lines go out when done: the parent prints them (and
         * its progress) as they come, and a run stopped keeps them. */
        if (fflush(f) != 0)
            _exit(1);
    }
    /* _exit skips stdio's exit flush, and so never flushes the parent's
     * stdout buffer a second time; this pipe is flushed here by hand. */
    _exit(fclose(f) == 0 ? 0 : 1);
}

/* One point's line as it passes to stdout, for the caller's hook. */
typedef struct {
    char buf[JOBS_LINE_MAX];
    unsigned len;
    bool report; /* the run reports its progress (progress.h) */
} line_t;

static void line_put(line_t *l, char c)
{
    if (l->report && l->len == 0)
        progress_hold();
    port_putc(c);
    if (l->len + 1u < sizeof l->buf)
        l->buf[l->len++] = c;
    l->buf[l->len] = '\0';
}

static void put_line(void *ctx, char c)
{
    line_put(ctx, c);
}

/* Copy one line from r to stdout. */
static int copy_line(FILE *r, line_t *l)
{
    int c;
    while ((c = getc(r)) != EOF) {
        line_put(l, (char)c);
        if (c == '\n')
            return 0;
    }
    return -1;
}

/* After each item: its line to the hook, then its points to the progress. */
static void point_done(line_t *l, unsigned i, unsigned points, jobs_line_fn hook, void *ctx)
{
    fflush(stdout);
    if (hook)
        hook(ctx, i, l->buf);
    l->len = 0;
    l->buf[0] = '\0';
    if (l->report) {
        progress_hold(); /* an item with no row had none */
        progress_step(points);
    }
}

/* The progress is over (before a message, so that it is not drawn over). */
static void report_end(bool *report)
{
    if (*report)
        progress_end();
    *report = false;
}

int jobs_run(unsigned n, unsigned k, jobs_point_fn point, void *ctx)
{
    return jobs_run_lines(n, k, point, ctx, NULL);
}

static int run_all(unsigned n, unsigned k, jobs_point_fn point, void *ctx, jobs_line_fn hook,
                   jobs_rows_fn rows);

int jobs_run_lines(unsigned n, unsigned k, jobs_point_fn point, void *ctx, jobs_line_fn hook)
{
    return run_all(n, k, point, ctx, hook, NULL);
}

int jobs_run_rows(unsigned n, unsigned k, jobs_point_fn point, void *ctx, jobs_rows_fn rows)
{
    return run_all(n, k, point, ctx, NULL, rows);
}

/* The lines of item i: rows(ctx, i), or 1; each is a point. */
static unsigned item_rows(jobs_rows_fn rows, void *ctx, unsigned i)
{
    return rows ? rows(ctx, i) : 1u;
}

static int copy_item(FILE *r, line_t *l, jobs_rows_fn rows, void *ctx, unsigned i)
{
    unsigned m, nl = item_rows(rows, ctx, i);
    for (m = 0; m < nl; m++)
        if (copy_line(r, l) != 0)
            return -1;
    return 0;
}

/* The workers k processes need for n points: no more than n or JOBS_MAX. */
static unsigned workers_for(unsigned n, unsigned k)
{
    if (k > n)
        k = n;
    return k > JOBS_MAX ? JOBS_MAX : k;
}

/* A worker dies with the process that started it, whatever ended that
 * (SIGTERM, SIGKILL, SIGHUP): on Linux the kernel sends it SIGKILL then.
 * The parent may have died before the request was made, leaving the worker
 * to another parent already: getppid() tells, and the worker ends. Where
 * there is no such request, a worker ends at its next write to the pipe,
 * at the end of its point. */
static void die_with(pid_t parent)
{
#ifdef __linux__
    if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != parent)
        _exit(1);
#else
    (void)parent;
#endif
}

/* Start worker j with a pipe back to this process: in the worker, 0, with
 * the pipe's write end in *wfd and the read ends rfd[0 .. j-1] of the
 * earlier workers closed; here, the worker's pid, with the read end in
 * rfd[j]; -1 after a message when the pipe or the fork failed. */
static pid_t spawn(unsigned j, int *rfd, int *wfd)
{
    int fd[2];
    pid_t pid, parent = getpid();
    if (pipe(fd) != 0) {
        fprintf(stderr, "antjam: pipe: %s\n", strerror(errno));
        return -1;
    }
    pid = fork();
    if (pid < 0) {
        fprintf(stderr, "antjam: fork: %s\n", strerror(errno));
        close(fd[0]);
        close(fd[1]);
        return -1;
    }
    if (pid == 0) {
        unsigned m;
        progress_worker();
        die_with(parent);
        for (m = 0; m < j; m++)
            close(rfd[m]);
        close(fd[0]);
        *wfd = fd[1];
        return 0;
    }
    close(fd[1]);
    rfd[j] = fd[0];
    return pid;
}

/* Wait for workers pid[0 .. n-1], whose read ends are closed (one still
 * writing gets EPIPE and ends): status, or 1 after a message when status
 * was 0 and a worker failed. */
static int reap(const pid_t *pid, unsigned n, int status)
{
    unsigned j;
    for (j = 0; j < n; j++) {
        int ws;
        while (waitpid(pid[j], &ws, 0) < 0 && errno == EINTR)
            ;
        if (status == 0 && !(WIFEXITED(ws) && WEXITSTATUS(ws) == 0)) {
            fprintf(stderr, "antjam: worker %u failed\n", j);
            status = 1;
        }
    }
    return status;
}

static int run_all(unsigned n, unsigned k, jobs_point_fn point, void *ctx, jobs_line_fn hook,
                   jobs_rows_fn rows)
{
    static line_t line;
    FILE *r[JOBS_MAX];
    int rfd[JOBS_MAX];
    pid_t pid[JOBS_MAX];
    aj_out_t o = {put_line, &line};
    unsigned i, j, started = 0, points = 0;
    int status = 0;

    for (i = 0; i < n; i++)
        points += item_rows(rows, ctx, i);
    line.len = 0;
    line.buf[0] = '\0';
    line.report = progress_start(points);

    k = workers_for(n, k);
    if (k <= 1) {
        for (i = 0; i < n; i++) {
            point(ctx, i, &o);
            point_done(&line, i, item_rows(rows, ctx, i), hook, ctx);
        }
        report_end(&line.report);
        return 0;
    }
    fflush(stdout); /* the header must not be copied into every worker */
    for (j = 0; j < k; j++) {
        int wfd;
        pid[j] = spawn(j, rfd, &wfd);
        if (pid[j] < 0) {
            status = 1;
            break;
        }
        if (pid[j] == 0)
            worker(j, n, k, wfd, point, ctx);
        r[j] = fdopen(rfd[j], "r");
        started++;
        if (!r[j]) {
            fprintf(stderr, "antjam: fdopen: %s\n", strerror(errno));
            close(rfd[j]);
            status = 1;
            break;
        }
    }
    for (i = 0; status == 0 && i < n; i++)
        if (copy_item(r[i % k], &line, rows, ctx, i) != 0) {
            report_end(&line.report);
            fprintf(stderr, "antjam: worker %u ended before point %u\n", i % k, i);
            status = 1;
        } else {
            point_done(&line, i, item_rows(rows, ctx, i), hook, ctx);
        }
    report_end(&line.report);
    for (j = 0; j < started; j++)
        if (r[j])
            fclose(r[j]);
    return reap(pid, started, status);
}

/* Write or read all of n bytes on fd (EINTR retried): 0, or -1. */
static int fd_all(int fd, void *buf, size_t n, bool wr)
{
    char *b = buf;
    while (n) {
        ssize_t d = wr ? write(fd, b, n) : read(fd, b, n);
        if (d < 0 && errno == EINTR)
            continue;
        if (d <= 0)
            return -1;
        b += d;
        n -= (size_t)d;
    }
    return 0;
}

/* Task i's result to done, a point to the progress (done may print). */
static void task_done(jobs_result_fn done, void *ctx, unsigned i, const void *res, bool report)
{
    if (report)
        progress_hold();
    done(ctx, i, res);
    if (report)
        progress_step(1);
}

int jobs_map(unsigned n, unsigned k, jobs_task_fn task, jobs_result_fn done, void *ctx,
             size_t size)
{
    int fd[JOBS_MAX];
    pid_t pid[JOBS_MAX];
    unsigned i, j, started = 0;
    int status = 0;
    bool report;
    void *buf = malloc(size ? size : 1u);
    if (!buf) {
        fprintf(stderr, "antjam: out of memory\n");
        return 1;
    }
    report = progress_start(n);
    k = workers_for(n, k);
    if (k <= 1) {
        for (i = 0; i < n; i++) {
            task(ctx, i, buf);
            task_done(done, ctx, i, buf, report);
        }
        report_end(&report);
        free(buf);
        return 0;
    }
    fflush(stdout);
    for (j = 0; j < k; j++) {
        int wfd;
        pid[j] = spawn(j, fd, &wfd);
        if (pid[j] < 0) {
            status = 1;
            break;
        }
        if (pid[j] == 0) {
            for (i = j; i < n; i += k) {
                task(ctx, i, buf);
                if (fd_all(wfd, buf, size, true) != 0)
                    _exit(1);
            }
            _exit(close(wfd) == 0 ? 0 : 1);
        }
        started++;
    }
    for (i = 0; status == 0 && i < n; i++)
        if (fd_all(fd[i % k], buf, size, false) != 0) {
            report_end(&report);
            fprintf(stderr, "antjam: worker %u ended before task %u\n", i % k, i);
            status = 1;
        } else {
            task_done(done, ctx, i, buf, report);
        }
    report_end(&report);
    for (j = 0; j < started; j++)
        close(fd[j]);
    free(buf);
    return reap(pid, started, status);
}
