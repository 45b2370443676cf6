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

.PHONY: all help help-checks deps test run clean check-boards size bench-boards flash FORCE

# The checks `make check` runs, in this order, each with the line `make help`
# prints for it (make help-checks: the list alone, which docs/testing.md
# shows). A check is added here, and nowhere else.
CHECKS := all test check-san check-freestanding cppcheck check-cli check-docs check-shard \
          check-slurm check-soak check-identity check-rng check-boards check-demo \
          check-arduino check-flash check-pace check-monitor check-fuzz
about_all := build/host/antjam and the test runner, warnings as errors
about_test := the unit, rule, differential and statistical suites
about_check-san := the same suites under AddressSanitizer and UBSan
about_check-freestanding := core/ linked for a Cortex-M0 with no libc at all
about_cppcheck := cppcheck over core, port, boards/host, cli and tests
about_check-cli := every antjam command: golden output, errors, docs/cli.md
about_check-docs := the docs' console blocks and links, the C example
about_check-shard := sweep --shard, antjam merge, --resume, the error columns
about_check-slurm := a sweep through GNU parallel and a one-node SLURM (root)
about_check-soak := every engine for 1e7 updates, invariants at every MCS
about_check-identity := the reduced model and multispin: same bytes, 7 builds, every width
about_check-rng := dieharder on antjam rng --raw: the picks and the planes
about_check-boards := every board: tests, identity in its emulator, footprint
about_check-demo := the uno's demo under simavr: its bytes and its LED
about_check-arduino := the Arduino library: examples built for Uno and Mega, run in simavr
about_check-flash := make flash's errors; the uno flashed by avrdude through optiboot
about_check-pace := make run at the board's pace: a paced minute of the uno in 60 +- 3 s
about_check-monitor := antjam monitor: its states, over ptys, every board's serial input
about_check-fuzz := the libFuzzer targets, FUZZ_TIME=30 seconds each (clang)
print_checks = $(foreach c,$(CHECKS),printf '  %-20s %s\n' 'make$(if $(filter all,$(c)),, $(c))' \
                 '$(subst ','\'',$(about_$(c)))';)

help:
	@echo "antjam targets (BOARD=$(BOARD)):"
	@echo "  make run             the paper's near-threshold run: L=500, rho=0.075, f=0"
	@echo "  make check           what CI runs: make deps, then the checks below, in order"
	@echo "  make deps            install the Debian packages (tools/deps.sh, apt-get as root)"
	@echo "  make check-input     every board's serial input (a part of check-monitor)"
	@echo "  make soak            check-soak with SOAK_UPDATES=1e9 per engine (minutes)"
	@echo "  make bench           ns per update: plain-C baseline, engines, Langevin step"
	@echo "  make rngtest         the whole dieharder battery on both streams (slow)"
	@echo "  make size            flash, static RAM and peak stack of every board"
	@echo "  make bench-boards    per update: uno cycles, the other boards' instructions"
	@echo "  make arduino         the Arduino IDE library: build/arduino/antjam.zip (docs/boards.md)"
	@echo "  make cli-docs        rewrite docs/cli.md from antjam's help (check-cli holds it)"
	@echo "  make figures         the paper's Figs. 3-8 and Figs. 9-10 (gnuplot); SCALE=paper"
	@echo "  make clean           remove build/"
	@echo "the checks, in the order make check runs them:"
	@$(print_checks)
	@echo "boards: $(BOARDS);"
	@echo "  with BOARD=<name>: make, make run (Ctrl-A x quits), make run-pty, make test,"
	@echo "  make deps, make flash (uno: PORT=/dev/ttyACM0; FIRMWARE=antjam-demo for the"
	@echo "  demo at power-on; docs/boards.md)"

help-checks:
	@$(print_checks)

ifeq ($(BOARD),host)
# The host: the antjam application (cli/cli.mk) and the host's tests and
# checks (tests/host.mk); below, the checks that span every board.
include cli/cli.mk
include tests/host.mk
include boards/arduino/arduino.mk

.PHONY: check

all: $(BUILD)/antjam $(BUILD)/antjam-tests

# make flash is for the boards (boards/firmware.mk).
flash:
	@echo "make flash: BOARD=host is this computer, not a board: there is nothing to flash" \
	  "(make BOARD=<name> flash, for uno, bluepill, lm3s6965 or microbit)" >&2; exit 2

check: deps
	@rm -rf build/results
	@set -e; for c in $(CHECKS); do echo "make $$c"; $(MAKE) $$c; done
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

# make deps: every target's Debian packages on the host (what make check
# needs), a board's and the host's with BOARD=<name> (tools/deps.sh).
deps:
	sh tools/deps.sh $(if $(filter host,$(BOARD)),,$(BOARD))

# Without its compiler a build stops here, naming the Debian packages the
# board needs, before any rule runs one.
ifeq ($(filter help help-checks clean deps,$(MAKECMDGOALS)),)
ifeq ($(shell command -v $(firstword $(CC)) 2>/dev/null),)
$(error $(firstword $(CC)) not found: BOARD=$(BOARD) needs Debian's $(shell sh tools/deps.sh --packages $(BOARD)) (sh tools/deps.sh $(BOARD) installs them))
endif
endif

clean:
	rm -rf build

# The compiler's dependency files: included, never remade (a .d matching a
# pattern rule's stem would otherwise be rebuilt through make's %: %.o).
%.d: ;
-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
