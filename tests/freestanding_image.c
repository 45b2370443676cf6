/* freestanding_image.c - an entry point that pulls every core module into a
 * -nostdlib Cortex-M0 link, so the link proves core/ needs no libc. */
#include "aj_err.h"
#include "parse.h"
#include "report.h"

static volatile char sink;
static sca_t sim;

static void put(void *ctx, char c)
{
    (void)ctx;
    sink = c;
}

void _start(void);
void _start(void)
{
    aj_out_t o = {put, 0};
    sca_params_t p;
    report_t r;
    prob_t f;
    uint64_t n;
    sca_params_default(&p);
    if (parse_prob("0.3", &f) == AJ_OK)
        p.f = f;
    if (parse_u64("75", 1000, &n) == AJ_OK)
        p.N = (uint16_t)n;
    if (sca_init(&sim, &p) == AJ_OK) {
        report_start(&r, &sim);
        sca_mcs(&sim);
        report_line(&r, &sim, &o);
        report_summary(&sim, &o);
    }
    fmt_str(&o, aj_strerror(AJ_ERR_N));
    for (;;)
        ;
}
