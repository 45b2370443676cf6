# cli/cli.mk - the host application: build/host/antjam (the CLI and its
# commands, on the host port boards/host/port_host.c) and the checks that run
# it. Included by the top Makefile for BOARD=host only.
#
# CLI_LIB_SRC is everything in cli/ but main.c and the commands: the option
# layer, the printers, jobs, statline, fit, tty. The test runner links it too
# (tests/host.mk), so its unit tests (tests/host/test_options.c, tests/host/test_fit.c)
# test the objects the binary is made of; the commands themselves are tested
# through the binary (tests/scripts/cli_test.sh, cli_errors_test.sh, cli_reduced_test.sh,
# cli_drift_test.sh, cli_lifetimes_test.sh, cli_progress_test.sh,
# cli_jam_test.sh), and so are the scripts that run them for docs/results.md
# (tests/scripts/jam_fraction_test.sh).

CLI_SRC := $(wildcard cli/*.c cli/*/*.c)
CLI_LIB_SRC := $(filter-out cli/main.c cli/cmd_%.c,$(CLI_SRC))

# The multispin engine's extra widths (cli/sweep/widths.h): where its own
# lanes are 64 bits (not with ANTJAM_MS_BITS=32), the engine and
# cli/sweep/width_impl.c once more per width, in $(BUILD)/obj/ms<bits>/, its
# functions named ms<bits>_...; on x86-64 the 256- and 512-bit words with
# AVX2 and AVX-512 (run only where the CPU has them).
WIDTH_SRC := core/sca/multispin.c core/sca/multispin_census.c cli/sweep/width_impl.c
ifneq ($(findstring ANTJAM_MS_BITS=32,$(BOARD_CFLAGS)),)
WIDTHS :=
else ifneq ($(findstring x86_64,$(shell $(CC) -dumpmachine)),)
WIDTHS := 128 256 512
else
WIDTHS := 128
endif
width_flags_128 :=
width_flags_256 := -mavx2
width_flags_512 := -mavx512f -mavx512dq
WIDTH_OBJ := $(foreach w,$(WIDTHS),$(patsubst %,$(BUILD)/obj/ms$(w)/%.o,$(basename $(WIDTH_SRC))))
define width_rule
$(BUILD)/obj/ms$(1)/%.o: %.c
	@mkdir -p $$(dir $$@)
	@echo "  CC      $$@"
	@$$(CC) $$(CFLAGS_ALL) -UANTJAM_MS_BITS -DANTJAM_MS_BITS=$(1) -DMULTISPIN_PREFIX=ms$(1)_ \
	  -DWIDTH_TABLE=widths_ms$(1) -Wno-psabi $$(width_flags_$(1)) -c $$< -o $$@
endef
$(foreach w,$(WIDTHS),$(eval $(call width_rule,$(w))))
$(BUILD)/obj/cli/sweep/widths.o: CFLAGS_ALL += $(foreach w,$(WIDTHS),-DWIDTHS_HAVE_$(w))
$(BUILD)/obj/cli/sweep/widths.o: $(BUILD)/widths.list
$(BUILD)/widths.list: FORCE
	@mkdir -p $(dir $@)
	@echo '$(WIDTHS)' | cmp -s - $@ || echo '$(WIDTHS)' >$@
CLI_LIB_OBJ := $(call obj,$(CLI_LIB_SRC)) $(WIDTH_OBJ)
PORT_OBJ := $(call obj,$(BOARD_SRC))

.PHONY: run figures check-cli check-shard check-identity check-monitor check-input check-demo \
        check-flash check-pace
.PHONY: cli-docs check-cli-docs
.PHONY: check-rng rngtest

$(BUILD)/antjam: $(CORE_OBJ) $(call obj,$(CLI_SRC)) $(WIDTH_OBJ) $(PORT_OBJ)
	$(CC) $^ $(LDFLAGS_ALL) -lm -o $@

run: $(BUILD)/antjam
	$(BUILD)/antjam sca --L 500 --rho 0.075 --f 0 --mcs 3000000 --every 30000 --seed 1

# The paper's figures (tools/figures.sh; seeds and windows in tools/figures/params.sh).
SCALE ?= quick
figures: $(BUILD)/antjam
	@sh tools/figures.sh $(SCALE) $(BUILD)/antjam

