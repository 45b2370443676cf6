/* tty.c - raw termios, once. */
#define _POSIX_C_SOURCE 200809L
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include "monitor/tty.h"

static const struct {
    unsigned long rate;
    speed_t code;
} speeds[] = {
    {1200, B1200}, {2400, B2400}, {4800, B4800}, {9600, B9600}, {19200, B19200},
    {38400, B38400},
#ifdef B57600
    {57600, B57600},
#endif
#ifdef B115200
    {115200, B115200},
#endif
#ifdef B230400
    {230400, B230400},
#endif
#ifdef B460800
    {460800, B460800},
#endif
#ifdef B921600
    {921600, B921600},
#endif
#ifdef B1000000
    {1000000, B1000000},
#endif
#ifdef B2000000
    {2000000, B2000000},
#endif
};
#define NSPEEDS (sizeof speeds / sizeof speeds[0])

int tty_speed(unsigned long rate, speed_t *code)
{
    unsigned i;
    for (i = 0; i < NSPEEDS; i++)
        if (speeds[i].rate == rate) {
            *code = speeds[i].code;
            return 0;
        }
    return -1;
}

void tty_speed_list(char *buf, size_t size)
{
    size_t n = 0;
    unsigned i;
    buf[0] = '\0';
    for (i = 0; i < NSPEEDS && n + 12u < size; i++)
        n += (size_t)snprintf(buf + n, size - n, "%s%lu", i ? " " : "", speeds[i].rate);
}

int tty_raw(int fd, speed_t speed, struct termios *saved)
{
    struct termios t;
    if (tcgetattr(fd, &t) != 0)
        return -1;
    if (saved)
        *saved = t;
    t.c_iflag &= ~(tcflag_t)(IGNBRK | BRKINT | PARMRK | ISTRIP | INLCR | IGNCR | ICRNL | IXON |
                             IXOFF | IXANY);
    t.c_oflag &= ~(tcflag_t)OPOST;
    t.c_lflag &= ~(tcflag_t)(ECHO | ECHONL | ICANON | ISIG | IEXTEN);
    t.c_cflag &= ~(tcflag_t)(CSIZE | PARENB | CSTOPB);
#ifdef CRTSCTS
    t.c_cflag &= ~(tcflag_t)CRTSCTS;
#endif
    t.c_cflag |= CS8 | CREAD | CLOCAL;
    t.c_cc[VMIN] = 1;
    t.c_cc[VTIME] = 0;
    if (cfsetispeed(&t, speed) != 0 || cfsetospeed(&t, speed) != 0)
        return -1;
    return tcsetattr(fd, TCSANOW, &t);
}

void tty_catch_signals(void (*handler)(int sig))
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = handler; /* no SA_RESTART: poll must wake up */
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
}
