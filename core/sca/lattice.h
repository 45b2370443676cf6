/* lattice.h - the bit-packed two-lane lattice: occupancy, direction and
 * pheromone as bit planes of machine words. Owns lattice_t.
 *
 * A cell (y, x), lane y in {0, 1}, column x in 0 .. L-1, is bit x of three
 * planes per lane: LATTICE_OCC (a particle is there), LATTICE_DIR (its direction is
 * rightward, d = +1; meaningless on an empty cell) and LATTICE_PHE (one unit of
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
#include "base/aj_config.h"
#include "base/aj_util.h"

#if ANTJAM_WORD_BITS == 8
typedef uint8_t lattice_word_t;
#elif ANTJAM_WORD_BITS == 16
typedef uint16_t lattice_word_t;
#elif ANTJAM_WORD_BITS == 32
typedef uint32_t lattice_word_t;
#else
typedef uint64_t lattice_word_t;
#endif

#define LATTICE_WBITS ANTJAM_WORD_BITS
/* Words per plane and lane: MAX_L columns plus two always-empty ones. */
#define LATTICE_WORDS ((ANTJAM_MAX_L + 2 + LATTICE_WBITS - 1) / LATTICE_WBITS)

enum { LATTICE_OCC = 0, LATTICE_DIR = 1, LATTICE_PHE = 2, LATTICE_PLANES = 3 };

/* The state of a column, for space-time diagrams. */
typedef enum {
    LATTICE_COL_EMPTY = 0, /* no particle */
    LATTICE_COL_RIGHT = 1, /* only rightward particles */
    LATTICE_COL_LEFT = 2,  /* only leftward particles */
    LATTICE_COL_BOTH = 3   /* one of each */
} lattice_col_t;

typedef struct {
    /* w[plane][lane][word]: bit (x % LATTICE_WBITS) of word (x / LATTICE_WBITS). */
    lattice_word_t w[LATTICE_PLANES][2][LATTICE_WORDS];
    /* Lane length in cells, 2 .. ANTJAM_MAX_L. */
    uint16_t L;
} lattice_t;

/* The mask of column x within its word. With 8-bit words (AVR, which has no
 * barrel shifter) a table of eight masks beats a variable shift loop. */
#if LATTICE_WBITS == 8
extern const uint8_t lattice_bit_mask[8];
#define LATTICE_BIT(x) (lattice_bit_mask[(unsigned)(x) & 7u])
#else
#define LATTICE_BIT(x) ((lattice_word_t)((lattice_word_t)1 << ((unsigned)(x) % LATTICE_WBITS)))
#endif
#if LATTICE_WBITS == 8 && LATTICE_WORDS <= 256
/* x / 8 in bytes (x < 2048): avr-gcc makes a loop of a 16-bit shift by 3. */
AJ_HOT_INLINE uint8_t lattice_word8_(unsigned x)
{
    return (uint8_t)((uint8_t)((uint8_t)(x >> 8) << 5) | aj_shr3_u8((uint8_t)x));
}
#define LATTICE_WORD(x) lattice_word8_((unsigned)(x))
#else
#define LATTICE_WORD(x) ((unsigned)(x) / LATTICE_WBITS)
#endif

/* Bit counts on one word (aj_util.h gives them and their portable
 * fallbacks). lattice_ctz: index of the lowest set bit; lattice_msb: of the highest
 * (m != 0); lattice_popcount: the number of set bits. */
#if LATTICE_WBITS == 64
#define lattice_ctz(m) aj_ctz64(m)
#define lattice_msb(m) aj_msb64(m)
#define lattice_popcount(m) aj_popcount64(m)
#elif LATTICE_WBITS == 8
/* With 8-bit words (AVR) on bytes (lattice.c): the 32-bit builtins are
 * library calls there, and the 32-bit SWAR sum a 32-bit multiply (another
 * call). One copy of each, not one per file that uses them. */
int lattice_ctz8_(uint8_t m);
int lattice_msb8_(uint8_t m);
unsigned lattice_popcount8_(uint8_t m);
#define lattice_ctz(m) lattice_ctz8_((uint8_t)(m))
#define lattice_msb(m) lattice_msb8_((uint8_t)(m))
#define lattice_popcount(m) lattice_popcount8_((uint8_t)(m))
#else
#define lattice_ctz(m) aj_ctz32(m)
#define lattice_msb(m) aj_msb32(m)
#define lattice_popcount(m) aj_popcount32(m)
#endif

/* Word i of the column map: bit x % LATTICE_WBITS is set when column x holds a
 * particle in either lane. */
static inline lattice_word_t lattice_col_word(const lattice_t *lat, unsigned i)
{
    return (lattice_word_t)(lat->w[LATTICE_OCC][0][i] | lat->w[LATTICE_OCC][1][i]);
}

/* Empty every cell and set the lane length (L must already be valid). */
void lattice_clear(lattice_t *lat, uint16_t L);

static inline bool lattice_get(const lattice_t *lat, int plane, int y, int x)
{
    return (lat->w[plane][y][LATTICE_WORD(x)] & LATTICE_BIT(x)) != 0;
}

static inline void lattice_set(lattice_t *lat, int plane, int y, int x)
{
    lat->w[plane][y][LATTICE_WORD(x)] |= LATTICE_BIT(x);
}

static inline void lattice_clr(lattice_t *lat, int plane, int y, int x)
{
    lat->w[plane][y][LATTICE_WORD(x)] &= (lattice_word_t)~LATTICE_BIT(x);
}

static inline bool lattice_col_occupied(const lattice_t *lat, int x)
{
    return lattice_get(lat, LATTICE_OCC, 0, x) || lattice_get(lat, LATTICE_OCC, 1, x);
}

/* The state of column x. */
lattice_col_t lattice_column(const lattice_t *lat, int x);

/* The smallest occupied column >= from, or L when there is none. */
int lattice_next_occ(const lattice_t *lat, int from);

/* The smallest c >= from (from <= L) with columns c and c+1 both empty; columns
 * >= L count as empty, so the answer is at most L. */
int lattice_next_gap2(const lattice_t *lat, int from);

/* The largest c <= from (from >= 0) with columns c and c+1 both empty; columns
 * < 0 count as empty, so the answer is at least -2. */
int lattice_prev_gap2(const lattice_t *lat, int from);

/* The number of particles (both lanes) in columns x0 .. x1, 0 <= x0 <= x1 < L. */
unsigned lattice_count(const lattice_t *lat, int x0, int x1);

/* The number of particles on the whole lattice. */
unsigned lattice_particles(const lattice_t *lat);

#endif
