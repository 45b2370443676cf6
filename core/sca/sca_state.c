/* sca_state.c - the SCA's state around its updates: the parameters and their
 * checks, the initial placement, the counts, and the per-MCS snapshot. The
 * updates themselves are in sca.c. */
#include "sca/sca.h"
#include "sca/sca_impl.h"
#include "base/aj_err.h"
#include "text/parse.h"

/* round(0.95 * 2^31) and round(0.25 * 2^31), as the parser gives them. */
#define PROB_095 ((prob_t)2040109466u)
#define PROB_025 ((prob_t)536870912u)

void sca_params_default(sca_params_t *p)
{
    p->L = ANTJAM_MAX_L < 500 ? ANTJAM_MAX_L : 500;
    p->N = (uint16_t)(((uint32_t)p->L * 150u + 500u) / 1000u); /* round(0.075 * 2L) */
    if (p->N < 1)
        p->N = 1;
    p->Q = PROB_095;
    p->q = PROB_025;
    p->f = 0;
    p->seed = 1;
    p->init = SCA_INIT_RANDOM;
}

int sca_validate(const sca_params_t *p)
{
    if (p->L < 2 || p->L > ANTJAM_MAX_L)
        return AJ_ERR_L;
    if (p->N < 1 || p->N >= 2u * p->L)
        return AJ_ERR_N;
    if (p->Q > RNG_PROB_ONE || p->q > RNG_PROB_ONE || p->f > RNG_PROB_ONE)
        return AJ_ERR_PROB;
    if (p->init != SCA_INIT_RANDOM && p->init != SCA_INIT_PBC)
        return AJ_ERR_INIT;
    if (p->init == SCA_INIT_PBC) {
        if (p->N % 2u)
            return AJ_ERR_PBC_N;
        if (2u * p->L != p->N + 20u)
            return AJ_ERR_PBC_L;
    }
    return AJ_OK;
}

uint16_t sca_N_of_rho(uint32_t rho_e9, uint16_t L)
{
    return (uint16_t)(((uint64_t)rho_e9 * (2u * (uint32_t)L) + PARSE_E9 / 2u) / PARSE_E9);
}

static void place_random(sca_t *s)
{
    unsigned k, c;
    int y, x;
    for (k = 0; k < s->p.N; k++) {
        do {
            c = rng_below(&s->rng, s->cells);
            y = c >= s->p.L;
            x = (int)(y ? c - s->p.L : c);
        } while (lattice_get(&s->lat, LATTICE_OCC, y, x));
        lattice_set(&s->lat, LATTICE_OCC, y, x);
        if (rng_bernoulli(&s->rng, RNG_PROB_HALF))
            lattice_set(&s->lat, LATTICE_DIR, y, x);
    }
}

static void place_block(sca_t *s)
{
    unsigned m = s->p.N / 2u, x0 = (s->p.L - m) / 2u, i;
    int y;
    for (i = 0; i < m; i++)
        for (y = 0; y < 2; y++) {
            lattice_set(&s->lat, LATTICE_OCC, y, (int)(x0 + i));
            if (i < m / 2u)
                lattice_set(&s->lat, LATTICE_DIR, y, (int)(x0 + i));
        }
}

int sca_init(sca_t *s, const sca_params_t *p)
{
    int err = sca_validate(p);
    if (err)
        return err;
    s->p.L = p->L;
    s->p.N = p->N;
    s->p.Q = p->Q;
    s->p.q = p->q;
    s->p.f = p->f;
#ifndef ANTJAM_NO_RECORD
    s->p.seed = p->seed;
    s->p.init = p->init;
#endif
    s->cells = (uint16_t)(2u * p->L);
    s->cell_mask = (uint16_t)rng_mask_for(s->cells);
    s->t = 0;
    lattice_clear(&s->lat, p->L);
    rng_seed(&s->rng, p->seed);
    if (p->init == SCA_INIT_PBC)
        place_block(s);
    else
        place_random(s);
    cluster_pbc_rescan(&s->lat, &s->pbc);
#if LATTICE_WBITS == 64
    sca_cells_make(s);
#endif
    sca_reset_counts(s);
    {
        cluster_census_t c;
        sca_snapshot(s, &c);
    }
    return AJ_OK;
}

/* Every counter of sca_counts_t, for the operations on all of them below
 * (the check after it keeps the list whole: every field is one of them). */
#ifndef ANTJAM_NO_RECORD
#define COUNTERS_RECORD(X) X(cluster_sum) X(size_sum) X(joining_events)
#else
#define COUNTERS_RECORD(X)
#endif
#define COUNTERS(X)                                                                          \
    X(mcs) X(moves) X(flux_events) X(leaving_events) X(n_sum) X(s_sum) COUNTERS_RECORD(X)
#define ONE_MORE(f) +1
typedef char counters_whole_[sizeof(sca_counts_t) == 8u * (0 COUNTERS(ONE_MORE)) ? 1 : -1];

void sca_counts_zero(sca_counts_t *c)
{
#define ZERO(f) c->f = 0;
    COUNTERS(ZERO)
#undef ZERO
}

void sca_counts_diff(sca_counts_t *d, const sca_counts_t *now, const sca_counts_t *then)
{
#define DIFF(f) u64_sub(&d->f, &now->f, &then->f);
    COUNTERS(DIFF)
#undef DIFF
}

void sca_counts_add(sca_counts_t *total, const sca_counts_t *c)
{
#define ADD(f) u64_add(&total->f, &c->f);
    COUNTERS(ADD)
#undef ADD
}

void sca_counts_copy(sca_counts_t *dst, const sca_counts_t *src)
{
#define COPY(f) u64_copy(&dst->f, &src->f);
    COUNTERS(COPY)
#undef COPY
}

void sca_snapshot(sca_t *s, cluster_census_t *cen)
{
    cluster_census(&s->lat, cen);
    cluster_pbc_from_census(&s->pbc, cen);
    s->n_now = cen->pbc.count;
    s->s_now = cen->clusters
                   ? (((uint32_t)cen->size_sum << SCA_S_FRAC_BITS) + cen->clusters / 2u) /
                         cen->clusters
                   : 0;
}

void sca_mcs_end(sca_t *s)
{
    cluster_census_t cen;
    u64_add32(&s->t, 1);
    sca_snapshot(s, &cen);
    u64_add32(&s->c.mcs, 1);
    u64_add32(&s->c.n_sum, s->n_now);
    u64_add32(&s->c.s_sum, s->s_now);
#ifndef ANTJAM_NO_RECORD
    u64_add32(&s->c.cluster_sum, cen.clusters);
    u64_add32(&s->c.size_sum, cen.size_sum);
#endif
}
