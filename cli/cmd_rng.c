/* cmd_rng.c - antjam rng: the random stream itself, as decimal lines or as raw
 * little-endian 32-bit words for statistical test suites (dieharder -g 200). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdbool.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include "base/aj_err.h"
#include "cli.h"
#include "cmds.h"
#include "port.h"
#include "base/rng.h"
#include "sca/multispin.h"

/* 64 KiB per write: big enough that the generator, not the pipe, is the limit. */
#define RAW_WORDS 16384u

static const cli_flag_t rng_flags[] = {
    {"raw", NULL, NULL, "write raw little-endian 32-bit words instead of decimal lines"},
    {"seed", "n", "1", "seed, below 1e19, as for antjam sca --seed"},
    {"count", "n", NULL, "outputs to write (default 10; with --raw: no end, until the "
                         "reader stops)"},
    {"stream", "name", "picks", "picks (xoshiro128**, every engine's) or planes (the multispin "
                                "engine's bit planes)"},
    CLI_FLAGS_END};

static const cli_cmd_t rng_cmd = {
    "rng", "[flags]",
    "Prints rng_next's outputs from rng_seed(--seed): the stream every engine\n"
    "draws from, for checking it against other builds or feeding a test suite:\n"
    "  antjam rng --raw --seed 1 | dieharder -a -g 200\n"
    "Each output is a 32-bit word of xoshiro128**, printed one a line in decimal\n"
    "(0 .. 4294967295), or with --raw as its 4 bytes, least significant first.\n"
    "--stream planes prints instead the multispin engine's bit planes\n"
    "(core/sca/multispin.h): the counter-based streams of the 8 lanes of a word\n"
    "seeded --seed, interleaved (lane 0's output 0, lane 1's output 0, ..., lane\n"
    "7's, lane 0's output 1, ...), each 64-bit output as two 32-bit words, low\n"
    "half first; so a test suite sees one lane's stream and the lanes against\n"
    "each other at once.\n",
    CLI_TABLES(rng_flags),
    "A reader that closes the pipe ends --raw quietly, with exit status 0.\n"};

/* The stream --stream names: the pick stream, or the planes of 8 lanes. */
#define PLANE_LANES 8u
typedef struct {
    bool planes;
    rng_t r;
    uint64_t key[PLANE_LANES], ctr;
    uint32_t hi;  /* the high half of the last plane output, still to come */
    unsigned at;  /* the next 32-bit word: its lane, and which half */
} stream_t;

static void stream_start(stream_t *g, bool planes, uint64_t seed)
{
    unsigned i;
    g->planes = planes;
    rng_seed(&g->r, seed);
    for (i = 0; i < PLANE_LANES; i++)
        g->key[i] = multispin_lane_key(multispin_lane_seed(seed, i));
    g->ctr = 0;
    g->hi = 0;
    g->at = 0;
}

static uint32_t stream_next(stream_t *g)
{
    uint64_t v;
    if (!g->planes)
        return rng_next(&g->r);
    if (g->at & 1u) {
        g->at = (g->at + 1u) % (2u * PLANE_LANES);
        if (g->at == 0)
            g->ctr++;
        return g->hi;
    }
    v = multispin_plane_bits(g->key[g->at / 2u], g->ctr);
    g->hi = (uint32_t)(v >> 32);
    g->at++;
    return (uint32_t)v;
}

static int raw(stream_t *r, uint64_t count, int endless)
{
    static unsigned char buf[4u * RAW_WORDS];
    /* A closed pipe must show up as EPIPE from fwrite, not kill the process. */
    signal(SIGPIPE, SIG_IGN);
    while (endless || count) {
        unsigned n = endless || count > RAW_WORDS ? RAW_WORDS : (unsigned)count, i;
        for (i = 0; i < n; i++) { /* little-endian on every host */
            uint32_t w = stream_next(r);
            buf[4u * i] = (unsigned char)w;
            buf[4u * i + 1u] = (unsigned char)(w >> 8);
            buf[4u * i + 2u] = (unsigned char)(w >> 16);
            buf[4u * i + 3u] = (unsigned char)(w >> 24);
        }
        if (fwrite(buf, 4u, n, stdout) != n || fflush(stdout) != 0) {
            if (errno == EPIPE) {
                clearerr(stdout);
                return CLI_OK;
            }
            fprintf(stderr, "antjam rng: write error: %s\n", strerror(errno));
            return CLI_EXIT_FAIL;
        }
        if (!endless)
            count -= n;
    }
    return CLI_OK;
}

int cmd_rng(int argc, char **argv)
{
    cli_args_t a;
    stream_t r;
    const char *name;
    uint64_t seed, count = 10, i;
    aj_out_t out = {port_put, NULL};
    int err = cli_parse(&a, &rng_cmd, argc, argv);
    if (err)
        return err == CLI_HELP ? CLI_OK : err;
    if ((err = cli_seed(&a, "seed", &seed)) ||
        (cli_given(&a, "count") &&
         (err = cli_u64(&a, "count", cli_text(&a, "count"), UINT64_MAX, &count))))
        return err;
    name = cli_text(&a, "stream");
    if (strcmp(name, "picks") != 0 && strcmp(name, "planes") != 0)
        return cli_fail(&a, "stream", "picks or planes (got '%s')", name);
    stream_start(&r, strcmp(name, "planes") == 0, seed);
    if (cli_given(&a, "raw"))
        return raw(&r, count, !cli_given(&a, "count"));
    for (i = 0; i < count; i++) {
        fmt_u64(&out, stream_next(&r));
        fmt_char(&out, '\n');
    }
    return CLI_OK;
}
