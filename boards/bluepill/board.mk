# boards/bluepill: STM32F103C8 "Blue Pill" (Cortex-M3, 64 KiB flash, 20 KiB
# RAM), emulated by QEMU's stm32vldiscovery (STM32F100RB, the same USART1).
# The image is linked for what both chips have: 64 KiB flash, 8 KiB RAM.
include boards/arch/cortex-m/cortex-m3.mk
QEMU_MACHINE := qemu-system-arm -M stm32vldiscovery
# make run's pace (firmware.mk): the real Blue Pill's 72 MHz (its PLL, which
# port_init starts; under QEMU the chip stays at 8 MHz).
PACE_HZ := 72000000
# The tests: one image per suite, as on the uno: all of them together (and
# their strings) no longer fit 64 KiB of flash.
TEST_SPLIT := 1
# The sequential engine alone (core/base/aj_config.h: ANTJAM_NO_RFREE): with the
# rejection-free engine (core/sca/rfree.h) the console's state is over 8 KB,
# more than the 8 KiB of RAM the image is linked for (the emulated
# STM32F100's) can hold with a stack.
BOARD_CFLAGS += -DANTJAM_NO_RFREE
BOARD_TEST_EXCLUDE := tests/unit/test_rfree.c
# USART1's interrupt (its vector: board_uart_irq), and a receive ring
# (boards/common/rx_ring.h) of 256 bytes: more than a 64-byte paste, and more
# than arrives at 115200 baud during one MCS at L = 500.
UART_IRQ := 37
BOARD_CFLAGS += -DRX_RING_SIZE=256
# make size checks these (tools/size.sh): flash, static RAM (.data + .bss)
# and the deepest peak stack of the SCA, Langevin and console runs, in bytes.
# Measured 19952, 1076 and 564; the budget is 10% more flash and RAM (to
# 1 KiB and 256 B) and 25% more stack (to 64 B).
SIZE_BUDGET := 22528 1280 768
# make flash (boards/firmware.mk): through an ST-Link on the SWD pins, with
# st-flash, or with OpenOCD when FLASH_WITH=openocd.
FLASH_WITH ?= st-flash
ifeq ($(FLASH_WITH),st-flash)
FLASH_TOOL := st-flash:stlink-tools
FLASH_CMD = st-flash --reset write $(FLASH_IMAGE) 0x08000000
else ifeq ($(FLASH_WITH),openocd)
FLASH_TOOL := openocd:openocd
FLASH_CMD = openocd -f interface/stlink.cfg -f target/stm32f1x.cfg \
            -c 'program $(FLASH_ELF) verify reset exit'
else
FLASH_NONE = FLASH_WITH=$(FLASH_WITH): st-flash (the default) or openocd
endif
