/* multispin_impl.h - what multispin.c and multispin_census.c share: the
 * bit-sliced counters (a number per slot, bit i of it in plane i) and the
 * census of one MCS. Not part of the engine's interface (multispin.h). */
#ifndef MULTISPIN_IMPL_H
#define MULTISPIN_IMPL_H

#include "sca/multispin.h"
#include "base/aj_util.h"

#define ONES MULTISPIN_ONES
#define ZERO MULTISPIN_ZERO

/* Add one to the np-plane bit-sliced counter v in the slots of carry (a
 * carry out of the top plane is lost: callers fold before it can be). */
static inline void vinc(multispin_word_t *v, unsigned np, multispin_word_t carry)
{
    unsigned i;
    AJ_UNROLL(16)
    for (i = 0; i < np; i++) {
        multispin_word_t t = v[i] & carry;
        v[i] ^= carry;
        carry = t;
    }
}

/* Add the ns-plane bit-sliced counter sm into the np-plane one v (full
 * adders; the sum must fit in np planes), and clear sm. */
static inline void vfold(multispin_word_t *v, unsigned np, multispin_word_t *sm, unsigned ns)
{
    multispin_word_t c = ZERO;
    unsigned i;
    AJ_UNROLL(16)
    for (i = 0; i < np; i++) {
        multispin_word_t a = v[i], b = i < ns ? sm[i] : ZERO;
        v[i] = a ^ b ^ c;
        c = (a & b) | (c & (a ^ b));
    }
    for (i = 0; i < ns; i++)
        sm[i] = ZERO;
}

/* sca_mcs's snapshot in every slot at once, into each slot's counters
 * (multispin_census.c). */
void multispin_census(multispin_t *m);

#endif
