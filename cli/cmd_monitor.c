/* cmd_monitor.c - antjam monitor DEVICE: listen to a board's serial line (a
 * tty, a pseudo-terminal, or stdin), keep the stats records whose checksum
 * holds (statline.h), send commands one at a time and wait for each reply,
 * write the records to CSV, and show the run live when stdout is a terminal. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#include "cli.h"
#include "cmds.h"
#include "console/console.h"
#include "monitor/monitor.h"
#include "monitor/statline.h"
#include "monitor/tty.h"

static const cli_flag_t monitor_flags[] = {
    {"baud", "rate", "115200", "line speed of a tty DEVICE (raw, 8N1)"},
    {"send", "cmd", NULL, "send cmd (with CR LF) and wait for its OK or ERR before the next; "
                          "repeatable, sent in order; at most 63 characters, the console's "
                          "line limit"},
    {"csv", "file", NULL, "write the accepted stats records to file: a header (t and the "
                          "fields), then one row each"},
    {"timeout", "s", "0", "give up after s seconds without the end line (0: wait for ever; "
                          "to the millisecond, and a positive s below 0.001 waits 0.001 s)"},
    {"protocol", "v", "2", "read the lines as protocol version v (1 or 2) until a banner "
                           "names its version"},
    CLI_FLAGS_END};

static const cli_cmd_t monitor_cmd = {
    "monitor", "DEVICE [flags]",
    "Reads the antjam serial protocol (docs/protocol.md) from DEVICE: a serial port\n"
    "(/dev/ttyACM0), a pseudo-terminal (antjam console --pty, make BOARD=x run-pty),\n"
    "or - for stdin. Only stats lines whose checksum holds and whose fields have\n"
    "the documented form are kept; the others are counted. The checksum is that of\n"
    "the protocol version the board's banner names (protocol=2: a CRC-16, *hhhh;\n"
    "protocol=1: an XOR, *hh), or --protocol's before a banner has come. It stops\n"
    "at the end-of-run line (end ...) and prints on stderr how many lines were\n"
    "accepted, how many had a bad checksum and how many were other lines (not\n"
    "data, not the console's own banner, echo or replies).\n"
    "On a terminal it redraws the latest t, J, S, n, v (n, J for Langevin), a\n"
    "sparkline of J and the bad-line count; otherwise it prints each accepted\n"
    "record as text (t=200 J=0.1000 ...). The end line is printed either way.\n",
    CLI_TABLES(monitor_flags),
    "Exit status: 0 at the end line, or when --send's commands start no run, once\n"
    "the last has its OK; 1 on an ERR reply (shown on stderr), a run that ended\n"
    "(OK done, OK stopped, the prompt) or a board that started again (its banner)\n"
    "before the end line was read, a timeout, or a device that closed; 2 for bad\n"
    "flags or a DEVICE that cannot be opened (then the --csv file is not touched).\n"
    "Before the first --send it waits for the board's prompt (opening an Uno's port\n"
    "resets it), sending an empty line each second to ask an idle board for it;\n"
    "after 10 s without one the commands are sent anyway. A command with no reply\n"
    "within 5 s is reported and the next one is sent. With --send only the lines\n"
    "after its own run's OK running are its run: a run already going when the\n"
    "port was opened is left out (stderr says how many of its lines).\n"
    "docs/protocol.md, \"Recording a run\", gives the monitor's states.\n"
    "Example: antjam monitor /dev/ttyACM0 --send 'set rho 0.08' --send run --csv run.csv\n"};


static volatile sig_atomic_t interrupted;

static void on_signal(int sig)
{
    (void)sig;
    interrupted = 1;
}

static int64_t now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000 + ts.tv_nsec / 1000000;
}

/* --send is the one repeatable flag, and DEVICE the one word that is not a
 * flag: take them out here, so cli_parse sees a command line it knows. */
