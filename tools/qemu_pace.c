/* qemu_pace.c - a QEMU board at its own clock rate, for `make run` and `make
 * run-pty` (tools/pace.c does the arithmetic, as for simavr_run --pace).
 *
 *   qemu_pace [--fast] [--seconds S] HZ QEMU [ARG...]
 *
 * Runs QEMU with its arguments, -icount (instructions counted; the guest's
 * virtual time 2^shift ns per instruction, the shift whose rate is nearest
 * HZ) and a QMP socket of its own, and holds the instructions executed to
 * HZ per second of wall time, one instruction per clock cycle: while the
 * board is ahead of real time QEMU is stopped (SIGSTOP), until the wall
 * clock has caught up (SIGCONT). Its instruction count comes from QMP
 * query-replay (struct gauge below says how it is estimated between two
 * answers). A host that falls behind makes up at most PACE_MAX_LAG_US
 * (pace.h) at full speed.
 *
 * QEMU's own -icount align=on is not used: on QEMU 7.2 it lets the guest run
 * ahead at full speed for a second or so of guest time, then sleeps far more
 * than the guest ran, seconds per demo line (docs/boards.md).
 *
 * QEMU starts stopped (-S) and is let go (QMP cont) once the pacer is
 * connected, so board time and wall time both begin at its first
 * instruction: a slow start-up is not run off at full speed.
 *
 * --seconds S ends the run (QEMU gets SIGTERM) once QEMU's count has
 * reached S seconds of board time, S * HZ instructions (a little more: the
 * count comes late; paced, not before the wall clock has caught up with
 * the count), with status 124; --fast counts without pacing, for a
 * test's unpaced run of the same length. QEMU's stdin, stdout and stderr are
 * ours. SIGINT, SIGTERM and SIGHUP go on to QEMU (resumed first); the exit
 * status is QEMU's, or 128 + the signal that ended it.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif
#include "pace.h"

#define SLOT_US 250L        /* QEMU runs at most this long between two looks */
#define RATE_FIRST_NS 100000000u /* QEMU's speed, first measured over 100 ms of running, */
#define RATE_SPAN_NS 1000000000u /* then over each second of it */
#define ANSWER_MS 2000      /* QEMU's longest wait for an answer before we give up */
#define CONNECT_MS 10000    /* QEMU's longest start-up, to its QMP socket */

static pid_t child = -1;
static int child_ended, child_status; /* QEMU ended before it answered */
static volatile sig_atomic_t got_signal;
static char dir[64], sock_path[96];

static void on_signal(int sig)
{
    got_signal = sig;
}

static void nap_us(long us)
{
    struct timespec t = {0, us * 1000L};
    nanosleep(&t, NULL);
}

static void cleanup(void)
{
    if (sock_path[0])
        unlink(sock_path);
    if (dir[0])
        rmdir(dir);
}

/* Wait for the child to end; its status as ours. */
static int reap(void)
{
    int st = 0;
    kill(child, SIGCONT); /* if it is held */
    while (waitpid(child, &st, 0) < 0 && errno == EINTR)
        ;
    cleanup();
    if (WIFEXITED(st))
        return WEXITSTATUS(st);
    return WIFSIGNALED(st) ? 128 + WTERMSIG(st) : 1;
}

static int finish(int sig, int status)
{
    kill(child, SIGCONT);
    kill(child, sig);
    reap();
    return status;
}

/* The shift of -icount whose 2^shift ns per instruction is nearest 1/hz:
 * the guest's timers then run at about the board's pace too. */
static int icount_shift(unsigned long hz)
{
    int s = 0;
    /* nearest on a log scale: 2^(s + 1/2) ns, compared as squares */
    while (s < 10 && 2.0 * (double)(1ul << s) * (double)(1ul << s) * (double)hz * (double)hz < 1e18)
        s++;
    return s;
}

static int connect_qmp(void)
{
    struct sockaddr_un a;
    int fd, waited;
    memset(&a, 0, sizeof a);
    a.sun_family = AF_UNIX;
    strncpy(a.sun_path, sock_path, sizeof a.sun_path - 1);
    for (waited = 0; waited < CONNECT_MS; waited += 10) {
        fd = socket(AF_UNIX, SOCK_STREAM, 0);
        if (fd < 0)
            return -1;
        if (connect(fd, (struct sockaddr *)&a, sizeof a) == 0)
            return fd;
        close(fd);
        if (waitpid(child, &child_status, WNOHANG) == child) {
            child_ended = 1;
            return -1;
        }
        if (got_signal)
            return -1;
        nap_us(10000);
    }
    return -1;
}

/* The next QMP line that holds key (events and other answers are
 * skipped) into buf: 0; 1 when none has come within wait_ms; -1 when QEMU
 * has gone. */
