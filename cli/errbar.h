/* errbar.h - error bars for the sweep's observables: the mean and standard
 * error of independent estimates, from independent runs (replicas) or from
 * the batches of one run (batch means).
 *
 * The observables are those of report.h, J, v, S, n_bar and T_leaving, as
 * doubles from a window's counters. An estimate that is undefined (T_leaving
 * of a window without a leaving event) is left out of that observable's
 * sample; an error needs two estimates or more.
 *
 * Replicas are independent by construction, so their standard error is
 * exact in expectation. Batch means are only as good as the batches are
 * long against the correlation time: tests/test_errbar.c checks both against
 * the spread of independent seeds at a fixed point.
 */
#ifndef ERRBAR_H
#define ERRBAR_H

#include "sca.h"

enum { EB_J, EB_V, EB_S, EB_N, EB_T, EB_OBS };

/* The observables of the counters c of a window with N particles; x[EB_T] is
 * NaN without a leaving event (and every one is NaN without an MCS). */
void eb_observables(const sca_counts_t *c, unsigned N, double x[EB_OBS]);

/* A running sample per observable (Welford's update). */
typedef struct {
    unsigned n[EB_OBS];
    double mean[EB_OBS], m2[EB_OBS];
} eb_acc_t;

void eb_clear(eb_acc_t *a);

/* Add one estimate of each observable (NaN ones are left out). */
void eb_add(eb_acc_t *a, const double x[EB_OBS]);

/* The sample's standard error of the mean, sqrt(var / n) with the n - 1
 * variance; NaN with fewer than two estimates. */
double eb_se(const eb_acc_t *a, int which);

#endif
