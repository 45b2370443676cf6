# boards/rv32virt: a RISC-V rv32imac machine, QEMU's virt (NS16550 UART, the
# SiFive test device for the exit status), the image loaded into RAM.
ARCH := riscv
CPU_FLAGS := -march=rv32imac -mabi=ilp32 -mcmodel=medany
IMAGE := bin
QEMU_MACHINE := qemu-system-riscv32 -M virt -bios none
# make run's pace (firmware.mk): no chip to match, so the 10 MHz of virt's
# timebase, the clock the banner gives.
PACE_HZ := 10000000
# A receive ring (boards/common/rx_ring.h) of 256 bytes: more than a 64-byte
# paste, and more than arrives at 115200 baud during one MCS at L = 500.
BOARD_CFLAGS += -DRX_RING_SIZE=256
# make size checks these (tools/size.sh): flash, static RAM (.data + .bss)
# and the deepest peak stack of the SCA, Langevin and console runs, in bytes.
# Measured 29598, 8680 and 544; the budget is 10% more flash and RAM (to
# 1 KiB and 256 B) and 25% more stack (to 64 B).
SIZE_BUDGET := 32768 9728 704
# No make flash: no board but QEMU's (FLASH_NONE, boards/firmware.mk).
FLASH_NONE = BOARD=rv32virt is QEMU's virt machine, not a board: there is nothing to flash \
             (make BOARD=rv32virt run starts it)
