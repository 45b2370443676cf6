/* test_differential.c - the packed engine (core/sca/sca.c, core/sca/cluster.c) against
 * the naive reference (tests/host/lib/ref_engine.c), update by update.
 *
 * Both engines draw from the same stream in the same order, so for the same
 * parameters they must agree exactly: after every elementary update the
 * lattices (occupancy, direction of every particle, pheromone), the random
 * state, the counters and the PBC the packed tracker keeps incrementally must
 * equal what the reference finds by full scans. A disagreement is a bug in one
 * of the two, to be settled against docs/model.md.
 */
#include "base/aj_err.h"
#include "fixture.h"
#include "ref_engine.h"
#include "sca/sca.h"
#include "unit.h"

#define ONE RNG_PROB_ONE
#define HALF RNG_PROB_HALF
#define RND SCA_INIT_RANDOM
#define PBC SCA_INIT_PBC

/* Elementary updates per configuration (rounded up to whole MCS). */
#define UPDATES_PER_CONFIG 40000u
/* Configurations drawn at random on top of the hand-picked ones. */
#define N_DRAWN 36u

typedef struct {
    uint16_t L, N;
    prob_t Q, q, f;
    sca_init_t init;
    uint64_t seed;
} diff_cfg_t;

/* Hand-picked corners: the smallest lattice, a single particle, a full lattice
 * but one cell, the extreme probabilities, both initial conditions, word
 * boundaries (L around 32) and the largest lattices tested. */
static const diff_cfg_t fixed_cfgs[] = {
    {2, 1, P_095, P_025, 0, RND, 1},       /* L = 2, N = 1 */
    {2, 2, P_095, P_025, P_030, RND, 2},   /* L = 2, half full */
    {2, 3, P_095, P_025, 0, RND, 3},       /* L = 2, N = 2L - 1 */
    {2, 3, ONE, ONE, ONE, RND, 4},         /* L = 2, every draw certain */
    {3, 5, P_095, P_025, HALF, RND, 5},    /* N = 2L - 1 */
    {17, 33, P_095, P_025, P_030, RND, 6}, /* N = 2L - 1 */
    {200, 399, P_095, P_025, 0, RND, 7},   /* N = 2L - 1, large */
    {200, 1, P_095, P_025, 0, RND, 8},     /* N = 1, large */
    {50, 10, P_095, P_025, 0, RND, 9},     /* f = 0 */
    {50, 10, P_095, P_025, ONE, RND, 10},  /* f = 1 */
    {50, 30, P_025, P_025, P_030, RND, 11}, /* Q = q */
    {50, 30, P_095, 0, P_030, RND, 12},    /* q = 0: moves only onto pheromone */
    {50, 30, 0, P_095, P_001, RND, 13},    /* Q = 0: moves only off pheromone */
    {50, 30, ONE, ONE, 0, RND, 14},        /* moves certain */
    {50, 60, ONE, 0, ONE, RND, 15},        /* q = 0 with f = 1: frozen after init */
    {31, 20, P_095, P_025, P_001, RND, 16}, /* word boundary */
    {32, 40, P_095, P_025, P_001, RND, 17}, /* word boundary */
    {33, 50, P_095, P_025, 0, RND, 18},    /* word boundary */
    {64, 100, P_095, P_025, P_030, RND, 19}, /* two full words */
    {65, 20, P_095, P_025, HALF, RND, 20},
    {200, 30, P_095, P_025, 0, RND, 21},   /* the paper's rho = 0.075 */
    {200, 30, P_095, P_025, P_001, RND, 22},
    {200, 30, P_095, P_025, ONE, RND, 23},
    {200, 300, P_095, P_025, P_030, RND, 24}, /* high density */
    {11, 2, P_095, P_025, 0, PBC, 25},     /* pbc, smallest */
    {20, 20, P_095, P_025, 0, PBC, 26},
    {35, 50, P_095, P_025, ONE, PBC, 27},
    {60, 100, P_095, P_025, 0, PBC, 28},
    {60, 100, P_095, P_025, P_030, PBC, 29},
    {110, 200, P_095, P_025, P_001, PBC, 30},
    {200, 380, P_095, P_025, 0, PBC, 31},  /* pbc, largest */
    {200, 380, P_095, P_025, ONE, PBC, 32},
    {3, 1, P_095, P_025, 0, RND, 33},      /* sparse and tiny: every cell at an end */
    {4, 1, P_095, P_025, P_030, RND, 34},
    {5, 2, P_095, P_025, 0, RND, 35},
};
#define N_FIXED (sizeof fixed_cfgs / sizeof fixed_cfgs[0])