static int take_words(cli_args_t *a, int argc, char **argv, char **rest, int *nrest,
                      monitor_t *m)
{
    int i, k = 0;
    for (i = 0; i < argc; i++) {
        const char *w = argv[i], *cmd = NULL;
        const cli_flag_t *f;
        if (strcmp(w, "--send") == 0 && i + 1 < argc && strncmp(argv[i + 1], "--", 2) != 0)
            cmd = argv[++i];
        else if (strncmp(w, "--send=", 7) == 0)
            cmd = w + 7;
        if (cmd) {
            const char *c;
            if (m->nsend == MONITOR_MAX_SEND)
                return cli_fail(a, "send", "at most %d commands", MONITOR_MAX_SEND);
            if (!*cmd)
                return cli_fail(a, "send", "an empty command");
            if (strlen(cmd) > CONSOLE_LINE_MAX)
                return cli_fail(a, "send",
                                "a command of %zu characters; the console takes lines of at "
                                "most %d (nothing was sent)",
                                strlen(cmd), CONSOLE_LINE_MAX);
            for (c = cmd; *c; c++)
                if ((unsigned char)*c < 0x20 || (unsigned char)*c > 0x7E)
                    return cli_fail(a, "send", "a command is one line of printable text");
            m->send[m->nsend++] = cmd;
            continue;
        }
        if (strcmp(w, "-") == 0 || w[0] != '-') {
            if (m->dev)
                return cli_fail(a, NULL, "one DEVICE only (got '%s' and '%s')", m->dev, w);
            m->dev = w;
            continue;
        }
        rest[k++] = argv[i];
        /* A flag's value goes with it, even when it looks like a DEVICE. */
        for (f = monitor_flags; f->name; f++)
            if (strncmp(w, "--", 2) == 0 && strcmp(w + 2, f->name) == 0 && f->arg &&
                i + 1 < argc && strncmp(argv[i + 1], "--", 2) != 0)
                rest[k++] = argv[++i];
    }
    *nrest = k;
    return CLI_OK;
}

static int parse_baud(const cli_args_t *a, speed_t *code)
{
    uint64_t rate;
    char list[160];
    int err = cli_u64(a, "baud", cli_text(a, "baud"), UINT64_MAX, &rate);
    if (err)
        return err;
    if (rate <= 0xFFFFFFFFu && tty_speed((unsigned long)rate, code) == 0)
        return CLI_OK;
    tty_speed_list(list, sizeof list);
    return cli_fail(a, "baud", "unsupported speed %s (one of %s)", cli_text(a, "baud"), list);
}

/* Whether a number that parsed (digits, a point, an exponent) is above 0:
 * whether its digits before any exponent hold one that is not 0. */
static int positive(const char *s)
{
    for (; *s && *s != 'e' && *s != 'E'; s++)
        if (*s >= '1' && *s <= '9')
            return 1;
    return 0;
}

/* cmd and CR LF to the board ("" for an empty line); 0, or -1 when it is gone. */
static int send_cmd(monitor_t *m, const char *cmd)
{
    char out[STATLINE_MAX_LINE + 3];
    size_t len = (size_t)snprintf(out, sizeof out, "%s\r\n", cmd), off = 0;
    int64_t give_up = now_ms() + MONITOR_REPLY_MS;
    if (len >= sizeof out)
        len = sizeof out - 1;
    while (off < len) {
        ssize_t w = write(m->fd, out + off, len - off);
        if (w > 0) {
            off += (size_t)w;
        } else if (w < 0 && (errno == EAGAIN || errno == EINTR) && now_ms() < give_up) {
            struct pollfd pfd = {m->fd, POLLOUT, 0};
            poll(&pfd, 1, 100);
        } else {
            return -1;
        }
    }
    return 0;
}

/* What the monitor waits for in its state, for a message: "prompt". */
static const char *awaited(const monitor_t *m, char *buf, size_t size)
{
    if (m->state == MONITOR_PROMPT)
        return "prompt";
    if (m->state == MONITOR_SENT && m->awaiting) {
        snprintf(buf, size, "reply to '%s'", m->send[m->next]);
        return buf;
    }
    return "end line";
}

static void closed(monitor_t *m)
{
    char what[CONSOLE_LINE_MAX + 20];
    monitor_fail(m, "%s: device closed before the %s", m->dev, awaited(m, what, sizeof what));
}

/* The step of MONITOR_PROMPT that time brings: the prompt taken once quiet,
 * the commands sent anyway after MONITOR_PROMPT_MS, an empty line to ask. */
