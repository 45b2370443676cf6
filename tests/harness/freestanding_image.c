/* freestanding_image.c - an entry point that pulls every core module into a
 * -nostdlib Cortex-M0 link, so the link proves core/ needs no libc. */
#include "base/aj_err.h"
#include "text/cksum.h"
#include "console/console.h"
#include "reduced/langevin.h"
#include "text/parse.h"
#include "reduced/reduced.h"
#include "text/report.h"
#include "text/statfmt.h"

static volatile char sink;
static sca_t sim;
static langevin_t lgv;
static console_t con;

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
    fmt_str_rom(&o, aj_strerror(AJ_ERR_N));
    {
        /* The console, its checksum filter and its other stats formats. */
        static const char cmds[] = "set L 20\rset format csv\rrun\r\003set model langevin\rrun\r";
        static const console_board_t b = {"freestanding", 1, 0};
        const char *c;
        cksum_t k;
        console_init(&con, &o, &b);
        for (c = cmds; *c; c++) {
            console_feed(&con, *c);
            console_poll(&con);
        }
        cksum_init(&k, &o);
        statfmt_sca_header(&k.out);
        statfmt_sca_line(&r, &sim, &k.out, true);
        statfmt_sca_end(&sim, &k.out);
        statfmt_langevin_header(&k.out);
        sink = (char)(cksum_line_ok(cmds, 5) + cksum_crc(cmds, 3));
    }
    {
        /* The reduced model: every entry point of reduced.h and langevin.h. */
        langevin_params_t lp;
        langevin_report_t lr;
        reduced_model_t m;
        reduced_fp_t fp[REDUCED_FP_MAX];
        reduced_stat_t st;
        unsigned k;
        fx_t Nc, nc;
        langevin_params_default(&lp);
        if (langevin_init(&lgv, &lp) == AJ_OK) {
            langevin_report_start(&lr, &lgv);
            langevin_run(&lgv, 10);
            langevin_report_line(&lr, &lgv, &o);
            langevin_report_summary(&lgv, &o);
            fx_fmt(&o, langevin_J(&lgv) + langevin_reflect(-FX_ONE, FX_INT(5)), 3);
        }
        if (reduced_init(&m, &lp.model) == AJ_OK) {
            reduced_fixed_points(&m, fp, &k);
            if (reduced_saddle_node(&m, &Nc, &nc) && reduced_stationary(&m, lp.gamma, &st) == AJ_OK)
                fx_fmt(&o, st.n_bar + reduced_map(&m, Nc) + reduced_potential_q40(&m, nc), 3);
        }
    }
    for (;;)
        ;
}
