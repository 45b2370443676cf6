/* cmd_merge.c - antjam merge: the shards of one sweep (antjam sweep --shard
 * k/m) back into the bytes of the unsplit sweep. */
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "cmds.h"
#include "sweep/shard.h"

static const char usage_text[] =
    "usage: antjam merge SHARD...\n\n"
    "Checks that the files are the shards 0/m .. (m-1)/m of one antjam sweep\n"
    "(--shard k/m, the same other flags, none missing or given twice, none cut\n"
    "short) and prints the sweep's CSV: the header and every row in the order\n"
    "the unsplit sweep prints them, byte for byte. A refusal names the file\n"
    "and what is wrong, prints nothing on stdout and exits with status 1.\n";

int cmd_merge(int argc, char **argv)
{
    int i;
    for (i = 0; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            fputs(usage_text, stdout);
            return CLI_OK;
        }
        if (argv[i][0] == '-' && argv[i][1]) {
            fprintf(stderr, "antjam merge: %s: no such flag (antjam merge --help)\n", argv[i]);
            return CLI_EXIT_USAGE;
        }
    }
    if (argc < 1) {
        fprintf(stderr, "antjam merge: no shard given (antjam merge --help)\n");
        return CLI_EXIT_USAGE;
    }
    return shard_merge((const char *const *)argv, (unsigned)argc, stdout) ? CLI_EXIT_FAIL
                                                                            : CLI_OK;
}
