/* width_impl.c - one width of the multispin engine as a widths_engine_t
 * (widths.h). Built once per extra width with ANTJAM_MS_BITS, MULTISPIN_PREFIX
 * and WIDTH_TABLE set (cli/cli.mk), beside core/sca/multispin*.c built alike;
 * without them, the engine's own width (widths_native). */
#include "sweep/widths.h"
#include "sca/multispin.h"

#ifndef WIDTH_TABLE
#define WIDTH_TABLE widths_native
#endif

static void *word(void)
{
    static multispin_t m;
    return &m;
}

static int init_lanes(void *m, uint16_t L, const uint64_t *seed, const sca_params_t *const *p,
                      const unsigned *ns)
{
    return multispin_init_lanes(m, L, seed, p, ns);
}

static void mcs(void *m)
{
    multispin_mcs(m);
}

static void reset_counts(void *m)
{
    multispin_reset_counts(m);
}

static void counts(const void *m, unsigned s, sca_counts_t *out)
{
    multispin_counts(m, s, out);
}

static uint16_t n_now(const void *m, unsigned s)
{
    return ((const multispin_t *)m)->n_now[s];
}

extern const widths_engine_t WIDTH_TABLE;
const widths_engine_t WIDTH_TABLE = {ANTJAM_MS_BITS, MULTISPIN_LANES, MULTISPIN_LANE_BITS, word,
                                     init_lanes, mcs, reset_counts, counts, n_now};
