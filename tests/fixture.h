/* fixture.h - SCA parameters for tests: the paper's defaults with the
 * values a test names. */
#ifndef FIXTURE_H
#define FIXTURE_H

#include "sca.h"

static inline void fixture_params(sca_params_t *p, uint16_t L, uint16_t N, prob_t Q, prob_t q,
                                  prob_t f, uint64_t seed)
{
    sca_params_default(p);
    p->L = L;
    p->N = N;
    p->Q = Q;
    p->q = q;
    p->f = f;
    p->seed = seed;
}

#endif