/* A probability for a drawn configuration: often an exact corner. */
static prob_t draw_prob(rng_t *r)
{
    switch (rng_below(r, 6)) {
    case 0: return 0;
    case 1: return ONE;
    case 2: return HALF;
    default: return (prob_t)rng_below(r, ONE + 1u);
    }
}

/* Drawn configuration k: L in 2 .. 200, densities from one particle to full
 * but one cell, every fifth one a pbc start. Fixed by the seed below. */
static void draw_cfg(unsigned k, diff_cfg_t *c)
{
    rng_t r;
    rng_seed(&r, rng_derive(0xD1FFu, k, 0));
    c->Q = draw_prob(&r);
    c->q = draw_prob(&r);
    c->f = draw_prob(&r);
    c->seed = rng_derive(0x5EEDu, k, 1);
    if (k % 5u == 4u) {
        c->init = PBC;
        c->N = (uint16_t)(2u + 2u * rng_below(&r, 190)); /* 2 .. 380, even */
        c->L = (uint16_t)((c->N + 20u) / 2u);
        return;
    }
    c->init = RND;
    c->L = (uint16_t)(2u + rng_below(&r, 199));
    switch (rng_below(&r, 3)) {
    case 0: c->N = (uint16_t)(1u + rng_below(&r, c->L / 5u + 1u)); break; /* rho < 0.1 */
    case 1: c->N = (uint16_t)(1u + rng_below(&r, c->L)); break;           /* rho < 0.5 */
    default: c->N = (uint16_t)(1u + rng_below(&r, 2u * c->L - 1u)); break; /* any */
    }
}

static void to_params(const diff_cfg_t *c, sca_params_t *p)
{
    p->L = c->L;
    p->N = c->N;
    p->Q = c->Q;
    p->q = c->q;
    p->f = c->f;
    p->seed = c->seed;
    p->init = c->init;
}

/* Where a run went wrong, printed before the failed check. */
static void where(unsigned cfg, const diff_cfg_t *c, uint64_t update, const char *what)
{
    static const char *const name[] = {" (L=", " N=", " Q=", " q=", " f="};
    const uint64_t value[] = {c->L, c->N, c->Q, c->q, c->f};
    const aj_out_t *o = ut_out();
    unsigned i;
    fmt_str(o, "  differential: config ");
    fmt_u64(o, cfg);
    for (i = 0; i < sizeof value / sizeof value[0]; i++) {
        fmt_str(o, name[i]);
        fmt_u64(o, value[i]);
    }
    fmt_str(o, c->init == PBC ? " pbc" : " random");
    fmt_str(o, ") after update ");
    fmt_u64(o, update);
    fmt_str(o, ": ");
    fmt_str(o, what);
    fmt_char(o, '\n');
}

/* Cell by cell: occupancy, pheromone, and direction where a particle is. */
static bool same_cells(const sca_t *s, const ref_t *r)
{
    int y, x;
    for (y = 0; y < 2; y++)
        for (x = 0; x < r->L; x++) {
            bool occ = lattice_get(&s->lat, LATTICE_OCC, y, x);
            if (occ != (r->occ[y][x] != 0))
                return false;
            if (lattice_get(&s->lat, LATTICE_PHE, y, x) != (r->phe[y][x] != 0))
                return false;
            if (occ && lattice_get(&s->lat, LATTICE_DIR, y, x) != (r->dir[y][x] != 0))
                return false;
        }
    return true;
}

