/* drift_est.h - the conditional drift and noise of the PBC's size n from its
 * path n(0), n(1), ... (one point per MCS), binned by n(t): Kramers-Moyal
 * estimates at a lag tau, the joining and leaving events and the jumps of n,
 * with errors from batches of the path. Owns drift_cfg_t, drift_obs_t,
 * drift_est_t, drift_row_t and drift_pooled_t.
 *
 * A sample is a start time t = 0 .. samples - 1, with Delta = n(t + tau) -
 * n(t); the bin of n(t) is floor(n(t) / bin). For each bin:
 *   D     = E[Delta] / tau,
 *   Gamma = Var[Delta] / (2 tau)   (the n - 1 variance),
 * so that for dn = D dt + sqrt(2 Gamma) dW, the Langevin equation of
 * core/reduced/langevin.h, both tend to D(n) and Gamma as tau -> 0. At a
 * finite lag they are biased: D by tau/2 (D D' + Gamma D'') and Gamma by the
 * factor 1 + tau D'(n), to first order in tau. join and leave are the events
 * in (t, t + tau] over tau. The jumps are judged MCS by MCS, at lag 1
 * whatever tau is: step (t, t + 1) is a jump when its change delta = n(t+1) -
 * n(t) differs from its joining less its leaving events by jump or more (a
 * cluster merged, the PBC split, or another cluster became the largest); a
 * switch is a step after which the PBC shares no column with the one before
 * (both present).
 *
 * Errors: the path is cut into `batches` runs of consecutive start times
 * (batch floor(t batches / samples)), each a unit: every value is a ratio of
 * sums over the units, and its standard error is that of the ratio
 * estimator (the delta method), sqrt(G / (G - 1) sum_b z_b^2) / C over the
 * G batches, z_b the batch's residual (for D, sum Delta - D tau c_b; for
 * Gamma, the sum of (Delta - mean)^2 - 2 tau Gamma c_b) and C the bin's
 * count. A batch without a sample of the bin is a unit with nothing in it.
 * It is honest when batches are much longer than the time over which n
 * forgets where it was; an error is NaN when fewer than two batches hold the
 * bin. Doubles throughout: the sums of whole numbers are exact below 2^53.
 */
#ifndef DRIFT_EST_H
#define DRIFT_EST_H

#include <stdbool.h>
#include <stdint.h>

/* The most batches (memory: batches x bins x 10 doubles). */
#define DRIFT_MAX_BATCHES 100u

typedef struct {
    unsigned tau;     /* the lag, at least 1 */
    double bin;       /* a bin's width, above 0 */
    double n_max;     /* the largest n there can be (N): bins 0 .. floor(n_max / bin) */
    unsigned batches; /* 2 .. DRIFT_MAX_BATCHES */
    uint64_t samples; /* start times, at least batches: the path has samples + tau points */
    double jump;      /* a step is a jump when |delta - joins + leaves| >= jump (above 0) */
} drift_cfg_t;

/* One point of the path: n(t), the running totals of joining and leaving
 * events up to t, and the PBC's span then (unused when n is 0). */
typedef struct {
    double n;
    uint64_t joins, leaves;
    int start, end;
} drift_obs_t;

/* The sums of one bin in one batch (drift_est.c indexes them). */
#define DRIFT_SUMS 10u

typedef struct {
    drift_cfg_t cfg;
    unsigned bins;      /* floor(n_max / bin) + 1 */
    double *sum;        /* [batches][bins][DRIFT_SUMS] */
    drift_obs_t *ring;  /* the last tau + 1 points */
    uint64_t points;    /* points added */
} drift_est_t;

/* What one bin gives; NaN where undefined. */
typedef struct {
    double n;                /* the mean of n(t) over the bin's samples */
    uint64_t count;          /* its samples */
    double D, D_err;         /* E[Delta] / tau */
    double Gamma, Gamma_err; /* Var[Delta] / (2 tau) */
    double join, join_err;   /* joining events per MCS */
    double leave, leave_err; /* leaving events per MCS */
    double jump_rate, jump_rate_err; /* jumps per MCS */
    double jump_D;           /* E[delta; jump], the drift the jumps carry */
    double jump_Gamma;       /* E[delta^2; jump] / 2, their share of Gamma at lag 1 */
    double switch_rate;      /* switches per MCS */
} drift_row_t;

/* Over every sample: Gamma as one constant (the mean over the samples of
 * the squared deviation of Delta from its bin's mean, over 2 tau), and the
 * jumps and switches. */
typedef struct {
    uint64_t samples, jumps, switches;
    double Gamma, Gamma_err;
} drift_pooled_t;

/* 0, or -1 when the memory cannot be had (e is then empty: drift_est_free
 * is harmless). The configuration must be valid (the caller checks it). */
int drift_est_init(drift_est_t *e, const drift_cfg_t *cfg);
void drift_est_free(drift_est_t *e);

/* The next point of the path, n(points); points past samples + tau - 1 are
 * ignored. */
void drift_est_add(drift_est_t *e, const drift_obs_t *o);

/* Bin k's row: false when it has no sample. */
bool drift_est_row(const drift_est_t *e, unsigned k, drift_row_t *r);

void drift_est_pooled(const drift_est_t *e, drift_pooled_t *p);

#endif
