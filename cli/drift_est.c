/* drift_est.c - the conditional drift and noise of n, bin by bin, with the
 * batches' ratio-estimator errors (drift_est.h). */
#include <math.h>
#include <stdlib.h>
#include "drift_est.h"

/* The sums of a bin in a batch. */
enum {
    S_C,  /* samples */
    S_N,  /* n(t) */
    S_D1, /* Delta */
    S_D2, /* Delta^2 */
    S_J,  /* joining events in (t, t + tau] */
    S_L,  /* leaving events in (t, t + tau] */
    S_JN, /* jumps (lag 1) */
    S_JD, /* delta of the jumps */
    S_JG, /* delta^2 of the jumps */
    S_SW  /* switches (lag 1) */
};
typedef char drift_sums_fit_[S_SW + 1 == DRIFT_SUMS ? 1 : -1];

static double *at(const drift_est_t *e, unsigned b, unsigned k)
{
    return e->sum + ((size_t)b * e->bins + k) * DRIFT_SUMS;
}

int drift_est_init(drift_est_t *e, const drift_cfg_t *cfg)
{
    e->cfg = *cfg;
    e->bins = (unsigned)floor(cfg->n_max / cfg->bin) + 1u;
    e->points = 0;
    e->sum = calloc((size_t)cfg->batches * e->bins * DRIFT_SUMS, sizeof *e->sum);
    e->ring = malloc(((size_t)cfg->tau + 1u) * sizeof *e->ring);
    if (!e->sum || !e->ring) {
        drift_est_free(e);
        return -1;
    }
    return 0;
}

void drift_est_free(drift_est_t *e)
{
    free(e->sum);
    free(e->ring);
    e->sum = NULL;
    e->ring = NULL;
}

static unsigned bin_of(const drift_est_t *e, double n)
{
    double k = floor(n / e->cfg.bin);
    if (!(k >= 0)) /* NaN too */
        return 0;
    return k >= (double)e->bins ? e->bins - 1u : (unsigned)k;
}

/* The sample starting at t: its points at t, t + 1 and t + tau. */
static void take(drift_est_t *e, uint64_t t, const drift_obs_t *a, const drift_obs_t *a1,
                 const drift_obs_t *z)
{
    const drift_cfg_t *c = &e->cfg;
    unsigned b = (unsigned)((double)t * c->batches / (double)c->samples);
    double *s = at(e, b < c->batches ? b : c->batches - 1u, bin_of(e, a->n));
    double d = z->n - a->n, d1 = a1->n - a->n;
    double rest = d1 - ((double)(a1->joins - a->joins) - (double)(a1->leaves - a->leaves));
    s[S_C] += 1;
    s[S_N] += a->n;
    s[S_D1] += d;
    s[S_D2] += d * d;
    s[S_J] += (double)(z->joins - a->joins);
    s[S_L] += (double)(z->leaves - a->leaves);
    if (fabs(rest) >= c->jump) {
        s[S_JN] += 1;
        s[S_JD] += d1;
        s[S_JG] += d1 * d1;
    }
    if (a->n > 0 && a1->n > 0 && (a1->start > a->end || a1->end < a->start))
        s[S_SW] += 1;
}

void drift_est_add(drift_est_t *e, const drift_obs_t *o)
{
    uint64_t i = e->points++, len = (uint64_t)e->cfg.tau + 1u, t;
    e->ring[i % len] = *o;
    if (i < e->cfg.tau)
        return;
    t = i - e->cfg.tau;
    if (t < e->cfg.samples)
        take(e, t, &e->ring[t % len], &e->ring[(t + 1u) % len], o);
}

/* The sums of bin k over every batch into tot. */
static void totals(const drift_est_t *e, unsigned k, double tot[DRIFT_SUMS])
{
    unsigned b, j;
    for (j = 0; j < DRIFT_SUMS; j++)
        tot[j] = 0;
    for (b = 0; b < e->cfg.batches; b++)
        for (j = 0; j < DRIFT_SUMS; j++)
            tot[j] += at(e, b, k)[j];
}

/* The ratio estimator's standard error from the residuals' sum of squares
 * zz over G units and the total count C; NaN with fewer than two units
 * holding samples. */
