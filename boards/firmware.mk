# firmware.mk - building and running a board's firmware (BOARD != host).
# A board.mk names ARCH, CPU_FLAGS, IMAGE and its emulator; its port is
# boards/<name>/port_<name>.c and its memory map boards/<name>/memory.ld.
# boards/arch/$(ARCH)/arch.mk names the toolchain, startup and EMU_RUN.
#
#   build/<board>/antjam.elf (+ .hex or .bin)  the firmware: the serial console
#   build/<board>/antjam-demo.elf (+ image)    the same, typing `demo` at
#                                              power-on (a board on a shelf)
#   build/<board>/antjam-ident.elf             the console typing an SCA run to
#                                              itself (200 MCS), then exiting
#   build/<board>/antjam-ident-rf.elf          the same with the rejection-free
#                                              engine (not with NO_RFREE)
#   build/<board>/antjam-ident-lgv.elf         the same for a Langevin run
#   build/<board>/antjam-ident-con.elf         the console typing its other
#                                              commands to itself (make size)
#   build/<board>/antjam-tests.elf             the unit tests that fit a board
#
# Board options: every variable a board.mk may set, in one list
# (docs/boards.md points here). Unset means the default.
#
#   Describing the board (required)
#   ARCH               cortex-m, riscv or avr: boards/arch/$(ARCH)/arch.mk
#   CPU_FLAGS          the compiler's CPU flags (-mcpu=..., -mmcu=...)
#   BOARD_SRC          the board's sources besides its port (port/port.h),
#                      boards/<name>/port_<name>.c, which every board has
#   IMAGE              hex or bin: the image made next to antjam.elf
#   QEMU_MACHINE       the emulator and machine (cortex-m, riscv)
#   PACE_HZ            the real board's clock in Hz (cortex-m, riscv): make
#                      run and run-pty hold QEMU to that many instructions
#                      per second (tools/qemu_pace.c)
#   AVR_MCU, F_CPU     the MCU and clock in Hz (avr, for simavr; make run
#                      paces simavr to F_CPU)
#   UART_IRQ           the UART's interrupt number (cortex-m): the vector
#                      table's entry for board_uart_irq
#
#   Serial input
#   -DRX_RING_SIZE=N   (in BOARD_CFLAGS) the receive ring's bytes, a power of
#                      two (boards/common/rx_ring.h; default 64, at most 128
#                      on AVR): the longest burst never lost
#
#   Capacity and features
#   BOARD_CFLAGS       added compiler flags; the core's own options
#                      (ANTJAM_WORD_BITS, ANTJAM_NO_RFREE, ANTJAM_ROM, ...) are
#                      -D flags here, documented in core/base/aj_config.h
#   FW_MAX_L           ANTJAM_MAX_L of the firmware (default 500)
#   NO_LANGEVIN = 1    the console with the SCA alone (-DANTJAM_NO_LANGEVIN);
#                      the Langevin identity firmware runs without the console
#   -DANTJAM_NO_RFREE  (in BOARD_CFLAGS) the sequential engine alone: no
#                      rejection-free identity firmware, and make size skips it
#   COLD_CFLAGS        flags added for the core's sources off the SCA's hot
#                      path (HOT_SRC below), e.g. for size before speed
#
#   Tests
#   BOARD_TEST_EXCLUDE suites of features the board leaves out (tests/unit/*.c)
#   TEST_MAX_L         build the tests with this ANTJAM_MAX_L, in $(BUILD)/t,
#                      to fit a small RAM
#   TEST_BUILD = 1     set by firmware.mk (not by a board) in that test build,
#                      for a board.mk's flags of the tests only
#   TEST_SPLIT = 1     one test image per suite, run one after another
#
#   Footprint
#   SIZE_BUDGET        "flash ram stack" in bytes (required): make size
#                      fails a board over any of them, its stack the deepest
#                      of the SCA, Langevin and console runs (tools/size.sh)
#
#   Flashing (make flash, below)
#   FLASH_CMD          the command that writes FLASH_IMAGE (or FLASH_ELF),
#                      the FIRMWARE's image, onto the board at hand
#   FLASH_NONE         why a board has no FLASH_CMD (an emulated machine):
#                      what make flash says then
#   FLASH_TOOL         program:package, the program FLASH_CMD runs and its
#                      Debian package, both named when the program is missing
#   FLASH_PORT         an example of the serial port FLASH_CMD writes through:
#                      when set, make flash needs PORT=... and gives it

