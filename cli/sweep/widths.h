/* widths.h - the multispin engine (core/sca/multispin.h) at every word width
 * this antjam was built with, chosen at run time. The engine's own width
 * (ANTJAM_MS_BITS: 64 on the host) is always there; where its lanes are 64
 * bits, so are 128-, 256- and 512-bit words of 2, 4 and 8 independent lanes
 * (cli/sweep/width_impl.c built once per width, its engine named
 * ms<bits>_...), the 256- and 512-bit ones for x86-64's AVX2 and AVX-512,
 * usable when the CPU has them. A lane gives the same bytes at every width
 * (multispin_init_lanes), so the width changes the speed only.
 */
#ifndef WIDTHS_H
#define WIDTHS_H

#include <stddef.h>
#include <stdint.h>
#include "sca/sca.h"

/* The most lanes of any width (512 bits). */
#define WIDTHS_MAX_LANES 8u

/* One width's engine, on its own word (word(): a static multispin_t of
 * that width, one per process). */
typedef struct {
    unsigned bits, lanes, lane_bits;
    void *(*word)(void);
    int (*init_lanes)(void *m, uint16_t L, const uint64_t *seed, const sca_params_t *const *p,
                      const unsigned *ns);
    void (*mcs)(void *m);
    void (*reset_counts)(void *m);
    void (*counts)(const void *m, unsigned s, sca_counts_t *out);
    /* n(t) of slot s at the last census */
    uint16_t (*n_now)(const void *m, unsigned s);
} widths_engine_t;

/* The engine of `bits` bits, or NULL when this build has none that wide or
 * this CPU cannot run it (widths_why says which). */
const widths_engine_t *widths_get(unsigned bits);

/* Why widths_get(bits) is NULL: a phrase for a message. */
const char *widths_why(unsigned bits);

/* The narrowest width usable here with at least `lanes` lanes, else the
 * widest usable. */
const widths_engine_t *widths_for_lanes(unsigned lanes);

/* The widths this build has, as text ("64, 128, 256, 512"). */
const char *widths_built(void);

#endif
