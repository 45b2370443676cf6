/* rfree_impl.h - private to the rejection-free engine's files (rfree.c,
 * rfree_class.c, rfree_policy.c): what they share and no caller of rfree.h
 * needs. The classes (rfree.h: RFREE_Q, RFREE_QB, RFREE_F) are kept in rfree_class.c;
 * a cell's class changes only through rfree_reclass.
 */
#ifndef RFREE_IMPL_H
#define RFREE_IMPL_H

#include "sca/rfree.h"

#ifndef ANTJAM_NO_RFREE
/* The class of cell (y, x): RFREE_Q .. RFREE_F, or RFREE_NONE. */
static inline int class_at(const rfree_t *rf, int y, int x)
{
    return rf->klass[y * rf->s.p.L + x];
}

/* The array and index of class k's j-th member (k < RFREE_CLASSES). */
static inline uint16_t *slot(rfree_t *rf, int k, unsigned j)
{
    if (k == RFREE_Q)
        return &rf->part[j];
    if (k == RFREE_QB)
        return &rf->part[rf->s.cells - 1u - j];
    return &rf->empty[j];
}

/* The classes' weights, summed in class order: t[0] = n_Q Q, t[1] = t[0] +
 * n_q q, t[2] = t[1] + n_f f = A, the chance times 2L 2^31 that an update
 * changes the state. */
static inline void weights(const rfree_t *rf, uint64_t t[3])
{
    const sca_params_t *p = &rf->s.p;
    t[0] = (uint64_t)rf->n[RFREE_Q] * p->Q;
    t[1] = t[0] + (uint64_t)rf->n[RFREE_QB] * p->q;
    t[2] = t[1] + (uint64_t)rf->n[RFREE_F] * p->f;
}

/* Move cell (y, x) from class a to class b (RFREE_Q .. RFREE_NONE, a != b). */
void rfree_reclass(rfree_t *rf, int y, int x, int a, int b);

/* The classes brought up to date after an event that changed cells (ya, xa),
 * of class ka before, and (yb, xb), of class kb (rfree_class.c says more). */
void rfree_refresh_event(rfree_t *rf, int ya, int xa, int ka, int yb, int xb, int kb);
#endif

#endif