static void prompt_step(monitor_t *m, int64_t now)
{
    if (m->at_prompt && now - m->last_rx >= MONITOR_QUIET_MS) {
        m->state = MONITOR_SENT;
    } else if (now >= m->prompt_deadline) {
        monitor_live_close(m);
        fprintf(stderr, "antjam monitor: %s: no prompt within %d s; sending anyway\n", m->dev,
                MONITOR_PROMPT_MS / 1000);
        m->state = MONITOR_SENT;
    } else if (!m->at_prompt && now >= m->nudge_at) {
        if (send_cmd(m, "") != 0)
            closed(m);
        m->nudge_at = now + MONITOR_NUDGE_MS;
    }
}

/* How long poll may wait before time brings a step (at least 0), or -1:
 * for ever. */
static int64_t next_wait(const monitor_t *m, int64_t now, int64_t deadline)
{
    int64_t due = -1;
    if (m->awaiting)
        due = m->reply_deadline;
    if (m->state == MONITOR_PROMPT) {
        due = m->at_prompt ? m->last_rx + MONITOR_QUIET_MS : m->nudge_at;
        if (m->prompt_deadline < due)
            due = m->prompt_deadline;
    }
    if (deadline && (due < 0 || deadline < due))
        due = deadline;
    return due < 0 ? -1 : due > now ? due - now : 0;
}

static void run(monitor_t *m, int64_t timeout_ms, const char *timeout_text)
{
    int64_t deadline = timeout_ms ? now_ms() + timeout_ms : 0;
    char chunk[512];
    while (m->state < MONITOR_ENDED) {
        struct pollfd pfd = {m->fd, POLLIN, 0};
        int64_t now, wait;
        ssize_t r;
        if (interrupted) {
            monitor_fail(m, "interrupted");
            break;
        }
        now = now_ms();
        if (m->state == MONITOR_PROMPT)
            prompt_step(m, now);
        if ((m->state == MONITOR_SENT || m->state == MONITOR_RUNNING) && !m->awaiting &&
            m->next < m->nsend) {
            if (send_cmd(m, m->send[m->next]) != 0) {
                closed(m);
                break;
            }
            m->awaiting = 1;
            m->reply_deadline = now + MONITOR_REPLY_MS;
        }
        if (m->awaiting && now >= m->reply_deadline) {
            fprintf(stderr, "antjam monitor: no reply to '%s' within %d s\n", m->send[m->next],
                    MONITOR_REPLY_MS / 1000);
            m->missed = 1;
            monitor_next(m);
            continue;
        }
        if (m->state >= MONITOR_ENDED)
            break;
        if (deadline && now >= deadline) {
            char what[CONSOLE_LINE_MAX + 20];
            monitor_fail(m, "%s: timeout: no %s within %s s", m->dev,
                         awaited(m, what, sizeof what), timeout_text);
            break;
        }
        wait = next_wait(m, now, deadline);
        if (poll(&pfd, 1, wait < 0 ? -1 : (int)(wait > 60000 ? 60000 : wait)) < 0) {
            if (errno == EINTR)
                continue;
            closed(m);
            break;
        }
        if (!pfd.revents)
            continue;
        /* Read what is there even on a hangup: a board's last lines may be
         * waiting behind it. Then EOF or EIO says it is gone. */
        r = read(m->fd, chunk, sizeof chunk);
        if (r > 0) {
            m->last_rx = now_ms();
            monitor_feed(m, chunk, (size_t)r);
        } else if (r == 0 || (errno != EAGAIN && errno != EINTR)) {
            closed(m);
        }
    }
}

