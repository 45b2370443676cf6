# RISC-V boards: riscv64-unknown-elf-gcc for rv32imac/ilp32 (its multilib
# libgcc for 64-bit division), no libc, QEMU with the test device for the
# exit status.
CC := riscv64-unknown-elf-gcc
OBJCOPY := riscv64-unknown-elf-objcopy
SIZE := riscv64-unknown-elf-size
ARCH_CFLAGS := $(CPU_FLAGS) -ffreestanding -ffunction-sections -fdata-sections
ARCH_SRC := boards/arch/riscv/start.S boards/arch/riscv/crt.c \
            boards/common/libc_min.c boards/common/putc_crlf.c boards/common/stack_paint.c
ARCH_LDFLAGS := $(CPU_FLAGS) -nostdlib -nostartfiles -T $(LDSCRIPT) -Wl,--gc-sections -Wl,--no-warn-rwx-segments -lgcc
# EMU_RUN ELF: no input, as on cortex-m (arch.mk there says why).
EMU_RUN = timeout 900 $(QEMU_MACHINE) -nographic -monitor none -serial stdio </dev/null -kernel
# EMU_TERM ELF, EMU_PTY ELF, EMU_LIVE and EMU_PACE: as on cortex-m (arch.mk there).
EMU_TERM = $(EMU_LIVE) $(QEMU_MACHINE) -nographic -monitor none -serial stdio -kernel
EMU_PTY = $(EMU_LIVE) $(QEMU_MACHINE) -nographic -monitor none -serial pty -kernel
EMU_PACE = $(QEMU_PACE) $(PACE_HZ)
EMU_PACE_DEPS = $(QEMU_PACE)
# BENCH_RUN ELF: one virtual nanosecond per instruction; mcycle then counts
# instructions (boards/common/bench.c calibrates it all the same).
BENCH_RUN = timeout 900 $(QEMU_MACHINE) -icount shift=0 -nographic -monitor none \
            -serial stdio </dev/null -kernel
