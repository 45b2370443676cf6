/* multispin.c - MULTISPIN_SLOTS systems of the SCA updated together, one per bit. */
#include "sca/multispin.h"
#include "base/aj_err.h"
#include "reduced/fx.h"
#include "sca/multispin_impl.h"

/* The word with slot s alone set. */
static inline multispin_word_t multispin_slot(unsigned s)
{
    multispin_word_t w = ZERO;
    MULTISPIN_LANE(w, s / MULTISPIN_LANE_BITS) = (multispin_lane_t)((multispin_lane_t)1 << (s % MULTISPIN_LANE_BITS));
    return w;
}

/* Index of the lowest set bit of m (m != 0). */
#if MULTISPIN_LANE_BITS == 64
#define multispin_ctz(m) aj_ctz64(m)
#else
#define multispin_ctz(m) aj_ctz32(m)
#endif

/* Output number ctr of a wyrand stream whose state starts at key: the state
 * after ctr + 1 steps of its Weyl sequence, key + (ctr + 1) W, folded by one
 * 64 x 64 -> 128-bit product (the high and low halves xored). A
 * counter-based generator, so any word of it costs the same and none
 * depends on which others were drawn. */
static inline uint64_t multispin_mix(uint64_t key, uint64_t ctr)
{
    uint64_t z = key + (ctr + 1u) * 0xA0761D6478BD642Fu;
    fx_u128_t p;
    fx_umul128(z, z ^ 0xE7037ED1A0B428DBu, &p);
    return p.hi ^ p.lo;
}

/* The slots of need whose Bernoulli draw (update i, draw k) succeeds, ctr
 * = 2 i + k: slot s uses probability khi where bit s of sel is set, klo
 * where it is clear. u < p is settled at the first of the MULTISPIN_SHARED shared
 * planes where a slot's bit of u differs from its threshold's (u < p where
 * p has the 1); a slot still tied after them compares the rest of u, its
 * own word of the stream, with the rest of p as integers (ties to the end
 * are u == p, a failure). */
AJ_HOT_INLINE multispin_word_t multispin_draw(const multispin_t *m, uint64_t ctr, multispin_word_t need, multispin_word_t sel,
                                int khi, int klo)
{
    const multispin_word_t *hi = m->thr[khi], *lo = m->thr[klo];
    multispin_word_t nsel = ~sel;
    multispin_word_t res = need & ((m->one[khi] & sel) | (m->one[klo] & nsel));
    multispin_word_t und = need & ((m->nz[khi] & sel) | (m->nz[klo] & nsel)) & ~res;
    uint64_t base = ctr * MULTISPIN_CTR_DRAW;
    unsigned b, i;
    /* All shared planes, whatever und: a test here would depend on the
     * draw's inputs and be mispredicted often, and a mispredicted branch
     * stops the next updates from overlapping this one. */
    AJ_UNROLL(16)
    for (b = 0; b < MULTISPIN_SHARED; b++) {
        multispin_word_t u, p, d;
        for (i = 0; i < MULTISPIN_LANES; i++)
            MULTISPIN_LANE(u, i) = (multispin_lane_t)multispin_mix(m->key[i], base + b);
        p = (hi[b] & sel) | (lo[b] & nsel);
        d = (u ^ p) & und;
        res |= d & p;
        und &= ~d;
    }
    if (multispin_any(und))
        for (i = 0; i < MULTISPIN_LANES; i++) {
            multispin_lane_t ul = MULTISPIN_LANE(und, i);
            while (ul) {
                unsigned j = (unsigned)multispin_ctz(ul), s = i * MULTISPIN_LANE_BITS + j;
                multispin_lane_t bit = (multispin_lane_t)((multispin_lane_t)1 << j);
                uint32_t p = ((MULTISPIN_LANE(sel, i) & bit) ? m->prob[khi][s] : m->prob[klo][s]) &
                             MULTISPIN_TAIL_MASK;
                uint32_t u = (uint32_t)multispin_mix(m->key[i], base + MULTISPIN_SHARED + j) & MULTISPIN_TAIL_MASK;
                if (u < p)
                    MULTISPIN_LANE(res, i) |= bit;
                ul &= (multispin_lane_t)(ul - 1u);
            }
        }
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
        m->c[s].moves += vget(m->v_moves, MULTISPIN_VBITS, s);
        m->c[s].flux_events += vget(m->v_flux, MULTISPIN_VBITS, s);
    }
    for (i = 0; i < MULTISPIN_VBITS; i++)
        m->v_moves[i] = m->v_flux[i] = ZERO;
    m->pending = 0;
}

