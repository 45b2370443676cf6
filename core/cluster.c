/* cluster.c - run finding, census, and the incremental PBC tracker. */
#include "cluster.h"

bool clu_next(const lat_t *lat, int from, clu_t *run)
{
    int s = lat_next_occ(lat, from), e;
    if (s >= (int)lat->L)
        return false;
    e = lat_next_gap2(lat, s) - 1;
    clu_set(run, (int16_t)s, (int16_t)e, (uint16_t)lat_count(lat, s, e));
    return true;
}

void clu_census(const lat_t *lat, clu_census_t *out)
{
    clu_t r;
    int from = 0;
    out->clusters = 0;
    out->size_sum = 0;
    clu_set(&out->pbc, 0, 0, 0);
    out->second = 0;
    while (clu_next(lat, from, &r)) {
        from = r.end + 1;
        if (r.count < 2)
            continue;
        out->clusters++;
        out->size_sum = (uint16_t)(out->size_sum + (r.end - r.start + 1));
        if (clu_better(&r, &out->pbc)) {
            if (out->pbc.count > out->second)
                out->second = out->pbc.count;
            clu_copy(&out->pbc, &r);
        } else if (r.count > out->second) {
            out->second = r.count;
        }
    }
}

void clu_pbc_from_census(clu_pbc_t *t, const clu_census_t *c)
{
    clu_copy(&t->pbc, &c->pbc);
    t->bound = c->second;
}

void clu_pbc_rescan(const lat_t *lat, clu_pbc_t *t)
{
    clu_census_t c;
    clu_census(lat, &c);
    clu_pbc_from_census(t, &c);
}

static inline uint16_t max16(uint16_t a, uint16_t b)
{
    return a > b ? a : b;
}

/* Occupancy changed only in lo .. hi, so the bridged column map changed only in
 * lo-1 .. hi+1, and every run that differs from before intersects lo-2 .. hi+2.
 * Runs outside that window are the same runs with the same counts. */
void clu_pbc_update(const lat_t *lat, clu_pbc_t *t, int lo, int hi)
{
    int w0 = lo - 2, w1 = hi + 2, from;
    clu_t r, best, old;
    uint16_t others = 0;
    bool touched;

    clu_set(&best, 0, 0, 0);
    clu_copy(&old, &t->pbc);
    if (w0 < 0)
        w0 = 0;
    /* Runs starting after a double gap at or before w0 are whole runs. */
    from = lat_prev_gap2(lat, w0) + 2;
    while (clu_next(lat, from, &r) && r.start <= w1) {
        from = r.end + 1;
        if (r.count < 2)
            continue;
        if (clu_better(&r, &best)) {
            others = max16(others, best.count);
            clu_copy(&best, &r);
        } else {
            others = max16(others, r.count);
        }
    }

    touched = old.count && old.start <= w1 && old.end >= w0;
    if (!touched) {
        /* The old PBC is unchanged and beat every unchanged cluster. */
        if (clu_better(&best, &old)) {
            t->bound = max16(max16(t->bound, others), old.count);
            clu_copy(&t->pbc, &best);
        } else {
            t->bound = max16(max16(t->bound, others), best.count);
        }
    } else if (best.count > t->bound) {
        /* The old PBC changed, but a re-measured run beats every other one. */
        t->bound = max16(t->bound, others);
        clu_copy(&t->pbc, &best);
    } else {
        clu_pbc_rescan(lat, t);
    }
}
