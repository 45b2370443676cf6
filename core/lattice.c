/* lattice.c - word-at-a-time scans of the bit-packed lattice. */
#include "lattice.h"

#define ALL_ONES ((lat_word_t)~(lat_word_t)0)

#if LAT_WBITS == 8
const uint8_t lat_bit_mask[8] = {1u, 2u, 4u, 8u, 16u, 32u, 64u, 128u};

int lat_ctz8_(uint8_t m)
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

int lat_msb8_(uint8_t m)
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

unsigned lat_popcount8_(uint8_t m)
{
    uint8_t v = (uint8_t)(m - ((m >> 1) & 0x55u));
    v = (uint8_t)((v & 0x33u) + ((v >> 2) & 0x33u));
    return (uint8_t)((v + (v >> 4)) & 0x0Fu);
}
#endif

/* Bit c of the result: columns c and c+1 are both empty. */
static inline lat_word_t gap2_word(const lat_t *lat, unsigned i)
{
    lat_word_t e = (lat_word_t)~lat_col_word(lat, i);
    lat_word_t next = (i + 1 < LAT_WORDS) ? (lat_word_t)~lat_col_word(lat, i + 1) : ALL_ONES;
    return (lat_word_t)(e & ((lat_word_t)(e >> 1) | (lat_word_t)(next << (LAT_WBITS - 1))));
}

void lat_clear(lat_t *lat, uint16_t L)
{
    unsigned p, y, i;
    for (p = 0; p < LAT_PLANES; p++)
        for (y = 0; y < 2; y++)
            for (i = 0; i < LAT_WORDS; i++)
                lat->w[p][y][i] = 0;
    lat->L = L;
}

lat_col_t lat_column(const lat_t *lat, int x)
{
    unsigned r = 0, y;
    for (y = 0; y < 2; y++)
        if (lat_get(lat, LAT_OCC, (int)y, x))
            r |= lat_get(lat, LAT_DIR, (int)y, x) ? LAT_COL_RIGHT : LAT_COL_LEFT;
    return (lat_col_t)r;
}

/* The words a forward scan reads: the occupied columns, or the gaps of two. */
typedef lat_word_t (*lat_word_fn)(const lat_t *lat, unsigned i);

/* The first set bit at or after bit from (0 <= from < L) of word(lat, 0),
 * word(lat, 1), ..., or L when there is none: the one forward scan, inlined
 * into each caller so that word is a direct call there. */
AJ_HOT_INLINE int scan_up(const lat_t *lat, int from, lat_word_fn word)
{
    unsigned i = (unsigned)from / LAT_WBITS;
    lat_word_t m = (lat_word_t)(word(lat, i) &
                                (lat_word_t)(ALL_ONES << ((unsigned)from % LAT_WBITS)));
    while (!m) {
        if (++i >= LAT_WORDS)
            return lat->L; /* for gaps unreachable: columns L and L+1 are empty */
        m = word(lat, i);
    }
    return (int)(i * LAT_WBITS) + lat_ctz(m);
}

int lat_next_occ(const lat_t *lat, int from)
{
    if (from >= (int)lat->L)
        return lat->L;
    return scan_up(lat, from < 0 ? 0 : from, lat_col_word);
}

int lat_next_gap2(const lat_t *lat, int from)
{
    if (from < 0)
        from = 0;
    if (from >= (int)lat->L)
        return from;
    return scan_up(lat, from, gap2_word);
}

int lat_prev_gap2(const lat_t *lat, int from)
{
    unsigned i;
    lat_word_t m;
    if (from < 0)
        return -2;
    if (from > (int)lat->L)
        from = lat->L;
    i = (unsigned)from / LAT_WBITS;
    m = (lat_word_t)(gap2_word(lat, i) &
                     (lat_word_t)(ALL_ONES >> (LAT_WBITS - 1 - (unsigned)from % LAT_WBITS)));
    while (!m) {
        if (i == 0)
            return lat_col_occupied(lat, 0) ? -2 : -1;
        m = gap2_word(lat, --i);
    }
    return (int)(i * LAT_WBITS) + lat_msb(m);
}

unsigned lat_count(const lat_t *lat, int x0, int x1)
{
    unsigned i0 = (unsigned)x0 / LAT_WBITS, i1 = (unsigned)x1 / LAT_WBITS, i, y, n = 0;
    lat_word_t lo = (lat_word_t)(ALL_ONES << ((unsigned)x0 % LAT_WBITS));
    lat_word_t hi = (lat_word_t)(ALL_ONES >> (LAT_WBITS - 1 - (unsigned)x1 % LAT_WBITS));
    for (y = 0; y < 2; y++) {
        const lat_word_t *w = lat->w[LAT_OCC][y];
        if (i0 == i1) {
            n += lat_popcount((lat_word_t)(w[i0] & lo & hi));
            continue;
        }
        n += lat_popcount((lat_word_t)(w[i0] & lo));
        for (i = i0 + 1; i < i1; i++)
            n += lat_popcount(w[i]);
        n += lat_popcount((lat_word_t)(w[i1] & hi));
    }
    return n;
}

unsigned lat_particles(const lat_t *lat)
{
    return lat_count(lat, 0, lat->L - 1);
}
