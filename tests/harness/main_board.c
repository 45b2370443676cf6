/* main_board.c - the test runner on a board: every suite that fits a small
 * board, results over the serial line, pass or fail as the exit status. */
#include "port.h"
#include "suites.h"

int main(void)
{
    aj_out_t o = {port_put, 0};
    unsigned failed;
    port_init();
    fmt_str(&o, "antjam tests on ");
    fmt_str_rom(&o, port_board());
    fmt_char(&o, '\n');
    failed = ut_run(all_suites, all_suites_n, &o, 0);
    fmt_str(&o, "# stack_peak=");
    fmt_u64(&o, port_stack_peak());
    fmt_char(&o, '\n');
    return failed ? 1 : 0;
}
