/* multispin.c - MULTISPIN_SLOTS systems of the SCA updated together, one per bit. */
#include "sca/multispin.h"
#include "base/aj_err.h"
#include "sca/multispin_impl.h"
#include "sca/multispin_segment.h"
#include "sca/multispin_pick.h"

/* Segment word (multispin_segment.h) of plane k of column x - 1 + c. */
#define SEG(c, k) ((c) * LATTICE_PLANES + (k))

/* The word with slot s alone set. */
static inline multispin_word_t multispin_slot(unsigned s)
{
    multispin_word_t w = ZERO;
    MULTISPIN_LANE(w, s / MULTISPIN_LANE_BITS) = (multispin_lane_t)((multispin_lane_t)1 << (s % MULTISPIN_LANE_BITS));
    return w;
}

/* The bit streams' generator: output number ctr of lane i's stream is
 * SplitMix64's output function (Stafford's mix 13: two xor-shifts, each
 * followed by a 64 x 64 -> 64-bit product, and a last xor-shift) of the
 * Weyl sequence key_i + (ctr + 1) G: a counter-based generator, so any
 * word of it costs the same and none depends on which others were drawn.
 * Only shifts, xors, adds and low products, which a vector unit has for
 * every lane at once (a 64-bit low product is three 32 x 32 -> 64 ones),
 * so one call gives every lane's word. A 32-bit lane keeps the low 32
 * bits. */
#define MULTISPIN_GAMMA 0x9E3779B97F4A7C15u
#define MULTISPIN_M1 0xBF58476D1CE4E5B9u
#define MULTISPIN_M2 0x94D049BB133111EBu
static inline uint64_t mix1(uint64_t key, uint64_t ctr)
{
    uint64_t z = key + (ctr + 1u) * MULTISPIN_GAMMA;
    z = (z ^ (z >> 30)) * MULTISPIN_M1;
    z = (z ^ (z >> 27)) * MULTISPIN_M2;
    return z ^ (z >> 31);
}

#if MULTISPIN_LANES > 1
static inline multispin_word_t mixv(multispin_key_t key, uint64_t ctr)
{
    multispin_key_t z = key + (ctr + 1u) * MULTISPIN_GAMMA;
    z = (z ^ (z >> 30)) * MULTISPIN_M1;
    z = (z ^ (z >> 27)) * MULTISPIN_M2;
    return z ^ (z >> 31);
}
#else
#define mixv(key, ctr) ((multispin_word_t)mix1(key, ctr))
#endif

uint64_t multispin_lane_key(uint64_t seed)
{
    return rng_derive(seed, MULTISPIN_KEY_A, MULTISPIN_KEY_B);
}

uint64_t multispin_plane_bits(uint64_t key, uint64_t ctr)
{
    return mix1(key, ctr);
}

/* One plane of a draw: the slots of *und whose bit of u differs from
 * their threshold's p are settled, into *res where p has the 1. */
static inline void draw_plane(multispin_word_t u, multispin_word_t p, multispin_word_t *res,
                              multispin_word_t *und)
{
    multispin_word_t d = (u ^ p) & *und;
    *res |= d & p;
    *und &= ~d;
}

/* The slots of need whose Bernoulli draw (update i, draw k) succeeds, ctr
 * = 2 i + k: slot s uses probability khi where bit s of sel is set, klo
 * where it is clear. u < p is settled at the first plane, most significant
 * first, where a slot's bit of u differs from its threshold's (u < p where
 * p has the 1); ties to the end are u == p, a failure. The first
 * MULTISPIN_FIRST planes are compared whatever the slots (a test there
 * would depend on the draw's inputs and be mispredicted often, and a
 * mispredicted branch stops the next updates from overlapping this one);
 * the rest only while a slot is still tied, about one in 2^MULTISPIN_FIRST
 * after them. Which planes were looked at never changes a result. */