static double ratio_se(double zz, unsigned G, double C, unsigned held)
{
    if (held < 2u || C <= 0)
        return NAN;
    return sqrt((double)G / (G - 1u) * zz) / C;
}

/* The error of sum[x] / sum[S_C] over the batches of bin k, R that ratio. */
static double se_of(const drift_est_t *e, unsigned k, int x, double R, double C, unsigned held)
{
    double zz = 0;
    unsigned b;
    for (b = 0; b < e->cfg.batches; b++) {
        const double *s = at(e, b, k);
        double z = s[x] - R * s[S_C];
        zz += z * z;
    }
    return ratio_se(zz, e->cfg.batches, C, held);
}

/* The residual of batch b of bin k for the variance V about the mean m:
 * sum (Delta - m)^2 - V c_b. */
static double var_residual(const double *s, double m, double V)
{
    return s[S_D2] - 2.0 * m * s[S_D1] + m * m * s[S_C] - V * s[S_C];
}

bool drift_est_row(const drift_est_t *e, unsigned k, drift_row_t *r)
{
    double tot[DRIFT_SUMS], C, m, V, tau = e->cfg.tau, zz = 0;
    unsigned b, held = 0;
    if (k >= e->bins)
        return false;
    totals(e, k, tot);
    C = tot[S_C];
    if (C <= 0)
        return false;
    for (b = 0; b < e->cfg.batches; b++)
        held += at(e, b, k)[S_C] > 0;
    m = tot[S_D1] / C;
    V = tot[S_D2] / C - m * m;
    if (V < 0)
        V = 0;
    r->n = tot[S_N] / C;
    r->count = (uint64_t)C;
    r->D = m / tau;
    r->D_err = se_of(e, k, S_D1, m, C, held) / tau;
    r->Gamma = C >= 2 ? V * C / (C - 1) / (2 * tau) : NAN;
    for (b = 0; b < e->cfg.batches; b++) {
        double z = var_residual(at(e, b, k), m, V);
        zz += z * z;
    }
    r->Gamma_err = C >= 2 ? ratio_se(zz, e->cfg.batches, C, held) / (2 * tau) : NAN;
    r->join = tot[S_J] / C / tau;
    r->join_err = se_of(e, k, S_J, tot[S_J] / C, C, held) / tau;
    r->leave = tot[S_L] / C / tau;
    r->leave_err = se_of(e, k, S_L, tot[S_L] / C, C, held) / tau;
    r->jump_rate = tot[S_JN] / C;
    r->jump_rate_err = se_of(e, k, S_JN, r->jump_rate, C, held);
    r->jump_D = tot[S_JD] / C;
    r->jump_Gamma = tot[S_JG] / C / 2;
    r->switch_rate = tot[S_SW] / C;
    return true;
}

void drift_est_pooled(const drift_est_t *e, drift_pooled_t *p)
{
    double C = 0, ss = 0, zz = 0, V, tau = e->cfg.tau;
    double *mean = calloc(e->bins, sizeof *mean);
    unsigned k, b, held = 0;
    p->samples = p->jumps = p->switches = 0;
    p->Gamma = p->Gamma_err = NAN;
    if (!mean)
        return;
    /* The bins' means, and the squared deviations from them. */
    for (k = 0; k < e->bins; k++) {
        double tot[DRIFT_SUMS];
        totals(e, k, tot);
        if (tot[S_C] <= 0)
            continue;
        mean[k] = tot[S_D1] / tot[S_C];
        C += tot[S_C];
        ss += tot[S_D2] - mean[k] * tot[S_D1];
        p->jumps += (uint64_t)tot[S_JN];
        p->switches += (uint64_t)tot[S_SW];
    }
    p->samples = (uint64_t)C;
    if (C > 0) {
        V = ss / C;
        for (b = 0; b < e->cfg.batches; b++) {
            double z = 0, cb = 0;
            for (k = 0; k < e->bins; k++) {
                const double *s = at(e, b, k);
                z += var_residual(s, mean[k], V);
                cb += s[S_C];
            }
            held += cb > 0;
            zz += z * z;
        }
        p->Gamma = V / (2 * tau);
        p->Gamma_err = ratio_se(zz, e->cfg.batches, C, held) / (2 * tau);
    }
    free(mean);
}
