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
INC := -Icore -Iport -Itests
CFLAGS_ALL = $(WARN) $(BOARD_CFLAGS) $(SAN_FLAGS) $(INC) -MMD -MP
LDFLAGS_ALL = $(BOARD_LDFLAGS) $(SAN_FLAGS)

CORE_SRC := $(wildcard core/*.c)
# Suites too large or slow for a small board, and what only they use.
HOST_ONLY_TEST_SRC := tests/test_differential.c tests/test_statistics.c tests/ref_engine.c
# The reduced model's accuracy and long-run checks (libm, doubles, 10^7 steps).
HOST_ONLY_TEST_SRC += tests/test_fixmath_libm.c tests/test_normal_stats.c \
                      tests/test_reduced_host.c tests/test_langevin_stats.c
# The host harness's power-law fit (boards/host/fit.c, linked into the runner).
HOST_ONLY_TEST_SRC += tests/test_fit.c
# The engines against the exact chain on tiny lattices, and against each other.
HOST_ONLY_TEST_SRC += tests/test_exact_chain.c tests/exact_chain.c tests/test_engine_equiv.c tests/sample.c
# The multispin engine (a 270 KB state, doubles, some 10^8 slot-updates).
HOST_ONLY_TEST_SRC += tests/test_multispin.c
TEST_SRC := $(filter-out tests/main_%.c tests/freestanding_%.c tests/suites_one.c,$(wildcard tests/*.c))
# BOARD_TEST_EXCLUDE (board.mk): suites of features a board leaves out.
BOARD_TEST_SRC := $(filter-out $(HOST_ONLY_TEST_SRC) $(BOARD_TEST_EXCLUDE),$(TEST_SRC))

obj = $(patsubst %,$(BUILD)/obj/%.o,$(basename $(1)))
CORE_OBJ = $(call obj,$(CORE_SRC))

$(BUILD)/obj/%.o: %.c
	@mkdir -p $(dir $@)
	@echo "  CC      $@"
	@$(CC) $(CFLAGS_ALL) -c $< -o $@

$(BUILD)/obj/%.o: %.S
	@mkdir -p $(dir $@)
	@echo "  AS      $@"
	@$(CC) $(CFLAGS_ALL) -c $< -o $@

.PHONY: all help deps test run clean check-boards size bench-boards

help:
	@echo "antjam targets (BOARD=$(BOARD)):"
	@echo "  make                 build build/host/antjam and the test runner"
	@echo "  make run             the demo: L=500, f=0, rho=0.075; a jam forms within a minute"
	@echo "  make test            run the unit, rule, differential and statistical tests"
	@echo "  make check           everything CI runs: -Werror builds, tests, sanitizers,"
	@echo "                       the freestanding Cortex-M0 link check, cppcheck, CLI tests,"
	@echo "                       dieharder (quick), and check-boards"
	@echo "  make bench           ns per update: plain-C baseline, sequential and rejection-free"
	@echo "                       engines (with their ratios and targets), and the Langevin step"
	@echo "  make rngtest         feed 'antjam rng --raw' to dieharder (slow, minutes)"
	@echo "  make deps            install the Debian packages the tests need (apt-get)"
	@echo "  make check-monitor   antjam monitor: its parser, then end to end over ptys against"
	@echo "                       antjam console --pty and every board (QEMU, simavr)"
	@echo "  make check-fuzz      the libFuzzer targets, FUZZ_TIME=30 seconds each (clang)"
	@echo "  make soak            every engine for SOAK_UPDATES=1e9 updates, invariants at every MCS"
	@echo "  make check-soak      the same for 1e7 updates per engine"
	@echo "  make check-identity  the reduced model's and the multispin engine's output from"
	@echo "                       gcc and clang, -O0 and -O2, with and without __int128 and"
	@echo "                       intrinsics, 64- and 32-bit multispin words: byte for byte"
	@echo "  make check-boards    build every board, run its tests and the identity check"
	@echo "                       in its emulator, check the uno's footprint budget"
	@echo "  make size            flash, static RAM and peak stack of every board"
	@echo "  make bench-boards    cycles per update on uno, instructions on lm3s6965"
	@echo "  make figures         the paper's Figs. 3-8: results/quick/*.csv and"
	@echo "                       docs/figures/quick/*.png, *.svg (gnuplot); SCALE=paper for 10^7 MCS"
	@echo "  make clean           remove build/"
	@echo "boards: $(BOARDS); with BOARD=<name>: make, make run, make run-pty, make test"

ifeq ($(BOARD),host)
BENCH_SRC := tests/bench/bench.c tests/bench/baseline.c tests/sample.c
APP_OBJ := $(call obj,$(APP_SRC))
TEST_OBJ := $(call obj,$(TEST_SRC))
PORT_OBJ := $(call obj,boards/host/port_host.c)

.PHONY: check check-san check-freestanding freestanding-image cppcheck check-cli check-rng bench rngtest
.PHONY: check-identity soak check-soak
.PHONY: check-monitor check-fuzz fuzz-statline fuzz-console figures

# The paper's figures (tools/figures.sh; seeds and windows in tools/figures/params.sh).
SCALE ?= quick
figures: $(BUILD)/antjam
	@sh tools/figures.sh $(SCALE) $(BUILD)/antjam

all: $(BUILD)/antjam $(BUILD)/antjam-tests

$(BUILD)/antjam: $(CORE_OBJ) $(APP_OBJ)
	$(CC) $^ $(LDFLAGS_ALL) -lm -o $@

$(BUILD)/antjam-tests: $(CORE_OBJ) $(TEST_OBJ) $(PORT_OBJ) $(call obj,tests/main_host.c boards/host/fit.c)
	$(CC) $^ $(LDFLAGS_ALL) -lm -o $@

$(BUILD)/antjam-bench: $(CORE_OBJ) $(call obj,$(BENCH_SRC)) $(PORT_OBJ)
	$(CC) $^ $(LDFLAGS_ALL) -lm -o $@

test: $(BUILD)/antjam-tests
	@sh tools/counted.sh unit-$(notdir $(BUILD)) $(BUILD)/antjam-tests

# The same tests built with AddressSanitizer and UBSan, no recovery.
check-san:
	$(MAKE) BUILD=build/host-san SAN_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer" test

# core/ must compile freestanding for a Cortex-M0 and link without any libc.
FS_CC := arm-none-eabi-gcc
FS_FLAGS := -mcpu=cortex-m0 -mthumb -Os -ffreestanding -nostdlib $(WARN) -Icore
check-freestanding:
	@sh tools/counted.sh freestanding $(MAKE) -s freestanding-image

freestanding-image:
	@mkdir -p build/freestanding
	$(FS_CC) $(FS_FLAGS) $(CORE_SRC) tests/freestanding_image.c -lgcc -o build/freestanding/core.elf
	@if arm-none-eabi-nm -u build/freestanding/core.elf | grep .; then \
	  echo "core references undefined symbols (above)"; exit 1; fi
	@if grep -rnE '#\s*include\s*<' core | grep -vE '<(stdint|stddef|stdbool)\.h>'; then \
	  echo "core includes a header other than stdint.h, stddef.h, stdbool.h"; exit 1; fi
	@echo "core: freestanding Cortex-M0 image links with no libc symbol"

cppcheck:
	@sh tools/counted.sh cppcheck cppcheck --quiet --error-exitcode=1 --enable=warning,portability --std=c99 \
	  --inline-suppr -Icore -Iport -Itests core port boards/host tests

check-cli: $(BUILD)/antjam
	@sh tools/counted.sh cli sh tests/cli_test.sh $(BUILD)/antjam

# The reduced model and the multispin engine print the same bytes whatever
# builds them: the CLI built with gcc and clang at -O0 and -O2, with the
# portable 32-bit pieces instead of __int128 and the bit intrinsics, and with
# 32-bit multispin words, each in build/ident-<name>/, against the same runs.
IDENT_BUILDS := gcc-O0 gcc-O2 clang-O0 clang-O2 gcc-O2-portable gcc-O2-ms32
ident_flags = $(if $(findstring O0,$(1)),-O0,-O2) $(if $(findstring portable,$(1)),-DANTJAM_NO_INT128 -DANTJAM_NO_INTRINSICS) $(if $(findstring ms32,$(1)),-DANTJAM_MS_BITS=32)
check-identity:
	@$(foreach b,$(IDENT_BUILDS),$(MAKE) BUILD=build/ident-$(b) CC=$(firstword $(subst -, ,$(b))) \
	  BOARD_CFLAGS="$(call ident_flags,$(b)) -DANTJAM_MAX_L=4096" build/ident-$(b)/antjam >/dev/null || exit 1;)
	@sh tools/counted.sh identity sh tests/ident_builds.sh \
	  $(foreach b,$(IDENT_BUILDS),build/ident-$(b)/antjam)

# antjam monitor: its parser through stdin, then end to end over ptys against
# antjam console --pty and every board's firmware in its emulator.
MONITOR_BOARDS := $(BOARDS)
check-monitor: $(BUILD)/antjam
	@for b in $(MONITOR_BOARDS); do $(MAKE) BOARD=$$b pty-cmd >/dev/null || exit 1; done
	@sh tools/counted.sh monitor sh tests/monitor_test.sh $(BUILD)/antjam \
	  $(foreach b,$(MONITOR_BOARDS),"$(b)=$$($(MAKE) -s BOARD=$(b) pty-cmd)")

# libFuzzer targets, each run FUZZ_TIME seconds from its corpus in
# tests/fuzz/corpus/ (tools/fuzz.sh); check-fuzz runs them all.
FUZZ_CC := clang
FUZZ_FLAGS := -std=c99 -Wall -Wextra -Wpedantic -Werror -g -O1 \
              -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
FUZZ_TIME ?= 30
check-fuzz: fuzz-statline fuzz-console

build/fuzz/fuzz_statline: tests/fuzz/fuzz_statline.c boards/host/statline.c boards/host/statline.h
	@mkdir -p $(dir $@)
	@echo "  FUZZCC  $@"
	@$(FUZZ_CC) $(FUZZ_FLAGS) -Iboards/host $(filter %.c,$^) -o $@

fuzz-statline: build/fuzz/fuzz_statline
	@sh tools/counted.sh fuzz-statline sh tools/fuzz.sh statline $< tests/fuzz/corpus/statline $(FUZZ_TIME)

# The console's input: core/ as it is, with the host's capacity (ANTJAM_MAX_L).
build/fuzz/fuzz_console: tests/fuzz/fuzz_console.c $(CORE_SRC) $(wildcard core/*.h)
	@mkdir -p $(dir $@)
	@echo "  FUZZCC  $@"
	@$(FUZZ_CC) $(FUZZ_FLAGS) -Icore $(filter %.c,$^) -o $@

fuzz-console: build/fuzz/fuzz_console
	@sh tools/counted.sh fuzz-console sh tools/fuzz.sh console $< tests/fuzz/corpus/console $(FUZZ_TIME)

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
	$(MAKE) check-soak
	$(MAKE) check-identity
	$(MAKE) check-rng
	$(MAKE) check-boards
	$(MAKE) check-monitor
	$(MAKE) check-fuzz
	@sh tools/total.sh

bench: $(BUILD)/antjam-bench
	$(BUILD)/antjam-bench

# Every engine long across the parameter space, the model's invariants checked
# at every MCS (tests/soak/soak.c): SOAK_UPDATES per engine; check-soak is a
# short one for `make check`.
SOAK_UPDATES ?= 1e9
$(BUILD)/antjam-soak: $(CORE_OBJ) $(call obj,tests/soak/soak.c tests/invariant.c)
	$(CC) $^ $(LDFLAGS_ALL) -lm -o $@

soak: $(BUILD)/antjam-soak
	$(BUILD)/antjam-soak $(SOAK_UPDATES)

check-soak: $(BUILD)/antjam-soak
	@sh tools/counted.sh soak $(BUILD)/antjam-soak 1e7

run: $(BUILD)/antjam
	$(BUILD)/antjam sca --L 500 --rho 0.075 --f 0 --mcs 3000000 --every 30000 --seed 1

rngtest: $(BUILD)/antjam
	sh tests/rngtest.sh $(BUILD)/antjam

# A minute of dieharder (six tests) for `make check`; `make rngtest` runs all.
check-rng: $(BUILD)/antjam
	@RNGTEST_QUICK=1 sh tools/counted.sh rngtest sh tests/rngtest.sh $(BUILD)/antjam

# Every board: build, unit tests in the emulator, identity with the host,
# then the footprint table (which fails when the uno is over its budget).
check-boards:
	@for b in $(BOARDS); do \
	  $(MAKE) BOARD=$$b all test ident || exit 1; \
	done
	@sh tools/counted.sh size $(MAKE) size

size:
	@for b in $(BOARDS); do $(MAKE) BOARD=$$b build/$$b/antjam-ident.elf >/dev/null || exit 1; done
	@printf '%-10s %8s %8s %8s\n' board flash ram stack
	@st=0; for b in $(BOARDS); do $(MAKE) -s BOARD=$$b size-row || st=1; done; exit $$st

bench-boards:
	@sh tools/bench_boards.sh

endif # host

ifneq ($(BOARD),host)
include boards/arch/$(ARCH)/arch.mk
include boards/firmware.mk
endif

clean:
	rm -rf build

-include $(shell find build -name '*.d' 2>/dev/null)
