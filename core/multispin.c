/* multispin.c - MS_SLOTS systems of the SCA updated together, one per bit. */
#include "multispin.h"
#include "aj_err.h"
#include "cluster.h"

#define ONES ((ms_word_t)~(ms_word_t)0)
#define SLOT(s) ((ms_word_t)((ms_word_t)1 << (s)))

/* Index of the lowest set bit of m (m != 0). */
#if ANTJAM_MS_BITS == 64
#define ms_ctz(m) aj_ctz64(m)
#else
#define ms_ctz(m) aj_ctz32(m)
#endif

/* SplitMix64's output number ctr of the stream whose state starts at key:
 * a counter-based generator, so any word of it costs the same and none
 * depends on which others were drawn. */
static inline uint64_t ms_mix(uint64_t key, uint64_t ctr)
{
    uint64_t z = key + (ctr + 1u) * 0x9E3779B97F4A7C15u;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
    return z ^ (z >> 31);
}

/* The slots of need whose Bernoulli draw (update i, draw k) succeeds, ctr
 * = 2 i + k: slot s uses probability khi where bit s of sel is set, klo
 * where it is clear. u < p is settled at the first of the MS_SHARED shared
 * planes where a slot's bit of u differs from its threshold's (u < p where
 * p has the 1); a slot still tied after them compares the rest of u, its
 * own word of the stream, with the rest of p as integers (ties to the end
 * are u == p, a failure). */
static inline ms_word_t ms_draw(const ms_t *m, uint64_t ctr, ms_word_t need, ms_word_t sel,
                                int khi, int klo)
{
    const ms_word_t *hi = m->thr[khi], *lo = m->thr[klo];
    ms_word_t nsel = (ms_word_t)~sel;
    ms_word_t res = need & ((m->one[khi] & sel) | (m->one[klo] & nsel));
    ms_word_t und = need & ((m->nz[khi] & sel) | (m->nz[klo] & nsel)) & (ms_word_t)~res;
    uint64_t base = ctr * MS_CTR_DRAW;
    unsigned b;
    /* All shared planes, whatever und: a test here would depend on the
     * draw's inputs and be mispredicted often, and a mispredicted branch
     * stops the next updates from overlapping this one. */
    AJ_UNROLL(16)
    for (b = 0; b < MS_SHARED; b++) {
        ms_word_t u = (ms_word_t)ms_mix(m->key, base + b);
        ms_word_t p = (hi[b] & sel) | (lo[b] & nsel);
        ms_word_t d = (u ^ p) & und;
        res |= d & p;
        und &= (ms_word_t)~d;
    }
    while (und) {
        unsigned s = (unsigned)ms_ctz(und);
        ms_word_t bit = SLOT(s);
        uint32_t p = ((sel & bit) ? m->prob[khi][s] : m->prob[klo][s]) & MS_TAIL_MASK;
        uint32_t u = (uint32_t)ms_mix(m->key, base + MS_SHARED + s) & MS_TAIL_MASK;
        if (u < p)
            res |= bit;
        und &= (ms_word_t)(und - 1u);
    }
    return res;
}

/* Add one to the bit-sliced counter v in the slots of carry. */
static inline void vadd(ms_word_t *v, ms_word_t carry)
{
    unsigned i;
    for (i = 0; carry && i < MS_VBITS; i++) {
        ms_word_t t = v[i] & carry;
        v[i] ^= carry;
        carry = t;
    }
}

/* Add the MS_SBITS-bit bit-sliced counter sm into v (full adders). */
static inline void vaddv(ms_word_t *v, const ms_word_t *sm)
{
    ms_word_t c = 0;
    unsigned i;
    AJ_UNROLL(16)
    for (i = 0; i < MS_VBITS; i++) {
        ms_word_t a = v[i], b = i < MS_SBITS ? sm[i] : 0;
        v[i] = a ^ b ^ c;
        c = (a & b) | (c & (a ^ b));
    }
}

/* Move the small counter of moves into v_moves. */
static inline void flush_small(ms_t *m)
{
    unsigned i;
    vaddv(m->v_moves, m->v_small);
    for (i = 0; i < MS_SBITS; i++)
        m->v_small[i] = 0;
    m->small = 0;
}

/* Add one to the small counter in the slots of carry (MS_SBITS planes). */
static inline void vadd_small(ms_word_t *v, ms_word_t carry)
{
    unsigned i;
    AJ_UNROLL(8)
    for (i = 0; i < MS_SBITS; i++) {
        ms_word_t t = v[i] & carry;
        v[i] ^= carry;
        carry = t;
    }
}

static uint64_t vget(const ms_word_t *v, unsigned planes, unsigned s)
{
    uint64_t n = 0;
    unsigned i;
    for (i = 0; i < planes; i++)
        n |= (uint64_t)((v[i] >> s) & 1u) << i;
    return n;
}

