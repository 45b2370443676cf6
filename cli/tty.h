/* tty.h - a serial line or pseudo-terminal as a plain byte pipe: raw 8N1 at a
 * given speed, and the speeds a --baud flag may name. Shared by antjam
 * monitor (a board's port), antjam console --pty and tools/simavr_run.c (the
 * pty they serve).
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

#endif
