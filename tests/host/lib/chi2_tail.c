/* chi2_tail.c - the upper tail of the chi-square law (chi2_tail.h). */
#include <math.h>
#include "chi2_tail.h"

double chi2_upper(double x, double df)
{
    double a = df / 2, z = x / 2, lead;
    int n;
    if (z <= 0)
        return 1.0;
    lead = exp(a * log(z) - z - lgamma(a));
    if (z < a + 1) {
        double term = 1.0 / a, sum = term;
        for (n = 1; n < 100000; n++) {
            term *= z / (a + n);
            sum += term;
            if (term < sum * 1e-16)
                break;
        }
        return 1.0 - lead * sum;
    } else {
        const double tiny = 1e-300;
        double b = z + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
        for (n = 1; n < 100000; n++) {
            double an = -n * (n - a), delta;
            b += 2;
            d = an * d + b;
            if (fabs(d) < tiny)
                d = tiny;
            c = b + an / c;
            if (fabs(c) < tiny)
                c = tiny;
            d = 1 / d;
            delta = d * c;
            h *= delta;
            if (fabs(delta - 1) < 1e-16)
                break;
        }
        return lead * h;
    }
}