FW_MAX_L ?= 500
# ANTJAM_BOARD: the core's options are these flags alone, never the ones
# core/base/aj_target.h picks from the target for a build that sets none.
BOARD_CFLAGS += -Os -g -DANTJAM_MAX_L=$(FW_MAX_L) -DANTJAM_BOARD -fno-tree-loop-distribute-patterns
# NO_LANGEVIN = 1 (board.mk): the console offers the SCA alone. The Langevin
# identity firmware then runs the model without the console.
ifeq ($(NO_LANGEVIN),1)
BOARD_CFLAGS += -DANTJAM_NO_LANGEVIN
endif
# -DANTJAM_NO_RFREE (board.mk): the sequential engine alone, for a RAM that
# cannot hold the rejection-free engine's state (core/sca/rfree.h). Otherwise the
# console has both, and the rejection-free identity firmware runs too.
NO_RFREE := $(if $(findstring -DANTJAM_NO_RFREE,$(BOARD_CFLAGS)),1)
IDENT_ELFS = $(BUILD)/antjam-ident.elf $(BUILD)/antjam-ident-lgv.elf
ifneq ($(NO_RFREE),1)
IDENT_ELFS += $(BUILD)/antjam-ident-rf.elf
endif
# make size: each identity run's peak stack (tools/size.sh), and the console's.
SIZE_RUNS = sca=$(BUILD)/antjam-ident.elf lgv=$(BUILD)/antjam-ident-lgv.elf \
            con=$(BUILD)/antjam-ident-con.elf $(if $(NO_RFREE),,rf=$(BUILD)/antjam-ident-rf.elf)
CFLAGS_ALL = $(WARN) $(ARCH_CFLAGS) $(BOARD_CFLAGS) -Iboards/common -Iboards/arch/$(ARCH) \
             $(INC) -MMD -MP
# COLD_CFLAGS (board.mk): added flags for every core source but the SCA's
# hot path (HOT_SRC), e.g. shared register saves that cost time on each call.
# Not core/base/rng.c: its generator step is inline in rng.h, or on AVR naked
# assembly that no flag changes; its C is the seeding and the draws of an
# initial condition.
HOT_SRC := $(addprefix core/sca/,sca.c sca_avr.c sca_avr_scan.c sca_cells.c cluster.c lattice.c)
ifneq ($(COLD_CFLAGS),)
$(call obj,$(filter-out $(HOT_SRC),$(CORE_SRC))): BOARD_CFLAGS += $(COLD_CFLAGS)
endif
PORT_SRC := boards/$(BOARD)/port_$(BOARD).c boards/common/board_name.c
FW_BASE_OBJ = $(CORE_OBJ) $(call obj,$(PORT_SRC) $(BOARD_SRC) $(ARCH_SRC))
# port_board's answer (boards/common/board_name.c): the board's directory name.
$(call obj,boards/common/board_name.c): CFLAGS_ALL += '-DBOARD_NAME="$(BOARD)"'

# The identity runs: the console's stats lines must be what the host prints
# with these flags (boards/common/firmware.c types the same parameters).
IDENT_MCS := 200
IDENT_EVERY := 20
IDENT_HOST_ARGS := sca --L 500 --rho 0.075 --f 0 --mcs $(IDENT_MCS) --every $(IDENT_EVERY) --seed 1
# The rejection-free engine's run has f = 0.3, so that all three of its
# classes (Q, q and evaporation) take part.
RFREE_IDENT_F := 0.3
RFREE_IDENT_HOST_ARGS := sca --L 500 --rho 0.075 --f $(RFREE_IDENT_F) --mcs $(IDENT_MCS) \
                      --every $(IDENT_EVERY) --seed 1 --engine rejection-free
LANGEVIN_IDENT_STEPS := 3000
LANGEVIN_IDENT_EVERY := 300
LANGEVIN_IDENT_HOST_ARGS := langevin --L 500 --N 75 --f 0 --Gamma 0.245 --dt 1 --seed 1 \
                       --steps $(LANGEVIN_IDENT_STEPS) --every $(LANGEVIN_IDENT_EVERY)

