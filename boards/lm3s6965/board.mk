# boards/lm3s6965: TI Stellaris LM3S6965 evaluation board (Cortex-M3, 256 KiB
# flash, 64 KiB RAM), emulated by QEMU's lm3s6965evb.
ARCH := cortex-m
CPU_FLAGS := -mcpu=cortex-m3 -mthumb
BOARD_SRC := boards/lm3s6965/port_lm3s6965.c boards/arch/cortex-m/systick.c
LDSCRIPT := boards/lm3s6965/memory.ld
IMAGE := bin
QEMU_MACHINE := qemu-system-arm -M lm3s6965evb
