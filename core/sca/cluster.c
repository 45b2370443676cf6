/* cluster.c - run finding, census, and the incremental PBC tracker. */
#include "sca/cluster.h"

bool cluster_next(const lattice_t *lat, int from, cluster_t *run)
{
    int s = lattice_next_occ(lat, from), e;
    if (s >= (int)lat->L)
        return false;
    e = lattice_next_gap2(lat, s) - 1;
    cluster_set(run, (int16_t)s, (int16_t)e, (uint16_t)lattice_count(lat, s, e));
    return true;
}

/* A cluster the census found: count its size, and keep the PBC and the
 * runner-up. Clusters arrive left to right, so a tie keeps the earlier one. */
static inline void census_add(cluster_census_t *out, int start, int end, unsigned count)
{
    out->clusters++;
    out->size_sum = (uint16_t)(out->size_sum + (end - start + 1));
    if (count > out->pbc.count) {
        if (out->pbc.count > out->second)
            out->second = out->pbc.count;
        cluster_set(&out->pbc, (int16_t)start, (int16_t)end, (uint16_t)count);
    } else if (count > out->second) {
        out->second = (uint16_t)count;
    }
}

#define W_ONES ((lattice_word_t)~(lattice_word_t)0)

/* The particles of both lanes under a mask of one word. */
static inline unsigned count_lanes(lattice_word_t a, lattice_word_t b, lattice_word_t m)
{
#if LATTICE_WBITS == 64
    return cluster_count2(a, b, m);
#else
    return lattice_popcount((lattice_word_t)(a & m)) + lattice_popcount((lattice_word_t)(b & m));
#endif
}

/* One pass over the column map, a word at a time. In each word, the runs
 * start at occupied columns whose two left neighbours are empty and end at
 * occupied columns whose two right neighbours are empty (columns outside the
 * lattice are empty); a run of one column and one particle is dropped at
 * once, so only clusters are walked. Runs alternate start, end, start, ...,
 * and a run may go on over several words. */
void cluster_census(const lattice_t *lat, cluster_census_t *out)
{
    const lattice_word_t *l0 = lat->w[LATTICE_OCC][0], *l1 = lat->w[LATTICE_OCC][1];
    unsigned nw = ((unsigned)lat->L - 1u) / LATTICE_WBITS + 1u, i;
    lattice_word_t prev = 0, cur = lattice_col_word(lat, 0);
    int run_start = -1;
    unsigned run_count = 0;

    out->clusters = 0;
    out->size_sum = 0;
    cluster_set(&out->pbc, 0, 0, 0);
    out->second = 0;
    for (i = 0; i < nw; i++) {
        lattice_word_t next = i + 1u < nw ? lattice_col_word(lat, i + 1u) : 0;
        lattice_word_t left = (lattice_word_t)((lattice_word_t)(cur << 1) | (lattice_word_t)(cur << 2) |
                                       (lattice_word_t)(prev >> (LATTICE_WBITS - 1)) |
                                       (lattice_word_t)(prev >> (LATTICE_WBITS - 2)));
        lattice_word_t right = (lattice_word_t)((lattice_word_t)(cur >> 1) | (lattice_word_t)(cur >> 2) |
                                        (lattice_word_t)(next << (LATTICE_WBITS - 1)) |
                                        (lattice_word_t)(next << (LATTICE_WBITS - 2)));
        lattice_word_t a = l0[i], b = l1[i];
        lattice_word_t starts = (lattice_word_t)(cur & ~left), ends = (lattice_word_t)(cur & ~right);
        lattice_word_t single = (lattice_word_t)(starts & ends & (a ^ b));
        starts = (lattice_word_t)(starts & ~single);
        ends = (lattice_word_t)(ends & ~single);
        for (;;) {
            lattice_word_t from;
            int e;
            if (run_start < 0) {
                int st;
                if (!starts)
                    break;
                st = lattice_ctz(starts);
                starts = (lattice_word_t)(starts & (starts - 1u));
                run_start = (int)(i * LATTICE_WBITS) + st;
                from = (lattice_word_t)(W_ONES << st);
            } else {
                from = W_ONES;
            }
            if (!ends) { /* the run goes on into the next word */
                run_count += count_lanes(a, b, from);
                break;
            }
            e = lattice_ctz(ends);
            ends = (lattice_word_t)(ends & (ends - 1u));
            from = (lattice_word_t)(from & (W_ONES >> (LATTICE_WBITS - 1 - e)));
            run_count += count_lanes(a, b, from);
            census_add(out, run_start, (int)(i * LATTICE_WBITS) + e, run_count);
            run_start = -1;
            run_count = 0;
        }
        prev = cur;
        cur = next;
    }
}

void cluster_pbc_from_census(cluster_pbc_t *t, const cluster_census_t *c)
{
    cluster_copy(&t->pbc, &c->pbc);
    t->bound = c->second;
}

void cluster_pbc_rescan(const lattice_t *lat, cluster_pbc_t *t)
{
    cluster_census_t c;
    cluster_census(lat, &c);
    cluster_pbc_from_census(t, &c);
}

static inline uint16_t max16(uint16_t a, uint16_t b)
{
    return a > b ? a : b;
}

