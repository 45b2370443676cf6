/* main.c - the antjam host harness: antjam <command> [flags]. */
#include <stdio.h>
#include <string.h>
#include "base/aj_config.h"
#include "cli.h"
#include "cmds.h"
#include "text/fmt.h"
#include "port.h"

static const struct {
    const char *name;
    int (*run)(int argc, char **argv);
    const char *what;
} cmds[] = {
#define CLI_COMMAND_ROW(name, fn, what) {name, fn, what},
    CLI_COMMANDS(CLI_COMMAND_ROW)
#undef CLI_COMMAND_ROW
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
        if (argc > 2) {
            fprintf(stderr, "antjam %s: takes no arguments (got '%s')\n", name, argv[2]);
            return CLI_EXIT_USAGE;
        }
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
