/* errbar.c - means and standard errors of the sweep's observables. */
#include "errbar.h"
#include <math.h>
#include "report.h"

static double value(const aj_ratio_t *r)
{
    return r->den ? (double)r->num / (double)r->den : NAN;
}

void eb_observables(const sca_counts_t *c, unsigned N, double x[EB_OBS])
{
    aj_ratio_t r;
    sca_J(c, &r);
    x[EB_J] = value(&r);
    sca_v(c, N, &r);
    x[EB_V] = value(&r);
    sca_S(c, &r);
    x[EB_S] = value(&r);
    sca_n_bar(c, &r);
    x[EB_N] = value(&r);
    sca_T_leaving(c, &r);
    x[EB_T] = c->mcs ? value(&r) : NAN;
}

void eb_clear(eb_acc_t *a)
{
    int i;
    for (i = 0; i < EB_OBS; i++) {
        a->n[i] = 0;
        a->mean[i] = a->m2[i] = 0;
    }
}

void eb_add(eb_acc_t *a, const double x[EB_OBS])
{
    int i;
    for (i = 0; i < EB_OBS; i++) {
        double d;
        if (isnan(x[i]))
            continue;
        a->n[i]++;
        d = x[i] - a->mean[i];
        a->mean[i] += d / a->n[i];
        a->m2[i] += d * (x[i] - a->mean[i]);
    }
}

double eb_se(const eb_acc_t *a, int which)
{
    unsigned n = a->n[which];
    return n < 2u ? NAN : sqrt(a->m2[which] / (n - 1u) / n);
}