int cmd_monitor(int argc, char **argv)
{
    static monitor_t m; /* two line buffers and the state: keep them off the stack */
    cli_args_t a;
    char *rest[64];
    int nrest = 0, err, status;
    uint64_t timeout_ms, proto;
    struct stat sb;
    speed_t speed = B115200;

    memset(&m, 0, sizeof m);
    a.cmd = &monitor_cmd;
    if (argc > 64)
        return cli_fail(&a, NULL, "too many arguments");
    if ((err = take_words(&a, argc, argv, rest, &nrest, &m)))
        return err;
    err = cli_parse(&a, &monitor_cmd, nrest, rest);
    if (err)
        return err == CLI_HELP ? CLI_OK : err;
    if (!m.dev)
        return cli_fail(&a, NULL, "no DEVICE given (a tty, a pty, or - for stdin)");
    if ((err = parse_baud(&a, &speed)))
        return err;
    if ((err = cli_fixed(&a, "timeout", cli_text(&a, "timeout"), 3, 1000000000000ull,
                         &timeout_ms)))
        return err;
    /* 0 means for ever: a positive timeout that rounds to 0 ms waits 1 ms. */
    if (timeout_ms == 0 && positive(cli_text(&a, "timeout")))
        timeout_ms = 1;
    if ((err = cli_u64(&a, "protocol", cli_text(&a, "protocol"), 2, &proto)))
        return err;
    if (proto == 0)
        return cli_fail(&a, "protocol", "version 1 or 2 (got '%s')", cli_text(&a, "protocol"));
    if (m.nsend && strcmp(m.dev, "-") == 0)
        return cli_fail(&a, "send", "needs a DEVICE to write to, not - (stdin)");

    if (strcmp(m.dev, "-") == 0) {
        m.fd = STDIN_FILENO;
    } else {
        m.fd = open(m.dev, (m.nsend ? O_RDWR : O_RDONLY) | O_NOCTTY | O_NONBLOCK);
        /* A directory opens for reading, but no line comes out of it. */
        if (m.fd >= 0 && fstat(m.fd, &sb) == 0 && S_ISDIR(sb.st_mode)) {
            close(m.fd);
            m.fd = -1;
            errno = EISDIR;
        }
        if (m.fd < 0) {
            fprintf(stderr, "antjam monitor: %s: %s\n", m.dev, strerror(errno));
            return CLI_EXIT_USAGE;
        }
        if (isatty(m.fd)) {
            if (tty_raw(m.fd, speed, &m.saved) != 0) {
                fprintf(stderr, "antjam monitor: %s: cannot set the line: %s\n", m.dev,
                        strerror(errno));
                close(m.fd);
                return CLI_EXIT_USAGE;
            }
            m.tty_saved = 1;
        }
    }
    if (cli_given(&a, "csv")) {
        m.csv_path = cli_text(&a, "csv");
        m.csv = fopen(m.csv_path, "w");
        if (!m.csv) {
            fprintf(stderr, "antjam monitor: --csv: %s: %s\n", m.csv_path, strerror(errno));
            if (m.tty_saved)
                tcsetattr(m.fd, TCSANOW, &m.saved);
            return CLI_EXIT_USAGE;
        }
    }
    m.live = isatty(STDOUT_FILENO);
    statline_init(&m.st);
    m.st.proto = (unsigned)proto;
    /* Commands wait for the prompt; a monitor that only listens need not. */
    m.listen = m.nsend == 0;
    m.state = m.listen ? MONITOR_RUNNING : MONITOR_PROMPT;
    m.nudge_at = now_ms() + MONITOR_NUDGE_FIRST_MS;
    m.prompt_deadline = now_ms() + MONITOR_PROMPT_MS;

    tty_catch_signals(on_signal);

    if (m.live)
        monitor_live_draw(&m);
    run(&m, (int64_t)timeout_ms, cli_text(&a, "timeout"));
    monitor_live_close(&m);
    fflush(stdout);
    if (m.stale)
        fprintf(stderr, "antjam monitor: %s: %lu stats lines came before the run's OK running "
                        "(another run's) and were not taken\n", m.dev, m.stale);
    fprintf(stderr, "antjam monitor: %lu lines accepted, %lu with a bad checksum, %lu other "
                    "lines\n", m.accepted, m.bad, m.other);
    status = monitor_status(&m);
    if (m.csv) {
        int bad = ferror(m.csv);
        if (fclose(m.csv) != 0 || bad) {
            fprintf(stderr, "antjam monitor: %s: write error\n", m.csv_path);
            status = CLI_EXIT_FAIL;
        }
    }
    if (m.tty_saved)
        tcsetattr(m.fd, TCSANOW, &m.saved);
    if (m.fd != STDIN_FILENO)
        close(m.fd);
    return status;
}
