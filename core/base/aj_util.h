/* aj_util.h - what antjam's core asks of the compiler and the target, in one
 * place: bit counts on a word, branch and inlining hints, and the one fact of
 * a target's instruction set that changes how the core spells an operation.
 *
 * aj_config.h holds the options a build chooses; this header holds what the
 * compiler and the target decide, so that no other file of core/ names a
 * builtin or tests a compiler or target macro (but aj_target.h, the options
 * of a build that sets none, from the target's macros). Each bit count has a portable
 * fallback that gives the same result (ANTJAM_NO_INTRINSICS selects it, and
 * `make check-identity` compares a build with it byte for byte). Each hint
 * is wrapped in #ifndef, so that a board can give its own with -D.
 */
#ifndef AJ_UTIL_H
#define AJ_UTIL_H

#include <stdint.h>
#include "base/aj_config.h"

#if defined(__GNUC__) || defined(__clang__)
#define AJ_GNUC_ 1
#else
#define AJ_GNUC_ 0
#endif

/* ---- hints ----------------------------------------------------------------- */

/* AJ_HOT_INLINE: for the few functions on an update's hot path. */
#ifndef AJ_HOT_INLINE
#if AJ_GNUC_
#define AJ_HOT_INLINE static inline __attribute__((always_inline))
#else
#define AJ_HOT_INLINE static inline
#endif
#endif

/* AJ_NOINLINE: a function kept out of line, so that its caller's loop keeps
 * what it needs in registers. */
#ifndef AJ_NOINLINE
#if AJ_GNUC_
#define AJ_NOINLINE __attribute__((noinline))
#else
#define AJ_NOINLINE
#endif
#endif

/* AJ_LIKELY(cond), AJ_UNLIKELY(cond): a branch the compiler should lay out
 * as the common one, or as the rare one. */
#ifndef AJ_LIKELY
#if AJ_GNUC_
#define AJ_LIKELY(cond) __builtin_expect(!!(cond), 1)
#define AJ_UNLIKELY(cond) __builtin_expect(!!(cond), 0)
#else
#define AJ_LIKELY(cond) (cond)
#define AJ_UNLIKELY(cond) (cond)
#endif
#endif

/* AJ_UNROLL(n): unroll the loop that follows n times, where the compiler
 * knows how (GCC 8 and later, clang); nothing elsewhere (the AVR's GCC 5,
 * which refuses the pragma under -Werror). */
#ifndef AJ_UNROLL
#if (defined(__GNUC__) && __GNUC__ >= 8) || defined(__clang__)
#define AJ_PRAGMA_(x) _Pragma(#x)
#define AJ_UNROLL(n) AJ_PRAGMA_(GCC unroll n)
#else
#define AJ_UNROLL(n)
#endif
#endif

/* ---- the target ------------------------------------------------------------ */

/* AJ_NO_BARREL_SHIFTER: 1 where a shift by k bits of a 32-bit value costs a
 * k-step loop and a 32-bit multiply a library call (AVR), so that rng.h
 * spells its rotations and multiplications as byte moves, short shifts and
 * adds (the same bits); 0 elsewhere. */
#ifndef AJ_NO_BARREL_SHIFTER
#ifdef __AVR__
#define AJ_NO_BARREL_SHIFTER 1
#else
#define AJ_NO_BARREL_SHIFTER 0
#endif
#endif

/* AJ_AVR_ASM: 1 where core/ uses its AVR assembly (rng.c's generator step,
 * the MCS loop of sca_avr_scan.c, aj_shr3_u8 below), which gives the same
 * bits as the C (the unit suites and the identity runs on the uno check
 * it), 0 for the C alone (a board may set -DAJ_AVR_ASM=0 to compare). */
#ifndef AJ_AVR_ASM
#ifdef __AVR__
#define AJ_AVR_ASM 1
#else
#define AJ_AVR_ASM 0
#endif
#endif

/* aj_shr3_u8(v): v >> 3 on a byte. avr-gcc widens it to a 16-bit shift
 * loop; three single shifts on AVR. */
AJ_HOT_INLINE uint8_t aj_shr3_u8(uint8_t v)
{
#if AJ_AVR_ASM
    __asm__("lsr %0\n\tlsr %0\n\tlsr %0" : "+r"(v));
    return v;
#else
    return (uint8_t)(v >> 3);
#endif
}

