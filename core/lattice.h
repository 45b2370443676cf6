/* lattice.h - the bit-packed two-lane lattice: occupancy, direction and
 * pheromone as bit planes of machine words. Owns lat_t.
 *
 * A cell (y, x), lane y in {0, 1}, column x in 0 .. L-1, is bit x of three
 * planes per lane: LAT_OCC (a particle is there), LAT_DIR (its direction is
 * rightward, d = +1; meaningless on an empty cell) and LAT_PHE (one unit of
 * pheromone). That is 3 bits per cell; every bit at a column >= L is always 0,
 * and the planes hold at least two such columns, so scans never test bounds
 * inside a word loop.
 *
 * Columns: a column is the pair of cells at one x. The scans below work a word
 * at a time on the column-occupancy map (lane 0 OR lane 1).
 */
#ifndef LATTICE_H
#define LATTICE_H

#include <stdbool.h>
#include <stdint.h>
#include "aj_config.h"
#include "aj_util.h"

#if ANTJAM_WORD_BITS == 8
typedef uint8_t lat_word_t;
#elif ANTJAM_WORD_BITS == 16
typedef uint16_t lat_word_t;
#elif ANTJAM_WORD_BITS == 32
typedef uint32_t lat_word_t;
#else
typedef uint64_t lat_word_t;
#endif

#define LAT_WBITS ANTJAM_WORD_BITS
/* Words per plane and lane: MAX_L columns plus two always-empty ones. */
#define LAT_WORDS ((ANTJAM_MAX_L + 2 + LAT_WBITS - 1) / LAT_WBITS)

enum { LAT_OCC = 0, LAT_DIR = 1, LAT_PHE = 2, LAT_PLANES = 3 };

/* The state of a column, for space-time diagrams. */
typedef enum {
    LAT_COL_EMPTY = 0, /* no particle */
    LAT_COL_RIGHT = 1, /* only rightward particles */
    LAT_COL_LEFT = 2,  /* only leftward particles */
    LAT_COL_BOTH = 3   /* one of each */
} lat_col_t;

typedef struct {
    /* w[plane][lane][word]: bit (x % LAT_WBITS) of word (x / LAT_WBITS). */
    lat_word_t w[LAT_PLANES][2][LAT_WORDS];
    /* Lane length in cells, 2 .. ANTJAM_MAX_L. */
    uint16_t L;
} lat_t;

/* The mask of column x within its word. With 8-bit words (AVR, which has no
 * barrel shifter) a table of eight masks beats a variable shift loop. */
#if LAT_WBITS == 8
extern const uint8_t lat_bit_mask[8];
#define LAT_BIT(x) (lat_bit_mask[(unsigned)(x) & 7u])
#else
#define LAT_BIT(x) ((lat_word_t)((lat_word_t)1 << ((unsigned)(x) % LAT_WBITS)))
#endif
#if LAT_WBITS == 8 && LAT_WORDS <= 256
/* x / 8 in bytes (x < 2048): avr-gcc makes a loop of a 16-bit shift by 3. */
AJ_HOT_INLINE uint8_t lat_word8_(unsigned x)
{
    return (uint8_t)((uint8_t)((uint8_t)(x >> 8) << 5) | aj_shr3_u8((uint8_t)x));
}
#define LAT_WORD(x) lat_word8_((unsigned)(x))
#else
#define LAT_WORD(x) ((unsigned)(x) / LAT_WBITS)
#endif

/* Bit counts on one word (aj_util.h gives them and their portable
 * fallbacks). lat_ctz: index of the lowest set bit; lat_msb: of the highest
 * (m != 0); lat_popcount: the number of set bits. */
#if LAT_WBITS == 64
#define lat_ctz(m) aj_ctz64(m)
#define lat_msb(m) aj_msb64(m)
#define lat_popcount(m) aj_popcount64(m)
#elif LAT_WBITS == 8
/* With 8-bit words (AVR) on bytes (lattice.c): the 32-bit builtins are
 * library calls there, and the 32-bit SWAR sum a 32-bit multiply (another
 * call). One copy of each, not one per file that uses them. */
int lat_ctz8_(uint8_t m);
int lat_msb8_(uint8_t m);
unsigned lat_popcount8_(uint8_t m);
#define lat_ctz(m) lat_ctz8_((uint8_t)(m))
#define lat_msb(m) lat_msb8_((uint8_t)(m))
#define lat_popcount(m) lat_popcount8_((uint8_t)(m))
#else
#define lat_ctz(m) aj_ctz32(m)
#define lat_msb(m) aj_msb32(m)
#define lat_popcount(m) aj_popcount32(m)
#endif

/* Word i of the column map: bit x % LAT_WBITS is set when column x holds a
 * particle in either lane. */
static inline lat_word_t lat_col_word(const lat_t *lat, unsigned i)
{
    return (lat_word_t)(lat->w[LAT_OCC][0][i] | lat->w[LAT_OCC][1][i]);
}

/* Empty every cell and set the lane length (L must already be valid). */
void lat_clear(lat_t *lat, uint16_t L);

static inline bool lat_get(const lat_t *lat, int plane, int y, int x)
{
    return (lat->w[plane][y][LAT_WORD(x)] & LAT_BIT(x)) != 0;
}

static inline void lat_set(lat_t *lat, int plane, int y, int x)
{
    lat->w[plane][y][LAT_WORD(x)] |= LAT_BIT(x);
}

static inline void lat_clr(lat_t *lat, int plane, int y, int x)
{
    lat->w[plane][y][LAT_WORD(x)] &= (lat_word_t)~LAT_BIT(x);
}

static inline bool lat_col_occupied(const lat_t *lat, int x)
{
    return lat_get(lat, LAT_OCC, 0, x) || lat_get(lat, LAT_OCC, 1, x);
}

/* The state of column x. */
lat_col_t lat_column(const lat_t *lat, int x);

/* The smallest occupied column >= from, or L when there is none. */
int lat_next_occ(const lat_t *lat, int from);

/* The smallest c >= from (from <= L) with columns c and c+1 both empty; columns
 * >= L count as empty, so the answer is at most L. */
int lat_next_gap2(const lat_t *lat, int from);

/* The largest c <= from (from >= 0) with columns c and c+1 both empty; columns
 * < 0 count as empty, so the answer is at least -2. */
int lat_prev_gap2(const lat_t *lat, int from);

/* The number of particles (both lanes) in columns x0 .. x1, 0 <= x0 <= x1 < L. */
unsigned lat_count(const lat_t *lat, int x0, int x1);

/* The number of particles on the whole lattice. */
unsigned lat_particles(const lat_t *lat);

#endif
