/* term_run.c - an emulated board's serial line on this terminal, for
 * `make BOARD=x run`: runs the emulator with the line on its stdin and
 * stdout (pipes) and passes the bytes both ways.
 *
 *   term_run EMULATOR [ARG...]
 *
 * When stdin is a terminal, it is raw while the board runs: no echo (the
 * board echoes what it receives), no line editing, no signals, so Ctrl-C
 * reaches the board as 0x03 and Enter as CR, and the board's bytes reach the
 * terminal as they are (its lines end in CR LF). It is set back as it was
 * when the emulator ends, when you quit, or on SIGTERM or SIGHUP. Ctrl-A x
 * quits (the emulator gets SIGTERM); Ctrl-A Ctrl-A sends one Ctrl-A; Ctrl-A
 * and anything else is dropped (QEMU's -serial mon:stdio keys). What the
 * emulator prints on stderr comes through too, its LF line ends made CR LF
 * while the terminal is raw.
 *
 * Input waits until the board has sent its first byte (the banner: its UART
 * is on by then), so a script piped in loses none of its first bytes. Until
 * then it stays in the pipe or the terminal: QEMU's STM32 USART drops what it
 * receives before the firmware enables it. Bytes to the emulator go through
 * a buffer of our own, so a slow board never blocks its output.
 *
 * The exit status is the emulator's (0 after Ctrl-A x; 128 + the signal
 * after SIGTERM, SIGHUP or SIGINT).
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>
#include "monitor/tty.h"

#define CTRL_A 0x01
#define INBUF 4096

static struct termios saved;
static int raw; /* the terminal is ours to set back */
static volatile sig_atomic_t got_signal;

static void on_signal(int sig)
{
    got_signal = sig;
}

static void restore(void)
{
    if (raw) {
        tcsetattr(STDIN_FILENO, TCSADRAIN, &saved);
        raw = 0;
    }
}

static void make_raw(void)
{
    struct termios t;
    if (!isatty(STDIN_FILENO) || tcgetattr(STDIN_FILENO, &saved) != 0)
        return;
    t = saved;
    t.c_iflag &= ~(tcflag_t)(IGNBRK | BRKINT | PARMRK | ISTRIP | INLCR | IGNCR | ICRNL | IXON |
                             IXOFF);
    t.c_oflag &= ~(tcflag_t)OPOST;
    t.c_lflag &= ~(tcflag_t)(ECHO | ECHONL | ICANON | ISIG | IEXTEN);
    t.c_cc[VMIN] = 1;
    t.c_cc[VTIME] = 0;
    if (tcsetattr(STDIN_FILENO, TCSANOW, &t) == 0)
        raw = 1;
}

static int write_all(int fd, const char *p, size_t n)
{
    while (n) {
        ssize_t w = write(fd, p, n);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0)
            return -1;
        p += w;
        n -= (size_t)w;
    }
    return 0;
}

/* The emulator's stderr: as it is, or with CR LF line ends on a raw terminal. */
static void pass_stderr(const char *p, size_t n, int *last_cr)
{
    size_t i;
    for (i = 0; i < n; i++) {
        if (raw && p[i] == '\n' && !*last_cr)
            write_all(STDERR_FILENO, "\r", 1);
        write_all(STDERR_FILENO, p + i, 1);
        *last_cr = p[i] == '\r';
    }
}

/* The emulator's status as ours. */
static int status_of(int st)
{
    if (WIFEXITED(st))
        return WEXITSTATUS(st);
    if (WIFSIGNALED(st))
        return 128 + WTERMSIG(st);
    return 1;
}

static int stop_child(pid_t child)
{
    int st = 0;
    kill(child, SIGTERM);
    while (waitpid(child, &st, 0) < 0 && errno == EINTR)
        ;
    return st;
}