static bool same_rng(const rng_t *a, const rng_t *b)
{
    return a->s[0] == b->s[0] && a->s[1] == b->s[1] && a->s[2] == b->s[2] && a->s[3] == b->s[3];
}

static bool same_counts(const sca_counts_t *a, const sca_counts_t *b)
{
    return a->mcs == b->mcs && a->moves == b->moves && a->flux_events == b->flux_events &&
           a->leaving_events == b->leaving_events && a->n_sum == b->n_sum &&
           a->s_sum == b->s_sum && a->cluster_sum == b->cluster_sum && a->size_sum == b->size_sum &&
           a->joining_events == b->joining_events;
}

/* The packed tracker's PBC against a full scan; its bound must cover every
 * other cluster. */
static bool same_pbc(const sca_t *s, const ref_t *r)
{
    ref_scan_t sc;
    ref_scan(r, &sc);
    if (s->pbc.pbc.count != sc.pbc.count || s->pbc.bound < sc.second)
        return false;
    return sc.pbc.count == 0 || (s->pbc.pbc.start == sc.pbc.start && s->pbc.pbc.end == sc.pbc.end);
}

static bool same_lattice_words(const lattice_t *a, const lattice_t *b)
{
    int p, y, i;
    for (p = 0; p < LATTICE_PLANES; p++)
        for (y = 0; y < 2; y++)
            for (i = 0; i < LATTICE_WORDS; i++)
                if (a->w[p][y][i] != b->w[p][y][i])
                    return false;
    return a->L == b->L;
}

static sca_t packed, packed_mcs;
static ref_t naive;

/* Run one configuration; returns the updates done, 0 after a failure. */
static uint64_t run_config(unsigned k, const diff_cfg_t *c)
{
    sca_params_t p;
    uint64_t mcs, m, u = 0;
    unsigned i;
    to_params(c, &p);
    if (sca_init(&packed, &p) != AJ_OK || sca_init(&packed_mcs, &p) != AJ_OK ||
        ref_init(&naive, &p) != AJ_OK) {
        where(k, c, 0, "init refused");
        return 0;
    }
    if (!same_cells(&packed, &naive) || !same_rng(&packed.rng, &naive.rng) ||
        !same_pbc(&packed, &naive) || packed.n_now != naive.n_now || packed.s_now != naive.s_now) {
        where(k, c, 0, "initial state differs");
        return 0;
    }
    mcs = (UPDATES_PER_CONFIG + 2u * c->L - 1u) / (2u * c->L);
    for (m = 0; m < mcs; m++) {
        cluster_census_t cen;
        for (i = 0; i < 2u * c->L; i++) {
            sca_update(&packed);
            ref_update(&naive);
            u++;
            if (!same_rng(&packed.rng, &naive.rng)) {
                where(k, c, u, "random streams diverged (a draw too many or too few)");
                return 0;
            }
            if (!same_cells(&packed, &naive)) {
                where(k, c, u, "lattices differ");
                return 0;
            }
            if (!same_pbc(&packed, &naive)) {
                where(k, c, u, "packed PBC tracker differs from a full scan");
                return 0;
            }
            if (!same_counts(&packed.c, &naive.c)) {
                where(k, c, u, "counters differ");
                return 0;
            }
        }
        /* The end of an MCS, exactly as sca_mcs does it. */
        packed.t++;
        sca_snapshot(&packed, &cen);
        packed.c.mcs++;
        packed.c.n_sum += packed.n_now;
        packed.c.s_sum += packed.s_now;
        packed.c.cluster_sum += cen.clusters;
        packed.c.size_sum += cen.size_sum;
        ref_snapshot(&naive);
        naive.t++;
        /* ... and sca_mcs itself must be that loop. */
        sca_mcs(&packed_mcs);
        if (!same_counts(&packed.c, &naive.c) || packed.n_now != naive.n_now ||
            packed.s_now != naive.s_now || !same_pbc(&packed, &naive)) {
            where(k, c, u, "snapshot differs");
            return 0;
        }
        if (!fixture_clear_from(&packed.lat, packed.lat.L)) {
            where(k, c, u, "a bit is set at a column >= L");
            return 0;
        }
        if (!same_lattice_words(&packed.lat, &packed_mcs.lat) ||
            !same_rng(&packed.rng, &packed_mcs.rng) || !same_counts(&packed.c, &packed_mcs.c) ||
            packed_mcs.t != packed.t) {
            where(k, c, u, "sca_mcs differs from 2L sca_update calls and a snapshot");
            return 0;
        }
    }
    if (ref_particles(&naive) != c->N || lattice_particles(&packed.lat) != c->N) {
        where(k, c, u, "particles not conserved");
        return 0;
    }
    return u;
}