static int answer(int fd, const char *key, char *buf, size_t size, int wait_ms)
{
    static char in[4096];
    static size_t len;
    struct timespec t0, t;
    long left;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (;;) {
        char *nl = memchr(in, '\n', len);
        struct pollfd p = {fd, POLLIN, 0};
        ssize_t r;
        int n;
        if (nl) {
            size_t used = (size_t)(nl - in) + 1;
            int mine;
            *nl = 0;
            mine = strstr(in, key) || strstr(in, "\"error\"");
            if (mine) {
                size_t c = used < size ? used : size - 1;
                memcpy(buf, in, c);
                buf[c] = 0;
            }
            memmove(in, in + used, len - used);
            len -= used;
            if (mine)
                return 0;
            continue;
        }
        if (len == sizeof in)
            len = 0; /* a line longer than any answer here: drop it */
        clock_gettime(CLOCK_MONOTONIC, &t);
        left = wait_ms - ((long)(t.tv_sec - t0.tv_sec) * 1000L + (t.tv_nsec - t0.tv_nsec) / 1000000L);
        n = poll(&p, 1, left > 0 ? (int)left : 0);
        if (n == 0 || (n < 0 && errno == EINTR))
            return 1;
        if (n < 0 || (r = read(fd, in + len, sizeof in - len)) <= 0)
            return -1;
        len += (size_t)r;
    }
}

static int send_line(int fd, const char *cmd)
{
    size_t n = strlen(cmd);
    return write(fd, cmd, n) == (ssize_t)n ? 0 : -1;
}

static int command(int fd, const char *cmd, char *buf, size_t size)
{
    if (send_line(fd, cmd) != 0)
        return -1;
    return answer(fd, "\"return\"", buf, size, ANSWER_MS) == 0 ? 0 : -1;
}


static uint64_t mono_ns(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (uint64_t)t.tv_sec * 1000000000u + (uint64_t)t.tv_nsec;
}

/* What the pacing loop knows of QEMU. Its count, as QEMU's main loop
 * answers, is updated only when the emulated CPU stops for the main loop
 * (every few ms to tens of ms), so each answer is exact but late by up to
 * that. The count now is estimated as the newest answer carried forward at
 * QEMU's speed over the host time it has run since (not held by SIGSTOP):
 * so the speed's error counts only until the next answer, and the pace
 * over seconds is the answers' own. The speed is measured between answers
 * RATE_SPAN_NS of running apart, long enough for their lateness not to
 * matter. */
struct gauge {
    int running;
    uint64_t run_ns, since;        /* run time before `since`, when it last resumed */
    uint64_t count, at;            /* the newest answer, and its run time */
    int counted;                   /* an answer has come */
    uint64_t rate_count, rate_run; /* where the speed was last measured */
    double rate;                   /* instructions per ns of running; 0: not yet known */
};

static uint64_t run_now(const struct gauge *g)
{
    return g->run_ns + (g->running ? mono_ns() - g->since : 0);
}

static void hold(struct gauge *g)
{
    if (!g->running)
        return;
    kill(child, SIGSTOP);
    g->run_ns += mono_ns() - g->since;
    g->running = 0;
}

static void release(struct gauge *g)
{
    if (g->running)
        return;
    kill(child, SIGCONT);
    g->since = mono_ns();
    g->running = 1;
}

/* An answer: c instructions. */
static void gauge_count(struct gauge *g, uint64_t c)
{
    uint64_t r = run_now(g);
    if (g->counted && c <= g->count)
        return;
    g->count = c;
    g->at = r;
    if (!g->counted) {
        g->counted = 1;
        g->rate_count = c;
        g->rate_run = r;
    } else if (r >= g->rate_run + (g->rate > 0 ? RATE_SPAN_NS : RATE_FIRST_NS)) {
        double seen = (double)(c - g->rate_count) / (double)(r - g->rate_run);
        g->rate = g->rate > 0 ? 0.5 * g->rate + 0.5 * seen : seen;
        g->rate_count = c;
        g->rate_run = r;
    }
}

/* The count now (see struct gauge). */
static uint64_t gauge_estimate(const struct gauge *g)
{
    return g->count + (uint64_t)(g->rate * (double)(run_now(g) - g->at));
}

static const char query[] = "{\"execute\": \"query-replay\"}\n";

/* The pacing loop. QEMU answers a question about its count only now and
 * then (its main loop waits while the emulated CPU runs, tens of ms at a
 * time), so the count between two answers is estimated from the time QEMU
 * has run since the last one, at the speed the answers have shown; each
 * answer corrects it. While the estimate is ahead of real time QEMU is held
 * (SIGSTOP) until the wall clock catches up; otherwise it runs, and the
 * loop looks again within SLOT_US. Returns our exit status. */
