/* cluster.h - clusters, the path-blocking cluster (PBC), and its incremental
 * tracking. Owns cluster_t, cluster_census_t and cluster_pbc_t.
 *
 * A run is a maximal group of occupied columns in which neighbouring occupied
 * columns are at most one empty column apart; two or more contiguous empty
 * columns end it. A run holding more than one particle is a cluster; its size is
 * end - start + 1 columns. The PBC is the cluster with the most particles, the
 * leftmost among equals.
 *
 * The PBC must be known before and after every move (leaving events). Instead of
 * a scan per move, cluster_pbc_t keeps the PBC and an upper bound on the particle
 * count of every other cluster. A move changes runs only near the columns it
 * touched, so after it only those runs are re-measured; a full scan is needed
 * only when the PBC itself was touched and no re-measured run beats the bound.
 * The result always equals a full scan (the differential test checks this).
 */
#ifndef CLUSTER_H
#define CLUSTER_H

#include <stdbool.h>
#include <stdint.h>
#include "sca/lattice.h"

/* A run of columns; count == 0 stands for "none". */
typedef struct {
    int16_t start;  /* first column */
    int16_t end;    /* last column */
    uint16_t count; /* particles in it, both lanes */
} cluster_t;

/* What a full scan sees. */
typedef struct {
    uint16_t clusters; /* number of clusters (runs with more than one particle) */
    uint16_t size_sum; /* sum of their sizes in columns */
    cluster_t pbc;         /* the PBC; count 0 when there is no cluster */
    uint16_t second;   /* most particles in a cluster other than the PBC (0: none) */
} cluster_census_t;

/* The PBC, kept current move by move. */
typedef struct {
    cluster_t pbc;      /* as a full scan would give it */
    uint16_t bound; /* >= the particle count of every cluster but the PBC */
} cluster_pbc_t;

/* true when a is a better PBC than b: more particles, or as many and further left. */
static inline bool cluster_better(const cluster_t *a, const cluster_t *b)
{
    return a->count > b->count || (a->count == b->count && a->count && a->start < b->start);
}

/* Copy a run field by field (a struct assignment may become a memcpy call,
 * which a freestanding core must not make). */
static inline void cluster_set(cluster_t *dst, int16_t start, int16_t end, uint16_t count)
{
    dst->start = start;
    dst->end = end;
    dst->count = count;
}
static inline void cluster_copy(cluster_t *dst, const cluster_t *src)
{
    cluster_set(dst, src->start, src->end, src->count);
}

/* The first run starting at or after column from; false when there is none. */
bool cluster_next(const lattice_t *lat, int from, cluster_t *run);

/* Scan the whole lattice. */
void cluster_census(const lattice_t *lat, cluster_census_t *out);

/* Set the tracker from a full scan (or from a census already made). */
void cluster_pbc_rescan(const lattice_t *lat, cluster_pbc_t *t);
void cluster_pbc_from_census(cluster_pbc_t *t, const cluster_census_t *c);

/* Bring the tracker up to date after one particle moved from one cell to
 * another within columns lo .. hi (so the particles there are as many as
 * before), changing which columns are occupied only within lo .. hi. */
void cluster_pbc_update(const lattice_t *lat, cluster_pbc_t *t, int lo, int hi);

/* true when runs holding n particles in all, every one inside columns
 * w0 .. w1 (and each holding what it held before the move, or the runs
 * there holding just the one particle that moved), cannot change the
 * tracker: w0 .. w1 is away from the PBC, and n is too few to beat it or to
 * raise the bound, or n < 2. Without branches. */
static inline unsigned cluster_pbc_few(const cluster_pbc_t *t, int w0, int w1, unsigned n)
{
    unsigned away = (unsigned)(t->pbc.count == 0) | (unsigned)(t->pbc.start > w1) |
                    (unsigned)(t->pbc.end < w0);
    unsigned few = ((unsigned)(n <= t->bound) & (unsigned)(n < t->pbc.count)) | (unsigned)(n < 2);
    return away & few;
}

#if LATTICE_WBITS == 64
/* The particles in two words under a mask (SWAR: no popcount instruction is
 * assumed). */
static inline unsigned cluster_count2(uint64_t a, uint64_t b, uint64_t m)
{
    uint64_t x = a & m, y = b & m;
    x = x - ((x >> 1) & 0x5555555555555555u);
    y = y - ((y >> 1) & 0x5555555555555555u);
    x = (x & 0x3333333333333333u) + ((x >> 2) & 0x3333333333333333u);
    y = (y & 0x3333333333333333u) + ((y >> 2) & 0x3333333333333333u);
    x += y;
    x = (x & 0x0F0F0F0F0F0F0F0Fu) + ((x >> 4) & 0x0F0F0F0F0F0F0F0Fu);
    return (unsigned)((x * 0x0101010101010101u) >> 56);
}

/* true when the tracker can be left as it is after a particle moved within
 * columns lo .. hi = lo + 1: a and b are the two lanes (either order) over
 * columns base .. base + 63, after the move, with lo - 2 >= base and
 * hi + 2 <= base + 62. That is so when the runs around the move lie inside
 * these columns, away from the PBC, with too few particles to beat it or to
 * raise the bound, or with just the one that moved. false means "not known":
 * call cluster_pbc_update. */
static inline bool cluster_pbc_quiet(const cluster_pbc_t *t, uint64_t a, uint64_t b, int base, int lo,
                                 int hi)
{
    int p0 = lo - 2 - base, p1 = hi + 2 - base;
    uint64_t v = a | b, e = ~v, gap = e & (e >> 1), left, right, m;
    unsigned n, away, found, few;
    /* After the last double gap at or before lo - 2, up to the first one at
     * or after hi + 1 (bit 63's right neighbour is unknown: no gap there).
     * Computed without branches, which would be mispredicted often here;
     * when a gap is missing, m is garbage and found is 0. */
    left = gap & ((2ull << p0) - 1u);
    right = gap & (~0ull << (p1 - 1));
    m = (~0ull << (lattice_msb(left | 1u) + 2)) & (~0ull >> (64 - lattice_ctz(right | (1ull << 63))));
    n = cluster_count2(a, b, m);
    away = (unsigned)(t->pbc.count == 0) | (unsigned)(t->pbc.start > hi + 2) |
           (unsigned)(t->pbc.end < lo - 2);
    found = (unsigned)(left != 0) & (unsigned)(right != 0);
    few = ((unsigned)(n <= t->bound) & (unsigned)(n < t->pbc.count)) | (unsigned)(n < 2);
    return away & found & few;
}
#endif

/* true when column x lies in the PBC's span (false when there is no PBC). */
static inline bool cluster_pbc_contains(const cluster_pbc_t *t, int x)
{
    return t->pbc.count && x >= t->pbc.start && x <= t->pbc.end;
}

#endif