check-cli: $(BUILD)/antjam
	@sh tools/counted.sh cli sh tests/scripts/cli_test.sh $(BUILD)/antjam
	@sh tools/counted.sh cli-errors sh tests/scripts/cli_errors_test.sh $(BUILD)/antjam
	@sh tools/counted.sh cli-reduced sh tests/scripts/cli_reduced_test.sh $(BUILD)/antjam
	@sh tools/counted.sh cli-drift sh tests/scripts/cli_drift_test.sh $(BUILD)/antjam
	@sh tools/counted.sh cli-leaving sh tests/scripts/cli_leaving_test.sh $(BUILD)/antjam
	@sh tools/counted.sh cli-lifetimes sh tests/scripts/cli_lifetimes_test.sh $(BUILD)/antjam
	@sh tools/counted.sh cli-progress sh tests/scripts/cli_progress_test.sh $(BUILD)/antjam
	@sh tools/counted.sh cli-jam sh tests/scripts/cli_jam_test.sh $(BUILD)/antjam
	@sh tools/counted.sh jam-fraction sh tests/scripts/jam_fraction_test.sh $(BUILD)/antjam
	@$(MAKE) check-cli-docs

# docs/cli.md is antjam's help, word for word (tools/cli_docs.sh): cli-docs
# writes it, check-cli-docs makes it again in $(BUILD)/cli.md and fails when
# the two differ.
cli-docs: $(BUILD)/antjam
	sh tools/cli_docs.sh $(BUILD)/antjam >docs/cli.md

check-cli-docs: $(BUILD)/antjam
	@sh tools/counted.sh cli-docs sh tools/cli_docs.sh --check $(BUILD)/antjam docs/cli.md \
	  $(BUILD)/cli.md

# A sweep split (--shard, antjam merge) and stopped (--resume), and its error
# columns; then both as properties over random sweeps, cuts, kills and splits
# (PROPERTY_CASES=n PROPERTY_SEED=s for more, or others).
check-shard: $(BUILD)/antjam
	@sh tools/counted.sh shard sh tests/scripts/shard_test.sh $(BUILD)/antjam
	@sh tools/counted.sh shard-property sh tests/scripts/shard_property_test.sh $(BUILD)/antjam

# A sweep split into shards and merged back: through the GNU parallel line
# of tools/slurm/README.md, then as a SLURM job array on a one-node cluster that
# tests/scripts/slurm_test.sh starts (as root) and stops.
.PHONY: check-slurm
check-slurm: $(BUILD)/antjam
	@sh tools/counted.sh parallel sh tests/scripts/parallel_test.sh $(BUILD)/antjam
	@sh tools/counted.sh slurm sh tests/scripts/slurm_test.sh $(BUILD)/antjam

# The reduced model and the multispin engine print the same bytes whatever
# builds them: the CLI built with gcc and clang at -O0 and -O2, with the
# portable 32-bit pieces instead of __int128 and the bit intrinsics, with
# 32-bit multispin words (the host's lanes are 64 bits, its words 64 to 512
# bits, each build's widths run too), and with the byte-wise fixed point of the uno
# (ANTJAM_FX_SMALL), each in build/ident-<name>/, against the same runs.
IDENT_BUILDS := gcc-O0 gcc-O2 clang-O0 clang-O2 gcc-O2-portable gcc-O2-ms32 gcc-O2-small
ident_flags = $(if $(findstring O0,$(1)),-O0,-O2) $(if $(findstring portable,$(1)),-DANTJAM_NO_INT128 -DANTJAM_NO_INTRINSICS) $(if $(findstring ms64,$(1)),-DANTJAM_MS_BITS=64) $(if $(findstring ms32,$(1)),-DANTJAM_MS_BITS=32) $(if $(findstring small,$(1)),-DANTJAM_NO_INT128 -DANTJAM_FX_SMALL)
check-identity:
	@$(foreach b,$(IDENT_BUILDS),$(MAKE) BUILD=build/ident-$(b) CC=$(firstword $(subst -, ,$(b))) \
	  BOARD_CFLAGS="$(call ident_flags,$(b)) -DANTJAM_MAX_L=4096" build/ident-$(b)/antjam >/dev/null || exit 1;)
	@sh tools/counted.sh identity sh tests/scripts/ident_builds.sh \
	  $(foreach b,$(IDENT_BUILDS),build/ident-$(b)/antjam)

