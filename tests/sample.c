/* sample.c - a sample's mean and standard error. */
#include <math.h>
#include "sample.h"

void sample_mean_se(const double *x, unsigned n, double *mean, double *se)
{
    double m = 0, ss = 0;
    unsigned i;
    for (i = 0; i < n; i++)
        m += x[i];
    m /= n;
    for (i = 0; i < n; i++)
        ss += (x[i] - m) * (x[i] - m);
    *mean = m;
    *se = sqrt(ss / (n - 1) / n);
}