static bool slot_occ(const multispin_t *m, unsigned s, unsigned y, unsigned x)
{
    return multispin_bit(m->w[LATTICE_OCC][y][x + 1u], s) != 0;
}

static void slot_set(multispin_t *m, int plane, unsigned s, unsigned y, unsigned x)
{
    m->w[plane][y][x + 1u] |= multispin_slot(s);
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

int multispin_init(multispin_t *m, uint16_t L, uint64_t seed, const sca_params_t *p, unsigned nslots)
{
    unsigned s, k, b, y, x;
    if (L < 2 || L > ANTJAM_MAX_L)
        return AJ_ERR_L;
    if (nslots < 1 || nslots > MULTISPIN_SLOTS)
        return AJ_ERR_ARG;
    for (s = 0; s < nslots; s++) {
        int err = sca_validate(&p[s]);
        if (err)
            return err;
        if (p[s].L != L)
            return AJ_ERR_L;
    }
    m->L = L;
    m->cells = (uint16_t)(2u * L);
    m->cell_mask = (uint16_t)rng_mask_for(m->cells);
    m->nslots = (uint8_t)nslots;
    m->used = ZERO;
    for (s = 0; s < nslots; s++)
        m->used |= multispin_slot(s);
    for (k = 0; k < LATTICE_PLANES; k++)
        for (y = 0; y < 2u; y++)
            for (x = 0; x < L + 2u; x++)
                m->w[k][y][x] = ZERO;
    for (y = 0; y < 2u; y++) {
        m->w[LATTICE_OCC][y][0] = ONES;
        m->w[LATTICE_OCC][y][L + 1u] = ONES;
    }
    for (k = 0; k < MULTISPIN_PROBS; k++) {
        m->one[k] = m->nz[k] = ZERO;
        for (b = 0; b < MULTISPIN_SHARED; b++)
            m->thr[k][b] = ZERO;
        for (s = 0; s < MULTISPIN_SLOTS; s++)
            m->prob[k][s] = 0;
    }
    for (b = 0; b < MULTISPIN_VBITS; b++)
        m->v_moves[b] = m->v_flux[b] = ZERO;
    for (b = 0; b < MULTISPIN_SBITS; b++)
        m->v_small[b] = ZERO;
    m->pending = 0;
    m->small = 0;
    for (s = 0; s < MULTISPIN_SLOTS; s++) {
        sca_counts_zero(&m->c[s]);
        m->N[s] = 0;
        m->n_now[s] = 0;
    }
    for (s = 0; s < nslots; s++) {
        prob_t pr[MULTISPIN_PROBS];
        pr[MULTISPIN_Q] = p[s].Q;
        pr[MULTISPIN_QB] = p[s].q;
        pr[MULTISPIN_F] = p[s].f;
        for (k = 0; k < MULTISPIN_PROBS; k++) {
            if (pr[k] >= RNG_PROB_ONE)
                m->one[k] |= multispin_slot(s);
            else if (pr[k])
                m->nz[k] |= multispin_slot(s);
            if (pr[k] < RNG_PROB_ONE) {
                m->prob[k][s] = pr[k];
                for (b = 0; b < MULTISPIN_SHARED; b++)
                    if ((pr[k] >> (30u - b)) & 1u)
                        m->thr[k][b] |= multispin_slot(s);
            }
        }
        m->N[s] = p[s].N;
        place(m, s, &p[s]);
    }
    rng_seed(&m->pick, seed);
    for (k = 0; k < MULTISPIN_LANES; k++)
        m->key[k] = rng_derive(seed, MULTISPIN_KEY_A, MULTISPIN_KEY_B + k);
    m->upd = 0;
    m->t = 0;
    /* n_now of the initial lattices: a census, its counts dropped. */
    multispin_census(m);
    for (s = 0; s < nslots; s++)
        sca_counts_zero(&m->c[s]);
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

/* Step 3 into one target, column tx of a lane's rows o, d, ph, for the
 * slots of mt: occupy, deposit, and set the direction dnew. */
static inline void arrive(multispin_word_t *o, multispin_word_t *d, multispin_word_t *ph, unsigned tx, multispin_word_t mt,
                          multispin_word_t dnew)
{
    o[tx] |= mt;
    ph[tx] |= mt;
    d[tx] |= mt & dnew; /* an empty cell's direction bit is 0 already */
}

/* The direction a mover with direction word dr has after arriving in padded
 * column tx: reversed at either end (x = L - 1 leftward, x = 0 rightward). */
static inline multispin_word_t dir_after(const multispin_t *m, unsigned tx, multispin_word_t dr)
{
    return tx == m->L ? ZERO : tx == 1u ? ONES : dr;
}

void multispin_update(multispin_t *m)
{
    unsigned c = rng_below_masked(&m->pick, m->cells, m->cell_mask);
    unsigned y = c >= m->L, x = (y ? c - m->L : c) + 1u, z = 1u - y;
    multispin_word_t *o0 = m->w[LATTICE_OCC][y], *o1 = m->w[LATTICE_OCC][z];
    multispin_word_t *p0 = m->w[LATTICE_PHE][y], *p1 = m->w[LATTICE_PHE][z];
    multispin_word_t *d0 = m->w[LATTICE_DIR][y], *d1 = m->w[LATTICE_DIR][z];
    multispin_word_t o = o0[x];
    uint64_t ctr = m->upd * 2u;
    /* No branch on the lattice's words anywhere below: an empty mask
     * changes nothing, and the branches would be mispredicted. */
    multispin_word_t dr = d0[x];
    multispin_word_t R = o & dr, Lf = o & (multispin_word_t)~dr;
    /* The five neighbours' free masks. */
    multispin_word_t a = (multispin_word_t)~o0[x + 1u], b = (multispin_word_t)~o1[x + 1u], sd = (multispin_word_t)~o1[x];
    multispin_word_t e = (multispin_word_t)~o1[x - 1u], g = (multispin_word_t)~o0[x - 1u];
    multispin_word_t r[5], l[5];
    multispin_word_t tf, tdf, ts, tdb, tb, ph, mv, fl, need, gone;
    /* Rightward: (y,x+1) (z,x+1) (z,x) (z,x-1) (y,x-1). */
    first_free(R, a, b, sd, e, g, r);
    /* Leftward: (y,x-1) (z,x-1) (z,x) (z,x+1) (y,x+1). */
    first_free(Lf, g, e, sd, b, a, l);
    tf = r[0] | l[4];  /* (y, x+1) */
    tdf = r[1] | l[3]; /* (z, x+1) */
    ts = r[2] | l[2];  /* (z, x) */
    tdb = r[3] | l[1]; /* (z, x-1) */
    tb = r[4] | l[0];  /* (y, x-1) */
    ph = (tf & p0[x + 1u]) | (tdf & p1[x + 1u]) | (ts & p1[x]) | (tdb & p1[x - 1u]) |
         (tb & p0[x - 1u]);
    mv = multispin_draw(m, ctr, tf | tdf | ts | tdb | tb, ph, MULTISPIN_Q, MULTISPIN_QB);
    {
        multispin_word_t dn = dir_after(m, x + 1u, dr), d = dir_after(m, x, dr);
        multispin_word_t db = dir_after(m, x - 1u, dr);
        arrive(o0, d0, p0, x + 1u, tf & mv, dn);
        arrive(o1, d1, p1, x + 1u, tdf & mv, dn);
        arrive(o1, d1, p1, x, ts & mv, d);
        arrive(o1, d1, p1, x - 1u, tdb & mv, db);
        arrive(o0, d0, p0, x - 1u, tb & mv, db);
    }
    /* Flux events: leftward movers that arrived in column 0 (padded 1). */
    fl = ((x == 2u ? tb | tdb : ZERO) | (x == 1u ? ts : ZERO)) & mv & (multispin_word_t)~dr;
    o &= (multispin_word_t)~mv;
    o0[x] = o;
    d0[x] = dr & (multispin_word_t)~mv;
    vinc(m->v_small, MULTISPIN_SBITS, mv);
    if (++m->small == ((uint32_t)1 << MULTISPIN_SBITS) - 1u)
        flush_small(m);
    if (multispin_any(fl)) /* rare: only at the ends */
        vinc(m->v_flux, MULTISPIN_VBITS, fl);
    /* Step 4: the slots where c is empty now and holds pheromone. */
    need = (multispin_word_t)~o & p0[x] & m->nz[MULTISPIN_F];
    gone = m->one[MULTISPIN_F] & (multispin_word_t)~o;
    /* A word with no slot at 0 < f < 1 draws nothing here: a branch on the
     * word's parameters, the same at every update. The draws are counted by
     * update, not taken from a stream, so leaving them out changes no other
     * draw. */
    if (multispin_any(m->nz[MULTISPIN_F]))
        gone |= multispin_draw(m, ctr + 1u, need, ONES, MULTISPIN_F, MULTISPIN_F);
    p0[x] &= (multispin_word_t)~gone;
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
                if (multispin_bit(m->w[LATTICE_DIR][y][x + 1u], s))
                    lattice_set(out, LATTICE_DIR, (int)y, (int)x);
            }
            if (multispin_bit(m->w[LATTICE_PHE][y][x + 1u], s))
                lattice_set(out, LATTICE_PHE, (int)y, (int)x);
        }
}