# antjam monitor: its parser through stdin, its states against a scripted
# board, its live view on a pty and plot format, then end to end over ptys
# against antjam console --pty and every board's firmware in its emulator,
# leaving a board idle (against the console and LEAVE_BOARDS); then the
# boards' serial input (check-input).
MONITOR_BOARDS := $(BOARDS)
LEAVE_BOARDS ?= uno
check-monitor: $(BUILD)/antjam
	@for b in $(MONITOR_BOARDS); do $(MAKE) BOARD=$$b pty-cmd term-cmd >/dev/null || exit 1; done
	@sh tools/counted.sh monitor sh tests/scripts/monitor_test.sh $(BUILD)/antjam
	@sh tools/counted.sh monitor-state sh tests/scripts/monitor_state_test.sh $(BUILD)/antjam
	@sh tools/counted.sh monitor-view sh tests/scripts/monitor_view_test.sh $(BUILD)/antjam
	@sh tools/counted.sh monitor-pty sh tests/scripts/monitor_pty_test.sh $(BUILD)/antjam \
	  $(foreach b,$(MONITOR_BOARDS),"$(b)=$$($(MAKE) -s BOARD=$(b) pty-cmd)")
	@sh tools/counted.sh monitor-leave sh tests/scripts/monitor_leave_test.sh $(BUILD)/antjam \
	  $(foreach b,$(LEAVE_BOARDS),"$(b)=$$($(MAKE) -s BOARD=$(b) pty-cmd)")
	@sh tools/counted.sh input sh tests/scripts/input_test.sh $(MONITOR_BOARDS)

# Every board's serial input in its emulator (tests/scripts/input_test.sh): a late
# terminal's banner, a paste while idle, bursts during a run, a script piped
# into make run, make run at a terminal. INPUT_BOARDS picks some.
INPUT_BOARDS ?= $(BOARDS)
check-input:
	@for b in $(INPUT_BOARDS); do $(MAKE) BOARD=$$b pty-cmd term-cmd >/dev/null || exit 1; done
	@sh tools/counted.sh input sh tests/scripts/input_test.sh $(INPUT_BOARDS)

# The demo on the uno under simavr: a minute of the power-on demo firmware,
# its view lines against antjam console's, its LED (PB5) against the jam
# rule on the host's n(t) (tests/scripts/demo_test.sh).
check-demo: $(BUILD)/antjam
	@$(MAKE) BOARD=uno all build/tools/simavr_run >/dev/null
	@sh tools/counted.sh demo sh tests/scripts/demo_test.sh $(BUILD)/antjam build/tools/simavr_run \
	  build/uno/antjam-demo.elf build/uno/antjam.elf

# make flash (boards/firmware.mk): its errors for each board and cause, the
# micro:bit's copy onto a drive, and the uno end to end under simavr: avrdude
# writes antjam.hex through Debian's optiboot, run from the boot section with
# the demo firmware as the application, and the console firmware then
# answers status on the same line (tests/scripts/flash_test.sh).
OPTIBOOT_HEX := /usr/share/arduino/hardware/arduino/avr/bootloaders/optiboot/optiboot_atmega328.hex
check-flash:
	@$(MAKE) BOARD=uno all build/tools/simavr_run >/dev/null
	@$(MAKE) BOARD=microbit all >/dev/null
	@sh tools/counted.sh flash sh tests/scripts/flash_test.sh build/tools/simavr_run \
	  $(OPTIBOOT_HEX) "$(MAKE)"

# make run's pace (tests/scripts/pace_test.sh): a paced minute of the uno's
# demo in 60 +- 3 s of wall time with the bytes of an unpaced one, and each
# QEMU board's demo paced with the bytes of an unpaced run. The one slow
# check: about two minutes.
PACE_BOARDS := $(filter-out uno,$(BOARDS))
check-pace:
	@$(MAKE) BOARD=uno all build/tools/simavr_run >/dev/null
	@for b in $(PACE_BOARDS); do $(MAKE) BOARD=$$b pace-cmd term-cmd pty-cmd >/dev/null || exit 1; done
	@$(MAKE) BOARD=uno term-cmd pty-cmd >/dev/null
	@sh tools/counted.sh pace sh tests/scripts/pace_test.sh build/tools/simavr_run \
	  build/uno/antjam-demo.elf build/tools/qemu_pace $(PACE_BOARDS)

rngtest: $(BUILD)/antjam
	RNGTEST_STREAM=picks sh tests/scripts/rngtest.sh $(BUILD)/antjam
	RNGTEST_STREAM=planes sh tests/scripts/rngtest.sh $(BUILD)/antjam

# Six dieharder tests on each stream for `make check`; `make rngtest` runs all.
check-rng: $(BUILD)/antjam
	@RNGTEST_QUICK=1 RNGTEST_STREAM=picks sh tools/counted.sh rngtest sh tests/scripts/rngtest.sh $(BUILD)/antjam
	@RNGTEST_QUICK=1 RNGTEST_STREAM=planes sh tools/counted.sh rngtest-planes sh tests/scripts/rngtest.sh $(BUILD)/antjam
