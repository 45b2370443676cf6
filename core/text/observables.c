/* observables.c - the tables of what is printed, and the SCA's derivations. */
#include "text/observables.h"

const observables_t observables_sca[OBSERVABLES_SCA_COUNT] ANTJAM_ROM = {
    {"J", "J", 4, 6},      /* flux events per MCS */
    {"v", "v", 4, 6},      /* moves per particle per MCS */
    {"S", "S", 2, 4},      /* mean cluster size, columns */
    {"n", "n_bar", 1, 3},  /* mean particles in the PBC */
    {"", "T_leaving", 0, 3} /* MCS per leaving event */
};

const observables_t observables_langevin[OBSERVABLES_LANGEVIN_COUNT] ANTJAM_ROM = {
    {"n", "n_bar", 2, 6}, /* mean PBC size */
    {"J", "J", 4, 6}      /* its flux (N - n) / (2L) */
};

static void ratio(aj_ratio_t *r, uint64_t num, uint64_t den)
{
    r->num = num;
    r->den = den;
}

void sca_J(const sca_counts_t *c, aj_ratio_t *r)
{
    ratio(r, c->flux_events, c->mcs);
}

void sca_v(const sca_counts_t *c, unsigned N, aj_ratio_t *r)
{
    ratio(r, c->moves, c->mcs * N);
}

void sca_S(const sca_counts_t *c, aj_ratio_t *r)
{
    ratio(r, c->s_sum, c->mcs << SCA_S_FRAC_BITS);
}

void sca_n_bar(const sca_counts_t *c, aj_ratio_t *r)
{
    ratio(r, c->n_sum, c->mcs);
}

void sca_T_leaving(const sca_counts_t *c, aj_ratio_t *r)
{
    ratio(r, c->mcs, c->leaving_events);
}

void observables_sca_ratio(unsigned which, const sca_counts_t *c, unsigned N, aj_ratio_t *r)
{
    switch (which) {
    case OBSERVABLES_J: sca_J(c, r); break;
    case OBSERVABLES_V: sca_v(c, N, r); break;
    case OBSERVABLES_S: sca_S(c, r); break;
    case OBSERVABLES_N: sca_n_bar(c, r); break;
    default: sca_T_leaving(c, r); break;
    }
}
