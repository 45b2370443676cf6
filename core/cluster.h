/* cluster.h - clusters, the path-blocking cluster (PBC), and its incremental
 * tracking. Owns clu_t, clu_census_t and clu_pbc_t.
 *
 * A run is a maximal group of occupied columns in which neighbouring occupied
 * columns are at most one empty column apart; two or more contiguous empty
 * columns end it. A run holding more than one particle is a cluster; its size is
 * end - start + 1 columns. The PBC is the cluster with the most particles, the
 * leftmost among equals.
 *
 * The PBC must be known before and after every move (leaving events). Instead of
 * a scan per move, clu_pbc_t keeps the PBC and an upper bound on the particle
 * count of every other cluster. A move changes runs only near the columns it
 * touched, so after it only those runs are re-measured; a full scan is needed
 * only when the PBC itself was touched and no re-measured run beats the bound.
 * The result always equals a full scan (the differential test checks this).
 */
#ifndef CLUSTER_H
#define CLUSTER_H

#include <stdbool.h>
#include <stdint.h>
#include "lattice.h"

/* A run of columns; count == 0 stands for "none". */
typedef struct {
    int16_t start;  /* first column */
    int16_t end;    /* last column */
    uint16_t count; /* particles in it, both lanes */
} clu_t;

/* What a full scan sees. */
typedef struct {
    uint16_t clusters; /* number of clusters (runs with more than one particle) */
    uint16_t size_sum; /* sum of their sizes in columns */
    clu_t pbc;         /* the PBC; count 0 when there is no cluster */
    uint16_t second;   /* most particles in a cluster other than the PBC (0: none) */
} clu_census_t;

/* The PBC, kept current move by move. */
typedef struct {
    clu_t pbc;      /* as a full scan would give it */
    uint16_t bound; /* >= the particle count of every cluster but the PBC */
} clu_pbc_t;

/* true when a is a better PBC than b: more particles, or as many and further left. */
static inline bool clu_better(const clu_t *a, const clu_t *b)
{
    return a->count > b->count || (a->count == b->count && a->count && a->start < b->start);
}

/* Copy a run field by field (a struct assignment may become a memcpy call,
 * which a freestanding core must not make). */
static inline void clu_set(clu_t *dst, int16_t start, int16_t end, uint16_t count)
{
    dst->start = start;
    dst->end = end;
    dst->count = count;
}
static inline void clu_copy(clu_t *dst, const clu_t *src)
{
    clu_set(dst, src->start, src->end, src->count);
}

/* The first run starting at or after column from; false when there is none. */
bool clu_next(const lat_t *lat, int from, clu_t *run);

/* Scan the whole lattice. */
void clu_census(const lat_t *lat, clu_census_t *out);

/* Set the tracker from a full scan (or from a census already made). */
void clu_pbc_rescan(const lat_t *lat, clu_pbc_t *t);
void clu_pbc_from_census(clu_pbc_t *t, const clu_census_t *c);

/* Bring the tracker up to date after one particle moved from one cell to
 * another within columns lo .. hi (so the particles there are as many as
 * before), changing which columns are occupied only within lo .. hi. */
void clu_pbc_update(const lat_t *lat, clu_pbc_t *t, int lo, int hi);

/* true when column x lies in the PBC's span (false when there is no PBC). */
static inline bool clu_pbc_contains(const clu_pbc_t *t, int x)
{
    return t->pbc.count && x >= t->pbc.start && x <= t->pbc.end;
}

#endif
