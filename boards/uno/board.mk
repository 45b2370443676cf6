# boards/uno: Arduino Uno (ATmega328P, 16 MHz, 32 KiB flash, 2 KiB RAM),
# run under simavr. 8-bit lattice words: AVR has no barrel shifter.
ARCH := avr
AVR_MCU := atmega328p
F_CPU := 16000000
CPU_FLAGS := -mmcu=$(AVR_MCU) -DF_CPU=$(F_CPU)UL
BOARD_CFLAGS := -DANTJAM_WORD_BITS=8
# The fixed-point library's 128-bit helpers as byte loops, the Langevin step
# and the normal draw as calls (core/base/aj_config.h: ANTJAM_FX_SMALL): with
# COLD_CFLAGS below the Langevin model's code is 12.4 KB instead of 21.9.
BOARD_CFLAGS += -DANTJAM_FX_SMALL
# Off the SCA's hot path (firmware.mk: COLD_CFLAGS), code size before speed:
# shared register saves in the prologues and epilogues, X not used as a
# pointer with an offset, and no inlining of small functions (together 2 KB
# less of the SCA's console, 4.6 KB less of the Langevin model's code); and
# no switch turned into a table of values, which avr-gcc would copy into RAM.
COLD_CFLAGS := -mcall-prologues -mstrict-X -fno-inline-small-functions \
               -fno-inline-functions-called-once -fno-tree-switch-conversion
# The sequential engine alone: the rejection-free engine's class arrays
# (core/sca/rfree.h, 6.5 KB at ANTJAM_MAX_L = 500) are three times the 2 KiB of RAM.
BOARD_CFLAGS += -DANTJAM_NO_RFREE
# A two-line help, the command words and the parameter names (core/base/aj_config.h:
# ANTJAM_TERSE_HELP): 258 bytes of flash less, which the Langevin model needs.
BOARD_CFLAGS += -DANTJAM_TERSE_HELP
# No cluster counts or joining events in the SCA's counters and no seed in
# its state (core/base/aj_config.h: ANTJAM_NO_RECORD): the console never
# prints them; 34 bytes of RAM, and the flash of counting joins.
BOARD_CFLAGS += -DANTJAM_NO_RECORD
BOARD_TEST_EXCLUDE := tests/unit/test_rfree.c
# Constant tables and texts in flash, not copied into the 2 KiB of RAM
# (core/base/aj_config.h: ANTJAM_ROM and its readers).
BOARD_CFLAGS += -include avr/pgmspace.h '-DANTJAM_ROM=__attribute__((progmem))' \
                -DANTJAM_ROM_READ_U8=pgm_read_byte -DANTJAM_ROM_READ_U32=pgm_read_dword \
                '-DANTJAM_ROM_READ_FN(type,ptr)=((type)pgm_read_word(ptr))'
# The receive ring (boards/common/rx_ring.h): 64 bytes, a paste of 64 bytes
# whole even while an MCS (about 20 ms at L = 500) keeps the main loop away.
BOARD_CFLAGS += -DRX_RING_SIZE=64
IMAGE := hex
# make size checks these (tools/size.sh): flash, static RAM (.data + .bss)
# and the deepest peak stack of the SCA, Langevin and console runs, in bytes:
# the 32 KiB less the 512 B bootloader, and the RAM and stack the uno has
# to spare with both models beside the console.
SIZE_BUDGET := 32256 768 512
# The tests: one image per suite (the suite table and its strings would not
# fit 32 KiB of flash at once), with a 64-column lattice to fit 2 KiB of RAM.
TEST_SPLIT := 1
TEST_MAX_L := 64
# Some suites' images come close to 32 KiB: shared register saves in the
# prologues and epilogues take 10% off them (not in the firmware, where they
# would cost stack and speed). The tests' console has the SCA alone
# (NO_LANGEVIN): with both models the console suites' images are some 8.5 KB
# over 32 KiB. The Langevin model's own suites (langevin, normal, reduced,
# fx) still run here, and the Langevin identity firmware types its run
# into the console with both models (make ident).
ifeq ($(TEST_BUILD),1)
BOARD_CFLAGS += -mcall-prologues
NO_LANGEVIN := 1
endif
# make flash (boards/firmware.mk): avrdude through the bootloader the Uno
# comes with (optiboot, 115200 baud), which runs when opening the port
# resets the board; PORT is its USB serial port.
FLASH_TOOL := avrdude:avrdude
FLASH_PORT := /dev/ttyACM0
FLASH_CMD = avrdude -c arduino -p $(AVR_MCU) -P '$(PORT)' -b 115200 -U flash:w:$(FLASH_IMAGE):i
