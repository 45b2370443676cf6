/* cmd_merge.c - antjam merge: the shards of one sweep (antjam sweep --shard
 * k/m) back into the bytes of the unsplit sweep, each part checked against
 * the sweep its tag describes. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "cmds.h"
#include "sweep/shard.h"
#include "sweep/sweep.h"

static const char usage_text[] =
    "usage: antjam merge SHARD...\n\n"
    "Checks that the files are the shards 0/m .. (m-1)/m of one antjam sweep\n"
    "or antjam lifetimes (--shard k/m, the same other flags, none missing or\n"
    "given twice, none cut short) and prints the sweep's CSV: the header and\n"
    "every row in the order the unsplit sweep prints them, byte for byte (the\n"
    "columns antjam sweep --help or antjam lifetimes --help defines). The\n"
    "sweep is rebuilt from each shard's tag: the flags there are compared as\n"
    "parsed (--mcs 4e1 is --mcs 40), and every row must have the parameter\n"
    "columns (L, N, rho, f, ..., replicas, batches; up, down of lifetimes and of\n"
    "sweep --jam-fraction too) that sweep prints at its place. Each SHARD must\n"
    "be a regular file, no larger than its part of the sweep can be. A refusal\n"
    "names the file and what is wrong, prints nothing on stdout and exits with\n"
    "status 1.\n";

/* One shard's sweep, rebuilt from its tag (sweep.h's sweep_parse). */
typedef struct {
    sweep_t w;
    cli_cmd_t cmd;   /* sweep_cmd or lifetimes_cmd, its messages naming the file */
    char *name;      /* "merge: <file>: its shard tag" */
    char *words;     /* the key, a word per flag */
    char key[SWEEP_KEY_MAX], header[SHARD_ROW_MAX];
} loaded_t;

static bool loaded_row_ok(void *ctx, unsigned i, unsigned r, const char *line, size_t len,
                          char *why, size_t size)
{
    const loaded_t *ld = ctx;
    return sweep_row_ok(&ld->w, i, r, line, len, why, size);
}

/* Whether word ("--name=value", or "--name" of a switch) names a flag of cmd
 * that a key has. */
static bool key_word(const cli_cmd_t *cmd, const char *word)
{
    static const char *const not_in_key[] = {"jobs", "shard", "resume", NULL};
    const cli_flag_t *const *t;
    const cli_flag_t *f;
    const char *eq = strchr(word, '=');
    const char *const *k;
    size_t len;
    if (strncmp(word, "--", 2) != 0)
        return false;
    len = eq ? (size_t)(eq - word - 2) : strlen(word + 2);
    for (k = not_in_key; *k; k++)
        if (strlen(*k) == len && strncmp(word + 2, *k, len) == 0)
            return false;
    for (t = cmd->tables; *t; t++)
        for (f = *t; f->name; f++)
            if (!f->arg == !eq && strlen(f->name) == len && strncmp(word + 2, f->name, len) == 0)
                return true;
    return false;
}

static int load(void *ctx, const char *path, const char *key, size_t len, shard_sweep_t *sw)
{
    loaded_t *ld = ctx;
    char *argv[CLI_MAX_FLAGS], *p;
    const cli_cmd_t *cmd;
    int argc = 0;
    unsigned i;
    fmt_buf_t b;
    aj_out_t o;
    cli_args_t a;
    free(ld->name);
    free(ld->words);
    ld->name = malloc(strlen(path) + 32u);
    ld->words = malloc(len + 1u);
    if (!ld->name || !ld->words) {
        fprintf(stderr, "antjam merge: out of memory\n");
        return 1;
    }
    sprintf(ld->name, "merge: %s: its shard tag", path);
    memcpy(ld->words, key, len);
    ld->words[len] = '\0';
    /* A key of antjam sweep has --model (lifetimes has none). */
    cmd = strstr(ld->words, " --model=") ? &sweep_cmd : &lifetimes_cmd;
    for (p = strtok(ld->words, " "); p; p = strtok(NULL, " ")) {
        if (argc == CLI_MAX_FLAGS || !key_word(cmd, p)) {
            fprintf(stderr, "antjam merge: %s: its shard tag is damaged (%.40s%s)\n", path, p,
                    argc == CLI_MAX_FLAGS ? ": too many flags" : ": not a sweep's flag");
            return 1;
        }
        argv[argc++] = p;
    }
    ld->cmd = *cmd;
    ld->cmd.name = ld->name;
    if (sweep_parse(&a, &ld->cmd, argc, argv, &ld->w))
        return 1;
    if (sweep_key(&ld->w, ld->key, sizeof ld->key)) {
        fprintf(stderr, "antjam merge: %s: its shard tag's sweep has too long a key\n", path);
        return 1;
    }
    fmt_buf_init(&b, &o, ld->header, sizeof ld->header);
    sweep_header(&ld->w, &o);
    sw->key = ld->key;
    sw->header = ld->header;
    sw->items = sweep_items(&ld->w);
    sw->per = sweep_item_rows(&ld->w, 0);
    for (sw->rows = i = 0; i < sw->items; i++)
        sw->rows += sweep_item_rows(&ld->w, i);
    sw->row_ok = loaded_row_ok;
    sw->ctx = ld;
    return 0;
}

int cmd_merge(int argc, char **argv)
{
    static loaded_t ld;
    int i, st;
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
    st = shard_merge((const char *const *)argv, (unsigned)argc, stdout, load, &ld);
    free(ld.name);
    free(ld.words);
    return st ? CLI_EXIT_FAIL : CLI_OK;
}