AJ_HOT_INLINE multispin_word_t multispin_draw(const multispin_t *m, uint64_t ctr, multispin_word_t need, multispin_word_t sel,
                                int khi, int klo)
{
    const multispin_word_t *hi = m->thr[khi], *lo = m->thr[klo];
    multispin_word_t nsel = ~sel;
    multispin_word_t res = need & ((m->one[khi] & sel) | (m->one[klo] & nsel));
    multispin_word_t und = need & ((m->nz[khi] & sel) | (m->nz[klo] & nsel)) & ~res;
    uint64_t base = ctr * MULTISPIN_CTR_DRAW;
    unsigned b;
    AJ_UNROLL(16)
    for (b = 0; b < MULTISPIN_FIRST; b++)
        draw_plane(mixv(m->key, base + b), (hi[b] & sel) | (lo[b] & nsel), &res, &und);
    for (; b < MULTISPIN_PLANES && multispin_any(und); b++)
        draw_plane(mixv(m->key, base + b), (hi[b] & sel) | (lo[b] & nsel), &res, &und);
    return res;
}

/* Move the small counter of moves into v_moves. */
static inline void flush_small(multispin_t *m)
{
    vfold(m->v_moves, MULTISPIN_VBITS, m->v_small, MULTISPIN_SBITS);
    m->small = 0;
}

static uint64_t vget(const multispin_word_t *v, unsigned planes, unsigned s)
{
    uint64_t n = 0;
    unsigned i;
    for (i = 0; i < planes; i++)
        n |= (uint64_t)multispin_bit(v[i], s) << i;
    return n;
}

static void fold(multispin_t *m)
{
    unsigned s, i;
    flush_small(m);
    for (s = 0; s < m->nslots; s++) {
        if (!m->N[s])
            continue;
        m->c[s].moves += vget(m->v_moves, MULTISPIN_VBITS, s);
        m->c[s].flux_events += vget(m->v_flux, MULTISPIN_VBITS, s);
    }
    for (i = 0; i < MULTISPIN_VBITS; i++)
        m->v_moves[i] = m->v_flux[i] = ZERO;
    m->pending = 0;
}

static bool slot_occ(const multispin_t *m, unsigned s, unsigned y, unsigned x)
{
    return multispin_bit(multispin_get(m, LATTICE_OCC, y, x + 1u), s) != 0;
}

static void slot_set(multispin_t *m, int plane, unsigned s, unsigned y, unsigned x)
{
    multispin_put(m, plane, y, x + 1u, multispin_get(m, plane, y, x + 1u) | multispin_slot(s));
}

/* sca_init's place_random and place_block, into slot s. */
static void place(multispin_t *m, unsigned s, const sca_params_t *p)
{
    rng_t r;
    unsigned k, c, y, x;
    if (p->init == SCA_INIT_PBC) {
        unsigned mm = p->N / 2u, x0 = (p->L - mm) / 2u, i;
        for (i = 0; i < mm; i++)
            for (y = 0; y < 2u; y++) {
                slot_set(m, LATTICE_OCC, s, y, x0 + i);
                if (i < mm / 2u)
                    slot_set(m, LATTICE_DIR, s, y, x0 + i);
            }
        return;
    }
    rng_seed(&r, p->seed);
    for (k = 0; k < p->N; k++) {
        do {
            c = rng_below(&r, m->cells);
            y = c >= p->L;
            x = y ? c - p->L : c;
        } while (slot_occ(m, s, y, x));
        slot_set(m, LATTICE_OCC, s, y, x);
        if (rng_bernoulli(&r, RNG_PROB_HALF))
            slot_set(m, LATTICE_DIR, s, y, x);
    }
}

uint64_t multispin_lane_seed(uint64_t seed, unsigned i)
{
    return i ? rng_derive(seed, MULTISPIN_LANE_A, i) : seed;
}

int multispin_init(multispin_t *m, uint16_t L, uint64_t seed, const sca_params_t *p, unsigned nslots)
{
    uint64_t seeds[MULTISPIN_LANES];
    const sca_params_t *lp[MULTISPIN_LANES];
    unsigned ns[MULTISPIN_LANES], i;
    if (nslots < 1 || nslots > MULTISPIN_SLOTS)
        return AJ_ERR_ARG;
    for (i = 0; i < MULTISPIN_LANES; i++) {
        unsigned first = i * MULTISPIN_LANE_BITS;
        seeds[i] = multispin_lane_seed(seed, i);
        lp[i] = p + (first < nslots ? first : 0u);
        ns[i] = first >= nslots ? 0u : nslots - first < MULTISPIN_LANE_BITS ? nslots - first : MULTISPIN_LANE_BITS;
    }
    return multispin_init_lanes(m, L, seeds, lp, ns);
}

