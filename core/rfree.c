/* rfree.c - PLACEHOLDER while the engine is written: sequential updates. */
#include "rfree.h"
#include "aj_err.h"

int rf_init(rf_t *rf, const sca_params_t *p)
{
    int err = sca_init(&rf->s, p);
    if (!err)
        rf_rebuild(rf);
    return err;
}

void rf_rebuild(rf_t *rf)
{
    rf->have_gap = false;
}

void rf_updates(rf_t *rf, uint64_t k)
{
    while (k--)
        sca_update(&rf->s);
}

void rf_mcs(rf_t *rf)
{
    sca_mcs(&rf->s);
}

int rf_class_of(const rf_t *rf, int y, int x)
{
    (void)rf; (void)y; (void)x;
    return RF_NONE;
}