int main(int argc, char **argv)
{
    int to_child[2], from_child[2], err_child[2];
    char in[INBUF], buf[4096];
    size_t in_len = 0;
    int heard = 0, stdin_open = 1, child_in = 1, child_err = 1, esc = 0, st = 0, last_cr = 0;
    pid_t child;

    if (argc < 2) {
        fprintf(stderr, "usage: term_run EMULATOR [ARG...]\n");
        return 2;
    }
    if (pipe(to_child) != 0 || pipe(from_child) != 0 || pipe(err_child) != 0) {
        perror("term_run: pipe");
        return 2;
    }
    child = fork();
    if (child < 0) {
        perror("term_run: fork");
        return 2;
    }
    if (child == 0) {
        dup2(to_child[0], STDIN_FILENO);
        dup2(from_child[1], STDOUT_FILENO);
        dup2(err_child[1], STDERR_FILENO);
        close(to_child[0]);
        close(to_child[1]);
        close(from_child[0]);
        close(from_child[1]);
        close(err_child[0]);
        close(err_child[1]);
        execvp(argv[1], argv + 1);
        fprintf(stderr, "term_run: %s: %s\n", argv[1], strerror(errno));
        _exit(127);
    }
    close(to_child[0]);
    close(from_child[1]);
    close(err_child[1]);
    fcntl(to_child[1], F_SETFL, fcntl(to_child[1], F_GETFL) | O_NONBLOCK);

    tty_catch_signals(on_signal);
    signal(SIGPIPE, SIG_IGN);

    make_raw();
    if (raw) {
        static const char hint[] = "term_run: Ctrl-A x quits; Ctrl-C goes to the board\r\n";
        write_all(STDERR_FILENO, hint, sizeof hint - 1);
    }

    for (;;) {
        struct pollfd p[4];
        int np = 0, ip = -1, op = -1, ep = -1, cp;
        ssize_t r;
        if (got_signal) {
            st = stop_child(child);
            restore();
            return 128 + got_signal;
        }
        cp = np;
        p[np].fd = from_child[0];
        p[np++].events = POLLIN;
        if (heard && stdin_open && in_len < sizeof in) {
            ip = np;
            p[np].fd = STDIN_FILENO;
            p[np++].events = POLLIN;
        }
        if (in_len) {
            op = np;
            p[np].fd = to_child[1];
            p[np++].events = POLLOUT;
        }
        if (child_err) {
            ep = np;
            p[np].fd = err_child[0];
            p[np++].events = POLLIN;
        }
        if (poll(p, (nfds_t)np, -1) < 0) {
            if (errno == EINTR)
                continue;
            break;
        }
        if (p[cp].revents) {
            r = read(from_child[0], buf, sizeof buf);
            if (r > 0) {
                heard = 1;
                if (write_all(STDOUT_FILENO, buf, (size_t)r) != 0) {
                    st = stop_child(child); /* nobody reads us any more */
                    break;
                }
            } else if (r == 0 || errno != EINTR) {
                /* The emulator closed its side: it has ended. */
                while (waitpid(child, &st, 0) < 0 && errno == EINTR)
                    ;
                break;
            }
        }
        if (ep >= 0 && p[ep].revents) {
            r = read(err_child[0], buf, sizeof buf);
            if (r > 0)
                pass_stderr(buf, (size_t)r, &last_cr);
            else if (r == 0 || errno != EINTR)
                child_err = 0;
        }
        if (ip >= 0 && p[ip].revents) {
            char c[256];
            ssize_t i;
            size_t room = sizeof in - in_len;
            r = read(STDIN_FILENO, c, raw ? 1 : (room < sizeof c ? room : sizeof c));
            if (r <= 0 && !(r < 0 && errno == EINTR))
                stdin_open = 0;
            for (i = 0; i < r; i++) {
                unsigned char b = (unsigned char)c[i];
                if (raw && esc) {
                    esc = 0;
                    if (b == 'x' || b == 'X') {
                        st = stop_child(child);
                        restore();
                        write_all(STDERR_FILENO, "\r\nterm_run: quit\r\n", 18);
                        return 0;
                    }
                    if (b != CTRL_A)
                        continue;
                } else if (raw && b == CTRL_A) {
                    esc = 1;
                    continue;
                }
                in[in_len++] = (char)b;
            }
        }
        if (op >= 0 && p[op].revents) {
            r = write(to_child[1], in, in_len);
            if (r > 0) {
                memmove(in, in + r, in_len - (size_t)r);
                in_len -= (size_t)r;
            } else if (r < 0 && errno != EAGAIN && errno != EINTR) {
                in_len = 0; /* the emulator no longer reads: drop what was for it */
                stdin_open = 0;
            }
        }
        if (!stdin_open && !in_len && child_in) {
            close(to_child[1]); /* the emulator sees the end of the input */
            child_in = 0;
        }
    }
    restore();
    return status_of(st);
}