/* Clear everything a word holds but its slots. */
static void clear(multispin_t *m, uint16_t L)
{
    unsigned s, k, b, y, x;
    m->L = L;
    m->cells = (uint16_t)(2u * L);
    m->cell_mask = (uint16_t)rng_mask_for(m->cells);
    m->used = ZERO;
    for (k = 0; k < LATTICE_PLANES; k++)
        for (y = 0; y < 2u; y++)
            for (x = 0; x < L + 2u; x++)
                multispin_put(m, (int)k, y, x, ZERO);
    for (y = 0; y < 2u; y++) {
        multispin_put(m, LATTICE_OCC, y, 0, ONES);
        multispin_put(m, LATTICE_OCC, y, L + 1u, ONES);
    }
    for (k = 0; k < MULTISPIN_PROBS; k++) {
        m->one[k] = m->nz[k] = ZERO;
        for (b = 0; b < MULTISPIN_PLANES; b++)
            m->thr[k][b] = ZERO;
    }
    for (b = 0; b < MULTISPIN_VBITS; b++)
        m->v_moves[b] = m->v_flux[b] = ZERO;
    for (b = 0; b < MULTISPIN_SBITS; b++)
        m->v_small[b] = ZERO;
    m->pending = 0;
    m->small = 0;
    m->n_most = 0;
    for (s = 0; s < MULTISPIN_SLOTS; s++) {
        sca_counts_zero(&m->c[s]);
        m->N[s] = 0;
        m->n_now[s] = 0;
    }
}

/* Slot s runs *p. */
static void slot_start(multispin_t *m, unsigned s, const sca_params_t *p)
{
    prob_t pr[MULTISPIN_PROBS];
    unsigned k, b;
    m->used |= multispin_slot(s);
    pr[MULTISPIN_Q] = p->Q;
    pr[MULTISPIN_QB] = p->q;
    pr[MULTISPIN_F] = p->f;
    for (k = 0; k < MULTISPIN_PROBS; k++) {
        if (pr[k] >= RNG_PROB_ONE)
            m->one[k] |= multispin_slot(s);
        else if (pr[k])
            m->nz[k] |= multispin_slot(s);
        if (pr[k] < RNG_PROB_ONE)
            for (b = 0; b < MULTISPIN_PLANES; b++)
                if ((pr[k] >> (30u - b)) & 1u)
                    m->thr[k][b] |= multispin_slot(s);
    }
    m->N[s] = p->N;
    if (p->N > m->n_most)
        m->n_most = p->N;
    place(m, s, p);
}

int multispin_init_lanes(multispin_t *m, uint16_t L, const uint64_t *seed, const sca_params_t *const *p,
                         const unsigned *ns)
{
    unsigned i, j, any = 0;
    if (L < 2 || L > ANTJAM_MAX_L)
        return AJ_ERR_L;
    for (i = 0; i < MULTISPIN_LANES; i++) {
        if (ns[i] > MULTISPIN_LANE_BITS)
            return AJ_ERR_ARG;
        any |= ns[i];
        for (j = 0; j < ns[i]; j++) {
            int err = sca_validate(&p[i][j]);
            if (err)
                return err;
            if (p[i][j].L != L)
                return AJ_ERR_L;
        }
    }
    if (!any)
        return AJ_ERR_ARG;
    clear(m, L);
    m->nslots = 0;
    for (i = 0; i < MULTISPIN_LANES; i++) {
        /* a lane without a slot runs on a seed of 0, its words empty */
        uint64_t sd = ns[i] ? seed[i] : 0u;
        for (j = 0; j < ns[i]; j++)
            slot_start(m, i * MULTISPIN_LANE_BITS + j, &p[i][j]);
        if (ns[i])
            m->nslots = (uint16_t)(i * MULTISPIN_LANE_BITS + ns[i]);
#if MULTISPIN_LANES > 1
        {
            rng_t r;
            unsigned k;
            rng_seed(&r, sd);
            for (k = 0; k < 4u; k++)
                m->pickv[k][i] = r.s[k];
        }
#else
        rng_seed(&m->pick[i], sd);
#endif
#if MULTISPIN_LANES > 1
        m->key[i] = multispin_lane_key(sd);
#else
        m->key = multispin_lane_key(sd);
#endif
    }
    m->upd = 0;
    m->t = 0;
    /* n_now of the initial lattices: a census, its counts dropped. */
    multispin_census(m);
    for (i = 0; i < MULTISPIN_SLOTS; i++)
        sca_counts_zero(&m->c[i]);
    return AJ_OK;
}

