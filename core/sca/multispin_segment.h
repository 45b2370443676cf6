/* multispin_segment.h - a cell's row segment of a word of several lanes
 * (multispin.h's lane-major lw), read into words and written back: the
 * three planes of padded columns x - 1, x, x + 1 of one row, in each lane
 * at its own x and row. Only multispin.c's update includes it, and only
 * where MULTISPIN_LANES > 1.
 *
 * Lane i's segment is MULTISPIN_SEG adjacent lane words from lw[i][y][x -
 * 1][0] on: word j is plane j % 3 of column x - 1 + j / 3. Its first 8 are
 * loaded as 8 / MULTISPIN_LANES vectors of MULTISPIN_LANES lane words (one
 * load each); for each such chunk the MULTISPIN_LANES lanes' vectors are a
 * square matrix of lane words, row i lane i's, and transposing it in
 * registers (constant shuffles) makes row j the word of segment word j of
 * every lane. The 9th word is gathered lane by lane. Writing back is the
 * same backwards: the transpose is its own inverse. The lanes' segments
 * never overlap (each lane has its own rows), so the loads and stores of
 * different lanes never alias. */
#ifndef MULTISPIN_SEGMENT_H
#define MULTISPIN_SEGMENT_H

#include "sca/multispin.h"
#include "base/aj_util.h"

#if MULTISPIN_LANES > 1

/* Lane words in a segment, and in its vector-loaded part. */
#define MULTISPIN_SEG 9u
#define MULTISPIN_SEG_VEC 8u

/* A word loaded from or stored to lane words of any alignment. */
typedef multispin_lane_t multispin_uword_t
    __attribute__((vector_size(ANTJAM_MS_BITS / 8), aligned(sizeof(multispin_lane_t)), may_alias));

/* A shuffle of a and b with the constant indices m, a parenthesized list
 * (0 .. MULTISPIN_LANES - 1 for a's lanes, the next for b's): clang's
 * builtin takes them as arguments, GCC's as a vector. */
#define MULTISPIN_UNPAREN(...) __VA_ARGS__
#if defined(__clang__)
#define MULTISPIN_SHUFV(a, b, ...) __builtin_shufflevector(a, b, __VA_ARGS__)
#else
#define MULTISPIN_SHUFV(a, b, ...) __builtin_shuffle(a, b, (multispin_word_t){__VA_ARGS__})
#endif
#define MULTISPIN_SHUF(a, b, m) MULTISPIN_SHUFV(a, b, MULTISPIN_UNPAREN m)

/* Rows i and j = i + h (i & h == 0) of a transpose level: they swap the
 * off-diagonal h x h blocks of their 2h x 2h block; the level's masks m
 * are the shuffles giving the new row i and row j. */
#define MULTISPIN_TPAIR_(r, i, j, lo, hi)                                                                   \
    do {                                                                                               \
        multispin_word_t a_ = (r)[i], b_ = (r)[j];                                                     \
        (r)[i] = MULTISPIN_SHUF(a_, b_, lo);                                                           \
        (r)[j] = MULTISPIN_SHUF(a_, b_, hi);                                                           \
    } while (0)
#define MULTISPIN_TPAIR(r, i, j, m) MULTISPIN_TPAIR_(r, i, j, m)

/* Transpose the MULTISPIN_LANES x MULTISPIN_LANES matrix of lane words r
 * (lane j of r[i] goes to lane i of r[j]): one level per bit of a lane's
 * index, h = 4, 2, 1. */
