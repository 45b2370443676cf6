/* sweep.h - antjam sweep's grid and its rows (cli/sweep/sweep_rows.c), shared by
 * the command (cli/cmd_sweep.c, which parses the grid and decides which rows
 * run and where they go). Owns sweep_t.
 *
 * The sweep's work is a list of items: its points (f outer, N inner), or
 * with the multispin engine its words of up to MULTISPIN_SLOTS points. Item i
 * writes sweep_item_rows rows, depending on nothing but the item.
 */
#ifndef SWEEP_H
#define SWEEP_H

#include <stdint.h>
#include "base/aj_config.h"
#include "sweep/errbar.h"
#include "text/fmt.h"
#include "base/rng.h"
#include "scaopt.h"

/* Distinct N for one L fit in 2L - 1 values; a --N list may repeat some. */
#define SWEEP_MAX_N (2u * ANTJAM_MAX_L)
#define SWEEP_MAX_F 256u

typedef enum { MODEL_SCA, MODEL_LANGEVIN, MODEL_STATIONARY } model_t;

typedef struct {
    scaopt_t o;
    errbar_plan_t eb;   /* --replicas, --batches (the SCA only) */
    model_t model;
    uint64_t gamma_e9, dt_e9, steps; /* the reduced model's */
    uint16_t L[SWEEP_MAX_N], N[SWEEP_MAX_N];
    prob_t f[SWEEP_MAX_F];
    unsigned nn, nf;
} sweep_t;

/* The items of the sweep. */
unsigned sweep_items(const sweep_t *w);

/* The rows item it writes. */
unsigned sweep_item_rows(const sweep_t *w, unsigned it);

/* Run item it (ctx is the sweep_t) and write its rows to out: a
 * jobs_point_fn. */
void sweep_run_item(void *ctx, unsigned it, const aj_out_t *out);

/* The CSV header line of the sweep's model, with its newline. */
void sweep_header(const sweep_t *w, const aj_out_t *o);

/* The parameter columns row r of item it starts with, each followed by its
 * comma: what --resume checks a kept row against (nothing is run). */
void sweep_row_params(const sweep_t *w, unsigned it, unsigned r, const aj_out_t *o);

#endif