/* Step 2's candidate order for the slots in mask m: of the free masks c1 ..
 * c5, in priority order, t[i] gets the slots whose first free candidate is
 * the i-th. */
static inline void first_free(multispin_word_t m, multispin_word_t c1, multispin_word_t c2, multispin_word_t c3, multispin_word_t c4,
                              multispin_word_t c5, multispin_word_t t[5])
{
    t[0] = m & c1;
    m &= (multispin_word_t)~c1;
    t[1] = m & c2;
    m &= (multispin_word_t)~c2;
    t[2] = m & c3;
    m &= (multispin_word_t)~c3;
    t[3] = m & c4;
    m &= (multispin_word_t)~c4;
    t[4] = m & c5;
}

#if MULTISPIN_LANES == 1
/* The words of one plane of a cell and its row's two neighbours: the
 * cell's at word offset o (multispin_t's w as an array of words, plane k's
 * at k MULTISPIN_PLANE_WORDS), its left neighbour the word before, its
 * right one the word after. */
#define MULTISPIN_PLANE_WORDS (2u * MULTISPIN_COLS)

static inline multispin_word_t gather(const multispin_word_t *w, unsigned o, int dx)
{
    return w[(int)o + dx];
}

static inline void scatter(multispin_word_t *w, unsigned o, int dx, multispin_word_t v)
{
    w[(int)o + dx] = v;
}
#endif

/* One elementary update of every lane, each at the cell its own pick
 * stream gives: the words of the cell and its five neighbours, gathered
 * (with several lanes, the two rows' segments of multispin_segment.h; the
 * six cells are distinct, so all are read first and written back last),
 * then steps 2-4 on all slots at once as if every lane were at one cell;
 * what depends on the column (the reversal at either end, the flux
 * through column 0) is a mask of the lanes. */
