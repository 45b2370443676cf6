/* mfpt_table.c - a drift table from a CSV file, interpolated for mfpt.h. */
#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "base/aj_err.h"
#include "csvline.h"
#include "mfpt_table.h"
#include "text/parse.h"

/* MFPT_TABLE_MAX as a message prints it. */
#define TABLE_MAX_TEXT "4096"
typedef char table_max_text[MFPT_TABLE_MAX == 4096u ? 1 : -1];

enum { COL_n, COL_D, COL_Gamma, COL_N, COLS };
static const char *const col_name[COLS] = {"n", "D", "Gamma", "N"};

typedef csvline_t line_t;

static int fail(char *msg, size_t size, unsigned line, const char *what, const char *field)
{
    if (line)
        snprintf(msg, size, "line %u: %s%s%s%s", line, what, field ? " (got '" : "",
                 field ? field : "", field ? "')" : "");
    else
        snprintf(msg, size, "%s", what);
    return -1;
}

/* The header's columns: col[c] the index of column c, or -1. */
static int header(const line_t *l, int col[COLS], bool need_gamma, char *msg, size_t size,
                  unsigned ln)
{
    unsigned i, c;
    for (c = 0; c < COLS; c++)
        col[c] = -1;
    for (i = 0; i < l->nf; i++)
        for (c = 0; c < COLS; c++)
            if (strcmp(l->f[i], col_name[c]) == 0 && col[c] < 0)
                col[c] = (int)i;
    if (col[COL_n] < 0 || col[COL_D] < 0 || (need_gamma && col[COL_Gamma] < 0))
        return fail(msg, size, ln,
                    need_gamma ? "the header needs the columns n, D and Gamma (or give --Gamma)"
                               : "the header needs the columns n and D",
                    NULL);
    return 0;
}

/* One data line into the table (or left out): 0, or -1 with the message. */
static int row(mfpt_table_t *t, const line_t *l, const int col[COLS], uint64_t N_e9,
               char *msg, size_t size, unsigned ln)
{
    const char *fn = l->f[col[COL_n]], *fd = l->f[col[COL_D]];
    const char *fg = t->gamma > 0 ? NULL : l->f[col[COL_Gamma]];
    double n, D, G = t->gamma;
    if (col[COL_N] >= 0) {
        uint64_t v;
        if (parse_fixed(l->f[col[COL_N]], 9, UINT64_MAX, false, &v) != AJ_OK)
            return fail(msg, size, ln, "N is not a number", l->f[col[COL_N]]);
        if (v != N_e9)
            return 0;
    }
    if (!*fd || (fg && !*fg))
        return 0; /* a level with no data */
    if (!csvline_number(fn, &n))
        return fail(msg, size, ln, "n is not a number", fn);
    if (!csvline_number(fd, &D))
        return fail(msg, size, ln, "D is not a number", fd);
    if (fg && !csvline_number(fg, &G))
        return fail(msg, size, ln, "Gamma is not a number", fg);
    if (!(G > 0))
        return fail(msg, size, ln, "Gamma must be above 0", fg);
    if (t->rows && !(n > t->n[t->rows - 1]))
        return fail(msg, size, ln, "n must increase from row to row", fn);
    if (t->rows == MFPT_TABLE_MAX)
        return fail(msg, size, ln, "more than " TABLE_MAX_TEXT " rows", NULL);
    t->n[t->rows] = n;
    t->D[t->rows] = D;
    t->G[t->rows++] = G;
    return 0;
}

int mfpt_table_read(mfpt_table_t *t, const char *path, uint64_t N_e9, double gamma, char *msg,
                    size_t size)
{
    static line_t l;
    int col[COLS];
    unsigned ln = 0;
    bool head = false;
    int err = 0;
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(msg, size, "cannot open it: %s", strerror(errno));
        return -1;
    }
    t->rows = 0;
    t->gamma = gamma;
    while (!err && fgets(l.buf, sizeof l.buf, f)) {
        ln++;
        if (!strchr(l.buf, '\n') && !feof(f))
            err = fail(msg, size, ln, "the line is too long", NULL);
        else if (l.buf[0] == '#' || l.buf[strspn(l.buf, "\r\n")] == '\0')
            continue;
        else if (!csvline_split(&l))
            err = fail(msg, size, ln, "more than " CSVLINE_FIELDS_TEXT " columns", NULL);
        else if (!head)
            err = header(&l, col, !(gamma > 0), msg, size, ln), head = true;
        else if ((unsigned)col[COL_n] >= l.nf || (unsigned)col[COL_D] >= l.nf ||
                 (!(gamma > 0) && (unsigned)col[COL_Gamma] >= l.nf) ||
                 (col[COL_N] >= 0 && (unsigned)col[COL_N] >= l.nf))
            err = fail(msg, size, ln, "too few columns", NULL);
        else
            err = row(t, &l, col, N_e9, msg, size, ln);
    }
    if (!err && ferror(f))
        err = fail(msg, size, 0, "cannot read it", NULL);
    fclose(f);
    if (!err && !head)
        err = fail(msg, size, 0, "no header line", NULL);
    if (!err && t->rows < 2u)
        err = fail(msg, size, 0,
                   col[COL_N] >= 0 ? "fewer than 2 rows with data for this N"
                                   : "fewer than 2 rows with data",
                   NULL);
    return err;
}

/* The straight line through the rows around n, the end rows' values beyond. */
static double interp(const mfpt_table_t *t, const double *y, double n)
{
    unsigned lo = 0, hi = t->rows - 1u;
    if (n <= t->n[0])
        return y[0];
    if (n >= t->n[hi])
        return y[hi];
    while (hi - lo > 1u) {
        unsigned mid = (lo + hi) / 2u;
        if (t->n[mid] <= n)
            lo = mid;
        else
            hi = mid;
    }
    return y[lo] + (y[hi] - y[lo]) * (n - t->n[lo]) / (t->n[hi] - t->n[lo]);
}

static double drift(void *ctx, double n, int side)
{
    (void)side;
    return interp(ctx, ((mfpt_table_t *)ctx)->D, n);
}

static double noise(void *ctx, double n, int side)
{
    (void)side;
    return interp(ctx, ((mfpt_table_t *)ctx)->G, n);
}

void mfpt_table_model(mfpt_table_t *t, double N, mfpt_model_t *out)
{
    unsigned i, lo = 0, k = 0;
    double dmax = 0, gmin = t->G[0];
    for (i = 0; i < t->rows; i++) {
        dmax = fmax(dmax, fabs(t->D[i]));
        gmin = fmin(gmin, t->G[i]);
        if (t->n[i] <= 0)
            lo = i + 1u;
        else if (t->n[i] < N)
            k++;
    }
    out->drift = drift;
    out->noise = noise;
    out->ctx = t;
    out->N = N;
    out->breaks = t->n + lo;
    out->nbreaks = k;
    out->dmax = dmax;
    out->gmin = gmin;
    out->drift_err = ldexp(dmax, -50);
}
