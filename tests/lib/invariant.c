/* invariant.c - the rules of invariant.h, checked from scratch. */
#include "invariant.h"
#include "sca/cluster.h"

/* Words of a plane that hold columns 0 .. L-1, and the last one's mask. */
static unsigned used_words(uint16_t L, lattice_word_t *last)
{
    unsigned nw = ((unsigned)L + LATTICE_WBITS - 1u) / LATTICE_WBITS, r = L % LATTICE_WBITS;
    *last = r ? (lattice_word_t)(((lattice_word_t)1 << r) - 1u) : (lattice_word_t)~(lattice_word_t)0;
    return nw;
}

const char *inv_lattice(const inv_t *iv, const lattice_t *lat)
{
    lattice_word_t last;
    unsigned nw = used_words(lat->L, &last), n = 0, p, y, i;
    for (p = 0; p < LATTICE_PLANES; p++)
        for (y = 0; y < 2u; y++)
            for (i = 0; i < LATTICE_WORDS; i++) {
                lattice_word_t keep = i + 1u < nw ? (lattice_word_t)~(lattice_word_t)0 : i + 1u == nw ? last : 0;
                if (lat->w[p][y][i] & (lattice_word_t)~keep)
                    return "a bit is set beyond column L - 1";
            }
    for (y = 0; y < 2u; y++)
        for (i = 0; i < nw; i++) {
            lattice_word_t occ = lat->w[LATTICE_OCC][y][i], dir = lat->w[LATTICE_DIR][y][i];
            lattice_word_t phe = lat->w[LATTICE_PHE][y][i];
            n += lattice_popcount(occ);
            if (dir & (lattice_word_t)~occ)
                return "a direction bit where there is no particle";
            if ((occ & (lattice_word_t)~phe) & (lattice_word_t)~iv->bare0.w[LATTICE_OCC][y][i])
                return "a particle that has moved stands on no pheromone";
            if (iv->f_one && (phe & (lattice_word_t)~occ))
                return "pheromone on an empty cell with f = 1";
        }
    if (n != iv->N)
        return "the particle count is not N";
    return NULL;
}

const char *inv_start(inv_t *iv, const lattice_t *lat, uint16_t N, prob_t f, const sca_counts_t *c,
                      uint64_t t)
{
    unsigned y, i;
    lattice_clear(&iv->bare0, lat->L);
    for (y = 0; y < 2u; y++)
        for (i = 0; i < LATTICE_WORDS; i++)
            iv->bare0.w[LATTICE_OCC][y][i] =
                (lattice_word_t)(lat->w[LATTICE_OCC][y][i] & (lattice_word_t)~lat->w[LATTICE_PHE][y][i]);
    iv->N = N;
    iv->f_one = f >= RNG_PROB_ONE;
    iv->t_prev = t;
    sca_counts_copy(&iv->prev, c);
    return inv_lattice(iv, lat);
}

const char *inv_step(inv_t *iv, const lattice_t *lat, const sca_counts_t *c, uint64_t t)
{
    const sca_counts_t *p = &iv->prev;
    const char *err = inv_lattice(iv, lat);
    unsigned y, i;
    if (err)
        return err;
    if (t != iv->t_prev + 1u || c->mcs != p->mcs + 1u)
        return "not exactly one MCS more";
    if (c->moves < p->moves || c->flux_events < p->flux_events ||
        c->leaving_events < p->leaving_events || c->n_sum < p->n_sum || c->s_sum < p->s_sum
#ifndef ANTJAM_NO_RECORD
        || c->cluster_sum < p->cluster_sum || c->size_sum < p->size_sum ||
        c->joining_events < p->joining_events
#endif
    )
        return "a counter went down";
    if (c->flux_events - p->flux_events > c->moves - p->moves ||
        c->leaving_events - p->leaving_events > c->moves - p->moves)
        return "more flux or leaving events than moves";
#ifndef ANTJAM_NO_RECORD
    if (c->joining_events - p->joining_events + c->leaving_events - p->leaving_events >
        c->moves - p->moves)
        return "more joining and leaving events than moves";
#endif
    if (c->n_sum - p->n_sum > iv->N)
        return "n(t) above N";
    /* A particle found on pheromone stays on it until it moves, so the bare
     * particles can only become fewer. */
    for (y = 0; y < 2u; y++)
        for (i = 0; i < LATTICE_WORDS; i++)
            iv->bare0.w[LATTICE_OCC][y][i] &=
                (lattice_word_t)(lat->w[LATTICE_OCC][y][i] & (lattice_word_t)~lat->w[LATTICE_PHE][y][i]);
    iv->t_prev = t;
    sca_counts_copy(&iv->prev, c);
    return NULL;
}

