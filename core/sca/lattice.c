/* lattice.c - word-at-a-time scans of the bit-packed lattice. */
#include "sca/lattice.h"

#define ALL_ONES ((lattice_word_t)~(lattice_word_t)0)

#if LATTICE_WBITS == 8
const uint8_t lattice_bit_mask[8] = {1u, 2u, 4u, 8u, 16u, 32u, 64u, 128u};

int lattice_ctz8_(uint8_t m)
{
    int n = 0;
    if (!(m & 15u)) {
        n = 4;
        m = (uint8_t)(m >> 4);
    }
    if (!(m & 3u)) {
        n += 2;
        m = (uint8_t)(m >> 2);
    }
    return n + !(m & 1u);
}

int lattice_msb8_(uint8_t m)
{
    int n = 0;
    if (m & 0xF0u) {
        n = 4;
        m = (uint8_t)(m >> 4);
    }
    if (m & 0x0Cu) {
        n += 2;
        m = (uint8_t)(m >> 2);
    }
    return n + ((m >> 1) & 1);
}

unsigned lattice_popcount8_(uint8_t m)
{
    uint8_t v = (uint8_t)(m - ((m >> 1) & 0x55u));
    v = (uint8_t)((v & 0x33u) + ((v >> 2) & 0x33u));
    return (uint8_t)((v + (v >> 4)) & 0x0Fu);
}
#endif

/* Bit c of the result: columns c and c+1 are both empty. */
static inline lattice_word_t gap2_word(const lattice_t *lat, unsigned i)
{
    lattice_word_t e = (lattice_word_t)~lattice_col_word(lat, i);
    lattice_word_t next = (i + 1 < LATTICE_WORDS) ? (lattice_word_t)~lattice_col_word(lat, i + 1) : ALL_ONES;
    return (lattice_word_t)(e & ((lattice_word_t)(e >> 1) | (lattice_word_t)(next << (LATTICE_WBITS - 1))));
}

void lattice_clear(lattice_t *lat, uint16_t L)
{
    unsigned p, y, i;
    for (p = 0; p < LATTICE_PLANES; p++)
        for (y = 0; y < 2; y++)
            for (i = 0; i < LATTICE_WORDS; i++)
                lat->w[p][y][i] = 0;
    lat->L = L;
}

lattice_col_t lattice_column(const lattice_t *lat, int x)
{
    unsigned r = 0, y;
    for (y = 0; y < 2; y++)
        if (lattice_get(lat, LATTICE_OCC, (int)y, x))
            r |= lattice_get(lat, LATTICE_DIR, (int)y, x) ? LATTICE_COL_RIGHT : LATTICE_COL_LEFT;
    return (lattice_col_t)r;
}

/* The words a forward scan reads: the occupied columns, or the gaps of two. */
typedef lattice_word_t (*lattice_word_fn)(const lattice_t *lat, unsigned i);

/* The first set bit at or after bit from (0 <= from < L) of word(lat, 0),
 * word(lat, 1), ..., or L when there is none: the one forward scan, inlined
 * into each caller so that word is a direct call there. */
AJ_HOT_INLINE int scan_up(const lattice_t *lat, int from, lattice_word_fn word)
{
    unsigned i = (unsigned)from / LATTICE_WBITS;
    lattice_word_t m = (lattice_word_t)(word(lat, i) &
                                (lattice_word_t)(ALL_ONES << ((unsigned)from % LATTICE_WBITS)));
    while (!m) {
        if (++i >= LATTICE_WORDS)
            return lat->L; /* for gaps unreachable: columns L and L+1 are empty */
        m = word(lat, i);
    }
    return (int)(i * LATTICE_WBITS) + lattice_ctz(m);
}

int lattice_next_occ(const lattice_t *lat, int from)
{
    if (from >= (int)lat->L)
        return lat->L;
    return scan_up(lat, from < 0 ? 0 : from, lattice_col_word);
}

int lattice_next_gap2(const lattice_t *lat, int from)
{
    if (from < 0)
        from = 0;
    if (from >= (int)lat->L)
        return from;
    return scan_up(lat, from, gap2_word);
}

int lattice_prev_gap2(const lattice_t *lat, int from)
{
    unsigned i;
    lattice_word_t m;
    if (from < 0)
        return -2;
    if (from > (int)lat->L)
        from = lat->L;
    i = (unsigned)from / LATTICE_WBITS;
    m = (lattice_word_t)(gap2_word(lat, i) &
                     (lattice_word_t)(ALL_ONES >> (LATTICE_WBITS - 1 - (unsigned)from % LATTICE_WBITS)));
    while (!m) {
        if (i == 0)
            return lattice_col_occupied(lat, 0) ? -2 : -1;
        m = gap2_word(lat, --i);
    }
    return (int)(i * LATTICE_WBITS) + lattice_msb(m);
}

unsigned lattice_count(const lattice_t *lat, int x0, int x1)
{
    unsigned i0 = (unsigned)x0 / LATTICE_WBITS, i1 = (unsigned)x1 / LATTICE_WBITS, i, y, n = 0;
    lattice_word_t lo = (lattice_word_t)(ALL_ONES << ((unsigned)x0 % LATTICE_WBITS));
    lattice_word_t hi = (lattice_word_t)(ALL_ONES >> (LATTICE_WBITS - 1 - (unsigned)x1 % LATTICE_WBITS));
    for (y = 0; y < 2; y++) {
        const lattice_word_t *w = lat->w[LATTICE_OCC][y];
        if (i0 == i1) {
            n += lattice_popcount((lattice_word_t)(w[i0] & lo & hi));
            continue;
        }
        n += lattice_popcount((lattice_word_t)(w[i0] & lo));
        for (i = i0 + 1; i < i1; i++)
            n += lattice_popcount(w[i]);
        n += lattice_popcount((lattice_word_t)(w[i1] & hi));
    }
    return n;
}

unsigned lattice_particles(const lattice_t *lat)
{
    return lattice_count(lat, 0, lat->L - 1);
}