void multispin_update(multispin_t *m)
{
#if MULTISPIN_LANES > 1
    multispin_lane_t *by[MULTISPIN_LANES], *bz[MULTISPIN_LANES];
    multispin_word_t sy[MULTISPIN_SEG], sz[MULTISPIN_SEG];
#else
    multispin_word_t *const W = &m->w[0][0][0];
    multispin_word_t *const Wo = W + LATTICE_OCC * MULTISPIN_PLANE_WORDS;
    multispin_word_t *const Wd = W + LATTICE_DIR * MULTISPIN_PLANE_WORDS;
    multispin_word_t *const Wp = W + LATTICE_PHE * MULTISPIN_PLANE_WORDS;
    unsigned oy, oz;
#endif
    /* the lanes at padded column 1, 2, L - 1 and L */
    multispin_word_t x1, x2, xl1, xl;
    uint64_t ctr = m->upd * 2u;
    multispin_word_t o, dr, R, Lf, a, b, sd, e, g;
    multispin_word_t oym, oyp, ozm, oz0, ozp, dym, dyp, dzm, dz0, dzp, pym, py0, pyp, pzm, pz0, pzp;
    multispin_word_t r[5], l[5];
    multispin_word_t tf, tdf, ts, tdb, tb, ph, mv, fl, need, gone;
#if MULTISPIN_LANES > 1
    pick_cells(m, by, bz, &x1, &x2, &xl1, &xl);
    multispin_seg_load((const multispin_lane_t *const *)by, sy);
    multispin_seg_load((const multispin_lane_t *const *)bz, sz);
    oym = sy[SEG(0, LATTICE_OCC)], o = sy[SEG(1, LATTICE_OCC)], oyp = sy[SEG(2, LATTICE_OCC)];
    dym = sy[SEG(0, LATTICE_DIR)], dr = sy[SEG(1, LATTICE_DIR)], dyp = sy[SEG(2, LATTICE_DIR)];
    pym = sy[SEG(0, LATTICE_PHE)], py0 = sy[SEG(1, LATTICE_PHE)], pyp = sy[SEG(2, LATTICE_PHE)];
    ozm = sz[SEG(0, LATTICE_OCC)], oz0 = sz[SEG(1, LATTICE_OCC)], ozp = sz[SEG(2, LATTICE_OCC)];
    dzm = sz[SEG(0, LATTICE_DIR)], dz0 = sz[SEG(1, LATTICE_DIR)], dzp = sz[SEG(2, LATTICE_DIR)];
    pzm = sz[SEG(0, LATTICE_PHE)], pz0 = sz[SEG(1, LATTICE_PHE)], pzp = sz[SEG(2, LATTICE_PHE)];
#else
    pick_cells(m, &oy, &oz, &x1, &x2, &xl1, &xl);
    o = gather(Wo, oy, 0);
    oym = gather(Wo, oy, -1), oyp = gather(Wo, oy, 1);
    ozm = gather(Wo, oz, -1), oz0 = gather(Wo, oz, 0), ozp = gather(Wo, oz, 1);
    dr = gather(Wd, oy, 0);
    dym = gather(Wd, oy, -1), dyp = gather(Wd, oy, 1);
    dzm = gather(Wd, oz, -1), dz0 = gather(Wd, oz, 0), dzp = gather(Wd, oz, 1);
    pym = gather(Wp, oy, -1), py0 = gather(Wp, oy, 0), pyp = gather(Wp, oy, 1);
    pzm = gather(Wp, oz, -1), pz0 = gather(Wp, oz, 0), pzp = gather(Wp, oz, 1);
#endif
    /* No branch on the lattice's words anywhere below: an empty mask
     * changes nothing, and the branches would be mispredicted. */
    R = o & dr;
    Lf = o & (multispin_word_t)~dr;
    /* The five neighbours' free masks. */
    a = (multispin_word_t)~oyp;
    b = (multispin_word_t)~ozp;
    sd = (multispin_word_t)~oz0;
    e = (multispin_word_t)~ozm;
    g = (multispin_word_t)~oym;
    /* Rightward: (y,x+1) (z,x+1) (z,x) (z,x-1) (y,x-1). */
    first_free(R, a, b, sd, e, g, r);
    /* Leftward: (y,x-1) (z,x-1) (z,x) (z,x+1) (y,x+1). */
    first_free(Lf, g, e, sd, b, a, l);
    tf = r[0] | l[4];  /* (y, x+1) */
    tdf = r[1] | l[3]; /* (z, x+1) */
    ts = r[2] | l[2];  /* (z, x) */
    tdb = r[3] | l[1]; /* (z, x-1) */
    tb = r[4] | l[0];  /* (y, x-1) */
    ph = (tf & pyp) | (tdf & pzp) | (ts & pz0) | (tdb & pzm) | (tb & pym);
    mv = multispin_draw(m, ctr, tf | tdf | ts | tdb | tb, ph, MULTISPIN_Q, MULTISPIN_QB);
    {
        /* the direction after arriving: reversed at either end (padded
         * column L leftward, column 1 rightward); an empty cell's
         * direction bit is 0 already */
        multispin_word_t dn = dr & (multispin_word_t)~xl1;
        multispin_word_t d = (dr & (multispin_word_t)~xl) | x1;
        multispin_word_t db = dr | x2;
        multispin_word_t mf = tf & mv, mdf = tdf & mv, ms = ts & mv, mdb = tdb & mv, mb = tb & mv;
        oyp |= mf, pyp |= mf, dyp |= mf & dn;
        ozp |= mdf, pzp |= mdf, dzp |= mdf & dn;
        oz0 |= ms, pz0 |= ms, dz0 |= ms & d;
        ozm |= mdb, pzm |= mdb, dzm |= mdb & db;
        oym |= mb, pym |= mb, dym |= mb & db;
    }
    /* Flux events: leftward movers that arrived in column 0 (padded 1). */
    fl = ((x2 & (tb | tdb)) | (x1 & ts)) & mv & (multispin_word_t)~dr;
    o &= (multispin_word_t)~mv;
    dr &= (multispin_word_t)~mv;
    vinc(m->v_small, MULTISPIN_SBITS, mv);
    if (++m->small == ((uint32_t)1 << MULTISPIN_SBITS) - 1u)
        flush_small(m);
    if (multispin_any(fl)) /* rare: only at the ends */
        vinc(m->v_flux, MULTISPIN_VBITS, fl);
    /* Step 4: the slots where c is empty now and holds pheromone. */
    need = (multispin_word_t)~o & py0 & m->nz[MULTISPIN_F];
    gone = m->one[MULTISPIN_F] & (multispin_word_t)~o;
    /* A word with no slot at 0 < f < 1 draws nothing here: a branch on the
     * word's parameters, the same at every update. The draws are counted by
     * update, not taken from a stream, so leaving them out changes no other
     * draw. */
    if (multispin_any(m->nz[MULTISPIN_F]))
        gone |= multispin_draw(m, ctr + 1u, need, ONES, MULTISPIN_F, MULTISPIN_F);
    py0 &= (multispin_word_t)~gone;
#if MULTISPIN_LANES > 1
    sy[SEG(0, LATTICE_OCC)] = oym, sy[SEG(1, LATTICE_OCC)] = o, sy[SEG(2, LATTICE_OCC)] = oyp;
    sy[SEG(0, LATTICE_DIR)] = dym, sy[SEG(1, LATTICE_DIR)] = dr, sy[SEG(2, LATTICE_DIR)] = dyp;
    sy[SEG(0, LATTICE_PHE)] = pym, sy[SEG(1, LATTICE_PHE)] = py0, sy[SEG(2, LATTICE_PHE)] = pyp;
    sz[SEG(0, LATTICE_OCC)] = ozm, sz[SEG(1, LATTICE_OCC)] = oz0, sz[SEG(2, LATTICE_OCC)] = ozp;
    sz[SEG(0, LATTICE_DIR)] = dzm, sz[SEG(1, LATTICE_DIR)] = dz0, sz[SEG(2, LATTICE_DIR)] = dzp;
    sz[SEG(0, LATTICE_PHE)] = pzm, sz[SEG(1, LATTICE_PHE)] = pz0, sz[SEG(2, LATTICE_PHE)] = pzp;
    multispin_seg_store(by, sy);
    multispin_seg_store(bz, sz);
#else
    scatter(Wo, oy, 0, o);
    scatter(Wo, oy, -1, oym), scatter(Wo, oy, 1, oyp);
    scatter(Wo, oz, -1, ozm), scatter(Wo, oz, 0, oz0), scatter(Wo, oz, 1, ozp);
    scatter(Wd, oy, 0, dr);
    scatter(Wd, oy, -1, dym), scatter(Wd, oy, 1, dyp);
    scatter(Wd, oz, -1, dzm), scatter(Wd, oz, 0, dz0), scatter(Wd, oz, 1, dzp);
    scatter(Wp, oy, -1, pym), scatter(Wp, oy, 0, py0), scatter(Wp, oy, 1, pyp);
    scatter(Wp, oz, -1, pzm), scatter(Wp, oz, 0, pz0), scatter(Wp, oz, 1, pzp);
#endif
    m->upd++;
    if (++m->pending == ((uint32_t)1 << MULTISPIN_VBITS) - 1u)
        fold(m);
}

