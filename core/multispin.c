/* multispin.c - MS_SLOTS systems of the SCA updated together, one per bit. */
#include "multispin.h"
#include "aj_err.h"
#include "fixmath.h"

#define ONES MS_ONES
#define ZERO MS_ZERO

/* The word with slot s alone set. */
static inline ms_word_t ms_slot(unsigned s)
{
    ms_word_t w = ZERO;
    MS_LANE(w, s / MS_LANE_BITS) = (ms_lane_t)((ms_lane_t)1 << (s % MS_LANE_BITS));
    return w;
}

/* Index of the lowest set bit of m (m != 0). */
#if MS_LANE_BITS == 64
#define ms_ctz(m) aj_ctz64(m)
#else
#define ms_ctz(m) aj_ctz32(m)
#endif

/* Output number ctr of a wyrand stream whose state starts at key: the state
 * after ctr + 1 steps of its Weyl sequence, key + (ctr + 1) W, folded by one
 * 64 x 64 -> 128-bit product (the high and low halves xored). A
 * counter-based generator, so any word of it costs the same and none
 * depends on which others were drawn. */
static inline uint64_t ms_mix(uint64_t key, uint64_t ctr)
{
    uint64_t z = key + (ctr + 1u) * 0xA0761D6478BD642Fu;
    fx_u128_t p;
    fx_umul128(z, z ^ 0xE7037ED1A0B428DBu, &p);
    return p.hi ^ p.lo;
}

/* The slots of need whose Bernoulli draw (update i, draw k) succeeds, ctr
 * = 2 i + k: slot s uses probability khi where bit s of sel is set, klo
 * where it is clear. u < p is settled at the first of the MS_SHARED shared
 * planes where a slot's bit of u differs from its threshold's (u < p where
 * p has the 1); a slot still tied after them compares the rest of u, its
 * own word of the stream, with the rest of p as integers (ties to the end
 * are u == p, a failure). */
AJ_HOT_INLINE ms_word_t ms_draw(const ms_t *m, uint64_t ctr, ms_word_t need, ms_word_t sel,
                                int khi, int klo)
{
    const ms_word_t *hi = m->thr[khi], *lo = m->thr[klo];
    ms_word_t nsel = ~sel;
    ms_word_t res = need & ((m->one[khi] & sel) | (m->one[klo] & nsel));
    ms_word_t und = need & ((m->nz[khi] & sel) | (m->nz[klo] & nsel)) & ~res;
    uint64_t base = ctr * MS_CTR_DRAW;
    unsigned b, i;
    /* All shared planes, whatever und: a test here would depend on the
     * draw's inputs and be mispredicted often, and a mispredicted branch
     * stops the next updates from overlapping this one. */
    AJ_UNROLL(16)
    for (b = 0; b < MS_SHARED; b++) {
        ms_word_t u, p, d;
        for (i = 0; i < MS_LANES; i++)
            MS_LANE(u, i) = (ms_lane_t)ms_mix(m->key[i], base + b);
        p = (hi[b] & sel) | (lo[b] & nsel);
        d = (u ^ p) & und;
        res |= d & p;
        und &= ~d;
    }
    if (ms_any(und))
        for (i = 0; i < MS_LANES; i++) {
            ms_lane_t ul = MS_LANE(und, i);
            while (ul) {
                unsigned j = (unsigned)ms_ctz(ul), s = i * MS_LANE_BITS + j;
                ms_lane_t bit = (ms_lane_t)((ms_lane_t)1 << j);
                uint32_t p = ((MS_LANE(sel, i) & bit) ? m->prob[khi][s] : m->prob[klo][s]) &
                             MS_TAIL_MASK;
                uint32_t u = (uint32_t)ms_mix(m->key[i], base + MS_SHARED + j) & MS_TAIL_MASK;
                if (u < p)
                    MS_LANE(res, i) |= bit;
                ul &= (ms_lane_t)(ul - 1u);
            }
        }
    return res;
}

/* Add one to the np-plane bit-sliced counter v in the slots of carry (a
 * carry out of the top plane is lost: callers fold before it can be). */
static inline void vinc(ms_word_t *v, unsigned np, ms_word_t carry)
{
    unsigned i;
    AJ_UNROLL(16)
    for (i = 0; i < np; i++) {
        ms_word_t t = v[i] & carry;
        v[i] ^= carry;
        carry = t;
    }
}

