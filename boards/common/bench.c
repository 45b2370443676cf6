/* bench.c - the board benchmark firmware: elementary updates of the SCA at
 * L = 500 in steady state, timed with port_cycles after a burn-in of
 * BURN_MCS MCS. Two points:
 *   rho = 0.075, f = 0: free flow (a PBC of about 5 particles, J > 0);
 *   rho = 0.3, f = 0.3: jammed (J = 0 after the burn-in, a PBC of 52 to 63
 *   particles over the timed MCS, seed 1).
 * Prints one line per point:
 *   bench rho=0.075 f=0 updates=100000 cycles=123456789 n=5 moves=71234
 * (n: the PBC's particles at the end; moves: those of the timed MCS, the
 * same on every board and on the host: antjam sca --burn 300 --mcs 100).
 * Under QEMU -icount shift=0 (one virtual ns per instruction) the timers
 * count virtual time; the "calib" line times a loop of known length (2
 * instructions per turn) so the host can turn the timer's units into
 * instructions. BENCH_ONLY=1 or 2 (-D) runs one point alone, for a profile. */
#include "base/aj_config.h"
#include "port.h"
#include "text/fmt.h"
#include "sca/sca.h"

#ifndef BENCH_MCS
#define BENCH_MCS 100
#endif
#ifndef BURN_MCS
#define BURN_MCS 300
#endif
#ifndef BENCH_ONLY
#define BENCH_ONLY 0
#endif
#define CALIB_TURNS 2000000u

static sca_t sim;

static void put_kv(const aj_out_t *o, const char *k, uint64_t v)
{
    fmt_char(o, ' ');
    fmt_str(o, k);
    fmt_char(o, '=');
    fmt_u64(o, v);
}

/* The "calib" line: the board's clock, and on the QEMU boards the timer's
 * count over a loop of 2 CALIB_TURNS instructions. */
static void calibrate(const aj_out_t *o)
{
    fmt_str(o, "calib");
    put_kv(o, "hz", port_clock_hz());
#if defined(__arm__) || defined(__riscv)
    {
        uint32_t n = CALIB_TURNS;
        uint64_t t0 = port_cycles(), t1;
#if defined(__arm__)
        __asm__ volatile(".syntax unified\n1: subs %0, %0, #1\n\tbne 1b" : "+l"(n) : : "cc");
#else
        __asm__ volatile("1: addi %0, %0, -1\n\tbnez %0, 1b" : "+r"(n));
#endif
        t1 = port_cycles();
        put_kv(o, "instructions", 2ull * CALIB_TURNS);
        put_kv(o, "cycles", t1 - t0);
    }
#endif
    fmt_char(o, '\n');
}

static void point(const aj_out_t *o, const char *rho, uint16_t N, const char *f, prob_t fp)
{
    sca_params_t p;
    uint64_t t0, t1, moves;
    unsigned k;
    sca_params_default(&p);
    p.N = N;
    p.f = fp;
    sca_init(&sim, &p);
    for (k = 0; k < BURN_MCS; k++)
        sca_mcs(&sim);
    moves = sim.c.moves;
    t0 = port_cycles();
    for (k = 0; k < BENCH_MCS; k++)
        sca_mcs(&sim);
    t1 = port_cycles();
    moves = sim.c.moves - moves;
    fmt_str(o, "bench rho=");
    fmt_str(o, rho);
    fmt_str(o, " f=");
    fmt_str(o, f);
    put_kv(o, "updates", (uint64_t)BENCH_MCS * sim.cells);
    put_kv(o, "cycles", t1 - t0);
    put_kv(o, "n", sim.n_now);    /* the PBC's particles at the end */
    put_kv(o, "moves", moves);    /* the same on every board (bench_boards.sh) */
    fmt_char(o, '\n');
}

int main(void)
{
    aj_out_t o = {port_put, 0};
    port_init();
    calibrate(&o);
    if (BENCH_ONLY != 2)
        point(&o, "0.075", 75, "0", 0);
    if (BENCH_ONLY != 1)
        point(&o, "0.3", 300, "0.3", 644245094u); /* round(0.3 * 2^31) */
    return 0;
}
