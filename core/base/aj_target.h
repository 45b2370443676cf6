/* aj_target.h - the options of a build that chooses none itself, taken from
 * what the compiler says of the target: the Arduino IDE's build of the
 * antjam library (`make arduino`), which can pass no flags of a library's.
 *
 * aj_config.h includes it for an AVR build without ANTJAM_BOARD. Every
 * board build of this tree (boards/firmware.mk) defines ANTJAM_BOARD and
 * sets its options with -D flags instead, so that nothing here reaches the
 * boards' firmware. Each option is one the uno's board.mk sets, for the
 * same reasons (aj_config.h gives them); an option the build does give
 * (-D, or a #define before the first include) is kept. Nothing here changes
 * results, as no option does.
 *
 * The flash a part has is known to the compiler only by its instruction
 * set: ELPM, the far flash read, exists on parts of more than 64 KiB (the
 * Mega 2560's 256 KiB), not on the Uno's 32 KiB. Its RAM is not known at
 * all, so the rejection-free engine's several KB stay out on every AVR.
 */
#ifndef AJ_TARGET_H
#define AJ_TARGET_H

#include <stdint.h>

#ifdef __AVR__
/* The lattice in bytes: AVR has no barrel shifter. */
#ifndef ANTJAM_WORD_BITS
#define ANTJAM_WORD_BITS 8
#endif
/* The sequential engine alone, and no record-only fields (which the
 * rejection-free engine would need). */
#ifndef ANTJAM_NO_RFREE
#define ANTJAM_NO_RFREE
#endif
#ifndef ANTJAM_NO_RECORD
#define ANTJAM_NO_RECORD
#endif

#ifndef __AVR_HAVE_ELPM__
/* At most 64 KiB of flash: the small fixed point, the terse help and the
 * SCA alone. With the Langevin model beside the console and the Arduino
 * core the Uno's Demo needs 36,712 B, over the 32,256 B its bootloader
 * leaves (docs/boards.md, "The Arduino IDE"); a part of 64 KiB
 * (ATmega644) goes without it too, as the compiler does not tell the two
 * apart. */
#ifndef ANTJAM_FX_SMALL
#define ANTJAM_FX_SMALL
#endif
#ifndef ANTJAM_TERSE_HELP
#define ANTJAM_TERSE_HELP
#endif
#ifndef ANTJAM_NO_LANGEVIN
#define ANTJAM_NO_LANGEVIN
#endif
#endif

/* Constant tables and texts in flash, read with LPM in its LPM Rd, Z+ form,
 * which every ATmega has (the Uno's, the Mega's, the Leonardo's); a part
 * small enough to lack it cannot hold the core anyway. The data lie in
 * the first 64 KiB of flash, where the linker puts .progmem on every part,
 * so Z alone reaches them. */
#ifndef ANTJAM_ROM
#define ANTJAM_ROM __attribute__((progmem))

static inline uint8_t aj_rom_u8_(const void *p)
{
    uint8_t v;
    __asm__("lpm %0, Z" : "=r"(v) : "z"(p));
    return v;
}

static inline uint16_t aj_rom_u16_(const void *p)
{
    uint16_t v;
    __asm__("lpm %A0, Z+\n\tlpm %B0, Z" : "=r"(v), "+z"(p));
    return v;
}

static inline uint32_t aj_rom_u32_(const void *p)
{
    uint32_t v;
    __asm__("lpm %A0, Z+\n\tlpm %B0, Z+\n\tlpm %C0, Z+\n\tlpm %D0, Z" : "=r"(v), "+z"(p));
    return v;
}

#define ANTJAM_ROM_READ_U8(ptr) aj_rom_u8_(ptr)
#define ANTJAM_ROM_READ_U32(ptr) aj_rom_u32_(ptr)
#define ANTJAM_ROM_READ_FN(type, ptr) ((type)aj_rom_u16_(ptr))
#endif
#endif /* __AVR__ */

#endif
