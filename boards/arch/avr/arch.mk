# AVR boards: avr-gcc with avr-libc's start-up code, run under simavr through
# tools/simavr_run.c (libsimavr), which wires UART0 to stdio byte for byte and
# returns the status port_exit leaves in GPIOR0.
CC := avr-gcc
OBJCOPY := avr-objcopy
SIZE := avr-size
ARCH_CFLAGS := $(CPU_FLAGS) -ffunction-sections -fdata-sections
ARCH_SRC := boards/arch/avr/crt_avr.c boards/common/putc_crlf.c boards/common/stack_paint.c
# --relax: a call or jump within reach becomes the 2-byte rcall or rjmp (a
# cycle faster, too).
ARCH_LDFLAGS := $(CPU_FLAGS) -Wl,--gc-sections -Wl,--relax
SIMAVR_RUN := build/tools/simavr_run
EMU_DEPS := $(SIMAVR_RUN)
EMU_RUN = timeout 900 $(SIMAVR_RUN) -m $(AVR_MCU) -f $(F_CPU) </dev/null
# EMU_TERM ELF (make run, through tools/term_run) and EMU_PTY ELF (UART0 on
# a pseudo-terminal, its path on stderr): input as a real line brings it, at
# line rate into a 3-byte receive buffer (simavr_run --real-uart), no limit.
# EMU_LIVE: what make run and run-pty add (firmware.mk): EMU_SHOW, the LED's
# changes as they happen, on stderr (term_run shows them between the
# board's lines), and EMU_PACE, the board at F_CPU cycles per second.
EMU_TERM = $(SIMAVR_RUN) --real-uart $(EMU_LIVE) -m $(AVR_MCU) -f $(F_CPU)
EMU_PTY = $(SIMAVR_RUN) --pty --real-uart $(EMU_LIVE) -m $(AVR_MCU) -f $(F_CPU)
EMU_SHOW := --led-stderr
EMU_PACE := --pace
BENCH_RUN = $(EMU_RUN)

# The pty's raw set-up is the host application's (cli/monitor/tty.c).
$(SIMAVR_RUN): tools/simavr_run.c tools/simavr_boot.c tools/simavr_boot.h tools/pace.c tools/pace.h \
               cli/monitor/tty.c cli/monitor/tty.h
	@mkdir -p $(dir $@)
	@echo "  HOSTCC  $@"
	@cc -std=c99 -O2 -Wall -Wextra -Werror -Icli $(filter %.c,$^) -lsimavr -o $@
