/* sample.c - a sample's mean and standard error, and how a test prints one. */
#include <math.h>
#include "sample.h"
#include "text/fmt.h"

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

void sample_show(const aj_out_t *o, const char *lead, const char *name, double v)
{
    fmt_str(o, lead);
    fmt_str(o, name);
    fmt_char(o, '=');
    if (v < 0)
        fmt_char(o, '-');
    fmt_ratio(o, (uint64_t)(fabs(v) * 1e6 + 0.5), 1000000u, 6);
}

bool sample_within(const aj_out_t *o, const char *what, double got, double want, double se,
                   double sigmas, double slack)
{
    if (fabs(got - want) <= sigmas * se + slack)
        return true;
    fmt_str(o, "  ");
    fmt_str(o, what);
    sample_show(o, ": ", "got", got);
    sample_show(o, " ", "want", want);
    sample_show(o, " ", "se", se);
    sample_show(o, ": more than ", "sigmas", sigmas);
    fmt_str(o, " standard errors apart\n");
    return false;
}
