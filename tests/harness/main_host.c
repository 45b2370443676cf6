/* main_host.c - the test runner on the host: antjam-tests [FILTER]. */
#include <stdio.h>
#include "port.h"
#include "suites.h"

int main(int argc, char **argv)
{
    aj_out_t o = {port_put, NULL};
    unsigned failed;
    if (argc > 2 || (argc == 2 && argv[1][0] == '-')) {
        fprintf(stderr, "usage: %s [FILTER]\n  runs the tests whose suite or name contains FILTER\n",
                argv[0]);
        return 2;
    }
    port_init();
    failed = ut_run(all_suites, all_suites_n, &o, argc == 2 ? argv[1] : NULL);
    fflush(stdout);
    return failed ? 1 : 0;
}
