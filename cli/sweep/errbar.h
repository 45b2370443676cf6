/* errbar.h - error bars for the sweep's observables: the mean and standard
 * error of independent estimates, from independent runs (replicas) or from
 * the batches of one run (batch means); the runs of one point that give
 * them (--replicas, --batches) and their CSV columns.
 *
 * The observables are those of report.h, J, v, S, n_bar and T_leaving, as
 * doubles from a window's counters; an error needs two estimates or more.
 * J, v, S and n_bar: the standard error of the mean of the estimates.
 * T_leaving is a ratio, the time over the leaving events, pooled over the
 * windows (the row's value): its error comes from the spread of both, time
 * and events, over the windows (the ratio estimator, by the delta method).
 * A window without a leaving event is no outlier to drop: it contributes
 * its time and 0 events. The error is undefined (empty) when no window had
 * an event.
 *
 * Replicas are independent by construction, so their standard error is
 * exact in expectation. Batch means are only as good as the batches are
 * long against the correlation time: tests/host/test_errbar.c checks both against
 * the spread of independent seeds at a fixed point.
 */
#ifndef ERRBAR_H
#define ERRBAR_H

#include <stdbool.h>
#include <stdint.h>
#include "cli.h"
#include "sca/engine.h"
#include "text/fmt.h"
#include "sca/multispin.h"
#include "sweep/widths.h"
#include "sca/sca.h"
#include "sca/spell.h"
#include "scaopt.h"

enum { ERRBAR_J, ERRBAR_V, ERRBAR_S, ERRBAR_N, ERRBAR_T, ERRBAR_OBS };

/* The observables of the counters c of a window with N particles; x[ERRBAR_T] is
 * NaN without a leaving event (and every one is NaN without an MCS). */
void errbar_observables(const sca_counts_t *c, unsigned N, double x[ERRBAR_OBS]);

/* A running sample per observable (Welford's update): n[i] estimates, their
 * mean and sum of squared deviations m2; for ERRBAR_T, those of the windows'
 * times (MCS), and e_ those of their leaving events, te_c2 the sum of the
 * products of the deviations of both. */
typedef struct {
    unsigned n[ERRBAR_OBS];
    double mean[ERRBAR_OBS], m2[ERRBAR_OBS];
    double e_mean, e_m2, te_c2;
    /* The jam fraction (errbar_plan_t's jam): the MCS of the windows after
     * which the state was a jam, summed (the row's value, over its MCS), and
     * the sample of the estimates' jam fractions. */
    uint64_t jam_mcs;
    unsigned jam_n;
    double jam_mean, jam_m2;
} errbar_acc_t;

void errbar_clear(errbar_acc_t *a);

/* Add the estimates of one window, its counters c with N particles (a
 * window without an MCS adds none). */
void errbar_add(errbar_acc_t *a, const sca_counts_t *c, unsigned N);

/* The standard error of an observable: for J, v, S and n_bar that of the
 * sample's mean, sqrt(var / n) with the n - 1 variance; for T_leaving, that
 * of the ratio sum(t) / sum(e) of the windows' times t and events e,
 * sqrt(var(t - T e) / n) / mean(e) with T that ratio. NaN with fewer than
 * two estimates, and for T_leaving without any leaving event. */
double errbar_se(const errbar_acc_t *a, int which);

/* Add the jam fraction jam / mcs of one window as an estimate (none
 * without an MCS), and its standard error (NaN with fewer than two). */
void errbar_add_jam(errbar_acc_t *a, uint64_t jam, uint64_t mcs);
double errbar_jam_se(const errbar_acc_t *a);

/* --replicas and --batches, the entries of a command's cli table. */
#define ERRBAR_FLAGS                                                                          \
    {"replicas", "R", "1",                                                                \
     "independent runs per point: mean and standard error (the *_err columns)"},          \
    {"batches", "B", "1", "batches of each point's window: batch-means standard errors"}

