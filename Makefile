# antjam - a fixed-memory simulator of jams in counter-flowing ant traffic.
# `make help` lists the targets. Everything builds under build/<BOARD>/.

MAKEFLAGS += --no-print-directory
.DEFAULT_GOAL := all

BOARD ?= host
BUILD ?= build/$(BOARD)
# Every board but the host, in the order check-boards runs them.
BOARDS := lm3s6965 microbit bluepill rv32virt uno
ifeq ($(wildcard boards/$(BOARD)/board.mk),)
$(error unknown BOARD '$(BOARD)': one of host $(BOARDS))
endif
include boards/$(BOARD)/board.mk

WARN := -std=c99 -Wall -Wextra -Wpedantic -Werror
INC := -Icore -Iport -Icli -Itests/harness -Itests/lib -Itests/host/lib
CFLAGS_ALL = $(WARN) $(BOARD_CFLAGS) $(SAN_FLAGS) $(INC) -MMD -MP
LDFLAGS_ALL = $(BOARD_LDFLAGS) $(SAN_FLAGS)

CORE_SRC := $(wildcard core/*/*.c)
# The tests (docs/testing.md): tests/harness/ (the runner), tests/unit/ (the
# suites every board runs) and tests/lib/ (their helpers), tests/host/ (suites
# and helpers of the host only: libm, doubles, the CLI's modules, long runs).
UNIT_TEST_SRC := $(wildcard tests/unit/*.c tests/lib/*.c) tests/harness/unit.c tests/harness/suites.c
HOST_TEST_SRC := $(wildcard tests/host/*.c tests/host/lib/*.c)
TEST_SRC := $(UNIT_TEST_SRC) $(HOST_TEST_SRC)
# BOARD_TEST_EXCLUDE (board.mk): suites of features a board leaves out.
BOARD_TEST_SRC := $(filter-out $(BOARD_TEST_EXCLUDE),$(UNIT_TEST_SRC))

obj = $(patsubst %,$(BUILD)/obj/%.o,$(basename $(1)))
CORE_OBJ = $(call obj,$(CORE_SRC))

# The suites a build's runner walks (tests/harness/suites.c): suite_<name> of every
# tests/{unit,host}/test_<name>.c it links, in name order. $(BUILD)/suites.list changes
# when they do, so that suites.o is rebuilt with a suite added or left out.
SUITES = $(sort $(patsubst test_%.c,%,$(filter test_%.c,$(notdir\
           $(if $(filter host,$(BOARD)),$(TEST_SRC),$(BOARD_TEST_SRC))))))

$(BUILD)/suites.list: FORCE
	@mkdir -p $(dir $@)
	@echo '$(SUITES)' | cmp -s - $@ || echo '$(SUITES)' >$@

$(BUILD)/obj/tests/harness/suites.o: tests/harness/suites.c $(BUILD)/suites.list
	@mkdir -p $(dir $@)
	@echo "  CC      $@"
	@$(CC) $(CFLAGS_ALL) '-DUT_SUITES=$(foreach s,$(SUITES),X($(s)))' -c $< -o $@

$(BUILD)/obj/%.o: %.c
	@mkdir -p $(dir $@)
	@echo "  CC      $@"
	@$(CC) $(CFLAGS_ALL) -c $< -o $@

$(BUILD)/obj/%.o: %.S
	@mkdir -p $(dir $@)
	@echo "  AS      $@"
	@$(CC) $(CFLAGS_ALL) -c $< -o $@

.PHONY: all help deps test run clean check-boards size bench-boards FORCE

help:
	@echo "antjam targets (BOARD=$(BOARD)):"
	@echo "  make                 build build/host/antjam and the test runner"
	@echo "  make run             the demo: L=500, f=0, rho=0.075; a jam forms within a minute"
	@echo "  make test            run the unit, rule, differential and statistical tests"
	@echo "  make check           everything CI runs, in this order: make, test, check-san,"
	@echo "                       check-freestanding, cppcheck, check-cli, check-shard,"
	@echo "                       check-slurm, check-soak, check-identity, check-rng,"
	@echo "                       check-boards, check-demo, check-pace, check-monitor, check-fuzz"
	@echo "  make check-san       the unit tests built with AddressSanitizer and UBSan"
	@echo "  make check-freestanding  core/ linked for a Cortex-M0 with no libc at all"
	@echo "  make cppcheck        cppcheck over core, port, boards/host, cli and tests"
	@echo "  make check-cli       the CLI's golden tests (tests/scripts/cli_*test.sh), then"
	@echo "                       check-cli-docs"
	@echo "  make check-cli-docs  docs/cli.md against antjam's help (make cli-docs rewrites it)"
	@echo "  make check-shard     sweep --shard, antjam merge, --resume and the error columns"
	@echo "  make check-slurm     a sweep in shards merged back: the README's GNU parallel line,"
	@echo "                       and tools/slurm/ on a one-node SLURM it starts (root)"
	@echo "  make check-rng       a minute of dieharder on antjam rng --raw"
	@echo "  make check-soak      every engine for 1e7 updates, the model's invariants at every MCS"
	@echo "  make soak            the same for SOAK_UPDATES=1e9 updates per engine (minutes)"
	@echo "  make bench           ns per update: plain-C baseline, sequential and rejection-free"
	@echo "                       engines (with their ratios and targets), and the Langevin step"
	@echo "  make rngtest         feed 'antjam rng --raw' to dieharder (slow, minutes)"
	@echo "  make deps            install the Debian packages the tests need (apt-get)"
	@echo "  make check-demo      the demo on the uno under simavr: a minute of it, its bytes"
	@echo "                       against antjam console's, its LED (PB5) against the jam rule"
	@echo "  make check-pace      make run's pace: a paced minute of the uno's demo in 60 +- 3 s"
	@echo "                       with an unpaced minute's bytes, each QEMU board paced too"
	@echo "                       (the one slow check: about two minutes)"
	@echo "  make check-monitor   antjam monitor: its parser, then end to end over ptys against"
	@echo "                       antjam console --pty and every board (QEMU, simavr); then"
	@echo "                       check-input"
	@echo "  make check-input     every board's serial input: pastes and bursts over its pty,"
	@echo "                       a script piped into make run, make run at a terminal"
	@echo "  make check-fuzz      the libFuzzer targets, FUZZ_TIME=30 seconds each (clang)"
	@echo "  make check-identity  the reduced model's and the multispin engine's output from"
	@echo "                       gcc and clang, -O0 and -O2, with and without __int128 and"
	@echo "                       intrinsics, 64- and 32-bit multispin words: byte for byte"
	@echo "  make check-boards    build every board, run its tests and the identity check"
	@echo "                       in its emulator, check the uno's footprint budget"
	@echo "  make size            flash, static RAM and peak stack of every board"
	@echo "  make bench-boards    per update in steady state: uno cycles, the others instructions"
	@echo "  make figures         the paper's Figs. 3-8: results/quick/*.csv and"
	@echo "                       docs/figures/quick/*.png, *.svg (gnuplot); SCALE=paper for 10^7 MCS"
	@echo "  make clean           remove build/"
	@echo "boards: $(BOARDS); with BOARD=<name>: make, make run (Ctrl-A x quits),"
	@echo "        make run-pty, make test; run and run-pty at the board's own clock"
	@echo "        rate, FAST=1 at full speed"

ifeq ($(BOARD),host)
# The host: the antjam application (cli/cli.mk) and the host's tests and
# checks (tests/host.mk); below, the checks that span every board.
include cli/cli.mk
include tests/host.mk

.PHONY: check

all: $(BUILD)/antjam $(BUILD)/antjam-tests

deps:
	sh tools/deps.sh

check: deps
	@rm -rf build/results
	$(MAKE) all
	$(MAKE) test
	$(MAKE) check-san
	$(MAKE) check-freestanding
	$(MAKE) cppcheck
	$(MAKE) check-cli
	$(MAKE) check-shard
	$(MAKE) check-slurm
	$(MAKE) check-soak
	$(MAKE) check-identity
	$(MAKE) check-rng
	$(MAKE) check-boards
	$(MAKE) check-demo
	$(MAKE) check-pace
	$(MAKE) check-monitor
	$(MAKE) check-fuzz
	@sh tools/total.sh

# Every board: build, unit tests in the emulator, identity with the host,
# then the footprint table (which fails when the uno is over its budget).
check-boards:
	@for b in $(BOARDS); do \
	  $(MAKE) BOARD=$$b all test ident || exit 1; \
	done
	@sh tools/counted.sh size $(MAKE) size SIZE_MD=

# make size and make bench-boards also write their tables as Markdown, with
# the commit, date and machine, into SIZE_MD and BENCH_BOARDS_MD
# (tools/results_table.sh; docs/performance.md links them). Empty: none.
SIZE_MD ?= results/bench/size.md
BENCH_BOARDS_MD ?= results/bench/boards.md

size:
	@for b in $(BOARDS); do $(MAKE) BOARD=$$b build/$$b/antjam-ident.elf >/dev/null || exit 1; done
	@sh tools/results_table.sh size "$(SIZE_MD)" $(MAKE) -s size-table

.PHONY: size-table
size-table:
	@printf '%-10s %8s %8s %8s %6s %6s %6s %6s\n' board flash ram stack sca rf lgv con
	@st=0; for b in $(BOARDS); do $(MAKE) -s BOARD=$$b size-row || st=1; done; exit $$st

bench-boards:
	@sh tools/results_table.sh boards "$(BENCH_BOARDS_MD)" sh tools/bench_boards.sh

else
# Every other board: its firmware, tests and identity runs (boards/firmware.mk).
# Its memory map is boards/<name>/memory.ld (avr: avr-libc's own), read by
# the arch.mk's link flags.
LDSCRIPT := boards/$(BOARD)/memory.ld
include boards/arch/$(ARCH)/arch.mk
include boards/firmware.mk
endif


clean:
	rm -rf build

-include $(shell find build -name '*.d' 2>/dev/null)