const char *inv_sca_snapshot(const sca_t *s)
{
    cluster_census_t cen;
    uint32_t sn;
    cluster_census(&s->lat, &cen);
    sn = cen.clusters
             ? (((uint32_t)cen.size_sum << SCA_S_FRAC_BITS) + cen.clusters / 2u) / cen.clusters
             : 0;
    if (s->n_now != cen.pbc.count || s->s_now != sn)
        return "n(t) or S(t) differs from a full scan";
    return NULL;
}

const char *inv_sca_tracker(const sca_t *s)
{
    cluster_census_t cen;
    cluster_census(&s->lat, &cen);
    if (s->pbc.pbc.count != cen.pbc.count || (cen.pbc.count && (s->pbc.pbc.start != cen.pbc.start ||
                                                                s->pbc.pbc.end != cen.pbc.end)))
        return "the PBC tracker differs from a full scan";
    if (s->pbc.bound < cen.second)
        return "the PBC tracker's bound is below the second cluster";
#if LATTICE_WBITS == 64
    {
        unsigned y, x, i, L = s->p.L, nw = (L + 63u) / 64u;
        bool fresh = true;
        for (y = 0; y < 2u; y++)
            for (i = 0; i < nw; i++)
                fresh &= s->seen[0][y][i] == s->lat.w[LATTICE_OCC][y][i] &&
                         s->seen[1][y][i] == s->lat.w[LATTICE_PHE][y][i];
        for (y = 0; fresh && y < 2u; y++)
            for (x = 0; x < L; x++) {
                unsigned b = s->cell_byte[y * L + x];
                bool occ = lattice_get(&s->lat, LATTICE_OCC, (int)y, (int)x);
                bool phe = lattice_get(&s->lat, LATTICE_PHE, (int)y, (int)x);
                if ((b & 1u) != occ || ((b >> 1) & 1u) != phe)
                    return "a cell's byte differs from the lattice";
                if (s->cell_act) {
                    int ty, tx;
                    bool act = occ ? sca_target(s, (int)y, (int)x, &ty, &tx) : phe && s->p.f;
                    if (((b >> 2) & 1u) != act)
                        return "a cell's can-act bit differs from the rules";
                }
            }
    }
#endif
    return NULL;
}

#ifndef ANTJAM_NO_RFREE
/* The class a cell belongs in, straight from step 2 and step 4. */
static int recount(const rfree_t *r, int y, int x)
{
    int ty, tx;
    if (lattice_get(&r->s.lat, LATTICE_OCC, y, x)) {
        if (!sca_target(&r->s, y, x, &ty, &tx))
            return RFREE_NONE;
        return lattice_get(&r->s.lat, LATTICE_PHE, ty, tx) ? RFREE_Q : RFREE_QB;
    }
    return r->s.p.f && lattice_get(&r->s.lat, LATTICE_PHE, y, x) ? RFREE_F : RFREE_NONE;
}

/* The j-th member of class k, as rfree.h lays the classes out. */
static unsigned member(const rfree_t *r, int k, unsigned j)
{
    if (k == RFREE_Q)
        return r->part[j];
    if (k == RFREE_QB)
        return r->part[r->s.cells - 1u - j];
    return r->empty[j];
}

const char *inv_rfree_classes(const rfree_t *r)
{
    unsigned count[RFREE_CLASSES] = {0, 0, 0}, j;
    int y, x, k;
    if (r->sweeping)
        return NULL;
    for (y = 0; y < 2; y++)
        for (x = 0; x < (int)r->s.p.L; x++) {
            int want = recount(r, y, x);
            if (rfree_class_of(r, y, x) != want)
                return "a cell's class differs from a recount";
            if (want != RFREE_NONE)
                count[want]++;
        }
    for (k = 0; k < RFREE_CLASSES; k++) {
        if (r->n[k] != count[k])
            return "a class's size differs from a recount";
        for (j = 0; j < r->n[k]; j++) {
            unsigned c = member(r, k, j);
            int cy = c >= r->s.p.L, cx = (int)c - (cy ? r->s.p.L : 0);
            if (c >= r->s.cells || r->pos[c] != j || rfree_class_of(r, cy, cx) != k)
                return "a member list disagrees with the class planes";
        }
    }
    return NULL;
}
#endif