static int pace_loop(int fd, unsigned long hz, long long end, int fast)
{
    struct pace pace;
    struct gauge g;
    char buf[512];
    int asked = 0;

    memset(&g, 0, sizeof g);
    /* QEMU was started stopped (-S): board time begins at its first
     * instruction, when it is let go, whatever its start-up took. */
    if (command(fd, "{\"execute\": \"cont\"}\n", buf, sizeof buf) != 0) {
        fprintf(stderr, "qemu_pace: QEMU would not start its CPU: %s\n", buf);
        return finish(SIGTERM, 2);
    }
    pace_start(&pace, hz, 0);
    g.running = 1;
    g.since = mono_ns();
    for (;;) {
        struct timespec until;
        int r = 1;
        if (got_signal)
            return finish(got_signal, 128 + got_signal);
        if (g.running) {
            if (!asked && send_line(fd, query) != 0)
                return reap();
            asked = 1;
            r = answer(fd, "\"icount\"", buf, sizeof buf, 0);
            if (r < 0)
                return reap(); /* QEMU has ended */
        }
        if (r == 0) {
            const char *k = strstr(buf, "\"icount\":");
            long long c = k ? strtoll(k + 9, NULL, 10) : -1;
            asked = 0;
            if (c < 0) {
                fprintf(stderr, "qemu_pace: QEMU gives no instruction count: %s\n", buf);
                return finish(SIGTERM, 2);
            }
            gauge_count(&g, (uint64_t)c);
        }
        if (end && g.count >= (uint64_t)end) {
            /* the count comes late: held, the run ends no sooner than
             * the board time it has run */
            if (!fast && pace_ahead(&pace, g.count, &until)) {
                hold(&g);
                pace_sleep(&until);
            }
            return finish(SIGTERM, 124);
        }
        if (!fast && pace_ahead(&pace, gauge_estimate(&g), &until)) {
            hold(&g);
            pace_sleep(&until);
            continue;
        }
        release(&g);
        nap_us(SLOT_US);
    }
}

static void usage(void)
{
    fprintf(stderr, "usage: qemu_pace [--fast] [--seconds S] HZ QEMU [ARG...]\n");
    exit(2);
}

int main(int argc, char **argv)
{
    char shift[32], qmp[128], buf[512], **args;
    unsigned long hz;
    double seconds = 0;
    int fast = 0, i = 1, fd, n;
    long long end = 0;
    struct sigaction sa;
    char *e;

    for (; i < argc && argv[i][0] == '-'; i++) {
        if (!strcmp(argv[i], "--fast"))
            fast = 1;
        else if (!strcmp(argv[i], "--seconds") && i + 1 < argc) {
            seconds = strtod(argv[++i], &e);
            if (*e || seconds <= 0)
                usage();
        } else
            usage();
    }
    if (i + 2 > argc)
        usage();
    hz = strtoul(argv[i], &e, 10);
    if (*e || hz == 0)
        usage();
    i++;
    if (seconds > 0)
        end = (long long)(seconds * (double)hz);

    strcpy(dir, "/tmp/qemu_pace.XXXXXX");
    if (!mkdtemp(dir)) {
        perror("qemu_pace: mkdtemp");
        return 2;
    }
    snprintf(sock_path, sizeof sock_path, "%s/qmp", dir);
    snprintf(shift, sizeof shift, "shift=%d", icount_shift(hz));
    snprintf(qmp, sizeof qmp, "unix:%s,server=on,wait=off", sock_path);
    n = argc - i;
    args = calloc((size_t)n + 6, sizeof *args);
    if (!args)
        return 2;
    memcpy(args, argv + i, (size_t)n * sizeof *args);
    args[n++] = "-S";
    args[n++] = "-icount";
    args[n++] = shift;
    args[n++] = "-qmp";
    args[n++] = qmp;

    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal; /* no SA_RESTART: a wait returns */
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
    signal(SIGPIPE, SIG_IGN);
    child = fork();
    if (child < 0) {
        perror("qemu_pace: fork");
        cleanup();
        return 2;
    }
    if (child == 0) {
#ifdef __linux__
        /* a pacer killed outright must not leave QEMU behind, held */
        prctl(PR_SET_PDEATHSIG, SIGKILL);
#endif
        signal(SIGPIPE, SIG_DFL);
        execvp(args[0], args);
        fprintf(stderr, "qemu_pace: %s: %s\n", args[0], strerror(errno));
        _exit(127);
    }
    fd = connect_qmp();
    if (fd < 0 || answer(fd, "\"QMP\"", buf, sizeof buf, ANSWER_MS) != 0 || /* the greeting */
        command(fd, "{\"execute\": \"qmp_capabilities\"}\n", buf, sizeof buf) != 0) {
        if (child_ended) { /* its message is out */
            cleanup();
            return WIFEXITED(child_status) && WEXITSTATUS(child_status) ? WEXITSTATUS(child_status) : 1;
        }
        if (got_signal)
            return finish(got_signal, 128 + got_signal);
        fprintf(stderr, "qemu_pace: no answer on QEMU's QMP socket\n");
        return finish(SIGTERM, 1);
    }
    unlink(sock_path); /* connected: the name is no longer needed */
    sock_path[0] = 0;
    return pace_loop(fd, hz, end, fast);
}