/* What the help of a command with ERRBAR_FLAGS says of T_leaving_err. */
#define ERRBAR_T_HELP                                                                   \
    "T_leaving_err is the error of the pooled ratio T_leaving = MCS / leaving\n"          \
    "events, from the spread of both over the runs or batches (the ratio\n"               \
    "estimator): a run or batch without a leaving event counts, with its MCS and\n"       \
    "0 events. It is empty when there was no leaving event at all.\n"

/* The most replicas, and the most batches. */
#define ERRBAR_MAX 10000u

/* How a point is run for its error bars: replicas runs of batches batches
 * each; one of the two is 1. Both 1: one run, no error columns. */
typedef struct {
    unsigned replicas, batches;
    /* Processes for the words of one multispin item's replicas (jobs.h's
     * jobs_map; 1: in this process). The rows are the same bytes whatever
     * it is. */
    unsigned workers;
    /* Whether to measure the jam fraction: the state by rule (spell.h) on
     * n(t), from the window's start and after each of its MCS, and the MCS
     * after which it was a jam (errbar_acc_t's jam_mcs). Off by
     * errbar_parse. */
    bool jam;
    spell_rule_t rule;
} errbar_plan_t;

/* --replicas and --batches into *pl, checked against the window of mcs MCS
 * (a batch needs at least one MCS): AJ_OK, or CLI_EXIT_USAGE with the
 * message printed. Refused: 0, more than ERRBAR_MAX, both above 1. */
int errbar_parse(const cli_args_t *a, uint64_t mcs, errbar_plan_t *pl);

/* Whether the rows get error columns (replicas or batches above 1). */
static inline bool errbar_on(const errbar_plan_t *pl)
{
    return pl->replicas > 1u || pl->batches > 1u;
}

/* The seed of replica r of a run seeded seed: seed itself for r = 0, so
 * replica 0 is the run without --replicas; else rng_derive(seed, r, 2^34)
 * less its top bit (2^34 is no point's f and no multispin word's). */
uint64_t errbar_replica_seed(uint64_t seed, unsigned r);

/* The point o->p (L, N, f and its seed set) on e by pl: each replica from
 * scaopt_start with its seed, its window cut into the batches. *total gets
 * the counts summed over the replicas (the row's observables and counts),
 * *acc the estimates the errors come from (each replica's or each batch's),
 * and with pl->jam the jam MCS. */
void errbar_run_point(engine_t *e, const scaopt_t *o, const errbar_plan_t *pl, sca_counts_t *total,
                  errbar_acc_t *acc);

/* The ns points p[0 .. ns-1] (ns <= MULTISPIN_LANE_BITS; each with its
 * point's seed) at lane length L on the multispin engine we, a lane's pick
 * stream seeded seed, by pl: burn MCS of burn-in, then a window of mcs
 * MCS, per replica and batch. Replica r runs in a lane of its own, seeded
 * errbar_replica_seed(seed, r), each slot's initial condition by
 * errbar_replica_seed of its point's seed; the replicas fill words of we's
 * lanes, side by side in pl->workers processes. So a replica gives the
 * same bytes at every width. total[s] and acc[s] as errbar_run_point's,
 * for point s. 0, -1 when the engine refuses the points, or -2 when a
 * process failed (a message said why). */
int errbar_run_word(const widths_engine_t *we, uint16_t L, uint64_t seed, const sca_params_t *p,
                    unsigned ns, uint64_t burn, uint64_t mcs, const errbar_plan_t *pl,
                    sca_counts_t *total, errbar_acc_t *acc);

/* ",replicas,batches" and then ",<name>_err" for each name in names (NULL
 * ends it): the columns errbar_columns prints. */
void errbar_header(const aj_out_t *o, const char *const *names);

/* ",R,B" and then the standard error of each observable in which (ERRBAR_OBS
 * ends it), %.6g, empty when undefined (errbar_se's NaN). */
void errbar_columns(const aj_out_t *o, const errbar_plan_t *pl, const errbar_acc_t *acc, const int *which);

#endif
