/* leaving_fit.c - antjam leaving's fit file, from the rows' text. */
#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "csvline.h"
#include "fit.h"
#include "leaving_fit.h"
#include "record.h"

typedef csvline_t line_t;

static int fail(char *msg, size_t size, const char *what, const char *field)
{
    snprintf(msg, size, "%s%s%s%s", what, field ? " (got '" : "", field ? field : "",
             field ? "')" : "");
    return -1;
}

static int column(const line_t *l, const char *name)
{
    unsigned i;
    for (i = 0; i < l->nf; i++)
        if (strcmp(l->f[i], name) == 0)
            return (int)i;
    return -1;
}

int lvfit_header(lvfit_t *w, const char *line, char *msg, size_t size)
{
    static line_t l;
    w->rows = w->nf = 0;
    if (!csvline_copy(&l, line))
        return fail(msg, size, "the header is too long", NULL);
    w->col_f = column(&l, "f");
    w->col_n = column(&l, "n_bar");
    w->col_T = column(&l, "T_leaving");
    w->col_Te = column(&l, "T_leaving_err");
    if (w->col_f < 0 || w->col_n < 0 || w->col_T < 0)
        return fail(msg, size, "the header needs the columns f, n_bar and T_leaving", NULL);
    return 0;
}

/* An optional field: 0 when empty, else a number > 0 or 0. */
static int optional(const char *s, const char *name, double *v, char *msg, size_t size)
{
    char what[64];
    *v = 0;
    if (!*s)
        return 0;
    if (csvline_number(s, v))
        return 0;
    snprintf(what, sizeof what, "%s is not a number", name);
    return fail(msg, size, what, s);
}

int lvfit_row(lvfit_t *w, const char *line, char *msg, size_t size)
{
    static line_t l;
    unsigned i = w->rows, k;
    int need = w->col_f;
    if (!csvline_copy(&l, line))
        return fail(msg, size, "the line is too long or has too many columns", NULL);
    if (w->col_n > need)
        need = w->col_n;
    if (w->col_T > need)
        need = w->col_T;
    if (w->col_Te > need)
        need = w->col_Te;
    if (l.nf <= (unsigned)need)
        return fail(msg, size, "too few columns", NULL);
    if (i == LVFIT_MAX_ROWS)
        return fail(msg, size, "more rows than the fit holds (" CLI_STR(LVFIT_MAX_ROWS) ")",
                    NULL);
    if (!csvline_number(l.f[w->col_n], &w->n_bar[i]))
        return fail(msg, size, "n_bar is not a number", l.f[w->col_n]);
    if (optional(l.f[w->col_T], "T_leaving", &w->T[i], msg, size) ||
        (w->col_Te >= 0 &&
         optional(l.f[w->col_Te], "T_leaving_err", &w->T_err[i], msg, size)))
        return -1;
    if (w->col_Te < 0)
        w->T_err[i] = 0;
    for (k = 0; k < w->nf && strcmp(w->f[k], l.f[w->col_f]) != 0; k++)
        ;
    if (k == w->nf) {
        if (w->nf == LVFIT_MAX_F)
            return fail(msg, size, "more values of f than the fit holds (16)", NULL);
        if (strlen(l.f[w->col_f]) >= LVFIT_F_TEXT)
            return fail(msg, size, "f is too long", l.f[w->col_f]);
        strcpy(w->f[w->nf++], l.f[w->col_f]);
    }
    w->g[i] = (unsigned char)k;
    w->rows++;
    return 0;
}

int lvfit_read(lvfit_t *w, const char *path, char *msg, size_t size)
{
    static char buf[CSVLINE_LEN + 2];
    char why[CLI_MSG_MAX];
    unsigned ln = 0;
    bool head = false;
    int err = 0;
    FILE *fp = fopen(path, "r");
    if (!fp)
        return fail(msg, size, "cannot open it", NULL);
    while (!err && fgets(buf, sizeof buf, fp)) {
        ln++;
        if (!strchr(buf, '\n') && !feof(fp))
            err = fail(why, sizeof why, "the line is too long", NULL);
        else if (buf[0] == '#' || buf[strspn(buf, "\r\n")] == '\0')
            continue;
        else if (!head)
            err = lvfit_header(w, buf, why, sizeof why), head = true;
        else
            err = lvfit_row(w, buf, why, sizeof why);
        if (err)
            snprintf(msg, size, "line %u: %s", ln, why);
    }
    if (!err && ferror(fp))
        err = fail(msg, size, "cannot read it", NULL);
    fclose(fp);
    if (!err && !head)
        err = fail(msg, size, "no header line", NULL);
    return err;
}

/* A double to 6 significant digits, or nothing when it is NaN. */
static void num(FILE *fp, double v)
{
    if (!isnan(v))
        fprintf(fp, "%.6g", v);
}

static void fit_row(FILE *fp, const lvfit_t *w, unsigned k, uint64_t nmin_e9, double Q,
                    double q)
{
    static double x[LVFIT_MAX_ROWS], y[LVFIT_MAX_ROWS], sy[LVFIT_MAX_ROWS];
    aj_out_t out = {cli_put_file, fp};
    double nmin = (double)nmin_e9 / 1e9, g = 1.0 - strtod(w->f[k], NULL);
    double b = NAN, be = NAN, A = NAN, Ae = NAN, c2 = NAN;
    bool wt = w->col_Te >= 0;
    unsigned i, m = 0;
    fit_t ft;
    fitw_t fw;
    for (i = 0; i < w->rows; i++)
        if (w->g[i] == k && w->n_bar[i] > nmin && w->T[i] > 0 && (!wt || w->T_err[i] > 0)) {
            x[m] = w->n_bar[i];
            y[m] = w->T[i];
            sy[m++] = w->T_err[i];
        }
    if (wt && fit_power_weighted(x, y, sy, m, &fw) == 0) {
        m = fw.n;
        b = fw.b, be = fw.se_b_scaled, A = fw.A, Ae = fw.se_A_scaled, c2 = fw.chi2_dof;
    } else if (!wt && fit_power(x, y, m, &ft) == 0) {
        m = ft.n;
        b = ft.b, be = ft.se_b, A = ft.A, Ae = ft.se_A;
    }
    fprintf(fp, "%s,", w->f[k]);
    record_e9(&out, nmin_e9);
    fprintf(fp, ",%u,%d,", m, wt ? 1 : 0);
    num(fp, b);
    putc(',', fp);
    num(fp, be);
    putc(',', fp);
    num(fp, A);
    putc(',', fp);
    num(fp, Ae);
    putc(',', fp);
    num(fp, c2);
    fprintf(fp, "," LVFIT_PAPER_B ",%.6g\n", 1.0 / (20.0 * (q + (Q - q) * g * g * g)));
}

void lvfit_write(FILE *fp, const lvfit_t *w, uint64_t nmin_e9, double Q, double q)
{
    unsigned k;
    fputs(LVFIT_COLUMNS "\n", fp);
    for (k = 0; k < w->nf; k++)
        fit_row(fp, w, k, nmin_e9, Q, q);
}
