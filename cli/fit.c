/* fit.c - the log-log least-squares power law, unweighted and weighted. */
#include <math.h>
#include <stdbool.h>
#include "fit.h"

int fit_power(const double *x, const double *y, unsigned n, fit_t *out)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0, mx, my, rss = 0;
    unsigned i, m = 0;
    for (i = 0; i < n; i++)
        if (x[i] > 0 && y[i] > 0) {
            sx += log(x[i]);
            sy += log(y[i]);
            m++;
        }
    if (m < 2)
        return -1;
    mx = sx / m;
    my = sy / m;
    for (i = 0; i < n; i++)
        if (x[i] > 0 && y[i] > 0) {
            double dx = log(x[i]) - mx, dy = log(y[i]) - my;
            sxx += dx * dx;
            sxy += dx * dy;
        }
    if (!(sxx > 0))
        return -1;
    out->n = m;
    out->b = sxy / sxx;
    out->A = exp(my - out->b * mx);
    for (i = 0; i < n; i++)
        if (x[i] > 0 && y[i] > 0) {
            double r = log(y[i]) - (my + out->b * (log(x[i]) - mx));
            rss += r * r;
        }
    out->se_b = m > 2 ? sqrt(rss / (m - 2) / sxx) : 0.0;
    return 0;
}

/* Point i of the weighted fit: its u = ln x, v = ln y and weight w = (y/sy)^2,
 * or false when it is skipped (fit.h). */
static bool wpoint(const double *x, const double *y, const double *sy, unsigned i, double *u,
                   double *v, double *w)
{
    double r;
    if (!(isfinite(x[i]) && isfinite(y[i]) && isfinite(sy[i])) || !(x[i] > 0) || !(y[i] > 0) ||
        !(sy[i] > 0))
        return false;
    r = y[i] / sy[i];
    *w = r * r;
    if (!isfinite(*w) || !(*w > 0))
        return false;
    *u = log(x[i]);
    *v = log(y[i]);
    return true;
}

int fit_power_weighted(const double *x, const double *y, const double *sy, unsigned n,
                       fitw_t *out)
{
    double W = 0, su = 0, sv = 0, suu = 0, suv = 0, chi2 = 0, ubar, vbar, b, a, u, v, w, scale;
    unsigned i, m = 0;
    /* Centred sums (weighted means first), so that a narrow range of ln x
     * far from 0 loses no digits. */
    for (i = 0; i < n; i++)
        if (wpoint(x, y, sy, i, &u, &v, &w)) {
            W += w;
            su += w * u;
            sv += w * v;
            m++;
        }
    if (m < 2)
        return -1;
    ubar = su / W;
    vbar = sv / W;
    for (i = 0; i < n; i++)
        if (wpoint(x, y, sy, i, &u, &v, &w)) {
            suu += w * (u - ubar) * (u - ubar);
            suv += w * (u - ubar) * (v - vbar);
        }
    if (!(suu > 0) || !isfinite(suu))
        return -1;
    b = suv / suu;
    a = vbar - b * ubar;
    for (i = 0; i < n; i++)
        if (wpoint(x, y, sy, i, &u, &v, &w)) {
            double r = v - a - b * u;
            chi2 += w * r * r;
        }
    out->n = m;
    out->b = b;
    out->A = exp(a);
    out->se_b = sqrt(1.0 / suu);
    out->se_lnA = sqrt(1.0 / W + ubar * ubar / suu);
    out->se_A = out->A * out->se_lnA;
    out->chi2 = chi2;
    out->chi2_dof = m > 2 ? chi2 / (m - 2) : NAN;
    scale = m > 2 && out->chi2_dof > 1 ? sqrt(out->chi2_dof) : 1.0;
    out->se_b_scaled = out->se_b * scale;
    out->se_A_scaled = out->se_A * scale;
    return 0;
}