/* ---- bit counts ------------------------------------------------------------ */

/* AJ_BUILTIN_BITS_: the compiler's count-zeros builtins are used. */
#if AJ_GNUC_ && !defined(ANTJAM_NO_INTRINSICS)
#define AJ_BUILTIN_BITS_ 1
#else
#define AJ_BUILTIN_BITS_ 0
#endif

/* aj_ctz32, aj_ctz64: the index of the lowest set bit of m, 0 .. 31 or
 * 0 .. 63 (m != 0). aj_msb32, aj_msb64: the index of the highest set bit of
 * m (m != 0). aj_clz64: the number of leading zero bits of x, 0 .. 64 (64
 * for x = 0). The builtins where the compiler has them (the 32-bit ones go
 * through unsigned long, which is at least 32 bits on every target: int is
 * 16 on AVR); else one portable loop each, on 64 bits for either width. */
#if AJ_BUILTIN_BITS_
static inline int aj_ctz32(uint32_t m)
{
    return __builtin_ctzl((unsigned long)m);
}

static inline int aj_ctz64(uint64_t m)
{
    return __builtin_ctzll((unsigned long long)m);
}

static inline int aj_msb32(uint32_t m)
{
    return (int)(sizeof(unsigned long) * 8 - 1) - __builtin_clzl((unsigned long)m);
}

static inline int aj_msb64(uint64_t m)
{
    return 63 - __builtin_clzll((unsigned long long)m);
}

static inline unsigned aj_clz64(uint64_t x)
{
    return x ? (unsigned)__builtin_clzll(x) : 64u;
}
#else
static inline int aj_ctz64(uint64_t m)
{
    int n = 0;
    while (!(m & 1u)) {
        m >>= 1;
        n++;
    }
    return n;
}

static inline int aj_msb64(uint64_t m)
{
    int n = 0;
    while (m >>= 1)
        n++;
    return n;
}

static inline int aj_ctz32(uint32_t m)
{
    return aj_ctz64(m);
}

static inline int aj_msb32(uint32_t m)
{
    return aj_msb64(m);
}

static inline unsigned aj_clz64(uint64_t x)
{
    return x ? 63u - (unsigned)aj_msb64(x) : 64u;
}
#endif

/* aj_popcount32, aj_popcount64: the number of set bits of m. The instruction
 * where the target has one, else a SWAR sum (a libgcc call would cost more
 * than these dozen operations). */
#if AJ_BUILTIN_BITS_ && (defined(__POPCNT__) || defined(__aarch64__))
#define AJ_POPCOUNT_INSN_ 1
#else
#define AJ_POPCOUNT_INSN_ 0
#endif

/* The one body of both widths, for an unsigned type T: the instruction, or
 * the SWAR sum of bit pairs, nibbles and bytes, whose masks are T's all-ones
 * divided (~0 / 3 = 0x55.., ~0 / 15 * 3 = 0x33.., ~0 / 255 * 15 = 0x0F..);
 * the multiply by ~0 / 255 = 0x01.. adds the bytes into the top one. */
#define AJ_ONES_(T) ((T)~(T)0)
#if AJ_POPCOUNT_INSN_
#define AJ_POPCOUNT_BODY_(T, m) return (unsigned)__builtin_popcountll((unsigned long long)(m))
#else
#define AJ_POPCOUNT_BODY_(T, m)                                                          \
    T v = (m);                                                                           \
    v = (T)(v - ((v >> 1) & (T)(AJ_ONES_(T) / 3u)));                                     \
    v = (T)((v & (T)(AJ_ONES_(T) / 15u * 3u)) + ((v >> 2) & (T)(AJ_ONES_(T) / 15u * 3u))); \
    v = (T)((v + (v >> 4)) & (T)(AJ_ONES_(T) / 255u * 15u));                             \
    return (unsigned)((T)(v * (T)(AJ_ONES_(T) / 255u)) >> (sizeof(T) - 1u) * 8u)
#endif

static inline unsigned aj_popcount32(uint32_t m)
{
    AJ_POPCOUNT_BODY_(uint32_t, m);
}

static inline unsigned aj_popcount64(uint64_t m)
{
    AJ_POPCOUNT_BODY_(uint64_t, m);
}

#endif