.PHONY: ident size-row bench-row run-pty pty-cmd term-cmd pace-cmd flash flash-ready
.SECONDARY:

all: $(BUILD)/antjam.elf $(BUILD)/antjam.$(IMAGE) $(BUILD)/antjam-demo.elf \
     $(BUILD)/antjam-demo.$(IMAGE)

# The firmware's variants (the list at the top): boards/common/firmware.c
# built with each one's defines, FW_DEFS_<variant>, into
# build/<board>/antjam-<variant>.elf.
FW_DEFS_demo := -DFW_DEMO=1
FW_DEFS_ident := -DFW_IDENT=1 -DFW_MCS=$(IDENT_MCS) -DFW_EVERY=$(IDENT_EVERY)
FW_DEFS_ident-rf := -DFW_IDENT=3 -DFW_MCS=$(IDENT_MCS) -DFW_EVERY=$(IDENT_EVERY) \
                    -DFW_F=$(RFREE_IDENT_F)
FW_DEFS_ident-lgv := -DFW_IDENT=2 -DFW_MCS=$(LANGEVIN_IDENT_STEPS) -DFW_EVERY=$(LANGEVIN_IDENT_EVERY)
FW_DEFS_ident-con := -DFW_IDENT=4

$(BUILD)/obj/fw-%/firmware.o: boards/common/firmware.c
	@mkdir -p $(dir $@)
	@echo "  CC      $@"
	@$(CC) $(CFLAGS_ALL) $(FW_DEFS_$*) -c $< -o $@

$(BUILD)/antjam.elf: $(FW_BASE_OBJ) $(call obj,boards/common/firmware.c)
	@echo "  LD      $@"
	@$(CC) $^ $(ARCH_LDFLAGS) -o $@

$(BUILD)/antjam-%.elf: $(FW_BASE_OBJ) $(BUILD)/obj/fw-%/firmware.o
	@echo "  LD      $@"
	@$(CC) $^ $(ARCH_LDFLAGS) -o $@

$(BUILD)/antjam-tests.elf: $(FW_BASE_OBJ) $(call obj,$(BOARD_TEST_SRC) tests/harness/main_board.c)
	@echo "  LD      $@"
	@$(CC) $^ $(ARCH_LDFLAGS) -o $@

$(BUILD)/antjam-bench.elf: $(FW_BASE_OBJ) $(call obj,boards/common/bench.c)
	@echo "  LD      $@"
	@$(CC) $^ $(ARCH_LDFLAGS) -o $@

$(BUILD)/%.hex: $(BUILD)/%.elf
	$(OBJCOPY) -O ihex $< $@

$(BUILD)/%.bin: $(BUILD)/%.elf
	$(OBJCOPY) -O binary $< $@

# The firmware's console on the terminal (tools/term_run.c): raw while the
# emulator runs, so Ctrl-C goes to the board; Ctrl-A x quits. Its signal
# set-up is the host application's (cli/monitor/tty.c).
TERM_RUN := build/tools/term_run
$(TERM_RUN): tools/term_run.c cli/monitor/tty.c cli/monitor/tty.h
	@mkdir -p $(dir $@)
	@echo "  HOSTCC  $@"
	@cc -std=c99 -O2 -Wall -Wextra -Werror -Icli $(filter %.c,$^) -o $@

# make run and run-pty run the board as a person watches it: at its own
# clock rate (EMU_PACE, arch.mk: simavr_run --pace, or tools/qemu_pace at
# PACE_HZ) unless FAST=1, and with what the emulator shows of the board
# (EMU_SHOW: the uno's LED). Everything else (the tests, term-cmd and
# pty-cmd) runs the emulator at full speed.
QEMU_PACE := build/tools/qemu_pace
$(QEMU_PACE): tools/qemu_pace.c tools/pace.c tools/pace.h
	@mkdir -p $(dir $@)
	@echo "  HOSTCC  $@"
	@cc -std=c99 -O2 -Wall -Wextra -Werror $(filter %.c,$^) -o $@
PACED := $(if $(filter 1,$(FAST)),,1)
run run-pty: EMU_LIVE = $(EMU_SHOW) $(if $(PACED),$(EMU_PACE))

