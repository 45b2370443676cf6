/* rfree_policy.c - how the rejection-free engine goes on at each MCS: by
 * events or by the sequential engine's sweep, chosen by a cost rule; its
 * set-up and its MCS entry points. */
#include "rfree.h"
#include "rfree_impl.h"

#ifndef ANTJAM_NO_RFREE

int rf_init(rf_t *rf, const sca_params_t *p)
{
    int err = sca_init(&rf->s, p);
    if (!err) {
        rf->policy = RF_AUTO;
        rf->wait = RF_RECHECK_MCS;
        rf_rebuild(rf);
    }
    return err;
}

void rf_set_policy(rf_t *rf, rf_policy_t policy)
{
    rf->policy = (uint8_t)policy;
    if (rf->sweeping)
        rf_rebuild(rf);
}

/* Whether events beat sweeping, by a cost model of the host's (fitted to
 * make bench's points; the boards take the same decisions, so that their
 * bytes stay the host's). Sweeping costs per MCS 2L C0 for the picks, N C1
 * for the particles picked, and, when 0 < f < 1, n_F C2 for the Bernoulli
 * draws on the empty cells with pheromone; events cost CM per move and CV
 * per evaporation, times their mean numbers per MCS (weights / 2^31).
 * Costs in tenths of a nanosecond. Events are taken while their cost is
 * below 4/5 of sweeping's (an event in a crowd costs more than the model
 * says, so the margin keeps the engine from going by events where they do
 * not pay). */
#define RF_COST_C0 30u
#define RF_COST_C1 155u
#define RF_COST_C2 110u
#define RF_COST_CM 1000u
#define RF_COST_CV 600u
/* On a crowded lattice (N >= 2L / 4) the sequential engine tests one byte
 * that says whether the cell's update can act at all: about CROWD per pick,
 * whatever N and f (measured at N = 300, L = 500). Events there cost more
 * than the model's CM (a crowd to re-class), so the rule counts no
 * pheromone draws for sweeping: a crowded lattice is swept. */
#define RF_COST_CROWD 37u
static bool rf_pays(const rf_t *rf, unsigned num, unsigned den)
{
    const sca_kept_params_t *p = &rf->s.p;
    uint64_t sweep = (uint64_t)rf->s.cells * RF_COST_C0 + (uint64_t)p->N * RF_COST_C1, t[3], events;
    weights(rf, t);
    events = (t[1] >> 31) * RF_COST_CM + ((t[2] - t[1]) >> 31) * RF_COST_CV;
    if (4u * p->N >= rf->s.cells)
        sweep = (uint64_t)rf->s.cells * RF_COST_CROWD; /* sca.c's crowded update */
    else if (p->f && p->f < RNG_PROB_ONE)
        sweep += (uint64_t)rf->n[RF_F] * RF_COST_C2;
    return events * num < sweep * den;
}

/* At an MCS boundary: go on by events or by sweeping. */
static void decide(rf_t *rf)
{
    if (rf->policy == RF_EVENTS_ONLY)
        return;
    if (rf->policy == RF_FLIP) {
        if (rf->sweeping)
            rf_rebuild(rf);
        else
            rf->sweeping = true;
        return;
    }
    if (rf->sweeping) {
        if (--rf->recheck)
            return;
        rf_rebuild(rf);
        if (rf_pays(rf, 5u, 4u)) {
            rf->wait = RF_RECHECK_MCS;
            return;
        }
        if (rf->wait < RF_RECHECK_MAX)
            rf->wait = (uint16_t)(rf->wait * 2u);
    } else if (rf_pays(rf, 5u, 4u)) {
        return;
    }
    rf->sweeping = true;
    rf->recheck = rf->wait;
}

void rf_mcs_updates(rf_t *rf)
{
    if (rf->sweeping)
        sca_mcs_updates(&rf->s);
    else
        rf_updates(rf, rf->s.cells);
}

void rf_mcs_end(rf_t *rf)
{
    sca_mcs_end(&rf->s);
    decide(rf);
}

void rf_mcs(rf_t *rf)
{
    rf_mcs_updates(rf);
    rf_mcs_end(rf);
}

#endif /* ANTJAM_NO_RFREE */
