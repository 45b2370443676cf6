/* cli.h - the host harness's flag parser: one table of flags per subcommand,
 * "--name value" or "--name=value", usage text generated from the same table,
 * and one-line errors on stderr. Owns cli_flag_t, cli_cmd_t and cli_args_t.
 *
 * A subcommand parses everything it needs before it prints anything, so bad
 * input always means: a message on stderr, nothing on stdout, exit status 2.
 */
#ifndef CLI_H
#define CLI_H

#include <stdbool.h>
#include <stddef.h> /* NULL, which ends the tables */
#include <stdint.h>
#include "text/fmt.h"
#include "base/rng.h"

/* Exit statuses of the harness. */
#define CLI_OK 0
#define CLI_HELP 1       /* only from cli_parse: --help was given and answered */
#define CLI_EXIT_FAIL 1  /* a run that went wrong (write error, child died) */
#define CLI_EXIT_USAGE 2 /* bad input */

/* The most flags one subcommand may have (its tables together). */
#define CLI_MAX_FLAGS 32

/* The room for one item of a list or one part of a range, its NUL included:
 * an item of 64 characters or more is refused, not cut. */
#define CLI_ITEM_MAX 64u

/* A macro's value as a string, for usage texts ("2 .. " CLI_STR(ANTJAM_MAX_L)). */
#define CLI_STR_(x) #x
#define CLI_STR(x) CLI_STR_(x)

typedef struct {
    /* The name without the leading "--"; NULL ends a table. */
    const char *name;
    /* The value's placeholder in the usage ("n", "p"); NULL for a switch. */
    const char *arg;
    /* The default as text, used as if given when the flag is absent; NULL when
     * there is none or it is computed (the help text then says how). */
    const char *def;
    /* What the flag means, one line. */
    const char *help;
} cli_flag_t;

/* The row that ends a flag table. */
#define CLI_FLAGS_END {NULL, NULL, NULL, NULL}

/* A command's list of flag tables for cli_cmd_t's tables, in the order the
 * usage lists them, with the NULL that ends the list put on here. */
#define CLI_TABLES(...) ((const cli_flag_t *const[]){__VA_ARGS__, NULL})

typedef struct {
    /* The subcommand's name, for "usage: antjam sca" and "antjam sca: ...". */
    const char *name;
    /* What follows the name in the usage line, e.g. "[flags]". */
    const char *synopsis;
    /* Lines printed between the usage line and the flags (each ends in "\n"). */
    const char *about;
    /* The flag tables, in the order the usage lists them; NULL ends the list. */
    const cli_flag_t *const *tables;
    /* Lines printed after the flags, or NULL. */
    const char *notes;
} cli_cmd_t;

/* What one command line said, flag by flag. */
typedef struct {
    const cli_cmd_t *cmd;
    unsigned n;                        /* flags in cmd's tables */
    const cli_flag_t *flag[CLI_MAX_FLAGS];
    const char *val[CLI_MAX_FLAGS];    /* given text ("" for a switch), NULL if absent */
} cli_args_t;

/* Parse argv[0 .. argc-1] (the words after the subcommand's name). Returns
 * CLI_OK, CLI_HELP after printing the usage to stdout, or CLI_EXIT_USAGE after
 * printing the problem to stderr. A flag given twice is an error: a sweep
 * script that says --f twice has a bug, and silently taking one hides it. */
int cli_parse(cli_args_t *a, const cli_cmd_t *cmd, int argc, char **argv);

/* The usage of cmd, every flag with its default and meaning, --help included. */
void cli_usage(const cli_cmd_t *cmd, const aj_out_t *o);

/* Whether the flag was on the command line. */
bool cli_given(const cli_args_t *a, const char *name);

/* Whether the command's tables have the flag at all (a parser shared by
 * commands with and without it asks this first). */
bool cli_has(const cli_args_t *a, const char *name);

/* The flag's text: as given, else its default, else NULL. */
const char *cli_text(const cli_args_t *a, const char *name);

/* The longest message cli_fail prints whole: a longer one (quoting a huge
 * argument) keeps its start and its end and says how much it left out. */
#define CLI_MSG_MAX 400u

