# boards/rv32virt: a RISC-V rv32imac machine, QEMU's virt (NS16550 UART, the
# SiFive test device for the exit status), the image loaded into RAM.
ARCH := riscv
CPU_FLAGS := -march=rv32imac -mabi=ilp32 -mcmodel=medany
BOARD_SRC := boards/rv32virt/port_rv32virt.c
LDSCRIPT := boards/rv32virt/memory.ld
IMAGE := bin
QEMU_MACHINE := qemu-system-riscv32 -M virt -bios none
