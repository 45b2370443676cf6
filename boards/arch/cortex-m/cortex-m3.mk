# What the Cortex-M3 boards (bluepill, lm3s6965) share, for their board.mk
# to include: the CPU, SysTick as the cycle clock (systick.c; the micro:bit's
# Cortex-M0 has none) and a binary image for QEMU.
ARCH := cortex-m
CPU_FLAGS := -mcpu=cortex-m3 -mthumb
BOARD_SRC += boards/arch/cortex-m/systick.c
IMAGE := bin
