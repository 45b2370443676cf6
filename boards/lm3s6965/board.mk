# boards/lm3s6965: TI Stellaris LM3S6965 evaluation board (Cortex-M3, 256 KiB
# flash, 64 KiB RAM), emulated by QEMU's lm3s6965evb.
include boards/arch/cortex-m/cortex-m3.mk
QEMU_MACHINE := qemu-system-arm -M lm3s6965evb
# make run's pace (firmware.mk): the 8 MHz crystal port_init runs the chip
# on (the PLL bypassed), not the 50 MHz the chip could reach.
PACE_HZ := 8000000
# UART0's interrupt (its vector: board_uart_irq), and a receive ring
# (boards/common/rx_ring.h) of 256 bytes: more than a 64-byte paste, and more
# than arrives at 115200 baud during one MCS at L = 500 (about 15 ms at 8 MHz).
UART_IRQ := 5
BOARD_CFLAGS += -DRX_RING_SIZE=256
# make size checks these (tools/size.sh): flash, static RAM (.data + .bss)
# and the deepest peak stack of the SCA, Langevin and console runs, in bytes.
# Measured 23900, 8688 and 572; the budget is 10% more flash and RAM (to
# 1 KiB and 256 B) and 25% more stack (to 64 B).
SIZE_BUDGET := 26624 9728 768
# make flash (boards/firmware.mk): OpenOCD through the board's own debugger
# (its USB port).
FLASH_TOOL := openocd:openocd
FLASH_CMD = openocd -f board/ek-lm3s6965.cfg -c 'program $(FLASH_ELF) verify reset exit'
