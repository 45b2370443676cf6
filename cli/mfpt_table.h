/* mfpt_table.h - a drift and a noise given as a table, read from a CSV file
 * (antjam drift's: the columns n, D and Gamma, found by name in the header),
 * as a diffusion for mfpt.h: the calibrated reduced model. Owns mfpt_table_t.
 *
 * D(n) and Gamma(n) are the straight lines between the table's rows (each
 * row a break), and the first and last row's values beyond them. Rows with
 * D empty (or Gamma, when the column is used) are levels with no data and are
 * left out; lines starting with '#' and blank lines are skipped; when the
 * header has a column N, only the rows whose N is the one asked for are used,
 * so that one file may hold the tables of several N. The n of the rows used
 * must increase, Gamma must be above 0, and at least two rows must be left.
 * D's error for mfpt.h's (c) is the decimal's rounding, 2^-50 max|D|.
 */
#ifndef MFPT_TABLE_H
#define MFPT_TABLE_H

#include <stddef.h>
#include <stdint.h>
#include "mfpt.h"

/* The most rows one N's table may have. */
#define MFPT_TABLE_MAX MFPT_BREAKS_MAX

typedef struct {
    unsigned rows;
    double n[MFPT_TABLE_MAX], D[MFPT_TABLE_MAX], G[MFPT_TABLE_MAX];
    double gamma; /* above 0: Gamma is this constant, the column unused */
} mfpt_table_t;

/* The rows of the file at path for particle number N (units of 1e-9) into
 * *t, with Gamma the constant gamma when gamma > 0 (the column otherwise).
 * 0, or -1 with the reason ("line 7: ...") in msg. */
int mfpt_table_read(mfpt_table_t *t, const char *path, uint64_t N_e9, double gamma, char *msg,
                    size_t size);

/* The table's diffusion on [0, N] into *out, which points into *t. */
void mfpt_table_model(mfpt_table_t *t, double N, mfpt_model_t *out);

#endif
