/* chain_runs.c - the exact-chain suites' configurations and one engine run
 * on one of them (chain_runs.h). */
#include "chain_runs.h"
#include "fixture.h"
#include "ref_engine.h"
#include "sca/rfree.h"

#define ONE RNG_PROB_ONE
#define HALF RNG_PROB_HALF

/* ---- The configurations ---- */

const chain_cfg_t chain_cfgs[] = {
    /* The initial condition alone. */
    {3, 3, P_095, P_025, P_030, 0, 0, 40000},
    /* L = 2: one particle, half full, N = 2L - 1; k across MCS boundaries. */
    {2, 1, P_095, P_025, P_030, 0, 9, 60000},
    {2, 2, P_095, P_025, P_030, 0, 5, 100000},
    {2, 2, P_095, P_025, 0, 0, 6, 100000},
    {2, 3, P_095, P_025, ONE, 0, 9, 100000},
    /* L = 3, the three f, from `random`. */
    {3, 2, P_095, P_025, P_030, 0, 7, 150000},
    {3, 3, P_095, P_025, 0, 0, 13, 150000},
    {3, 3, P_095, P_025, ONE, 0, 8, 150000},
    {3, 5, P_095, P_025, P_030, 0, 7, 150000},
    /* Fixed states with pheromone: all three classes present at once. */
    {3, 4, P_095, P_025, P_030, "r.L" "*lR", 3, 100000},
    {3, 3, P_095, P_025, P_030, "*R*" "l.L", 14, 150000},
    {2, 2, P_095, P_025, ONE, "R*" "*l", 5, 100000},
    /* Corners: moves only onto pheromone (q = 0), only off it (Q = 0),
     * every move certain, Q = q, and a frozen lattice (q = 0, f = 1). */
    {3, 3, ONE, 0, HALF, "r*L" ".l*", 8, 100000},
    {3, 3, 0, ONE, P_030, "R.*" "l*r", 8, 100000},
    {3, 3, ONE, ONE, HALF, 0, 7, 100000},
    {3, 2, P_025, P_025, P_030, "*r." "L.*", 9, 100000},
    {2, 2, ONE, 0, ONE, 0, 6, 20000},
    /* L = 4: clusters split, so leaving events happen. */
    {4, 2, P_095, P_025, P_030, 0, 9, 100000},
    {4, 3, P_095, P_025, ONE, 0, 10, 100000},
    {4, 3, P_095, P_025, P_030, "R.r*" "L..*", 6, 100000},
};
/* Fails to compile when CHAIN_N_CFGS is not the count. */
typedef char chain_cfgs_counted_[sizeof chain_cfgs / sizeof chain_cfgs[0] == CHAIN_N_CFGS ? 1
                                                                                  : -1];

/* ---- The engines ---- */

static sca_t seq;
static ref_t ref;
static rfree_t rf;

static void params_of(const chain_cfg_t *g, uint64_t seed, sca_params_t *p)
{
    sca_params_default(p);
    p->L = g->L;
    p->N = g->N;
    p->Q = g->Q;
    p->q = g->q;
    p->f = g->f;
    p->seed = seed;
    p->init = SCA_INIT_RANDOM;
}

/* Write t into a packed lattice. */
static void to_lattice(lattice_t *lat, const ch_state_t *t)
{
    int c;
    lattice_clear(lat, (uint16_t)t->L);
    for (c = 0; c < t->cells; c++) {
        int y = c / t->L, x = c % t->L;
        if (t->occ[c])
            lattice_set(lat, LATTICE_OCC, y, x);
        if (t->right[c])
            lattice_set(lat, LATTICE_DIR, y, x);
        if (t->phe[c])
            lattice_set(lat, LATTICE_PHE, y, x);
    }
}

static uint32_t from_lattice(const lattice_t *lat, int L)
{
    ch_state_t t;
    int c;
    t.L = L;
    t.cells = 2 * L;
    for (c = 0; c < t.cells; c++) {
        int y = c / L, x = c % L;
        t.occ[c] = lattice_get(lat, LATTICE_OCC, y, x);
        t.right[c] = t.occ[c] && lattice_get(lat, LATTICE_DIR, y, x);
        t.phe[c] = lattice_get(lat, LATTICE_PHE, y, x);
    }
    return ch_index_of(&t);
}

static uint32_t from_ref(const ref_t *r)
{
    ch_state_t t;
    int c;
    t.L = r->L;
    t.cells = 2 * r->L;
    for (c = 0; c < t.cells; c++) {
        int y = c / r->L, x = c % r->L;
        t.occ[c] = r->occ[y][x];
        t.right[c] = r->occ[y][x] && r->dir[y][x];
        t.phe[c] = r->phe[y][x];
    }
    return ch_index_of(&t);
}

static void copy_counts(sca_counts_t *d, const sca_counts_t *s)
{
    sca_counts_copy(d, s);
}

/* One run of engine w from a fresh seed: the start (the engine's own
 * `random` placement, or the fixed state written in), then k updates. */
void chain_run_once(which_t w, const chain_cfg_t *g, const ch_state_t *start, path_t path,
                    uint64_t seed, result_t *out)
{
    sca_params_t p;
    unsigned cells = 2u * g->L, mcs = path == BY_MCS ? g->k / cells : 0;
    unsigned rest = g->k - mcs * cells, i;
    params_of(g, seed, &p);
    switch (w) {
    case CHAIN_SEQ:
        (void)sca_init(&seq, &p);
        if (start) {
            to_lattice(&seq.lat, start);
            cluster_pbc_rescan(&seq.lat, &seq.pbc);
        }
        for (i = 0; i < mcs; i++)
            sca_mcs(&seq);
        for (i = 0; i < rest; i++)
            sca_update(&seq);
        out->state = from_lattice(&seq.lat, g->L);
        copy_counts(&out->c, &seq.c);
        break;
    case CHAIN_REF: {
        int y, x;
        (void)ref_init(&ref, &p);
        if (start)
            for (y = 0; y < 2; y++)
                for (x = 0; x < g->L; x++) {
                    int c = y * g->L + x;
                    ref.occ[y][x] = start->occ[c];
                    ref.dir[y][x] = start->occ[c] && start->right[c];
                    ref.phe[y][x] = start->phe[c];
                }
        for (i = 0; i < mcs; i++)
            ref_mcs(&ref);
        for (i = 0; i < rest; i++)
            ref_update(&ref);
        out->state = from_ref(&ref);
        copy_counts(&out->c, &ref.c);
        break;
    }
    case CHAIN_RFREE:
    case CHAIN_RFREE_FLIP:
    case CHAIN_RFREE_AUTO:
        (void)rfree_init(&rf, &p);
        if (start) {
            to_lattice(&rf.s.lat, start);
            cluster_pbc_rescan(&rf.s.lat, &rf.s.pbc);
            rfree_rebuild(&rf);
        }
        rfree_set_policy(&rf, w == CHAIN_RFREE ? RFREE_EVENTS_ONLY : w == CHAIN_RFREE_FLIP ? RFREE_FLIP : RFREE_AUTO);
        for (i = 0; i < mcs; i++)
            rfree_mcs(&rf);
        if (path == BY_PIECES) {
            unsigned piece = 1;
            while (rest) {
                unsigned now = piece < rest ? piece : rest;
                rfree_updates(&rf, now);
                rest -= now;
                piece++;
            }
        } else {
            rfree_updates(&rf, rest);
        }
        out->state = from_lattice(&rf.s.lat, g->L);
        copy_counts(&out->c, &rf.s.c);
        break;
    }
}
