/* pace.h - an emulated board held to the wall clock: its count of cycles
 * (simavr) or instructions (QEMU) over its clock rate is board time, which
 * must not run ahead of real time. Shared by tools/simavr_run.c --pace and
 * tools/qemu_pace.c. Owns one pacer's state: the rate, the count and the
 * wall time board time is measured from, the next count to look at the
 * clock, and the board time given up when the host fell behind. */
#ifndef PACE_H
#define PACE_H

#include <stdint.h>
#include <time.h>

/* Between two looks at the clock: 1 ms of board time. */
#define PACE_CHUNK_US 1000u
/* The most board time made up at full speed after the host fell behind. */
#define PACE_MAX_LAG_US 20000u

struct pace {
    unsigned long hz;      /* counts per second of board time */
    uint64_t origin;       /* the count at wall time `start` */
    struct timespec start; /* CLOCK_MONOTONIC */
    uint64_t next;         /* the count of the next look (PACE_CHUNK_US on) */
    uint64_t lost_ns;      /* board time given up */
};

/* Start pacing a board of hz counts per second, now at count `now`. */
void pace_start(struct pace *p, unsigned long hz, uint64_t now);

/* At count `now`: 1 and the wall time to wait for in *until when the board
 * is ahead of real time, else 0. A board more than PACE_MAX_LAG_US behind
 * gives the rest up, so that a stall never turns into a long burst faster
 * than the board's own pace. */
int pace_ahead(struct pace *p, uint64_t now, struct timespec *until);

/* Sleep until *until (CLOCK_MONOTONIC), or until a signal comes. */
void pace_sleep(const struct timespec *until);

/* simavr_run, after each instruction: one compare, and every
 * PACE_CHUNK_US of board time a sleep until the wall clock has caught up. */
static inline void pace_step(struct pace *p, uint64_t now)
{
    struct timespec until;
    if (now < p->next)
        return;
    p->next = now + (uint64_t)p->hz * PACE_CHUNK_US / 1000000u + 1u;
    if (pace_ahead(p, now, &until))
        pace_sleep(&until);
}

#endif
