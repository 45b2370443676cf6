/* sweep.h - antjam sweep's flags and grid (cli/sweep/sweep_parse.c) and its
 * rows (cli/sweep/sweep_rows.c), shared by the command (cli/cmd_sweep.c, which
 * decides which rows run and where they go) and antjam merge (which rebuilds
 * a shard's sweep from its tag to check every row). Owns sweep_t.
 *
 * The sweep's work is a list of items: its points (f outer, N inner), or
 * with the multispin engine its lanes of up to MULTISPIN_LANE_BITS points
 * (each replica a lane of its own, in words of widths.h's widths). Item i
 * writes sweep_item_rows rows, depending on nothing but the item.
 */
#ifndef SWEEP_H
#define SWEEP_H

#include <stdint.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include "base/aj_config.h"
#include "cli.h"
#include "sweep/errbar.h"
#include "sweep/shard.h"
#include "text/fmt.h"
#include "base/rng.h"
#include "scaopt.h"
#include "sca/spell.h"

/* Distinct N for one L fit in 2L - 1 values; a --N list may repeat some. */
#define SWEEP_MAX_N (2u * ANTJAM_MAX_L)
#define SWEEP_MAX_F 256u

/* MODEL_LIFETIMES: antjam lifetimes, the SCA's spells (cli/sweep/lifetimes.c). */
typedef enum { MODEL_SCA, MODEL_LANGEVIN, MODEL_STATIONARY, MODEL_LIFETIMES } model_t;

typedef struct {
    scaopt_t o;
    errbar_plan_t eb;   /* --replicas, --batches, --jam-fraction (the SCA only) */
    model_t model;
    uint64_t gamma_e9, dt_e9, steps; /* the reduced model's */
    uint16_t L[SWEEP_MAX_N], N[SWEEP_MAX_N];
    prob_t f[SWEEP_MAX_F];
    unsigned nn, nf;
    bool by_rho;        /* the grid is a --rho range (else a --N list) */
    uint64_t rho[3];    /* its a, last value and step, in units of 1e-9 */
    unsigned jobs;      /* --jobs (changes no byte) */
    unsigned word_bits; /* --word-bits (multispin; changes no byte), 0: by the run */
    spell_rule_t rule;  /* --up, --down (lifetimes, and sweep --jam-fraction) */
} sweep_t;

/* The longest key sweep_key writes, its NUL included: the --N list of
 * SWEEP_MAX_N points of up to 5 digits, SWEEP_MAX_F f of up to 11
 * characters, and the other flags. */
#define SWEEP_KEY_MAX (SWEEP_MAX_N * 6u + SWEEP_MAX_F * 12u + 1024u)
typedef char sweep_key_fits_tag[SWEEP_KEY_MAX + SHARD_TAG_EXTRA <= SHARD_TAG_MAX ? 1 : -1];

/* antjam sweep's flags, usage and help; antjam lifetimes' (its tables have
 * no --model: sweep_parse makes its sweep MODEL_LIFETIMES). */
extern const cli_cmd_t sweep_cmd, lifetimes_cmd;

/* --rho, --N and --f, the grid's entries of both tables. */
extern const cli_flag_t sweep_point_flags[];

/* argv[0 .. argc-1] by cmd (sweep_cmd, or a copy of it that names another
 * command in its messages; it must outlive a) into a, and the sweep they
 * describe into w: the model, the grid, --jobs, --replicas and --batches.
 * CLI_OK, CLI_HELP after the usage, or CLI_EXIT_USAGE after a message. */
int sweep_parse(cli_args_t *a, const cli_cmd_t *cmd, int argc, char **argv, sweep_t *w);

/* The sweep's key: every flag that shapes a row, as " --name=value" in one
 * fixed order and form (the values as parsed, so --mcs 4e1 is --mcs=40; a
 * --rho range ends at the last value it reaches; a flag the model does not
 * read is left out), into buf (size bytes). sweep_parse reads it back into
 * the same sweep. 0, or -1 when it does not fit. */
int sweep_key(const sweep_t *w, char *buf, size_t size);

/* The items of the sweep. */
unsigned sweep_items(const sweep_t *w);

/* The rows item it writes. */
unsigned sweep_item_rows(const sweep_t *w, unsigned it);

/* Run item it (ctx is the sweep_t) and write its rows to out: a
 * jobs_point_fn. */
void sweep_run_item(void *ctx, unsigned it, const aj_out_t *out);

/* The CSV header line of the sweep's model, with its newline. */
void sweep_header(const sweep_t *w, const aj_out_t *o);

/* Whether line (len bytes, no newline) can be row r of item it: shorter
 * than SHARD_ROW_MAX, the header's number of columns, and every column that
 * the flags and the grid decide (L, N, rho, f, Q, q, mcs, burn, seed, init,
 * engine, replicas, batches, up, down; the reduced model's L .. steps, seed)
 * as this sweep prints them there. What --resume and merge check a row against
 * (nothing is run); when it is not, what differs into why (size bytes):
 * "batches 2, where this sweep has 4". */
bool sweep_row_ok(const sweep_t *w, unsigned it, unsigned r, const char *line, size_t len,
                  char *why, size_t size);

/* The parameter columns of item it's row, each with its comma: L .. engine,
 * and with MODEL_LIFETIMES up, down, replicas (what sweep_row_ok checks). */
void sweep_row_params(const sweep_t *w, unsigned it, const aj_out_t *o);

/* MODEL_LIFETIMES (cli/sweep/lifetimes.c): up,down,replicas, each with its
 * comma; the header without its newline; item it run and its row written. */
void lifetimes_params(const sweep_t *w, const aj_out_t *o);
void lifetimes_header(const aj_out_t *o);
void lifetimes_item(const sweep_t *w, unsigned it, const aj_out_t *o);

/* --hist opened into *hist (NULL without it), its header written: CLI_OK,
 * or CLI_EXIT_USAGE after a message. */
int lifetimes_hist(const cli_args_t *a, FILE **hist);

/* Run the n items first, first + stride, ... in w->jobs processes, their
 * rows to stdout in that order and their survival functions to hist (if
 * not NULL, closed then). CLI_OK, or CLI_EXIT_FAIL after a message. */
int lifetimes_main(const sweep_t *w, unsigned n, unsigned first, unsigned stride, FILE *hist);

#endif
