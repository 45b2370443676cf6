# boards/microbit: BBC micro:bit v1 (nRF51822, Cortex-M0, 256 KiB flash,
# 16 KiB RAM), emulated by QEMU's microbit machine.
ARCH := cortex-m
CPU_FLAGS := -mcpu=cortex-m0 -mthumb
IMAGE := hex
QEMU_MACHINE := qemu-system-arm -M microbit
# make run's pace (firmware.mk): the nRF51822's 16 MHz.
PACE_HZ := 16000000
# The tests: one image per suite, as on the bluepill: the console's state
# with the rejection-free engine (over 8 KB) and the engine's own suites do
# not fit 16 KiB of RAM in one image.
TEST_SPLIT := 1
# UART0's interrupt (its vector: board_uart_irq), and a receive ring
# (boards/common/rx_ring.h) of 256 bytes: more than a 64-byte paste, and more
# than arrives at 115200 baud during one MCS at L = 500.
UART_IRQ := 2
BOARD_CFLAGS += -DRX_RING_SIZE=256
# make size checks these (tools/size.sh): flash, static RAM (.data + .bss)
# and the deepest peak stack of the SCA, Langevin and console runs, in bytes.
# Measured 25268, 8688 and 700; the budget is 10% more flash and RAM (to
# 1 KiB and 256 B) and 25% more stack (to 64 B).
SIZE_BUDGET := 28672 9728 896
# make flash (boards/firmware.mk): the image copied onto the MICROBIT drive
# the board's interface chip mounts, found or given as MICROBIT_DRIVE=path
# (tools/flash_microbit.sh).
FLASH_CMD = sh tools/flash_microbit.sh $(FLASH_IMAGE) '$(MICROBIT_DRIVE)'
