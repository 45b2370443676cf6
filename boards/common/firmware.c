/* firmware.c - what every board runs: a banner, then the default SCA (L =
 * 500 or ANTJAM_MAX_L, rho = 0.075, f = 0, seed 1) streaming the same stats
 * lines as `antjam sca`. Built with FW_MCS = n it stops after n MCS with the
 * summary and the peak stack; otherwise it runs for ever.
 * FW_EVERY: MCS between stats lines (default 100). */
#include "aj_config.h"
#include "port.h"
#include "report.h"

#ifndef FW_MCS
#define FW_MCS 0
#endif
#ifndef FW_EVERY
#define FW_EVERY 100
#endif
#define PROTOCOL_VERSION 1

static sca_t sim;

static void banner(const aj_out_t *o)
{
    fmt_str(o, "antjam " ANTJAM_VERSION " board=");
    fmt_str(o, port_board());
    fmt_str(o, " clock=");
    fmt_u64(o, port_clock_hz());
    fmt_str(o, " max_l=");
    fmt_u64(o, ANTJAM_MAX_L);
    fmt_str(o, " protocol=");
    fmt_u64(o, PROTOCOL_VERSION);
    fmt_char(o, '\n');
}

int main(void)
{
    aj_out_t o = {port_put, 0};
    sca_params_t p;
    report_t r;
    uint32_t k = 0;
    port_init();
    banner(&o);
    sca_params_default(&p);
    sca_init(&sim, &p);
    report_start(&r, &sim);
    for (;;) {
        sca_mcs(&sim);
        k++;
        if (k % FW_EVERY == 0)
            report_line(&r, &sim, &o);
#if FW_MCS
        if (k >= FW_MCS)
            break;
#endif
    }
    report_summary(&sim, &o);
    fmt_str(&o, "# stack_peak=");
    fmt_u64(&o, port_stack_peak());
    fmt_char(&o, '\n');
    return 0;
}