run: $(BUILD)/antjam.elf $(EMU_DEPS) $(TERM_RUN) $(if $(PACED),$(EMU_PACE_DEPS))
	$(TERM_RUN) $(EMU_TERM) $<

# The command run runs at full speed (FAST=1), for scripts
# (tests/scripts/input_test.sh): `make -s BOARD=x term-cmd`, once all is built.
term-cmd: $(BUILD)/antjam.elf $(EMU_DEPS) $(TERM_RUN)
	@echo "$(strip $(TERM_RUN) $(EMU_TERM)) $(BUILD)/antjam.elf"

# The firmware with its serial line on a pseudo-terminal, for a terminal program
# or antjam monitor: the emulator prints "... redirected to /dev/pts/N" and
# runs until Ctrl-C.
run-pty: $(BUILD)/antjam.elf $(EMU_DEPS) $(if $(PACED),$(EMU_PACE_DEPS))
	$(EMU_PTY) $<

# The command run-pty runs at full speed (FAST=1), for scripts that start the
# emulator themselves (tests/scripts/monitor_test.sh): `make -s BOARD=x
# pty-cmd`, once all is built.
pty-cmd: $(BUILD)/antjam.elf $(EMU_DEPS)
	@echo "$(strip $(EMU_PTY)) $(BUILD)/antjam.elf"

# For tests/scripts/pace_test.sh, on the QEMU boards: the board's pace and
# the command that runs its demo firmware at full speed, on stdio
# (`make -s BOARD=x pace-cmd`, once all is built).
pace-cmd: $(BUILD)/antjam-demo.elf $(EMU_DEPS) $(EMU_PACE_DEPS)
	@echo "$(PACE_HZ) $(strip $(EMU_TERM)) $(BUILD)/antjam-demo.elf"

# The firmware onto a board at hand: make BOARD=<name> flash [PORT=...]
# [FIRMWARE=antjam-demo]. Its errors come before anything is built: a board
# with no FLASH_CMD, a PORT missing or not there, FLASH_TOOL's program not
# installed, a FIRMWARE other than antjam (the console) or antjam-demo.
FIRMWARE ?= antjam
FLASH_ELF = $(BUILD)/$(FIRMWARE).elf
FLASH_IMAGE = $(BUILD)/$(FIRMWARE).$(IMAGE)
flash_tool = $(word 1,$(subst :, ,$(FLASH_TOOL)))
flash_pkg = $(word 2,$(subst :, ,$(FLASH_TOOL)))
ifeq ($(FLASH_CMD),)
flash:
	@echo "make flash: $(or $(FLASH_NONE),BOARD=$(BOARD) has no FLASH_CMD (boards/$(BOARD)/board.mk))" >&2; exit 2
else
flash: flash-ready $(FLASH_ELF) $(FLASH_IMAGE)
	$(FLASH_CMD)

flash-ready:
	@case '$(FIRMWARE)' in antjam|antjam-demo) ;; *) echo "make flash: FIRMWARE=$(FIRMWARE):" \
	  "antjam (the console, the default) or antjam-demo (the demo at power-on)" >&2; exit 2;; esac
ifneq ($(FLASH_PORT),)
	@[ -n '$(PORT)' ] || { echo "make flash: BOARD=$(BOARD) needs PORT, the board's serial port:" \
	  "make BOARD=$(BOARD) flash PORT=$(FLASH_PORT)" >&2; exit 2; }
	@[ -e '$(PORT)' ] || { echo "make flash: PORT=$(PORT): no such port (is the board" \
	  "plugged in? ls /dev/ttyACM* /dev/ttyUSB*)" >&2; exit 2; }
endif
ifneq ($(FLASH_TOOL),)
	@command -v $(flash_tool) >/dev/null 2>&1 || { echo "make flash: $(flash_tool) not found:" \
	  "it is in Debian's package $(flash_pkg) (sudo apt-get install $(flash_pkg))" >&2; exit 2; }
endif
endif

