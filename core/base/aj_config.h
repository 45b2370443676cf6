/* aj_config.h - every compile-time option of antjam's core, in one place.
 *
 * Each option is a plain macro that a build may set with -D; the defaults below
 * are what every board gets unless its board.mk says otherwise. Nothing here
 * changes results: for the same parameters and seed, every combination of
 * options gives the same bytes (only capacities and speed differ).
 */
#ifndef AJ_CONFIG_H
#define AJ_CONFIG_H

/* ANTJAM_BOARD: defined by every board build of this tree (boards/firmware.mk),
 * which sets the options below with -D flags. An AVR build without it, as
 * the Arduino IDE's of the antjam library, which passes no flags of its own,
 * gets the options the target needs from aj_target.h, chosen from the
 * compiler's macros; any it does set are kept. */
#if defined(__AVR__) && !defined(ANTJAM_BOARD)
#include "base/aj_target.h"
#endif

/* ANTJAM_MAX_L: the largest lane length L the lattice can hold. The lattice is
 * statically sized from it (6 bit planes of MAX_L + 2 bits). Must be at least 2
 * and below 32768 (cluster sums are kept in 32-bit fixed point, see cluster.h). */
#ifndef ANTJAM_MAX_L
#define ANTJAM_MAX_L 500
#endif

/* ANTJAM_WORD_BITS: width of one lattice word, 8, 16, 32 or 64. 32 suits
 * 32-bit cores; 8 suits AVR, where a variable 32-bit shift is a loop; 64 suits
 * a 64-bit host (the PBC tracker's window is one word there). */
#ifndef ANTJAM_WORD_BITS
#define ANTJAM_WORD_BITS 32
#endif

/* ANTJAM_NO_INTRINSICS: define to use portable C instead of the compiler's
 * count-trailing-zeros / count-leading-zeros / popcount builtins (aj_util.h
 * holds both). */

/* ANTJAM_NO_ERRSTR: define to drop the error message strings (aj_strerror then
 * returns "" for every code) and save their ROM on the smallest boards. */

/* ANTJAM_NO_INT128: define to do the 64x64 -> 128-bit products and 128/64
 * divisions of fx.h in portable 32-bit pieces even where the compiler
 * has unsigned __int128. Both ways give the same bits (tests/unit/test_fx.c
 * and `make check-langevin-identity` check it); only the speed differs. */

/* ANTJAM_ROM and ANTJAM_ROM_READ_U32(ptr): where the constant tables of fx.c and
 * normal.c live and how a uint32_t of them is read. By default they are
 * ordinary const arrays. A Harvard-architecture board (AVR) keeps them in
 * flash instead: its board.mk sets ANTJAM_ROM to __attribute__((progmem)) and
 * ANTJAM_ROM_READ_U32 to a flash read (pgm_read_dword, via -include
 * avr/pgmspace.h). The tables are about 1.2 KiB in all. */
#ifndef ANTJAM_ROM
#define ANTJAM_ROM
#endif
#ifndef ANTJAM_ROM_READ_U32
#define ANTJAM_ROM_READ_U32(ptr) (*(ptr))
#endif

/* ANTJAM_NO_LANGEVIN: define to build the console (console.h) with the SCA
 * alone: `set model langevin` is then refused. For a board whose flash does
 * not hold both models with the console (the Langevin model's 64- and
 * 128-bit fixed point is large on an 8-bit core). Every board's firmware has
 * both; the uno's unit tests are built with it, as its console suites with
 * both models would not fit 32 KiB with the test harness. */

/* ANTJAM_FX_SMALL: define to build fx.h's 128-bit helpers as loops over
 * the numbers' bytes, and the Langevin step and the normal draw (normal.h)
 * as calls rather than inlined: the same exact integer results in a fraction
 * of the flash on an 8-bit core, and slower. Needs a little-endian target.
 * `make check-identity` compares a host build with it byte for byte. */

/* ANTJAM_NO_RFREE: define to leave out the rejection-free engine (rfree.h):
 * engine_t is then the sequential engine's sca_t alone, and the console refuses
 * `set engine rejection-free`. Its state is several KB more than the
 * sequential engine's at ANTJAM_MAX_L = 500 (rfree.h gives the size), which
 * the uno's 2 KiB and the bluepill's 8 KiB of RAM cannot hold with the
 * console. */

/* ANTJAM_NO_RECORD: define to leave out of the SCA's state what only the
 * host's commands read (cli/record.c, antjam drift), never the console: the
 * number of clusters and their summed sizes and the joining events in the
 * counters (sca_counts_t: cluster_sum, size_sum, joining_events), and the
 * seed and initial condition in sca_t.p (sca_kept_params_t). 34 bytes of
 * RAM less for the uno, and the flash of counting joins; a build with the
 * rejection-free engine needs it off (rfree_init takes sca_t.p whole in the
 * tests), and one with 8-bit words needs it on (sca_avr.c counts no joins). */

/* ANTJAM_TERSE_HELP: define to make the console's `help` two lines, the
 * command words and the parameter names, without a description of each
 * (docs/protocol.md has them): some 260 bytes less of flash. For the uno,
 * whose console with the view format and the demo does not fit its flash
 * budget otherwise. */

/* ANTJAM_ROM_READ_U8(ptr): one byte of an ANTJAM_ROM string (the console's texts and
 * aj_strerror's messages; fmt_str_rom prints one). The uno's board.mk sets it
 * to pgm_read_byte. */
#ifndef ANTJAM_ROM_READ_U8
#define ANTJAM_ROM_READ_U8(ptr) (*(ptr))
#endif

/* ANTJAM_ROM_READ_FN(type, ptr): a function pointer of that type from an
 * ANTJAM_ROM table (the console's table of the models). The uno's board.mk
 * reads it with pgm_read_word. */
#ifndef ANTJAM_ROM_READ_FN
#define ANTJAM_ROM_READ_FN(type, ptr) (*(ptr))
#endif

#if ANTJAM_MAX_L < 2 || ANTJAM_MAX_L > 32767
#error "ANTJAM_MAX_L must be in 2 .. 32767"
#endif
#if ANTJAM_WORD_BITS != 8 && ANTJAM_WORD_BITS != 16 && ANTJAM_WORD_BITS != 32 && \
    ANTJAM_WORD_BITS != 64
#error "ANTJAM_WORD_BITS must be 8, 16, 32 or 64"
#endif

/* The compiler's hints (AJ_HOT_INLINE, AJ_LIKELY, AJ_UNROLL, ...) and its
 * bit-count builtins are not options but facts of the compiler and the
 * target: they are in aj_util.h. */

#define ANTJAM_VERSION "0.1.0"

#endif
