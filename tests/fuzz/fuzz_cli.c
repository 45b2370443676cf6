/* fuzz_cli.c - libFuzzer target for the CLI's flag parsers: the option base
 * (cli/cli.c: flag tables, numbers, lists, a:b:step ranges, --every) and
 * the SCA's option layer (cli/scaopt.c: L, N or rho, Q, q, f, mcs, burn,
 * seed, init, engine, and their rules). The input is cut at LF into at most
 * 24 words, given as argv to a command with every one of those flags.
 * Besides what ASan and UBSan catch, it checks what the parsers promise:
 *   - cli_parse answers CLI_OK, CLI_HELP or CLI_EXIT_USAGE, nothing else;
 *   - every parser returns AJ_OK or CLI_EXIT_USAGE;
 *   - what they accept is in range: a probability at most 1, mcs in
 *     1 .. SCAOPT_MCS_MAX, a seed at most CLI_SEED_MAX, a point that
 *     sca_validate takes with 2 <= L <= ANTJAM_MAX_L and 1 <= N < 2L, a
 *     range with a <= b, step >= 1 and at most CLI_RANGE_MAX values, a list
 *     of at most its capacity;
 *   - parsing the same words twice gives the same answers and values.
 * The parsers' messages (and --help's usage) are not the fuzzer's output:
 * it runs with -close_fd_mask=3 (libFuzzer keeps its own stderr).
 *   make fuzz-cli   (corpus: tests/fuzz/corpus/cli)
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "base/aj_config.h"
#include "base/aj_err.h"
#include "cli.h"
#include "text/parse.h"
#include "scaopt.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define MAX_WORDS 24
#define MAX_PROBS 16u

static const cli_flag_t extra_flags[] = {
    {"range", "a[:b:step]", NULL, "a range of 1e-9 decimals"},
    {"list", "list", NULL, "a list of whole numbers"},
    {"probs", "list", NULL, "a list of probabilities"},
    {"every", "K", NULL, "stats every K"},
    {"flag", NULL, NULL, "a switch"},
    {NULL, NULL, NULL, NULL}};

static const cli_flag_t *const tables[] = {scaopt_point_flags, scaopt_flags, extra_flags, NULL};

static const cli_cmd_t cmd = {"fuzz", "[flags]", "The CLI parsers under libFuzzer.\n", tables,
                              NULL};

/* Everything one parse found, to compare two parses of the same words. */
typedef struct {
    int parse, opts, point, range, list, probs, every;
    scaopt_t o;
    uint64_t v[3], items, sum, every_v;
    prob_t p[MAX_PROBS];
    unsigned np;
} result_t;

static void need(int ok)
{
    if (!ok)
        __builtin_trap();
}

static int status_ok(int err)
{
    return err == AJ_OK || err == CLI_EXIT_USAGE;
}

static int e9(const cli_args_t *a, const char *name, const char *text, uint64_t *v)
{
    return cli_fixed(a, name, text, 9, PARSE_E9, v);
}

static int item(const cli_args_t *a, const char *name, const char *text, void *ctx)
{
    result_t *r = ctx;
    uint64_t v;
    int err = cli_u64(a, name, text, UINT64_MAX, &v);
    if (!err) {
        r->items++;
        r->sum += v;
    }
    return err;
}

static void parse_all(int argc, char **argv, result_t *r)
{
    cli_args_t a;
    memset(r, 0, sizeof *r);
    r->parse = cli_parse(&a, &cmd, argc, argv);
    need(r->parse == CLI_OK || r->parse == CLI_HELP || r->parse == CLI_EXIT_USAGE);
    if (r->parse != CLI_OK)
        return;
    r->opts = scaopt_parse(&a, &r->o);
    need(status_ok(r->opts));
    if (r->opts == AJ_OK) {
        need(r->o.mcs >= 1u && r->o.mcs <= SCAOPT_MCS_MAX && r->o.burn <= SCAOPT_MCS_MAX);
        need(r->o.p.seed <= CLI_SEED_MAX);
        need(r->o.p.Q <= RNG_PROB_ONE && r->o.p.q <= RNG_PROB_ONE);
        r->point = scaopt_single_point(&a, &r->o);
        need(status_ok(r->point));
        if (r->point == AJ_OK) {
            need(sca_validate(&r->o.p) == AJ_OK);
            need(r->o.p.L >= 2u && r->o.p.L <= ANTJAM_MAX_L);
            need(r->o.p.N >= 1u && r->o.p.N < 2u * r->o.p.L);
            need(r->o.p.f <= RNG_PROB_ONE);
        }
    }
    if (cli_given(&a, "range")) {
        r->range = cli_range(&a, "range", cli_text(&a, "range"), e9, r->v);
        need(status_ok(r->range));
        if (r->range == AJ_OK)
            need(r->v[0] <= r->v[1] && r->v[2] >= 1u && r->v[1] <= PARSE_E9 &&
                 (r->v[1] - r->v[0]) / r->v[2] < CLI_RANGE_MAX);
    }
    if (cli_given(&a, "list")) {
        r->list = cli_list(&a, "list", item, r);
        need(status_ok(r->list));
    }
    if (cli_given(&a, "probs")) {
        unsigned i;
        r->probs = cli_prob_list(&a, "probs", r->p, MAX_PROBS, &r->np);
        need(status_ok(r->probs));
        if (r->probs == AJ_OK)
            for (need(r->np <= MAX_PROBS), i = 0; i < r->np; i++)
                need(r->p[i] <= RNG_PROB_ONE);
    }
    r->every = cli_every(&a, 1000u, &r->every_v);
    need(status_ok(r->every));
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static result_t r1, r2;
    char *buf = malloc(size + 1u), *argv[MAX_WORDS + 1], *s;
    int argc = 0;
    if (!buf)
        return 0;
    memcpy(buf, data, size);
    buf[size] = '\0';
    /* Words at LF (a NUL inside a word ends it, as it would in argv). */
    for (s = buf; argc < MAX_WORDS;) {
        char *e = strchr(s, '\n');
        argv[argc++] = s;
        if (!e)
            break;
        *e = '\0';
        s = e + 1;
    }
    argv[argc] = NULL;
    parse_all(argc, argv, &r1);
    parse_all(argc, argv, &r2);
    need(memcmp(&r1, &r2, sizeof r1) == 0);
    free(buf);
    return 0;
}