/* Print "antjam <cmd>: --<name>: <problem>\n" to stderr (printf-style) and
 * return CLI_EXIT_USAGE, so callers can `return cli_fail(...)`. */
int cli_fail(const cli_args_t *a, const char *name, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* The number parsers of core/text/parse.h, with the error reported for flag `name`
 * as "<aj_strerror text> (got '<text>')". They return AJ_OK or CLI_EXIT_USAGE. */
int cli_u64(const cli_args_t *a, const char *name, const char *text, uint64_t max,
            uint64_t *out);
int cli_fixed(const cli_args_t *a, const char *name, const char *text, unsigned scale,
              uint64_t max, uint64_t *out);
int cli_prob(const cli_args_t *a, const char *name, const char *text, prob_t *out);

/* The largest seed: 19 nines, so every seed has at most 19 digits and the
 * help's "below 1e19" holds (a point's derived seed is below 2^63). */
#define CLI_SEED_MAX 9999999999999999999ull

/* The seed flag `name` (given or its default) into *seed, 0 .. CLI_SEED_MAX. */
int cli_seed(const cli_args_t *a, const char *name, uint64_t *seed);

/* The --seed row of a model's own random stream, for cli_seed. */
#define CLI_SEED_FLAG {"seed", "n", "1", "seed of the random stream, a whole number below 1e19"}

/* --every: the flag's value when given (0: no stats lines), else n / 10 and
 * at least 1, n being the run's length (MCS or steps). */
int cli_every(const cli_args_t *a, uint64_t n, uint64_t *every);

/* The rows of a run that prints stats lines and a summary: --every, for
 * cli_every, its K counting `unit` of a run of `length` (a flag's name), and
 * --json. */
#define CLI_STATS_FLAGS(unit, length)                                                     \
    {"every", "K", NULL,                                                                 \
     "a stats line every K " unit ", 0 for none (default " length "/10, at least 1)"},    \
    {"json", NULL, NULL, "JSON lines: one object per stats line, then one with everything"}

/* The next item of a comma-separated list: copies the text from *pos to the
 * next comma (or the end) into buf and moves *pos past that comma. Returns 1
 * for an item, 0 when the list is used up, -1 when the item does not fit in
 * size - 1 bytes (cutting it could change the number it stands for). */
int cli_list_next(const char **pos, char *buf, unsigned size);

/* What a list or a range does with one item of flag `name`: AJ_OK, or
 * CLI_EXIT_USAGE with the message printed. */
typedef int (*cli_item_fn)(const cli_args_t *a, const char *name, const char *item, void *ctx);

/* Flag `name` as a comma-separated list, each item handed to each(ctx) in
 * order; an item longer than CLI_ITEM_MAX - 1 characters is refused. */
int cli_list(const cli_args_t *a, const char *name, cli_item_fn each, void *ctx);

/* One value of a range's part: AJ_OK or CLI_EXIT_USAGE, as cli_fixed. */
typedef int (*cli_value_fn)(const cli_args_t *a, const char *name, const char *text,
                            uint64_t *v);

/* The most values one a:b:step range may have (a caller's own bound on
 * points is usually lower; this one keeps walking the range quick). */
#define CLI_RANGE_MAX 1000000u

/* text as "a" or "a:b:step" for flag `name`, each part read by value, into
 * v[0] = a, v[1] = b, v[2] = step ("a" alone: b = a, step 1). Refused: another
 * form, a part longer than CLI_ITEM_MAX - 1 characters, step 0, b < a, more
 * than CLI_RANGE_MAX values. The caller walks a, a + step, ... up to b and
 * bounds the number of points. */
int cli_range(const cli_args_t *a, const char *name, const char *text, cli_value_fn value,
              uint64_t v[3]);

/* Flag `name` as a comma-separated list of probabilities into out[0 .. max-1],
 * their number in *n (0 when the list is empty: the caller decides whether
 * that is allowed). AJ_OK or CLI_EXIT_USAGE, with the message printed. */
int cli_prob_list(const cli_args_t *a, const char *name, prob_t *out, unsigned max,
                  unsigned *n);

/* An aj_out_t hook writing to the stdio FILE * in ctx. */
void cli_put_file(void *ctx, char c);

#endif
