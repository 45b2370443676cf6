/* multispin_census.c - the clusters of every slot of a multispin word at
 * once: the census that ends each MCS, on the occupancy words. */
#include "sca/multispin_impl.h"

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
static inline void transpose_level(multispin_lane_t *a, unsigned j, multispin_lane_t mask)
{
    unsigned k0, k;
    for (k0 = 0; k0 < MULTISPIN_LANE_BITS; k0 += 2u * j)
        for (k = k0; k < k0 + j; k++) {
            multispin_lane_t t = (multispin_lane_t)(((a[k] >> j) ^ a[k + j]) & mask);
            a[k] ^= (multispin_lane_t)(t << j);
            a[k + j] ^= t;
        }
}

/* Transpose a square bit matrix of lanes: bit j of a[i] goes to bit i of a[j]. */
static void transpose(multispin_lane_t *a)
{
#if MULTISPIN_LANE_BITS == 64
    transpose_level(a, 32u, (multispin_lane_t)0x00000000FFFFFFFFu);
#endif
    transpose_level(a, 16u, (multispin_lane_t)0x0000FFFF0000FFFFu);
    transpose_level(a, 8u, (multispin_lane_t)0x00FF00FF00FF00FFu);
    transpose_level(a, 4u, (multispin_lane_t)0x0F0F0F0F0F0F0F0Fu);
    transpose_level(a, 2u, (multispin_lane_t)0x3333333333333333u);
    transpose_level(a, 1u, (multispin_lane_t)0x5555555555555555u);
}

/* The census's three bit-sliced counts of lane i's slots, by transposes:
 * v[j] holds slot j's M in bits 0-15, clusters in bits 16-31 and summed
 * size in bits 32-47 (plane b of the counts is bit b of those 48). */
static void counts_of_lane(const multispin_word_t *M, const multispin_word_t *nc, const multispin_word_t *ns,
                           unsigned i, uint64_t *v)
{
    const multispin_word_t *cnt[3] = {M, nc, ns};
    unsigned g, k;
    for (k = 0; k < MULTISPIN_LANE_BITS; k++)
        v[k] = 0;
    for (g = 0; g * MULTISPIN_LANE_BITS < 3u * MULTISPIN_CBITS; g++) {
        multispin_lane_t a[MULTISPIN_LANE_BITS];
        for (k = 0; k < MULTISPIN_LANE_BITS; k++) {
            unsigned b = g * MULTISPIN_LANE_BITS + k;
            a[k] = b < 3u * MULTISPIN_CBITS ? MULTISPIN_LANE(cnt[b / MULTISPIN_CBITS][b % MULTISPIN_CBITS], i) : 0;
        }
        transpose(a);
        for (k = 0; k < MULTISPIN_LANE_BITS; k++)
            v[k] |= (uint64_t)a[k] << (g * MULTISPIN_LANE_BITS);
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
void multispin_census(multispin_t *m)
{
    /* a run's particles, and so P and M, are at most the largest N */
    unsigned L = m->L, wp = planes_for(m->n_most), wk = planes_for(L), x, i, j, s;
    multispin_word_t P[MULTISPIN_CBITS], M[MULTISPIN_CBITS], nc[MULTISPIN_CBITS], ns[MULTISPIN_CBITS];
    multispin_word_t smc[MULTISPIN_CSMALL], sms[MULTISPIN_CSMALL];
    multispin_word_t a0 = multispin_get(m, LATTICE_OCC, 0, 1), b0 = multispin_get(m, LATTICE_OCC, 1, 1);
    multispin_word_t a1 = multispin_get(m, LATTICE_OCC, 0, 2), b1 = multispin_get(m, LATTICE_OCC, 1, 2);
    /* columns x and x + 1: C and D of x, C and D of x + 1 */
    multispin_word_t fl = ZERO, c = a0 | b0, cn = a1 | b1, dc = a0 & b0, dn = a1 & b1, f = c, fn;
    for (i = 0; i < MULTISPIN_CBITS; i++)
        P[i] = M[i] = nc[i] = ns[i] = ZERO;
    for (i = 0; i < MULTISPIN_CSMALL; i++)
        smc[i] = sms[i] = ZERO;
    for (x = 0; x < L; x++) {
        multispin_word_t d = dc, cnn = ZERO, dnn = ZERO;
        multispin_word_t rs, re, one, cy, gt, eq;
        if (x + 2u < L) {
            multispin_word_t a2 = multispin_get(m, LATTICE_OCC, 0, x + 3u), b2 = multispin_get(m, LATTICE_OCC, 1, x + 3u);
            cnn = a2 | b2;
            dnn = a2 & b2;
        }
        fn = cn | (c & cnn);
        rs = f & (multispin_word_t)~fl;
        re = f & (multispin_word_t)~fn;
        one = rs & re & (multispin_word_t)~d;
        vinc(smc, MULTISPIN_CSMALL, rs & (multispin_word_t)~one);
        vinc(sms, MULTISPIN_CSMALL, f & (multispin_word_t)~one);
        if (x % ((1u << MULTISPIN_CSMALL) - 1u) == (1u << MULTISPIN_CSMALL) - 2u) {
            vfold(nc, wk, smc, MULTISPIN_CSMALL);
            vfold(ns, wk, sms, MULTISPIN_CSMALL);
        }
        /* P += C + D: bit 0 of that is C & ~D; D and the carry out of
         * bit 0 never meet, as D clears bit 0. */
        cy = P[0] & c & (multispin_word_t)~d;
        P[0] ^= c & (multispin_word_t)~d;
        cy |= d;
        AJ_UNROLL(16)
        for (i = 1; i < wp; i++) {
            multispin_word_t t = P[i] & cy;
            P[i] ^= cy;
            cy = t;
        }
        /* At the runs' ends: M = max(M, P), most significant plane first. */
        gt = ZERO;
        eq = re;
        AJ_UNROLL(16)
        for (i = wp; i-- > 0;) {
            multispin_word_t df = P[i] ^ M[i];
            gt |= eq & df & P[i];
            eq &= (multispin_word_t)~df;
        }
        AJ_UNROLL(16)
        for (i = 0; i < wp; i++) {
            M[i] ^= (M[i] ^ P[i]) & gt;
            P[i] &= (multispin_word_t)~re;
        }
        fl = f;
        f = fn;
        c = cn;
        cn = cnn;
        dc = dn;
        dn = dnn;
    }
    vfold(nc, wk, smc, MULTISPIN_CSMALL);
    vfold(ns, wk, sms, MULTISPIN_CSMALL);
    for (i = 0; i < MULTISPIN_LANES; i++) {
        uint64_t v[MULTISPIN_LANE_BITS];
        counts_of_lane(M, nc, ns, i, v);
        for (j = 0; j < MULTISPIN_LANE_BITS && (s = i * MULTISPIN_LANE_BITS + j) < m->nslots; j++) {
            sca_counts_t *k = &m->c[s];
            if (!m->N[s])
                continue;
            uint32_t most = (uint32_t)(v[j] & 0xFFFFu), clusters = (uint32_t)((v[j] >> 16) & 0xFFFFu);
            uint32_t size = (uint32_t)((v[j] >> 32) & 0xFFFFu);
            m->n_now[s] = (uint16_t)(most > 1u ? most : 0u);
            k->mcs++;
            k->n_sum += m->n_now[s];
            k->s_sum += clusters ? ((size << SCA_S_FRAC_BITS) + clusters / 2u) / clusters : 0u;
#ifndef ANTJAM_NO_RECORD
            k->cluster_sum += clusters;
            k->size_sum += size;
#endif
        }
    }
}

