/* fit.c - the log-log least-squares power law, unweighted and weighted. */
#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include "fit.h"

/* Point i of a fit: its u = ln x, v = ln y and weight w, or false when it is
 * skipped (fit.h). Without sy (the unweighted fit) every point with x > 0
 * and y > 0 counts with w = 1; with sy, w = (y/sy)^2 and every value must
 * be finite. */
static bool point(const double *x, const double *y, const double *sy, unsigned i, double *u,
                  double *v, double *w)
{
    double r;
    if (!sy) {
        if (!(x[i] > 0 && y[i] > 0))
            return false;
        *w = 1.0;
    } else {
        if (!(isfinite(x[i]) && isfinite(y[i]) && isfinite(sy[i])) || !(x[i] > 0) ||
            !(y[i] > 0) || !(sy[i] > 0))
            return false;
        r = y[i] / sy[i];
        *w = r * r;
        if (!isfinite(*w) || !(*w > 0))
            return false;
    }
    *u = log(x[i]);
    *v = log(y[i]);
    return true;
}

/* The weighted means of u and v and the centred sums (weighted means first,
 * so that a narrow range of ln x far from 0 loses no digits). With unit
 * weights W is the count exactly and every product by w is exact. */
typedef struct {
    unsigned m;
    double W, ubar, vbar, suu, suv;
} sums_t;

static int centred(const double *x, const double *y, const double *sy, unsigned n, sums_t *s)
{
    double su = 0, sv = 0, u, v, w;
    unsigned i;
    s->m = 0;
    s->W = s->suu = s->suv = 0;
    for (i = 0; i < n; i++)
        if (point(x, y, sy, i, &u, &v, &w)) {
            s->W += w;
            su += w * u;
            sv += w * v;
            s->m++;
        }
    if (s->m < 2)
        return -1;
    s->ubar = su / s->W;
    s->vbar = sv / s->W;
    for (i = 0; i < n; i++)
        if (point(x, y, sy, i, &u, &v, &w)) {
            s->suu += w * (u - s->ubar) * (u - s->ubar);
            s->suv += w * (u - s->ubar) * (v - s->vbar);
        }
    return 0;
}

int fit_power(const double *x, const double *y, unsigned n, fit_t *out)
{
    sums_t s;
    double rss = 0, u, v, w;
    unsigned i;
    if (centred(x, y, NULL, n, &s) || !(s.suu > 0))
        return -1;
    out->n = s.m;
    out->b = s.suv / s.suu;
    out->A = exp(s.vbar - out->b * s.ubar);
    for (i = 0; i < n; i++)
        if (point(x, y, NULL, i, &u, &v, &w)) {
            double r = v - (s.vbar + out->b * (u - s.ubar));
            rss += r * r;
        }
    /* no residual, no error */
    out->se_b = s.m > 2 ? sqrt(rss / (s.m - 2) / s.suu) : NAN;
    out->se_A = s.m > 2 ? out->A * sqrt(rss / (s.m - 2) * (1.0 / s.W + s.ubar * s.ubar / s.suu))
                        : NAN;
    return 0;
}

int fit_power_weighted(const double *x, const double *y, const double *sy, unsigned n,
                       fitw_t *out)
{
    sums_t s;
    double chi2 = 0, b, a, u, v, w, scale;
    unsigned i;
    if (centred(x, y, sy, n, &s) || !(s.suu > 0) || !isfinite(s.suu))
        return -1;
    b = s.suv / s.suu;
    a = s.vbar - b * s.ubar;
    for (i = 0; i < n; i++)
        if (point(x, y, sy, i, &u, &v, &w)) {
            double r = v - a - b * u;
            chi2 += w * r * r;
        }
    out->n = s.m;
    out->b = b;
    out->A = exp(a);
    out->se_b = sqrt(1.0 / s.suu);
    out->se_lnA = sqrt(1.0 / s.W + s.ubar * s.ubar / s.suu);
    out->se_A = out->A * out->se_lnA;
    out->chi2 = chi2;
    out->chi2_dof = s.m > 2 ? chi2 / (s.m - 2) : NAN;
    /* Without a degree of freedom the scatter cannot be judged: no error. */
    scale = s.m < 3 ? NAN : out->chi2_dof > 1 ? sqrt(out->chi2_dof) : 1.0;
    out->se_b_scaled = out->se_b * scale;
    out->se_A_scaled = out->se_A * scale;
    return 0;
}