/* Add the ns-plane bit-sliced counter sm into the np-plane one v (full
 * adders; the sum must fit in np planes), and clear sm. */
static inline void vfold(ms_word_t *v, unsigned np, ms_word_t *sm, unsigned ns)
{
    ms_word_t c = ZERO;
    unsigned i;
    AJ_UNROLL(16)
    for (i = 0; i < np; i++) {
        ms_word_t a = v[i], b = i < ns ? sm[i] : ZERO;
        v[i] = a ^ b ^ c;
        c = (a & b) | (c & (a ^ b));
    }
    for (i = 0; i < ns; i++)
        sm[i] = ZERO;
}

/* Move the small counter of moves into v_moves. */
static inline void flush_small(ms_t *m)
{
    vfold(m->v_moves, MS_VBITS, m->v_small, MS_SBITS);
    m->small = 0;
}

static uint64_t vget(const ms_word_t *v, unsigned planes, unsigned s)
{
    uint64_t n = 0;
    unsigned i;
    for (i = 0; i < planes; i++)
        n |= (uint64_t)ms_bit(v[i], s) << i;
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
        m->v_moves[i] = m->v_flux[i] = ZERO;
    m->pending = 0;
}

static bool slot_occ(const ms_t *m, unsigned s, unsigned y, unsigned x)
{
    return ms_bit(m->w[LAT_OCC][y][x + 1u], s) != 0;
}

static void slot_set(ms_t *m, int plane, unsigned s, unsigned y, unsigned x)
{
    m->w[plane][y][x + 1u] |= ms_slot(s);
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
    m->used = ZERO;
    for (s = 0; s < nslots; s++)
        m->used |= ms_slot(s);
    for (k = 0; k < LAT_PLANES; k++)
        for (y = 0; y < 2u; y++)
            for (x = 0; x < L + 2u; x++)
                m->w[k][y][x] = ZERO;
    for (y = 0; y < 2u; y++) {
        m->w[LAT_OCC][y][0] = ONES;
        m->w[LAT_OCC][y][L + 1u] = ONES;
    }
    for (k = 0; k < MS_PROBS; k++) {
        m->one[k] = m->nz[k] = ZERO;
        for (b = 0; b < MS_SHARED; b++)
            m->thr[k][b] = ZERO;
        for (s = 0; s < MS_SLOTS; s++)
            m->prob[k][s] = 0;
    }
    for (b = 0; b < MS_VBITS; b++)
        m->v_moves[b] = m->v_flux[b] = ZERO;
    for (b = 0; b < MS_SBITS; b++)
        m->v_small[b] = ZERO;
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
                m->one[k] |= ms_slot(s);
            else if (pr[k])
                m->nz[k] |= ms_slot(s);
            if (pr[k] < RNG_PROB_ONE) {
                m->prob[k][s] = pr[k];
                for (b = 0; b < MS_SHARED; b++)
                    if ((pr[k] >> (30u - b)) & 1u)
                        m->thr[k][b] |= ms_slot(s);
            }
        }
        m->N[s] = p[s].N;
        place(m, s, &p[s]);
    }
    rng_seed(&m->pick, seed);
    for (k = 0; k < MS_LANES; k++)
        m->key[k] = rng_derive(seed, MS_KEY_A, MS_KEY_B + k);
    m->upd = 0;
    m->t = 0;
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
    d[tx] |= mt & dnew; /* an empty cell's direction bit is 0 already */
}

/* The direction a mover with direction word dr has after arriving in padded
 * column tx: reversed at either end (x = L - 1 leftward, x = 0 rightward). */
