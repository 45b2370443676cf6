/* sca_impl.h - private to the sequential engine's files (sca.c, sca_state.c,
 * sca_cells.c): what they share and no caller of sca.h needs.
 *
 * On the host (LAT_WBITS == 64) sca_t mirrors the lattice in cell_byte[], one
 * byte per cell at the cell's index c = y L + x, 0 .. 2L-1, with the bits
 * below; seen[][][] holds the words of the occupancy and pheromone planes it
 * was made from, so that a change made behind its back (sca_move, lat_set,
 * a test) is found at the next MCS and the bytes made anew. cell_act says
 * whether CB_ACT is kept (the crowded loop keeps it, the sparse one not).
 */
#ifndef SCA_IMPL_H
#define SCA_IMPL_H

#include "sca.h"

/* *total += v, out of line: a 64-bit addition spelled out is some 40
 * instructions on an 8-bit core, and these are once per MCS. */
void sca_u64_add(uint64_t *total, uint32_t v);

#if LAT_WBITS == 64
/* The bits of s->cell_byte: a particle, pheromone, and "this cell's update
 * can draw or change something" (a particle with a free candidate cell, or
 * an empty cell with pheromone and f > 0). */
#define CB_OCC 1u
#define CB_PHE 2u
#define CB_ACT 4u

/* Note the words s->cell_byte now mirrors: the first nw (1 .. LAT_WORDS) of
 * each lane of the occupancy and pheromone planes. */
void sca_cells_seen(sca_t *s, unsigned nw);
/* s->cell_byte made anew from the lattice, CB_ACT included (cell_act set). */
void sca_cells_make(sca_t *s);
/* s->cell_byte made anew if the lattice's words are not the ones it mirrors. */
void sca_cells_check(sca_t *s);
#endif

#endif
