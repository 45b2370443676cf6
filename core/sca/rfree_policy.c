/* rfree_policy.c - how the rejection-free engine goes on at each MCS: by
 * events or by the sequential engine's sweep, chosen by a cost rule; its
 * set-up and its MCS entry points. */
#include "sca/rfree.h"
#include "sca/rfree_impl.h"

#ifndef ANTJAM_NO_RFREE

int rfree_init(rfree_t *rf, const sca_params_t *p)
{
    int err = sca_init(&rf->s, p);
    if (!err) {
        rf->policy = RFREE_AUTO;
        rf->wait = RFREE_RECHECK_MCS;
        rfree_rebuild(rf);
    }
    return err;
}

void rfree_set_policy(rfree_t *rf, rfree_policy_t policy)
{
    rf->policy = (uint8_t)policy;
    if (rf->sweeping)
        rfree_rebuild(rf);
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
#define RFREE_COST_C0 30u
#define RFREE_COST_C1 155u
#define RFREE_COST_C2 110u
#define RFREE_COST_CM 1000u
#define RFREE_COST_CV 600u
/* On a crowded lattice (N >= 2L / 4) the sequential engine tests one byte
 * that says whether the cell's update can act at all: about CROWD per pick,
 * whatever N and f (measured at N = 300, L = 500). Events there cost more
 * than the model's CM (a crowd to re-class), so the rule counts no
 * pheromone draws for sweeping: a crowded lattice is swept. */
#define RFREE_COST_CROWD 37u
static bool rfree_pays(const rfree_t *rf, unsigned num, unsigned den)
{
    const sca_kept_params_t *p = &rf->s.p;
    uint64_t sweep = (uint64_t)rf->s.cells * RFREE_COST_C0 + (uint64_t)p->N * RFREE_COST_C1, t[3], events;
    weights(rf, t);
    events = (t[1] >> 31) * RFREE_COST_CM + ((t[2] - t[1]) >> 31) * RFREE_COST_CV;
    if (4u * p->N >= rf->s.cells)
        sweep = (uint64_t)rf->s.cells * RFREE_COST_CROWD; /* sca.c's crowded update */
    else if (p->f && p->f < RNG_PROB_ONE)
        sweep += (uint64_t)rf->n[RFREE_F] * RFREE_COST_C2;
    return events * num < sweep * den;
}

/* At an MCS boundary: go on by events or by sweeping. */
static void decide(rfree_t *rf)
{
    if (rf->policy == RFREE_EVENTS_ONLY)
        return;
    if (rf->policy == RFREE_FLIP) {
        if (rf->sweeping)
            rfree_rebuild(rf);
        else
            rf->sweeping = true;
        return;
    }
    if (rf->sweeping) {
        if (--rf->recheck)
            return;
        rfree_rebuild(rf);
        if (rfree_pays(rf, 5u, 4u)) {
            rf->wait = RFREE_RECHECK_MCS;
            return;
        }
        if (rf->wait < RFREE_RECHECK_MAX)
            rf->wait = (uint16_t)(rf->wait * 2u);
    } else if (rfree_pays(rf, 5u, 4u)) {
        return;
    }
    rf->sweeping = true;
    rf->recheck = rf->wait;
}

void rfree_mcs_updates(rfree_t *rf)
{
    if (rf->sweeping)
        sca_mcs_updates(&rf->s);
    else
        rfree_updates(rf, rf->s.cells);
}

void rfree_mcs_end(rfree_t *rf)
{
    sca_mcs_end(&rf->s);
    decide(rf);
}

void rfree_mcs(rfree_t *rf)
{
    rfree_mcs_updates(rf);
    rfree_mcs_end(rf);
}

#endif /* ANTJAM_NO_RFREE */