AJ_HOT_INLINE void multispin_transpose(multispin_word_t *r)
{
#if MULTISPIN_LANES == 8
#define MULTISPIN_T4 (0, 1, 2, 3, 8, 9, 10, 11), (4, 5, 6, 7, 12, 13, 14, 15)
#define MULTISPIN_T2 (0, 1, 8, 9, 4, 5, 12, 13), (2, 3, 10, 11, 6, 7, 14, 15)
#define MULTISPIN_T1 (0, 8, 2, 10, 4, 12, 6, 14), (1, 9, 3, 11, 5, 13, 7, 15)
    MULTISPIN_TPAIR(r, 0, 4, MULTISPIN_T4);
    MULTISPIN_TPAIR(r, 1, 5, MULTISPIN_T4);
    MULTISPIN_TPAIR(r, 2, 6, MULTISPIN_T4);
    MULTISPIN_TPAIR(r, 3, 7, MULTISPIN_T4);
    MULTISPIN_TPAIR(r, 0, 2, MULTISPIN_T2);
    MULTISPIN_TPAIR(r, 1, 3, MULTISPIN_T2);
    MULTISPIN_TPAIR(r, 4, 6, MULTISPIN_T2);
    MULTISPIN_TPAIR(r, 5, 7, MULTISPIN_T2);
    MULTISPIN_TPAIR(r, 0, 1, MULTISPIN_T1);
    MULTISPIN_TPAIR(r, 2, 3, MULTISPIN_T1);
    MULTISPIN_TPAIR(r, 4, 5, MULTISPIN_T1);
    MULTISPIN_TPAIR(r, 6, 7, MULTISPIN_T1);
#elif MULTISPIN_LANES == 4
#define MULTISPIN_T2 (0, 1, 4, 5), (2, 3, 6, 7)
#define MULTISPIN_T1 (0, 4, 2, 6), (1, 5, 3, 7)
    MULTISPIN_TPAIR(r, 0, 2, MULTISPIN_T2);
    MULTISPIN_TPAIR(r, 1, 3, MULTISPIN_T2);
    MULTISPIN_TPAIR(r, 0, 1, MULTISPIN_T1);
    MULTISPIN_TPAIR(r, 2, 3, MULTISPIN_T1);
#elif MULTISPIN_LANES == 2
#define MULTISPIN_T1 (0, 2), (1, 3)
    MULTISPIN_TPAIR(r, 0, 1, MULTISPIN_T1);
#else
#error "a transpose for this many lanes"
#endif
}

/* The segments whose first lane words are at base[i] in lane i, as
 * MULTISPIN_SEG words: s[j] is segment word j of every lane. */
AJ_HOT_INLINE void multispin_seg_load(const multispin_lane_t *const *base, multispin_word_t *s)
{
    unsigned c, i;
    AJ_UNROLL(8)
    for (c = 0; c < MULTISPIN_SEG_VEC; c += MULTISPIN_LANES) {
        multispin_word_t *r = s + c;
        AJ_UNROLL(8)
        for (i = 0; i < MULTISPIN_LANES; i++)
            r[i] = (multispin_word_t) * (const multispin_uword_t *)(const void *)(base[i] + c);
        multispin_transpose(r);
    }
    AJ_UNROLL(8)
    for (i = 0; i < MULTISPIN_LANES; i++)
        s[MULTISPIN_SEG_VEC][i] = base[i][MULTISPIN_SEG_VEC];
}

/* Write the segment words s back where multispin_seg_load read them (s is
 * clobbered). */
AJ_HOT_INLINE void multispin_seg_store(multispin_lane_t *const *base, multispin_word_t *s)
{
    unsigned c, i;
    AJ_UNROLL(8)
    for (i = 0; i < MULTISPIN_LANES; i++)
        base[i][MULTISPIN_SEG_VEC] = s[MULTISPIN_SEG_VEC][i];
    AJ_UNROLL(8)
    for (c = 0; c < MULTISPIN_SEG_VEC; c += MULTISPIN_LANES) {
        multispin_word_t *r = s + c;
        multispin_transpose(r);
        AJ_UNROLL(8)
        for (i = 0; i < MULTISPIN_LANES; i++)
            *(multispin_uword_t *)(void *)(base[i] + c) = (multispin_uword_t)r[i];
    }
}

#endif
#endif