static inline ms_word_t dir_after(const ms_t *m, unsigned tx, ms_word_t dr)
{
    return tx == m->L ? ZERO : tx == 1u ? ONES : dr;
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
    fl = ((x == 2u ? tb | tdb : ZERO) | (x == 1u ? ts : ZERO)) & mv & (ms_word_t)~dr;
    o &= (ms_word_t)~mv;
    o0[x] = o;
    d0[x] = dr & (ms_word_t)~mv;
    vinc(m->v_small, MS_SBITS, mv);
    if (++m->small == ((uint32_t)1 << MS_SBITS) - 1u)
        flush_small(m);
    if (ms_any(fl)) /* rare: only at the ends */
        vinc(m->v_flux, MS_VBITS, fl);
    /* Step 4: the slots where c is empty now and holds pheromone. */
    need = (ms_word_t)~o & p0[x] & m->nz[MS_F];
    gone = m->one[MS_F] & (ms_word_t)~o;
    /* A word with no slot at 0 < f < 1 draws nothing here: a branch on the
     * word's parameters, the same at every update. The draws are counted by
     * update, not taken from a stream, so leaving them out changes no other
     * draw. */
    if (ms_any(m->nz[MS_F]))
        gone |= ms_draw(m, ctr + 1u, need, ONES, MS_F, MS_F);
    p0[x] &= (ms_word_t)~gone;
    m->upd++;
    if (++m->pending == ((uint32_t)1 << MS_VBITS) - 1u)
        fold(m);
}

/* Planes enough for the numbers 0 .. v. */
static unsigned planes_for(unsigned v)
{
    unsigned n = 1;
    while (v >> n)
        n++;
    return n;
}

/* One level of a lane transpose: swap the j x j blocks off the diagonal of
 * each 2j x 2j block (mask: the low j bits of every 2j). */
static inline void transpose_level(ms_lane_t *a, unsigned j, ms_lane_t mask)
{
    unsigned k0, k;
    for (k0 = 0; k0 < MS_LANE_BITS; k0 += 2u * j)
        for (k = k0; k < k0 + j; k++) {
            ms_lane_t t = (ms_lane_t)(((a[k] >> j) ^ a[k + j]) & mask);
            a[k] ^= (ms_lane_t)(t << j);
            a[k + j] ^= t;
        }
}

/* Transpose a square bit matrix of lanes: bit j of a[i] goes to bit i of a[j]. */
static void transpose(ms_lane_t *a)
{
#if MS_LANE_BITS == 64
    transpose_level(a, 32u, (ms_lane_t)0x00000000FFFFFFFFu);
#endif
    transpose_level(a, 16u, (ms_lane_t)0x0000FFFF0000FFFFu);
    transpose_level(a, 8u, (ms_lane_t)0x00FF00FF00FF00FFu);
    transpose_level(a, 4u, (ms_lane_t)0x0F0F0F0F0F0F0F0Fu);
    transpose_level(a, 2u, (ms_lane_t)0x3333333333333333u);
    transpose_level(a, 1u, (ms_lane_t)0x5555555555555555u);
}

/* The census's three bit-sliced counts of lane i's slots, by transposes:
 * v[j] holds slot j's M in bits 0-15, clusters in bits 16-31 and summed
 * size in bits 32-47 (plane b of the counts is bit b of those 48). */
static void counts_of_lane(const ms_word_t *M, const ms_word_t *nc, const ms_word_t *ns,
                           unsigned i, uint64_t *v)
{
    const ms_word_t *cnt[3] = {M, nc, ns};
    unsigned g, k;
    for (k = 0; k < MS_LANE_BITS; k++)
        v[k] = 0;
    for (g = 0; g * MS_LANE_BITS < 3u * MS_CBITS; g++) {
        ms_lane_t a[MS_LANE_BITS];
        for (k = 0; k < MS_LANE_BITS; k++) {
            unsigned b = g * MS_LANE_BITS + k;
            a[k] = b < 3u * MS_CBITS ? MS_LANE(cnt[b / MS_CBITS][b % MS_CBITS], i) : 0;
        }
        transpose(a);
        for (k = 0; k < MS_LANE_BITS; k++)
            v[k] |= (uint64_t)a[k] << (g * MS_LANE_BITS);
    }
}

/* sca_mcs's snapshot (cluster.h's clusters) in every slot at once, on the
 * occupancy words, column by column from the left. Column x is occupied (C)
 * where either lane holds a particle, double (D) where both do. A run covers
 * its occupied columns and the single empty columns between them: F = C |
 * (C of x - 1 & C of x + 1), columns outside the lattice empty. A run starts
 * where F does and ends where F stops; a run of one column and one particle
 * is not a cluster, every other run is. Bit-sliced per slot: the clusters,
 * counted where they start; their summed size, one per column of F; and the
 * particles P of the run under way, which at its end is compared with the
 * most any run held so far (M), and cleared. n(t) is M when M > 1. */