void multispin_mcs(multispin_t *m)
{
    unsigned k;
    for (k = 0; k < m->cells; k++)
        multispin_update(m);
    m->t++;
    multispin_census(m);
}

void multispin_counts(const multispin_t *m, unsigned s, sca_counts_t *out)
{
    sca_counts_copy(out, &m->c[s]);
    out->moves += vget(m->v_moves, MULTISPIN_VBITS, s) + vget(m->v_small, MULTISPIN_SBITS, s);
    out->flux_events += vget(m->v_flux, MULTISPIN_VBITS, s);
}

void multispin_reset_counts(multispin_t *m)
{
    unsigned s;
    fold(m);
    for (s = 0; s < MULTISPIN_SLOTS; s++)
        sca_counts_zero(&m->c[s]);
}

void multispin_lattice(const multispin_t *m, unsigned s, lattice_t *out)
{
    unsigned y, x;
    lattice_clear(out, m->L);
    for (y = 0; y < 2u; y++)
        for (x = 0; x < m->L; x++) {
            if (slot_occ(m, s, y, x)) {
                lattice_set(out, LATTICE_OCC, (int)y, (int)x);
                if (multispin_bit(multispin_get(m, LATTICE_DIR, y, x + 1u), s))
                    lattice_set(out, LATTICE_DIR, (int)y, (int)x);
            }
            if (multispin_bit(multispin_get(m, LATTICE_PHE, y, x + 1u), s))
                lattice_set(out, LATTICE_PHE, (int)y, (int)x);
        }
}
