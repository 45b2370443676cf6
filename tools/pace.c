/* pace.c - board time held to the wall clock (pace.h). The waits are to
 * absolute deadlines, start plus board time, so that a sleep's overshoot is
 * not added up: over a minute the board keeps to real time within a chunk,
 * whatever the host's timer slack. */
#define _POSIX_C_SOURCE 200809L
#include "pace.h"

#define NS_PER_S 1000000000ull

static uint64_t ns_of(const struct timespec *t)
{
    return (uint64_t)t->tv_sec * NS_PER_S + (uint64_t)t->tv_nsec;
}

static struct timespec timespec_of(uint64_t ns)
{
    struct timespec t;
    t.tv_sec = (time_t)(ns / NS_PER_S);
    t.tv_nsec = (long)(ns % NS_PER_S);
    return t;
}

void pace_start(struct pace *p, unsigned long hz, uint64_t now)
{
    p->hz = hz ? hz : 1;
    p->origin = now;
    p->next = now;
    p->lost_ns = 0;
    clock_gettime(CLOCK_MONOTONIC, &p->start);
}

/* ns of board time in `counts`, whole seconds apart: counts * 1e9 would
 * overflow 64 bits after 18e9 counts (minutes at 72 MHz). */
static uint64_t ns_in(const struct pace *p, uint64_t counts)
{
    return counts / p->hz * NS_PER_S + counts % p->hz * NS_PER_S / p->hz;
}

int pace_ahead(struct pace *p, uint64_t now, struct timespec *until)
{
    const uint64_t lag_max = (uint64_t)PACE_MAX_LAG_US * 1000u;
    /* a count before the origin (an estimate that fell back) is at it */
    uint64_t board = now > p->origin ? ns_in(p, now - p->origin) : 0;
    uint64_t start = ns_of(&p->start), wall;
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    wall = ns_of(&t) - start;
    if (wall > board + lag_max) {
        p->lost_ns += wall - board - lag_max;
        p->origin = now;
        p->start = timespec_of(ns_of(&t) - lag_max);
        return 0;
    }
    if (wall >= board)
        return 0;
    *until = timespec_of(start + board);
    return 1;
}

void pace_sleep(const struct timespec *until)
{
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, until, NULL);
}
