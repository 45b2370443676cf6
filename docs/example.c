#include "base/aj_err.h"
#include "port.h"
#include "sca/sca.h"
#include "text/fmt.h"

int main(void)
{
    static sca_t s; /* the whole state, placed by the caller: no malloc */
    sca_params_t p;
    aj_ratio_t J;
    aj_out_t out = {port_put, 0};
    sca_params_default(&p); /* L = 500, N = 75, Q = 0.95, q = 0.25, f = 0, seed 1 */
    p.seed = 7; /* any field may change here; sca_init checks them all */
    if (sca_init(&s, &p) != AJ_OK)
        return 1;
    for (int t = 0; t < 10000; t++)
        sca_mcs(&s); /* one Monte Carlo step: 2L updates */
    sca_J(&s.c, &J); /* flux events per MCS, an exact ratio */
    fmt_str(&out, "J=");
    fmt_ratio(&out, J.num, J.den, 6);
    fmt_char(&out, '\n');
    return 0;
}