/* A run the tracker re-measured: the best so far, or the others' maximum. */
static inline void consider(cluster_t *best, uint16_t *others, int start, int end, unsigned count)
{
    cluster_t r;
    if (count < 2)
        return;
    cluster_set(&r, (int16_t)start, (int16_t)end, (uint16_t)count);
    if (cluster_better(&r, best)) {
        *others = max16(*others, best->count);
        cluster_copy(best, &r);
    } else {
        *others = max16(*others, r.count);
    }
}

/* The tracker after re-measuring every run that intersects w0 .. w1: best is
 * the best of them, others the most particles in any other one. The runs
 * that do not intersect w0 .. w1 are unchanged; before the move none held
 * more particles than the old PBC, and those holding as many lay right of
 * its end (the PBC is the leftmost of its count). */
AJ_HOT_INLINE void settle(const lattice_t *lat, cluster_pbc_t *t, const cluster_t *best, uint16_t others,
                          int w0, int w1)
{
    const cluster_t *old = &t->pbc;
    if (!(old->count && old->start <= w1 && old->end >= w0)) {
        /* The old PBC is unchanged and beat every unchanged cluster. */
        if (cluster_better(best, old)) {
            t->bound = max16(max16(t->bound, others), old->count);
            cluster_copy(&t->pbc, best);
        } else {
            t->bound = max16(max16(t->bound, others), best->count);
        }
    } else if (best->count > t->bound ||
               (best->count == old->count && best->start <= old->end + 1)) {
        /* The old PBC changed, but a re-measured run beats every unchanged
         * one: it has more particles, or as many and starts left of every
         * unchanged run with as many. */
        t->bound = max16(t->bound, others);
        cluster_copy(&t->pbc, best);
    } else {
        cluster_pbc_rescan(lat, t);
    }
}

#if LATTICE_WBITS == 64
/* Where the window of the fast path starts, relative to lo. */
#define WIN_LEFT 30

/* Columns base .. base + 63 of a lane as bits 0 .. 63 (base > -64); columns
 * below 0 read as empty, like those at L and above. */
static inline uint64_t lane_window(const lattice_word_t *w, int base)
{
    unsigned i, j;
    uint64_t v;
    if (base < 0)
        return w[0] << (unsigned)-base;
    i = (unsigned)base / 64u;
    j = (unsigned)base % 64u;
    v = w[i] >> j;
    if (j && i + 1u < LATTICE_WORDS)
        v |= w[i + 1u] << (64u - j);
    return v;
}

/* cluster_pbc_update within one 64-column window around the move, when every
 * run it must re-measure lies inside (runs of up to about 28 columns on
 * either side); false, with nothing changed, when one does not. */
static bool update_in_window(const lattice_t *lat, cluster_pbc_t *t, int lo, int hi)
{
    int base = lo - WIN_LEFT, p1 = hi + 2 - base, w0 = lo - 2 < 0 ? 0 : lo - 2, w1 = hi + 2;
    uint64_t a, b, v, e, gap, left, right, m;
    cluster_t best;
    uint16_t others = 0;
    if (p1 > 40)
        return false;
    a = lane_window(lat->w[LATTICE_OCC][0], base);
    b = lane_window(lat->w[LATTICE_OCC][1], base);
    v = a | b;
    e = ~v;
    gap = e & (e >> 1); /* bit c: columns c, c+1 empty; bit 63 unknown, 0 */
    if (cluster_pbc_quiet(t, a, b, base, lo, hi))
        return true;
    /* The runs to re-measure: after the last double gap at or before
     * lo - 2, up to the first one at or after hi + 1, which ends the last
     * run starting at or before hi + 2. */
    left = gap & ((2ull << (WIN_LEFT - 2)) - 1u);
    right = gap & (~0ull << (p1 - 1));
    if (!left || !right)
        return false;
    m = (~0ull << (lattice_msb(left) + 2)) & (~0ull >> (64 - lattice_ctz(right)));
    m &= v;
    cluster_set(&best, 0, 0, 0);
    while (m) {
        int st = lattice_ctz(m), en;
        uint64_t span;
        if (st > p1)
            break;
        en = lattice_ctz(gap & (~0ull << st)) - 1;
        span = (~0ull << st) & (~0ull >> (63 - en));
        consider(&best, &others, base + st, base + en, cluster_count2(a, b, span));
        m &= ~0ull << (en + 2);
    }
    settle(lat, t, &best, others, w0, w1);
    return true;
}
#endif

/* Occupancy changed only in lo .. hi, so the bridged column map changed only in
 * lo-1 .. hi+1, and every run that differs from before intersects lo-2 .. hi+2.
 * Runs outside that window are the same runs with the same counts. */
void cluster_pbc_update(const lattice_t *lat, cluster_pbc_t *t, int lo, int hi)
{
    int w0 = lo - 2, w1 = hi + 2, from;
    cluster_t r, best;
    uint16_t others = 0;

#if LATTICE_WBITS == 64
    if (update_in_window(lat, t, lo, hi))
        return;
#endif
    cluster_set(&best, 0, 0, 0);
    if (w0 < 0)
        w0 = 0;
    /* Runs starting after a double gap at or before w0 are whole runs. */
    from = lattice_prev_gap2(lat, w0) + 2;
    while (cluster_next(lat, from, &r) && r.start <= w1) {
        from = r.end + 1;
        consider(&best, &others, r.start, r.end, r.count);
    }
    settle(lat, t, &best, others, w0, w1);
}
