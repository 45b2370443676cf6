/* tty.h - a serial line or pseudo-terminal as a plain byte pipe: raw 8N1 at a
 * given speed, the speeds a --baud flag may name, and the signals that end
 * a program serving a line. Shared by antjam monitor (a board's port), antjam
 * console --pty, tools/simavr_run.c (the pty they serve) and tools/term_run.c.
 */
#ifndef TTY_H
#define TTY_H

#include <stddef.h>
#include <termios.h>

/* Make fd raw 8N1 at speed: no echo, no line editing, no CR/LF translation,
 * no signals, no flow control, and CLOCAL so a port without modem lines
 * still opens. When saved is not NULL the settings before are kept there
 * (for tcsetattr at the end). 0, or -1 with errno set. */
int tty_raw(int fd, speed_t speed, struct termios *saved);

/* The speed_t of a rate in bits per second: 0, or -1 when the system has none. */
int tty_speed(unsigned long rate, speed_t *code);

/* The rates tty_speed knows, separated by spaces, into buf. */
void tty_speed_list(char *buf, size_t size);

/* Call handler on SIGINT, SIGTERM and SIGHUP, without SA_RESTART: a poll
 * waiting on the line then returns (EINTR), and the caller can set its
 * terminal back and end cleanly instead of dying with it raw. */
void tty_catch_signals(void (*handler)(int sig));

#endif
