/* cmd_console.c - antjam console: the board's serial console (core/console/console.h)
 * on the host, on stdin/stdout with LF line ends, or on a new pseudo-terminal
 * with CRLF line ends, exactly as a board speaks on its serial line. */
#define _XOPEN_SOURCE 600
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "cli.h"
#include "cmds.h"
#include "console/console.h"
#include "port.h"
#include "monitor/tty.h"

/* Console polls between two looks at the input while a run streams: a board
 * looks after every poll; the host need not pay a system call for each. */
#define POLLS_PER_LOOK 8u

static const cli_flag_t console_flags[] = {
    {"pty", NULL, NULL, "serve on a new pseudo-terminal (CRLF line ends) and print its path"},
    CLI_FLAGS_END};

static const cli_cmd_t console_cmd = {
    "console", "[--pty]",
    "Speaks the serial protocol of docs/protocol.md, as every board does: a\n"
    "banner, a prompt, help/show/set/run/stop/status/reset, stats lines with\n"
    "checksums. On stdin/stdout lines end in LF; the bytes typed are echoed. When\n"
    "stdin ends, a run in progress goes on to its end, then antjam exits:\n"
    "  printf 'set mcs 1000\\nrun\\n' | antjam console\n"
    "With --pty it opens a pseudo-terminal in raw mode, prints its path (one\n"
    "line) on stdout and waits for a terminal program or `antjam monitor` to\n"
    "open it; then the banner, and the console with CRLF line ends, until that\n"
    "peer closes it (a run in progress ends with it) or a signal ends antjam:\n"
    "  antjam console --pty          # prints e.g. /dev/pts/3\n"
    "  picocom /dev/pts/3\n"
    "A run's stats lines and end line have antjam sca's fields (set model\n"
    "langevin: antjam langevin's), defined in their --help, then the checksum\n"
    "*hhhh, a CRC-16 of the line; show's key=value pairs are the parameters that\n"
    "set takes; docs/protocol.md gives every reply and format.\n",
    CLI_TABLES(console_flags), NULL};

/* Output: buffered, flushed whenever the console waits for input. */
typedef struct {
    int fd;
    bool crlf;
    bool failed; /* a write failed: the peer is gone, or the disk full */
    int err;     /* its errno */
    unsigned n;
    char buf[4096];
} sink_t;

static void sink_flush(sink_t *k)
{
    unsigned off = 0;
    while (off < k->n && !k->failed) {
        ssize_t w = write(k->fd, k->buf + off, k->n - off);
        if (w > 0) {
            off += (unsigned)w;
        } else if (w < 0 && errno == EAGAIN) {
            /* A pty's buffer is full (its fd does not block): wait for room,
             * or for the peer's hang-up, which ends the console. */
            struct pollfd p;
            p.fd = k->fd;
            p.events = POLLOUT;
            if (poll(&p, 1, 100) > 0 && (p.revents & (POLLHUP | POLLERR))) {
                k->failed = true;
                k->err = EIO;
            }
        } else if (w < 0 && errno != EINTR) {
            k->failed = true;
            k->err = errno;
        }
    }
    k->n = 0;
}

static void sink_put(void *ctx, char c)
{
    sink_t *k = (sink_t *)ctx;
    if (k->n + 2u > sizeof k->buf)
        sink_flush(k);
    if (c == '\n' && k->crlf)
        k->buf[k->n++] = '\r';
    k->buf[k->n++] = c;
}

/* Wait up to timeout_ms (-1: for ever) for input on fd: the bytes read (0 at
 * the end of input or a hang-up, -1 when none came). */
static ssize_t input(int fd, char *buf, size_t size, int timeout_ms)
{
    struct pollfd p;
    ssize_t n;
    p.fd = fd;
    p.events = POLLIN;
    for (;;) {
        int r = poll(&p, 1, timeout_ms);
        if (r < 0 && errno == EINTR)
            continue;
        if (r < 0)
            return 0;
        if (r == 0)
            return -1;
        n = read(fd, buf, size);
        if (n < 0 && (errno == EINTR || errno == EAGAIN))
            return -1;
        return n < 0 ? 0 : n; /* EIO from a pty master: the peer hung up */
    }
}

/* Feed bytes and run until the input ends (and any run with it). Like a
 * board, one console_poll follows every byte fed while a run streams. */
