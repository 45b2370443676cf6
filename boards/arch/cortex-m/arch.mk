# Cortex-M boards: arm-none-eabi-gcc, no libc (boards/common/libc_min.c holds
# the four functions the compiler may call), libgcc for 64-bit division, and
# QEMU with semihosting for the exit status.
CC := arm-none-eabi-gcc
OBJCOPY := arm-none-eabi-objcopy
SIZE := arm-none-eabi-size
# UART_IRQ (board.mk): the UART's interrupt number, for the vector table.
ARCH_CFLAGS := $(CPU_FLAGS) -ffreestanding -ffunction-sections -fdata-sections \
               -DBOARD_UART_IRQ=$(UART_IRQ)
ARCH_SRC := boards/arch/cortex-m/startup.c boards/arch/cortex-m/semihost.c \
            boards/common/libc_min.c boards/common/putc_crlf.c boards/common/stack_paint.c
ARCH_LDFLAGS := $(CPU_FLAGS) -nostdlib -T $(LDSCRIPT) -Wl,--gc-sections -lgcc
# EMU_RUN ELF: run to the program's exit; its status is the program's. No
# input: under timeout the emulator is not in the terminal's foreground, and
# QEMU, which sets up a terminal on stdin, would be stopped (SIGTTOU). The
# redirection sits among the words, as a shell allows, since ELF follows.
EMU_RUN = timeout 900 $(QEMU_MACHINE) -nographic -monitor none -serial stdio \
          -semihosting-config enable=on,target=native </dev/null -kernel
# EMU_TERM ELF: the same with no time limit, for tools/term_run (make run).
# EMU_LIVE: what make run and run-pty put before it (firmware.mk): EMU_PACE,
# tools/qemu_pace holding QEMU to the board's PACE_HZ (board.mk).
EMU_TERM = $(EMU_LIVE) $(QEMU_MACHINE) -nographic -monitor none -serial stdio \
           -semihosting-config enable=on,target=native -kernel
# EMU_PTY ELF: the same with the serial line on a pseudo-terminal.
EMU_PTY = $(EMU_LIVE) $(QEMU_MACHINE) -nographic -monitor none -serial pty \
          -semihosting-config enable=on,target=native -kernel
EMU_PACE = $(QEMU_PACE) $(PACE_HZ)
EMU_PACE_DEPS = $(QEMU_PACE)
# BENCH_RUN ELF: one virtual nanosecond per instruction, so SysTick counts
# instructions (after calibration, boards/common/bench.c).
BENCH_RUN = timeout 900 $(QEMU_MACHINE) -icount shift=0 -nographic -monitor none \
            -serial stdio -semihosting-config enable=on,target=native </dev/null -kernel
