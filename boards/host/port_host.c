/* port_host.c - the port on a POSIX host: stdio for the serial line. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "port.h"

void port_init(void)
{
}

/* A write to stdout failed (a full disk, a closed file): say so and end the
 * run now, not at its end (exit's flush of what is left fails quietly). */
static void write_failed(void)
{
    fprintf(stderr, "antjam: write error on stdout: %s\n", strerror(errno));
    exit(1);
}

/* A buffered write fails when the buffer goes out, seen here at once; a line
 * ending 100 ms or more after the last flush is flushed too, so a slow run
 * (a stats line every few seconds) meets a failing write at the line it
 * wrote, not minutes later. Fast output fills the buffer well within that. */
void port_putc(char c)
{
    static uint64_t last;
    if (putchar((unsigned char)c) == EOF)
        write_failed();
    if (c == '\n') {
        uint64_t now = port_cycles();
        if (now - last >= 100000000u) {
            last = now;
            if (fflush(stdout) != 0)
                write_failed();
        }
    }
}

int port_getc(void)
{
    unsigned char c;
    int fl = fcntl(STDIN_FILENO, F_GETFL);
    ssize_t n;
    if (fl < 0)
        return -1;
    fcntl(STDIN_FILENO, F_SETFL, fl | O_NONBLOCK);
    n = read(STDIN_FILENO, &c, 1);
    fcntl(STDIN_FILENO, F_SETFL, fl);
    return n == 1 ? c : -1;
}

uint32_t port_rx_lost(void)
{
    return 0; /* stdin waits for its reader */
}

uint64_t port_cycles(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000000000u + (uint64_t)ts.tv_nsec;
}

const char *port_board(void)
{
    return "host";
}

uint32_t port_clock_hz(void)
{
    return 1000000000u; /* port_cycles counts nanoseconds here */
}

uint32_t port_stack_peak(void)
{
    return 0; /* not measured on the host */
}

/* No LED on the host. */
void port_led(bool on)
{
    (void)on;
}

void port_exit(int status)
{
    fflush(stdout);
    exit(status);
}

void port_put(void *ctx, char c)
{
    (void)ctx;
    port_putc(c);
}
