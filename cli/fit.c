/* fit.c - the log-log least-squares power law. */
#include <math.h>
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