static void census(ms_t *m)
{
    const ms_word_t *a = m->w[LAT_OCC][0] + 1, *b = m->w[LAT_OCC][1] + 1;
    unsigned L = m->L, wp = planes_for(2u * L), wk = planes_for(L), x, i, j, s;
    ms_word_t P[MS_CBITS], M[MS_CBITS], nc[MS_CBITS], ns[MS_CBITS];
    ms_word_t smc[MS_CSMALL], sms[MS_CSMALL];
    ms_word_t fl = ZERO, c = a[0] | b[0], cn = a[1] | b[1], f = c, fn;
    for (i = 0; i < MS_CBITS; i++)
        P[i] = M[i] = nc[i] = ns[i] = ZERO;
    for (i = 0; i < MS_CSMALL; i++)
        smc[i] = sms[i] = ZERO;
    for (x = 0; x < L; x++) {
        ms_word_t d = a[x] & b[x], cnn = x + 2u < L ? a[x + 2u] | b[x + 2u] : ZERO;
        ms_word_t rs, re, one, cy, gt, eq;
        fn = cn | (c & cnn);
        rs = f & (ms_word_t)~fl;
        re = f & (ms_word_t)~fn;
        one = rs & re & (ms_word_t)~d;
        vinc(smc, MS_CSMALL, rs & (ms_word_t)~one);
        vinc(sms, MS_CSMALL, f & (ms_word_t)~one);
        if (x % ((1u << MS_CSMALL) - 1u) == (1u << MS_CSMALL) - 2u) {
            vfold(nc, wk, smc, MS_CSMALL);
            vfold(ns, wk, sms, MS_CSMALL);
        }
        /* P += C + D: bit 0 of that is C & ~D; D and the carry out of
         * bit 0 never meet, as D clears bit 0. */
        cy = P[0] & c & (ms_word_t)~d;
        P[0] ^= c & (ms_word_t)~d;
        cy |= d;
        AJ_UNROLL(16)
        for (i = 1; i < wp; i++) {
            ms_word_t t = P[i] & cy;
            P[i] ^= cy;
            cy = t;
        }
        /* At the runs' ends: M = max(M, P), most significant plane first. */
        gt = ZERO;
        eq = re;
        AJ_UNROLL(16)
        for (i = wp; i-- > 0;) {
            ms_word_t df = P[i] ^ M[i];
            gt |= eq & df & P[i];
            eq &= (ms_word_t)~df;
        }
        AJ_UNROLL(16)
        for (i = 0; i < wp; i++) {
            M[i] ^= (M[i] ^ P[i]) & gt;
            P[i] &= (ms_word_t)~re;
        }
        fl = f;
        f = fn;
        c = cn;
        cn = cnn;
    }
    vfold(nc, wk, smc, MS_CSMALL);
    vfold(ns, wk, sms, MS_CSMALL);
    for (i = 0; i < MS_LANES; i++) {
        uint64_t v[MS_LANE_BITS];
        counts_of_lane(M, nc, ns, i, v);
        for (j = 0; j < MS_LANE_BITS && (s = i * MS_LANE_BITS + j) < m->nslots; j++) {
            sca_counts_t *k = &m->c[s];
            uint32_t most = (uint32_t)(v[j] & 0xFFFFu), clusters = (uint32_t)((v[j] >> 16) & 0xFFFFu);
            uint32_t size = (uint32_t)((v[j] >> 32) & 0xFFFFu);
            k->mcs++;
            k->n_sum += most > 1u ? most : 0u;
            k->s_sum += clusters ? ((size << SCA_S_FRAC_BITS) + clusters / 2u) / clusters : 0u;
#ifndef ANTJAM_NO_RECORD
            k->cluster_sum += clusters;
            k->size_sum += size;
#endif
        }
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
                if (ms_bit(m->w[LAT_DIR][y][x + 1u], s))
                    lat_set(out, LAT_DIR, (int)y, (int)x);
            }
            if (ms_bit(m->w[LAT_PHE][y][x + 1u], s))
                lat_set(out, LAT_PHE, (int)y, (int)x);
        }
}