static int serve(int in, sink_t *out, const char *board)
{
    static console_t con; /* the SCA's state at ANTJAM_MAX_L = 4096: off the stack */
    aj_out_t o = {sink_put, out};
    console_board_t b = {board, port_clock_hz(), NULL}; /* stdin loses nothing */
    char buf[256];
    bool open = true;
    unsigned polls = 0;
    console_init(&con, &o, &b);
    while (!out->failed) {
        ssize_t n, i;
        bool running = console_poll(&con);
        if (running && ++polls < POLLS_PER_LOOK)
            continue;
        polls = 0;
        if (!running && !open)
            break;
        if (!open)
            continue;
        sink_flush(out);
        n = input(in, buf, sizeof buf, running ? 0 : -1);
        if (n == 0 && out->crlf)
            break; /* the pty's peer hung up: no one is left to serve */
        if (n == 0)
            open = false;
        for (i = 0; i < n; i++) {
            console_feed(&con, (unsigned char)buf[i]);
            if (i + 1 < n)
                console_poll(&con);
        }
    }
    sink_flush(out);
    /* On stdout a failed write is an error (a full disk, a closed stdout),
     * but for a reader that went away (EPIPE); on a pty, the peer's close. */
    if (out->failed && !out->crlf && out->err != EPIPE) {
        fprintf(stderr, "antjam console: write error on stdout: %s\n", strerror(out->err));
        return CLI_EXIT_FAIL;
    }
    return CLI_OK;
}

/* A new pseudo-terminal in raw mode: the master's fd, the slave's path. */
static int open_pty(char *path, size_t size)
{
    const char *name;
    int m = posix_openpt(O_RDWR | O_NOCTTY), s;
    if (m < 0 || grantpt(m) != 0 || unlockpt(m) != 0 || !(name = ptsname(m)) ||
        strlen(name) >= size) {
        if (m >= 0)
            close(m);
        return -1;
    }
    strcpy(path, name);
    /* Raw on the slave side: the board's line is a plain byte pipe. */
    s = open(path, O_RDWR | O_NOCTTY);
    if (s < 0 || tty_raw(s, B115200, NULL) != 0) {
        if (s >= 0)
            close(s);
        close(m);
        return -1;
    }
    close(s);
    return m;
}

/* Wait until a peer opens the slave: until then the master polls as hung up. */
static void wait_for_peer(int m)
{
    struct timespec ms10 = {0, 10000000};
    for (;;) {
        struct pollfd p;
        p.fd = m;
        p.events = POLLIN;
        if (poll(&p, 1, 0) >= 0 && !(p.revents & POLLHUP))
            return;
        nanosleep(&ms10, NULL);
    }
}

int cmd_console(int argc, char **argv)
{
    cli_args_t a;
    static sink_t out;
    char path[129];
    int m, err = cli_parse(&a, &console_cmd, argc, argv);
    if (err)
        return err == CLI_HELP ? CLI_OK : err;
    /* A reader that goes away ends the console, quietly. */
    signal(SIGPIPE, SIG_IGN);
    if (!cli_given(&a, "pty")) {
        out.fd = STDOUT_FILENO;
        out.crlf = false;
        out.failed = false;
        return serve(STDIN_FILENO, &out, port_board());
    }
    m = open_pty(path, sizeof path - 1u); /* room for the newline */
    if (m < 0) {
        fprintf(stderr, "antjam console: cannot open a pseudo-terminal: %s\n", strerror(errno));
        return CLI_EXIT_FAIL;
    }
    /* Written directly: a failure is known now, and nothing stays buffered. */
    fflush(stdout);
    strcat(path, "\n");
    if (write(STDOUT_FILENO, path, strlen(path)) != (ssize_t)strlen(path)) {
        /* Nobody can learn the path: waiting for a peer would be for ever. */
        fprintf(stderr, "antjam console: cannot print the pseudo-terminal's path: %s\n",
                strerror(errno));
        close(m);
        return CLI_EXIT_FAIL;
    }
    wait_for_peer(m);
    fcntl(m, F_SETFL, fcntl(m, F_GETFL) | O_NONBLOCK);
    out.fd = m;
    out.crlf = true;
    err = serve(m, &out, port_board());
    close(m);
    return err;
}