static void fold(ms_t *m)
{
    unsigned s, i;
    flush_small(m);
    for (s = 0; s < m->nslots; s++) {
        m->c[s].moves += vget(m->v_moves, MS_VBITS, s);
        m->c[s].flux_events += vget(m->v_flux, MS_VBITS, s);
    }
    for (i = 0; i < MS_VBITS; i++)
        m->v_moves[i] = m->v_flux[i] = 0;
    m->pending = 0;
}

static bool slot_occ(const ms_t *m, unsigned s, unsigned y, unsigned x)
{
    return (m->w[LAT_OCC][y][x + 1u] >> s) & 1u;
}

static void slot_set(ms_t *m, int plane, unsigned s, unsigned y, unsigned x)
{
    m->w[plane][y][x + 1u] |= SLOT(s);
}

/* sca_init's place_random and place_block, into slot s. */
static void place(ms_t *m, unsigned s, const sca_params_t *p)
{
    rng_t r;
    unsigned k, c, y, x;
    if (p->init == SCA_INIT_PBC) {
        unsigned mm = p->N / 2u, x0 = (p->L - mm) / 2u, i;
        for (i = 0; i < mm; i++)
            for (y = 0; y < 2u; y++) {
                slot_set(m, LAT_OCC, s, y, x0 + i);
                if (i < mm / 2u)
                    slot_set(m, LAT_DIR, s, y, x0 + i);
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
        slot_set(m, LAT_OCC, s, y, x);
        if (rng_bernoulli(&r, RNG_PROB_HALF))
            slot_set(m, LAT_DIR, s, y, x);
    }
}

int ms_init(ms_t *m, uint16_t L, uint64_t seed, const sca_params_t *p, unsigned nslots)
{
    unsigned s, k, b, y, x;
    if (L < 2 || L > ANTJAM_MAX_L)
        return AJ_ERR_L;
    if (nslots < 1 || nslots > MS_SLOTS)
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
    m->used = nslots == MS_SLOTS ? ONES : (ms_word_t)(SLOT(nslots) - 1u);
    for (k = 0; k < LAT_PLANES; k++)
        for (y = 0; y < 2u; y++)
            for (x = 0; x < L + 2u; x++)
                m->w[k][y][x] = 0;
    for (y = 0; y < 2u; y++) {
        m->w[LAT_OCC][y][0] = ONES;
        m->w[LAT_OCC][y][L + 1u] = ONES;
    }
    for (k = 0; k < MS_PROBS; k++) {
        m->one[k] = m->nz[k] = 0;
        for (b = 0; b < MS_SHARED; b++)
            m->thr[k][b] = 0;
        for (s = 0; s < MS_SLOTS; s++)
            m->prob[k][s] = 0;
    }
    for (b = 0; b < MS_VBITS; b++)
        m->v_moves[b] = m->v_flux[b] = 0;
    for (b = 0; b < MS_SBITS; b++)
        m->v_small[b] = 0;
    m->pending = 0;
    m->small = 0;
    for (s = 0; s < MS_SLOTS; s++) {
        sca_counts_zero(&m->c[s]);
        m->N[s] = 0;
    }
    for (s = 0; s < nslots; s++) {
        prob_t pr[MS_PROBS];
        pr[MS_Q] = p[s].Q;
        pr[MS_QB] = p[s].q;
        pr[MS_F] = p[s].f;
        for (k = 0; k < MS_PROBS; k++) {
            if (pr[k] >= RNG_PROB_ONE)
                m->one[k] |= SLOT(s);
            else if (pr[k])
                m->nz[k] |= SLOT(s);
            if (pr[k] < RNG_PROB_ONE) {
                m->prob[k][s] = pr[k];
                for (b = 0; b < MS_SHARED; b++)
                    if ((pr[k] >> (30u - b)) & 1u)
                        m->thr[k][b] |= SLOT(s);
            }
        }
        m->N[s] = p[s].N;
        place(m, s, &p[s]);
    }
    rng_seed(&m->pick, seed);
    m->key = rng_derive(seed, MS_KEY_A, MS_KEY_B);
    m->upd = 0;
    m->t = 0;
    m->scratch.L = L;
    return AJ_OK;
}

/* Step 2's candidate order for the slots in mask m: of the free masks c1 ..
 * c5, in priority order, t[i] gets the slots whose first free candidate is
 * the i-th. */
static inline void first_free(ms_word_t m, ms_word_t c1, ms_word_t c2, ms_word_t c3, ms_word_t c4,
                              ms_word_t c5, ms_word_t t[5])
{
    t[0] = m & c1;
    m &= (ms_word_t)~c1;
    t[1] = m & c2;
    m &= (ms_word_t)~c2;
    t[2] = m & c3;
    m &= (ms_word_t)~c3;
    t[3] = m & c4;
    m &= (ms_word_t)~c4;
    t[4] = m & c5;
}

/* Step 3 into one target, column tx of a lane's rows o, d, ph, for the
 * slots of mt: occupy, deposit, and set the direction dnew. */
static inline void arrive(ms_word_t *o, ms_word_t *d, ms_word_t *ph, unsigned tx, ms_word_t mt,
                          ms_word_t dnew)
{
    o[tx] |= mt;
    ph[tx] |= mt;
    d[tx] = (d[tx] & (ms_word_t)~mt) | (mt & dnew);
}

/* The direction a mover with direction word dr has after arriving in padded
 * column tx: reversed at either end (x = L - 1 leftward, x = 0 rightward). */
static inline ms_word_t dir_after(const ms_t *m, unsigned tx, ms_word_t dr)
{
    return tx == m->L ? 0 : tx == 1u ? ONES : dr;
}

void ms_update(ms_t *m)
{
    unsigned c = rng_below_masked(&m->pick, m->cells, m->cell_mask);
    unsigned y = c >= m->L, x = (y ? c - m->L : c) + 1u, z = 1u - y;
    ms_word_t *o0 = m->w[LAT_OCC][y], *o1 = m->w[LAT_OCC][z];
    ms_word_t *p0 = m->w[LAT_PHE][y], *p1 = m->w[LAT_PHE][z];
    ms_word_t *d0 = m->w[LAT_DIR][y], *d1 = m->w[LAT_DIR][z];
    ms_word_t o = o0[x];
    uint64_t ctr = m->upd * 2u;
    /* No branch on the lattice's words anywhere below: an empty mask
     * changes nothing, and the branches would be mispredicted. */
    ms_word_t dr = d0[x];
    ms_word_t R = o & dr, Lf = o & (ms_word_t)~dr;
    /* The five neighbours' free masks. */
    ms_word_t a = (ms_word_t)~o0[x + 1u], b = (ms_word_t)~o1[x + 1u], sd = (ms_word_t)~o1[x];
    ms_word_t e = (ms_word_t)~o1[x - 1u], g = (ms_word_t)~o0[x - 1u];
    ms_word_t r[5], l[5];
    ms_word_t tf, tdf, ts, tdb, tb, ph, mv, fl, need, gone;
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
    mv = ms_draw(m, ctr, tf | tdf | ts | tdb | tb, ph, MS_Q, MS_QB);
    {
        ms_word_t dn = dir_after(m, x + 1u, dr), d = dir_after(m, x, dr);
        ms_word_t db = dir_after(m, x - 1u, dr);
        arrive(o0, d0, p0, x + 1u, tf & mv, dn);
        arrive(o1, d1, p1, x + 1u, tdf & mv, dn);
        arrive(o1, d1, p1, x, ts & mv, d);
        arrive(o1, d1, p1, x - 1u, tdb & mv, db);
        arrive(o0, d0, p0, x - 1u, tb & mv, db);
    }
    /* Flux events: leftward movers that arrived in column 0 (padded 1). */
    fl = ((x == 2u ? tb | tdb : 0) | (x == 1u ? ts : 0)) & mv & (ms_word_t)~dr;
    o &= (ms_word_t)~mv;
    o0[x] = o;
    d0[x] = dr & (ms_word_t)~mv;
    vadd_small(m->v_small, mv);
    if (++m->small == ((uint32_t)1 << MS_SBITS) - 1u)
        flush_small(m);
    if (fl) /* rare: only at the ends */
        vadd(m->v_flux, fl);
    /* Step 4: the slots where c is empty now and holds pheromone. */
    need = (ms_word_t)~o & p0[x] & m->nz[MS_F];
    gone = m->one[MS_F] & (ms_word_t)~o;
    /* A word with no slot at 0 < f < 1 draws nothing here: a branch on the
     * word's parameters, the same at every update. The draws are counted by
     * update, not taken from a stream, so leaving them out changes no other
     * draw. */
    if (m->nz[MS_F])
        gone |= ms_draw(m, ctr + 1u, need, ONES, MS_F, MS_F);
    p0[x] &= (ms_word_t)~gone;
    m->upd++;
    if (++m->pending == ((uint32_t)1 << MS_VBITS) - 1u)
        fold(m);
}

/* One level of transpose: swap the j x j blocks off the diagonal of each
 * 2j x 2j block (mask: the low j bits of every 2j). */
static inline void transpose_level(ms_word_t *a, unsigned j, ms_word_t mask)
{
    unsigned k0, k;
    for (k0 = 0; k0 < MS_SLOTS; k0 += 2u * j)
        for (k = k0; k < k0 + j; k++) {
            ms_word_t t = ((a[k] >> j) ^ a[k + j]) & mask;
            a[k] ^= (ms_word_t)(t << j);
            a[k + j] ^= t;
        }
}

/* Transpose a square bit matrix: bit j of a[i] goes to bit i of a[j]. The
 * levels are written out, so each one's loop has a constant stride. */
static void transpose(ms_word_t *a)
{
#if ANTJAM_MS_BITS == 64
    transpose_level(a, 32u, (ms_word_t)0x00000000FFFFFFFFu);
#endif
    transpose_level(a, 16u, (ms_word_t)0x0000FFFF0000FFFFu);
    transpose_level(a, 8u, (ms_word_t)0x00FF00FF00FF00FFu);
    transpose_level(a, 4u, (ms_word_t)0x0F0F0F0F0F0F0F0Fu);
    transpose_level(a, 2u, (ms_word_t)0x3333333333333333u);
    transpose_level(a, 1u, (ms_word_t)0x5555555555555555u);
}

/* Columns xb .. xb + MS_SLOTS - 1 of one lane of a lat_t plane (zeroed). */
static void put_cols(lat_word_t *dst, unsigned xb, ms_word_t bits)
{
#if LAT_WBITS >= ANTJAM_MS_BITS
    dst[xb / LAT_WBITS] |= (lat_word_t)((lat_word_t)bits << (xb % LAT_WBITS));
#else
    unsigned k;
    for (k = 0; k < ANTJAM_MS_BITS / LAT_WBITS; k++)
        if (xb / LAT_WBITS + k < LAT_WORDS)
            dst[xb / LAT_WBITS + k] = (lat_word_t)(bits >> (k * LAT_WBITS));
#endif
}

/* sca_mcs's snapshot, slot by slot: transpose the occupancy into per-slot
 * column words, then the lattice's own census. */
static void census(ms_t *m)
{
    unsigned L = m->L, nb = (L + MS_SLOTS - 1u) / MS_SLOTS, nw = (L - 1u) / LAT_WBITS + 1u;
    unsigned y, blk, j, s, i;
    for (y = 0; y < 2u; y++)
        for (blk = 0; blk < nb; blk++) {
            ms_word_t *a = m->tr[y][blk];
            for (j = 0; j < MS_SLOTS; j++) {
                unsigned x = blk * MS_SLOTS + j;
                a[j] = x < L ? m->w[LAT_OCC][y][x + 1u] : 0;
            }
            transpose(a);
        }
    for (s = 0; s < m->nslots; s++) {
        clu_census_t cen;
        sca_counts_t *c = &m->c[s];
        uint32_t sn;
        for (y = 0; y < 2u; y++) {
            lat_word_t *w = m->scratch.w[LAT_OCC][y];
            for (i = 0; i < nw; i++)
                w[i] = 0;
            for (blk = 0; blk < nb; blk++)
                put_cols(w, blk * MS_SLOTS, m->tr[y][blk][s]);
        }
        clu_census(&m->scratch, &cen);
        sn = cen.clusters ? (((uint32_t)cen.size_sum << SCA_S_FRAC_BITS) + cen.clusters / 2u) /
                                cen.clusters
                          : 0;
        c->mcs++;
        c->n_sum += cen.pbc.count;
        c->s_sum += sn;
#ifndef ANTJAM_NO_RECORD
        c->cluster_sum += cen.clusters;
        c->size_sum += cen.size_sum;
#endif
    }
}

void ms_mcs(ms_t *m)
{
    unsigned k;
    for (k = 0; k < m->cells; k++)
        ms_update(m);
    m->t++;
    census(m);
}

void ms_counts(const ms_t *m, unsigned s, sca_counts_t *out)
{
    sca_counts_copy(out, &m->c[s]);
    out->moves += vget(m->v_moves, MS_VBITS, s) + vget(m->v_small, MS_SBITS, s);
    out->flux_events += vget(m->v_flux, MS_VBITS, s);
}

void ms_reset_counts(ms_t *m)
{
    unsigned s;
    fold(m);
    for (s = 0; s < MS_SLOTS; s++)
        sca_counts_zero(&m->c[s]);
}

void ms_lattice(const ms_t *m, unsigned s, lat_t *out)
{
    unsigned y, x;
    lat_clear(out, m->L);
    for (y = 0; y < 2u; y++)
        for (x = 0; x < m->L; x++) {
            if (slot_occ(m, s, y, x)) {
                lat_set(out, LAT_OCC, (int)y, (int)x);
                if ((m->w[LAT_DIR][y][x + 1u] >> s) & 1u)
                    lat_set(out, LAT_DIR, (int)y, (int)x);
            }
            if ((m->w[LAT_PHE][y][x + 1u] >> s) & 1u)
                lat_set(out, LAT_PHE, (int)y, (int)x);
        }
}
