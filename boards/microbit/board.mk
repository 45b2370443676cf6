# boards/microbit: BBC micro:bit v1 (nRF51822, Cortex-M0, 256 KiB flash,
# 16 KiB RAM), emulated by QEMU's microbit machine.
ARCH := cortex-m
CPU_FLAGS := -mcpu=cortex-m0 -mthumb
BOARD_SRC := boards/microbit/port_microbit.c
LDSCRIPT := boards/microbit/memory.ld
IMAGE := hex
QEMU_MACHINE := qemu-system-arm -M microbit
# The tests: one image per suite, as on the bluepill: the console's state
# with the rejection-free engine (over 8 KB) and the engine's own suites do
# not fit 16 KiB of RAM in one image.
TEST_SPLIT := 1
