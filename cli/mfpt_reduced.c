/* mfpt_reduced.c - the reduced model's drift in doubles, for mfpt.h. */
#include <math.h>
#include "mfpt_reduced.h"

#define Q32 4294967296.0

static double drift(void *ctx, double n, int side)
{
    const mfpt_reduced_t *r = ctx;
    fx_t x = (fx_t)llround(n * Q32);
    /* just above the jump of alpha at 10, the power law's side */
    if (side > 0 && x == FX_INT(10))
        x++;
    return (double)reduced_drift(&r->m, x) / Q32;
}

static double noise(void *ctx, double n, int side)
{
    const mfpt_reduced_t *r = ctx;
    (void)n;
    (void)side;
    return r->gamma;
}

void mfpt_reduced(mfpt_reduced_t *r, const reduced_model_t *m, double gamma, mfpt_model_t *out)
{
    double v = (double)m->v / Q32, c = (double)m->c / Q32, N = (double)m->N / Q32;
    double L2 = (double)m->L2 / Q32;
    r->m = *m;
    r->gamma = gamma;
    r->breaks[0] = 10;
    out->drift = drift;
    out->noise = noise;
    out->ctx = r;
    out->N = N;
    out->breaks = r->breaks;
    out->nbreaks = N > 10 ? 1u : 0u;
    out->dmax = 2 * v + c / 2;
    out->gmin = gamma;
    out->drift_err = 2.5e-10 + ldexp(1.0, -34) + ldexp(2 * v / (L2 - N) + 0.06 * c, -33);
}
