/* leaving_fit.h - antjam leaving's power laws T_leaving = A n_bar^b, one per
 * f, from the rows of its CSV: a run's rows as it prints them, or an earlier
 * run's file read back (--refit). Both go through the rows' text, so a refit
 * of a run's CSV writes the bytes of that run's own --fit file. Writes the
 * fit file's CSV (LVFIT_COLUMNS). Owns lvfit_t. Host only (doubles, stdio).
 */
#ifndef LEAVING_FIT_H
#define LEAVING_FIT_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#define LVFIT_MAX_ROWS 4096u
#define LVFIT_MAX_F 16u
#define LVFIT_F_TEXT 32u

/* The fit file's header. */
#define LVFIT_COLUMNS "f,n_bar_min,points,weighted,b,b_err,A,A_err,chi2_dof,b_paper,A_paper"

/* The paper's exponent, b_paper. */
#define LVFIT_PAPER_B "1.85"

typedef struct {
    int col_f, col_n, col_T, col_Te; /* header columns; col_Te -1: no T_leaving_err */
    unsigned rows, nf;
    char f[LVFIT_MAX_F][LVFIT_F_TEXT]; /* each f's text, in order of first row */
    unsigned char g[LVFIT_MAX_ROWS];   /* row i's f: f[g[i]] */
    double n_bar[LVFIT_MAX_ROWS];
    double T[LVFIT_MAX_ROWS];     /* 0: no T_leaving (no leaving event) */
    double T_err[LVFIT_MAX_ROWS]; /* 0: none */
} lvfit_t;

/* The CSV's header line (w emptied first): 0, or -1 with the reason in msg
 * when f, n_bar or T_leaving is not among its columns. The fits are weighted
 * when it has T_leaving_err. */
int lvfit_header(lvfit_t *w, const char *line, char *msg, size_t size);

/* One row: 0, or -1 with the reason in msg (too few columns, n_bar or a
 * non-empty T_leaving or T_leaving_err not a number, too many rows or f). */
int lvfit_row(lvfit_t *w, const char *line, char *msg, size_t size);

/* A whole CSV of antjam leaving from path: its header, then its rows; empty
 * lines and lines starting with '#' are skipped. 0, or -1 with "line K: ..."
 * or the reason in msg. */
int lvfit_read(lvfit_t *w, const char *path, char *msg, size_t size);

/* The fit file: LVFIT_COLUMNS, then one row per f, fitted over the rows with
 * n_bar > nmin_e9 / 1e9 and a T_leaving (and, weighted, a T_leaving_err);
 * A_paper from Q and q. */
void lvfit_write(FILE *fp, const lvfit_t *w, uint64_t nmin_e9, double Q, double q);

#endif
