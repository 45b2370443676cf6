/* freestanding_image.c - an entry point that pulls every core module into a
 * -nostdlib Cortex-M0 link, so the link proves core/ needs no libc. */
#include "aj_err.h"
#include "cksum.h"
#include "console.h"
#include "langevin.h"
#include "parse.h"
#include "reduced.h"
#include "report.h"
#include "statfmt.h"

static volatile char sink;
static sca_t sim;
static lgv_t lgv;
static con_t con;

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
        con_board_t b = {"freestanding", 1};
        const char *c;
        cks_t k;
        console_init(&con, &o, &b);
        for (c = cmds; *c; c++) {
            console_feed(&con, *c);
            console_poll(&con);
        }
        cks_init(&k, &o);
        sfmt_sca_header(&k.out);
        sfmt_sca_line(&r, &sim, &k.out, true);
        sfmt_sca_end(&sim, &k.out);
        sfmt_lgv_header(&k.out);
        sink = (char)(cks_line_ok(cmds, 5) + cks_xor(cmds, 3));
    }
    {
        /* The reduced model: every entry point of reduced.h and langevin.h. */
        lgv_params_t lp;
        lgv_report_t lr;
        red_model_t m;
        red_fp_t fp[RED_FP_MAX];
        red_stat_t st;
        unsigned k;
        fx_t Nc, nc;
        lgv_params_default(&lp);
        if (lgv_init(&lgv, &lp) == AJ_OK) {
            lgv_report_start(&lr, &lgv);
            lgv_run(&lgv, 10);
            lgv_report_line(&lr, &lgv, &o);
            lgv_report_summary(&lgv, &o);
            fx_fmt(&o, lgv_J(&lgv) + lgv_reflect(-FX_ONE, FX_INT(5)), 3);
        }
        if (red_init(&m, &lp.model) == AJ_OK) {
            red_fixed_points(&m, fp, &k);
            if (red_saddle_node(&m, &Nc, &nc) && red_stationary(&m, lp.gamma, &st) == AJ_OK)
                fx_fmt(&o, st.n_bar + red_map(&m, Nc) + red_potential_q40(&m, nc), 3);
        }
    }
    for (;;)
        ;
}
