/* cmd_monitor.c - antjam monitor DEVICE: listen to a board's serial line (a
 * tty, a pseudo-terminal, or stdin), keep the stats records whose checksum
 * holds (statline.h), send commands one at a time and wait for each reply,
 * write the records to CSV, and show the run live when stdout is a terminal. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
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
    {"duration", "s", "0", "record s seconds, then stop the run and end with its end line "
                           "(exit 0): from the run's OK running, or from the start when "
                           "only listening (0: until the end line)"},
    {"show", "fields", "n,J", "on a terminal, the fields drawn, comma-separated, at most 4 "
                              "(n,J,S adds S)"},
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
    "protocol=1: an XOR, *hh), or --protocol's before a banner has come. Plot\n"
    "lines (set format plot) have none: label:value pairs, or values under a\n"
    "header of labels, are records as they come. It stops at the end-of-run line\n"
    "(end ...; in plot format, which has none, at OK done) and prints on stderr\n"
    "how many lines were accepted, how many had a bad checksum and how many were\n"
    "other lines (not data, not the console's own banner, echo or replies).\n"
    "On a terminal it redraws a view in place: t, the jam state (JAM from\n"
    "4n >= 3N until 3n < N, the boards' LED rule; N from show's reply, which it\n"
    "asks for before a run, or the demo's) and the bad-line count, then each\n"
    "--show field with its latest value, a sparkline of its recent values and the\n"
    "range the sparkline spans. Otherwise it prints each accepted record as text\n"
    "(t=200 J=0.1000 ...). The end line is printed either way.\n"
    "A record's fields are the board's stats line's: t (MCS or steps since the\n"
    "start) and, with model sca, J, v, S, n as antjam sca --help defines them,\n"
    "with model langevin n, J as antjam langevin's; a plot line's labels are the\n"
    "board's own. --csv's header names them in the order they come.\n",
    CLI_TABLES(monitor_flags),
    "Exit status: 0 at the end line (with --duration the stopped run's; in plot\n"
    "format OK done), or when --send's commands start no run, once the last has\n"
    "its OK; 1 on an ERR reply (shown on stderr), a run that ended (OK done, OK\n"
    "stopped, the prompt) or a board that started again (its banner) before the\n"
    "end line was read, a timeout, a signal, or a device that closed; 2 for bad\n"
    "flags or a DEVICE that cannot be opened (then the --csv file is not touched).\n"
    "Before the first --send it waits for the board's prompt (opening an Uno's port\n"
    "resets it), sending an empty line each second to ask an idle board for it;\n"
    "after 10 s without one the commands are sent anyway; a first command that a\n"
    "running board carries out (stop, status, reset) goes as soon as a run is\n"
    "seen streaming. A reply is a command's only after the command's echo (an\n"
    "earlier run's OK done is no reply to stop). A command with no reply within\n"
    "5 s is reported and the next one is sent. With --send only the lines after\n"
    "its own run's OK running are its run: a run already going when the port was\n"
    "opened is left out (stderr says how many of its lines). Leaving while its\n"
    "own run may still go on (a signal, --duration, --timeout, an ERR) it sends\n"
    "stop and waits up to 5 s for the reply, so the board is left idle.\n"
    "docs/protocol.md, \"Recording a run\", gives the monitor's states.\n"
    "Example:\n"
    "  antjam monitor /dev/ttyACM0 --send 'set rho 0.08' --send run --csv run.csv\n"};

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

/* --show: one to MONITOR_MAX_SHOW field names, comma-separated, each a key
 * of the protocol's form, none twice. The names point into the flag's text,
 * kept in buf. */
static int parse_show(const cli_args_t *a, monitor_t *m, char *buf, size_t size)
{
    const char *text = cli_text(a, "show");
    char *p;
    unsigned i;
    if (strlen(text) >= size)
        return cli_fail(a, "show", "too long (got '%s')", text);
    strcpy(buf, text);
    for (p = buf;;) {
        char *c = strchr(p, ',');
        const char *q;
        if (c)
            *c = '\0';
        if (!*p)
            return cli_fail(a, "show", "an empty field name (got '%s')", text);
        for (q = p; *q; q++)
            if (!((*q >= 'A' && *q <= 'Z') || (*q >= 'a' && *q <= 'z') ||
                  (*q >= '0' && *q <= '9') || *q == '_'))
                return cli_fail(a, "show", "a field name is letters, digits and _ (got '%s')",
                                text);
        for (i = 0; i < m->nshow; i++)
            if (strcmp(m->show[i], p) == 0)
                return cli_fail(a, "show", "%s named twice (got '%s')", p, text);
        if (m->nshow == MONITOR_MAX_SHOW)
            return cli_fail(a, "show", "at most %d fields (got '%s')", MONITOR_MAX_SHOW, text);
        m->show[m->nshow++] = p;
        if (!c)
            return CLI_OK;
        p = c + 1;
    }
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

/* --timeout and --duration: seconds to the millisecond, 0 for none; a
 * positive value that rounds to 0 ms is 1 ms. */
static int parse_ms(const cli_args_t *a, const char *name, uint64_t *ms)
{
    int err = cli_fixed(a, name, cli_text(a, name), 3, 1000000000000ull, ms);
    if (!err && *ms == 0 && positive(cli_text(a, name)))
        *ms = 1;
    return err;
}

int cmd_monitor(int argc, char **argv)
{
    static monitor_t m; /* two line buffers and the state: keep them off the stack */
    cli_args_t a;
    char *rest[64];
    int nrest = 0, err, status;
    uint64_t timeout_ms, duration_ms, proto;
    static char show[64];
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
    if ((err = parse_ms(&a, "timeout", &timeout_ms)) ||
        (err = parse_ms(&a, "duration", &duration_ms)))
        return err;
    if ((err = parse_show(&a, &m, show, sizeof show)))
        return err;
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
    m.can_send = m.nsend > 0;
    m.state = m.listen ? MONITOR_RUNNING : MONITOR_PROMPT;
    m.duration_ms = (int64_t)duration_ms;
    m.nudge_at = monitor_now_ms() + MONITOR_NUDGE_FIRST_MS;
    m.prompt_deadline = monitor_now_ms() + MONITOR_PROMPT_MS;

    monitor_catch_signals();

    if (m.live)
        monitor_live_draw(&m);
    monitor_run(&m, (int64_t)timeout_ms, cli_text(&a, "timeout"));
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