UT_TEST(packed_engine_equals_naive_reference_after_every_update)
{
    uint64_t total = 0, u;
    unsigned k;
    diff_cfg_t c;
    for (k = 0; k < N_FIXED + N_DRAWN; k++) {
        if (k < N_FIXED)
            c = fixed_cfgs[k];
        else
            draw_cfg(k - (unsigned)N_FIXED, &c);
        u = run_config(k, &c);
        UT_CHECK(u != 0);
        total += u;
    }
    /* The contract of this test: >= 50 configurations, >= 10^6 updates. */
    UT_CHECK(N_FIXED + N_DRAWN >= 50u);
    UT_CHECK(total >= 1000000u);
}

UT_TEST(reference_counts_particles_moves_and_flux_like_the_packed_engine_on_long_runs)
{
    /* A long run (480000 updates) driven by sca_mcs and ref_mcs alone,
     * compared only at the end: the engines must still agree after stretches
     * long enough for rare events (PBC ties, splits, rejoins) to occur. */
    static const diff_cfg_t c = {40, 12, P_095, P_025, P_001, RND, 77};
    sca_params_t p;
    unsigned m;
    to_params(&c, &p);
    UT_EQ_INT(sca_init(&packed, &p), AJ_OK);
    UT_EQ_INT(ref_init(&naive, &p), AJ_OK);
    for (m = 0; m < 6000u; m++) {
        sca_mcs(&packed);
        ref_mcs(&naive);
    }
    UT_CHECK(same_cells(&packed, &naive));
    UT_CHECK(same_rng(&packed.rng, &naive.rng));
    UT_EQ(packed.c.moves, naive.c.moves);
    UT_EQ(packed.c.flux_events, naive.c.flux_events);
    UT_EQ(packed.c.leaving_events, naive.c.leaving_events);
    UT_EQ(packed.c.n_sum, naive.c.n_sum);
    UT_EQ(packed.c.s_sum, naive.c.s_sum);
    UT_EQ(packed.c.cluster_sum, naive.c.cluster_sum);
    UT_EQ(packed.c.size_sum, naive.c.size_sum);
    UT_EQ(packed.c.joining_events, naive.c.joining_events);
    UT_EQ(packed.t, naive.t);
    /* The run must have exercised the counters it compares. */
    UT_CHECK(naive.c.flux_events > 0 && naive.c.leaving_events > 0 && naive.c.cluster_sum > 0 &&
             naive.c.joining_events > 0);
}

UT_TEST(reference_refuses_what_sca_validate_refuses_and_lattices_beyond_its_size)
{
    sca_params_t p;
    sca_params_default(&p);
    p.L = 10;
    p.N = 20;
    UT_EQ_INT(ref_init(&naive, &p), AJ_ERR_N);
    p.N = 5;
    p.init = PBC;
    UT_EQ_INT(ref_init(&naive, &p), AJ_ERR_PBC_N);
    p.init = RND;
    p.L = REF_MAX_L + 1;
    if (p.L <= ANTJAM_MAX_L)
        UT_EQ_INT(ref_init(&naive, &p), AJ_ERR_L);
}

static const ut_case_t cases[] = {
    UT_CASE(packed_engine_equals_naive_reference_after_every_update),
    UT_CASE(reference_counts_particles_moves_and_flux_like_the_packed_engine_on_long_runs),
    UT_CASE(reference_refuses_what_sca_validate_refuses_and_lattices_beyond_its_size),
};
UT_SUITE(suite_differential, "differential", cases);
