# boards/uno: Arduino Uno (ATmega328P, 16 MHz, 32 KiB flash, 2 KiB RAM),
# run under simavr. 8-bit lattice words: AVR has no barrel shifter.
ARCH := avr
AVR_MCU := atmega328p
F_CPU := 16000000
CPU_FLAGS := -mmcu=$(AVR_MCU) -DF_CPU=$(F_CPU)UL
BOARD_CFLAGS := -DANTJAM_WORD_BITS=8
BOARD_SRC := boards/uno/port_uno.c
IMAGE := hex
# make size checks these: flash, static RAM (.data + .bss), peak stack, bytes.
SIZE_BUDGET := 24576 1024 512
# The tests: one image per suite (the suite table and its strings would not
# fit 32 KiB of flash at once), with a 64-column lattice to fit 2 KiB of RAM.
TEST_SPLIT := 1
TEST_MAX_L := 64
FW_DEMO_EVERY := 20
