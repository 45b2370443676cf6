/* bench.c - the board benchmark firmware: elementary updates of the SCA at
 * L = 500, (rho, f) = (0.075, 0) and (0.3, 0.3), timed with port_cycles after
 * a burn-in. Prints one line per point:
 *   bench rho=0.075 f=0 updates=100000 cycles=123456789
 * On Cortex-M3 boards under QEMU -icount, SysTick counts virtual time; the
 * "calib" line times a loop of known length (2 instructions per turn) so the
 * host can turn ticks into instructions. */
#include "aj_config.h"
#include "port.h"
#include "fmt.h"
#include "sca.h"

#ifndef BENCH_MCS
#define BENCH_MCS 100
#endif
#define BURN_MCS 20
#define CALIB_TURNS 2000000u

static sca_t sim;

static void put_kv(const aj_out_t *o, const char *k, uint64_t v)
{
    fmt_char(o, ' ');
    fmt_str(o, k);
    fmt_char(o, '=');
    fmt_u64(o, v);
}

static void calibrate(const aj_out_t *o)
{
#if defined(__arm__) && !defined(__ARM_ARCH_6M__)
    uint32_t n = CALIB_TURNS;
    uint64_t t0 = port_cycles(), t1;
    __asm__ volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n) : : "cc");
    t1 = port_cycles();
    fmt_str(o, "calib");
    put_kv(o, "instructions", 2ull * CALIB_TURNS);
    put_kv(o, "cycles", t1 - t0);
    fmt_char(o, '\n');
#else
    (void)o;
#endif
}

static void point(const aj_out_t *o, const char *rho, uint16_t N, const char *f, prob_t fp)
{
    sca_params_t p;
    uint64_t t0, t1;
    unsigned k;
    sca_params_default(&p);
    p.N = N;
    p.f = fp;
    sca_init(&sim, &p);
    for (k = 0; k < BURN_MCS; k++)
        sca_mcs(&sim);
    t0 = port_cycles();
    for (k = 0; k < BENCH_MCS; k++)
        sca_mcs(&sim);
    t1 = port_cycles();
    fmt_str(o, "bench rho=");
    fmt_str(o, rho);
    fmt_str(o, " f=");
    fmt_str(o, f);
    put_kv(o, "updates", (uint64_t)BENCH_MCS * sim.cells);
    put_kv(o, "cycles", t1 - t0);
    fmt_char(o, '\n');
}

int main(void)
{
    aj_out_t o = {port_put, 0};
    port_init();
    calibrate(&o);
    point(&o, "0.075", 75, "0", 0);
    point(&o, "0.3", 300, "0.3", 644245094u); /* round(0.3 * 2^31) */
    return 0;
}
