/* ref_engine.c - the naive reference SCA (see ref_engine.h). Every rule is
 * written out the way docs/model.md states it, in the same order; speed is not a
 * goal. */
#include "ref_engine.h"
#include "base/aj_err.h"
#include "plain_moves.h"

/* Cell index c of the pick, 0 .. 2L-1: lane 0 for c < L, else lane 1. */
static void cell_of(int L, int c, int *y, int *x)
{
    *y = c < L ? 0 : 1;
    *x = c < L ? c : c - L;
}

static bool inside(const ref_t *r, int x)
{
    return x >= 0 && x < r->L;
}

/* Column x's particles, both lanes. */
static unsigned column(const void *ctx, int x)
{
    const ref_t *r = (const ref_t *)ctx;
    return (unsigned)r->occ[0][x] + r->occ[1][x];
}

void ref_scan(const ref_t *r, ref_scan_t *out)
{
    plain_census(column, r, r->L, out);
}

unsigned ref_particles(const ref_t *r)
{
    unsigned n = 0;
    int y, x;
    for (y = 0; y < 2; y++)
        for (x = 0; x < r->L; x++)
            n += r->occ[y][x];
    return n;
}

static bool in_pbc(const ref_scan_t *s, int x)
{
    return s->pbc.count > 0 && x >= s->pbc.start && x <= s->pbc.end;
}

/* S(t) * 2^16 rounded half up, and n(t), from a scan. */
static void observe(ref_t *r, const ref_scan_t *s)
{
    r->n_now = s->pbc.count;
    r->s_now = s->clusters
                   ? (((uint32_t)s->size_sum << SCA_S_FRAC_BITS) + s->clusters / 2u) / s->clusters
                   : 0;
}

int ref_init(ref_t *r, const sca_params_t *p)
{
    int err = sca_validate(p), y, x, k;
    ref_scan_t s;
    if (err)
        return err;
    if (p->L > REF_MAX_L)
        return AJ_ERR_L;
    r->p = *p;
    r->L = p->L;
    r->t = 0;
    sca_counts_zero(&r->c);
    for (y = 0; y < 2; y++)
        for (x = 0; x < REF_MAX_L; x++)
            r->occ[y][x] = r->dir[y][x] = r->phe[y][x] = 0;
    rng_seed(&r->rng, p->seed);

    if (p->init == SCA_INIT_PBC) {
        /* m full columns from x0; the left half of them rightward. */
        int m = p->N / 2, x0 = (p->L - m) / 2, i;
        for (i = 0; i < m; i++)
            for (y = 0; y < 2; y++) {
                r->occ[y][x0 + i] = 1;
                r->dir[y][x0 + i] = i < m / 2;
            }
    } else {
        for (k = 0; k < p->N; k++) {
            do
                cell_of(r->L, (int)rng_below(&r->rng, 2u * p->L), &y, &x);
            while (r->occ[y][x]);
            r->occ[y][x] = 1;
            r->dir[y][x] = rng_bernoulli(&r->rng, RNG_PROB_HALF);
        }
    }
    ref_scan(r, &s);
    observe(r, &s);
    return AJ_OK;
}

/* Step 3: the particle at (y, x) with direction d moves to (ty, tx). The PBC
 * is scanned in full just before and just after, for the leaving and the
 * joining event. */
static void move(ref_t *r, int y, int x, int d, int ty, int tx)
{
    ref_scan_t before, after;
    ref_scan(r, &before);

    r->occ[y][x] = 0;
    r->dir[y][x] = 0;
    r->occ[ty][tx] = 1;
    r->phe[ty][tx] = 1;
    if (d == +1 && tx == r->L - 1) {
        d = -1;
    } else if (d == -1 && tx == 0) {
        d = +1;
        r->c.flux_events++;
    }
    r->dir[ty][tx] = d == +1;
    r->c.moves++;

    ref_scan(r, &after);
    if (in_pbc(&before, x) && !in_pbc(&after, tx))
        r->c.leaving_events++;
    if (!in_pbc(&before, x) && in_pbc(&after, tx))
        r->c.joining_events++;
}

void ref_update(ref_t *r)
{
    int y, x;
    /* Step 1. */
    cell_of(r->L, (int)rng_below(&r->rng, 2u * (unsigned)r->L), &y, &x);

    /* Step 2: the first candidate inside the lattice and free of particles. */
    if (r->occ[y][x]) {
        int d = r->dir[y][x] ? +1 : -1, cy = 0, cx = 0;
        unsigned k;
        for (k = 0; k < PLAIN_CANDIDATES; k++) {
            plain_candidate(k, y, x, d, &cy, &cx);
            if (inside(r, cx) && !r->occ[cy][cx])
                break;
        }
        if (k < PLAIN_CANDIDATES && rng_bernoulli(&r->rng, r->phe[cy][cx] ? r->p.Q : r->p.q))
            move(r, y, x, d, cy, cx);
    }

    /* Step 4: an empty picked cell may lose its pheromone. */
    if (!r->occ[y][x] && r->phe[y][x] && rng_bernoulli(&r->rng, r->p.f))
        r->phe[y][x] = 0;
}

void ref_snapshot(ref_t *r)
{
    ref_scan_t s;
    ref_scan(r, &s);
    observe(r, &s);
    r->c.mcs++;
    r->c.n_sum += r->n_now;
    r->c.s_sum += r->s_now;
    r->c.cluster_sum += s.clusters;
    r->c.size_sum += s.size_sum;
}

void ref_mcs(ref_t *r)
{
    int k;
    for (k = 0; k < 2 * r->L; k++)
        ref_update(r);
    r->t++;
    ref_snapshot(r);
}