# The unit tests in the emulator: pass or fail is the emulator's exit status.
# TEST_MAX_L (board.mk): build the tests with a smaller ANTJAM_MAX_L, in
# $(BUILD)/t, to fit a small RAM (that build has TEST_BUILD = 1, for any
# flags of its own); TEST_SPLIT = 1: one image per suite.
ifneq ($(TEST_MAX_L),)
test:
	@$(MAKE) BOARD=$(BOARD) BUILD=$(BUILD)/t FW_MAX_L=$(TEST_MAX_L) TEST_MAX_L= TEST_BUILD=1 test
else ifeq ($(TEST_SPLIT),1)
TEST_SUITES := $(patsubst tests/unit/test_%.c,%,$(filter tests/unit/test_%.c,$(BOARD_TEST_SRC)))
TEST_ELFS := $(foreach s,$(TEST_SUITES),$(BUILD)/tests/$(s).elf)
# What some suites share (tests/lib/), in every image: the linker
# drops it where it is not used.
TEST_HELPER_SRC := $(filter tests/lib/%.c,$(BOARD_TEST_SRC))

$(BUILD)/obj/suites-one/%.o: tests/harness/suites_one.c
	@mkdir -p $(dir $@)
	@echo "  CC      $@"
	@$(CC) $(CFLAGS_ALL) -DONLY_SUITE=suite_$* -c $< -o $@

$(BUILD)/tests/%.elf: $(FW_BASE_OBJ) $(call obj,tests/harness/unit.c tests/harness/main_board.c $(TEST_HELPER_SRC)) \
                      $(BUILD)/obj/tests/unit/test_%.o $(BUILD)/obj/suites-one/%.o
	@mkdir -p $(dir $@)
	@echo "  LD      $@"
	@$(CC) $^ $(ARCH_LDFLAGS) -o $@

test: $(TEST_ELFS) $(EMU_DEPS)
	@sh tools/counted.sh unit-$(BOARD) sh tools/run_split.sh "$(EMU_RUN)" $(TEST_ELFS)
else
test: $(BUILD)/antjam-tests.elf $(EMU_DEPS)
	@sh tools/counted.sh unit-$(BOARD) $(EMU_RUN) $<
endif

# Byte-for-byte the same stats lines as the host: SCA (with each engine the
# board has) and Langevin; and the console's replies to the console
# firmware's commands, those of antjam console.
ident: $(IDENT_ELFS) $(BUILD)/antjam-ident-con.elf $(EMU_DEPS)
	@$(MAKE) BOARD=host build/host/antjam
	@sh tools/counted.sh ident-$(BOARD) sh tools/ident.sh "$(BOARD)" sca \
	  "build/host/antjam $(IDENT_HOST_ARGS)" "$(EMU_RUN) $(BUILD)/antjam-ident.elf"
ifneq ($(NO_RFREE),1)
	@sh tools/counted.sh ident-rf-$(BOARD) sh tools/ident.sh "$(BOARD)" rf \
	  "build/host/antjam $(RFREE_IDENT_HOST_ARGS)" "$(EMU_RUN) $(BUILD)/antjam-ident-rf.elf"
endif
	@sh tools/counted.sh ident-lgv-$(BOARD) sh tools/ident.sh "$(BOARD)" lgv \
	  "build/host/antjam $(LANGEVIN_IDENT_HOST_ARGS)" "$(EMU_RUN) $(BUILD)/antjam-ident-lgv.elf"
	@sh tools/counted.sh ident-con-$(BOARD) sh tools/ident_console.sh "$(BOARD)" build/host/antjam \
	  "$(EMU_RUN) $(BUILD)/antjam-ident-con.elf"

# One row of `make size`: flash and static RAM of the identity firmwares (the
# console), the deepest stack of their runs and each run's: the SCA (each
# engine), the Langevin model and the console's commands; each against
# SIZE_BUDGET.
size-row: $(IDENT_ELFS) $(BUILD)/antjam-ident-con.elf $(EMU_DEPS)
	@sh tools/size.sh "$(BOARD)" "$(SIZE)" "$(EMU_RUN)" "$(SIZE_RUNS)" "$(SIZE_BUDGET)"

# The benchmark firmware's lines (BENCH_RUN: the emulator in its counting mode).
bench-row: $(BUILD)/antjam-bench.elf $(EMU_DEPS)
	@$(BENCH_RUN) $< 2>/dev/null | tr -d '\r' | grep -E '^(bench|calib) '
