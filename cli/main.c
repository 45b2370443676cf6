/* main.c - the antjam host harness: antjam <command> [flags]. */
#include <stdio.h>
#include <string.h>
#include "aj_config.h"
#include "cli.h"
#include "cmds.h"
#include "fmt.h"
#include "port.h"

static const struct {
    const char *name;
    int (*run)(int argc, char **argv);
    const char *what;
} cmds[] = {
    {"sca", cmd_sca, "run the SCA once: stats lines and a summary, or JSON lines"},
    {"sweep", cmd_sweep, "run the SCA or the reduced model over a grid of rho (or N) and f: CSV"},
    {"merge", cmd_merge, "the shards of one sweep (sweep --shard k/m) back into its CSV"},
    {"diagram", cmd_diagram, "the space-time diagram: column states every K MCS, a matrix"},
    {"leaving", cmd_leaving, "the PBC's leaving interval T_leaving over N and f, with a power-law fit"},
    {"rng", cmd_rng, "the random stream: decimal lines, or raw words for dieharder"},
    {"langevin", cmd_langevin, "the reduced model's Langevin equation: stats lines and n_bar, J"},
    {"map", cmd_map, "the reduced model's deterministic map: the trajectory of n"},
    {"fixed-points", cmd_fixed_points, "the map's fixed points and their stability over N: CSV"},
    {"saddle-node", cmd_saddle_node, "the saddle-node point N_c, n_c where the jam appears"},
    {"stationary", cmd_stationary, "the Langevin equation's exact long-run n_bar and J"},
    {"monitor", cmd_monitor, "read a board's serial line: checked stats records, commands, CSV"},
    {"console", cmd_console, "the serial console of a board, on stdin/stdout or a pseudo-terminal"},
};
#define NCMDS (sizeof cmds / sizeof cmds[0])

static void usage(const aj_out_t *o)
{
    unsigned i;
    fmt_str(o, "usage: antjam <command> [flags]\n\n"
               "antjam simulates counter-flowing particles with pheromone on a two-lane\n"
               "lattice (Fujii, Awazu, Nishimori) and measures flux, clusters and jams.\n\n"
               "commands:\n");
    for (i = 0; i < NCMDS; i++) {
        unsigned n = (unsigned)strlen(cmds[i].name);
        fmt_str(o, "  ");
        fmt_str(o, cmds[i].name);
        while (n++ < 16u)
            fmt_char(o, ' ');
        fmt_str(o, cmds[i].what);
        fmt_char(o, '\n');
    }
    fmt_str(o, "  help [command]  this text, or a command's flags (as antjam <command> --help)\n"
               "  --version       the version, board and ANTJAM_MAX_L\n\n"
               "antjam <command> --help lists every flag with its default and meaning.\n");
}

static int dispatch(int argc, char **argv)
{
    aj_out_t out = {port_put, NULL};
    unsigned i;
    const char *name;
    if (argc < 2) {
        fprintf(stderr, "antjam: no command given (antjam help lists them)\n");
        return CLI_EXIT_USAGE;
    }
    name = argv[1];
    if (strcmp(name, "--version") == 0 || strcmp(name, "version") == 0) {
        fmt_str(&out, "antjam " ANTJAM_VERSION " (board ");
        fmt_str(&out, port_board());
        fmt_str(&out, ", ANTJAM_MAX_L ");
        fmt_u64(&out, ANTJAM_MAX_L);
        fmt_str(&out, ")\n");
        return CLI_OK;
    }
    if (strcmp(name, "help") == 0 || strcmp(name, "--help") == 0 || strcmp(name, "-h") == 0) {
        if (argc == 2) {
            usage(&out);
            return CLI_OK;
        }
        if (argc > 3) {
            fprintf(stderr, "antjam help: give at most one command (got '%s %s')\n", argv[2],
                    argv[3]);
            return CLI_EXIT_USAGE;
        }
        for (i = 0; i < NCMDS; i++)
            if (strcmp(argv[2], cmds[i].name) == 0) {
                char help[] = "--help";
                char *args[] = {help, NULL};
                return cmds[i].run(1, args);
            }
        fprintf(stderr, "antjam help: '%s': unknown command (antjam help lists them)\n",
                argv[2]);
        return CLI_EXIT_USAGE;
    }
    for (i = 0; i < NCMDS; i++)
        if (strcmp(name, cmds[i].name) == 0)
            return cmds[i].run(argc - 2, argv + 2);
    fprintf(stderr, "antjam: '%s': unknown command (antjam help lists them)\n", name);
    return CLI_EXIT_USAGE;
}

int main(int argc, char **argv)
{
    int status;
    port_init();
    status = dispatch(argc, argv);
    /* A full disk or a closed pipe must not pass for success. */
    if (fflush(stdout) != 0 || ferror(stdout)) {
        perror("antjam: write error on stdout");
        if (status == CLI_OK)
            status = CLI_EXIT_FAIL;
    }
    return status;
}
