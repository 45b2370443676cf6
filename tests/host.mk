# tests/host.mk - the test runner, benchmarks, sanitizers, static checks and
# fuzz targets on the host. Included by the top Makefile for BOARD=host only,
# after cli/cli.mk (the runner links CLI_LIB_OBJ, the host application's
# modules, for their unit tests).

BENCH_SRC := tests/bench/bench.c tests/bench/baseline.c tests/host/lib/sample.c
TEST_OBJ := $(call obj,$(TEST_SRC))

.PHONY: test check-san check-freestanding freestanding-image cppcheck bench soak check-soak
.PHONY: check-fuzz fuzz-statline fuzz-console fuzz-cli check-docs

$(BUILD)/antjam-tests: $(CORE_OBJ) $(TEST_OBJ) $(PORT_OBJ) $(CLI_LIB_OBJ) $(call obj,tests/harness/main_host.c)
	$(CC) $^ $(LDFLAGS_ALL) -lm -o $@

$(BUILD)/antjam-bench: $(CORE_OBJ) $(call obj,$(BENCH_SRC) cli/sweep/widths.c cli/sweep/width_impl.c) \
  $(WIDTH_OBJ) $(PORT_OBJ)
	$(CC) $^ $(LDFLAGS_ALL) -lm -o $@

test: $(BUILD)/antjam-tests
	@sh tools/counted.sh unit-$(notdir $(BUILD)) $(BUILD)/antjam-tests

# make bench also writes its tables as Markdown, with the commit, date and
# machine, into BENCH_MD (tools/results_table.sh; docs/performance.md links
# it). Empty: none.
BENCH_MD ?= results/bench/host.md
bench: $(BUILD)/antjam-bench
	@CC="$(CC)" sh tools/results_table.sh host "$(BENCH_MD)" $(BUILD)/antjam-bench

# Every engine long across the parameter space, the model's invariants checked
# at every MCS (tests/soak/soak.c): SOAK_UPDATES per engine; check-soak is a
# short one for `make check`.
SOAK_UPDATES ?= 1e9
$(BUILD)/antjam-soak: $(CORE_OBJ) $(call obj,tests/soak/soak.c tests/lib/invariant.c)
	$(CC) $^ $(LDFLAGS_ALL) -lm -o $@

soak: $(BUILD)/antjam-soak
	$(BUILD)/antjam-soak $(SOAK_UPDATES)

check-soak: $(BUILD)/antjam-soak
	@sh tools/counted.sh soak $(BUILD)/antjam-soak 1e7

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
	$(FS_CC) $(FS_FLAGS) $(CORE_SRC) tests/harness/freestanding_image.c -lgcc -o build/freestanding/core.elf
	@if arm-none-eabi-nm -u build/freestanding/core.elf | grep .; then \
	  echo "core references undefined symbols (above)"; exit 1; fi
	@if grep -rnE '#\s*include\s*<' core | grep -vE '<(stdint|stddef|stdbool)\.h>'; then \
	  echo "core includes a header other than stdint.h, stddef.h, stdbool.h"; exit 1; fi
	@echo "core: freestanding Cortex-M0 image links with no libc symbol"

# The docs (docs/testing.md): their console blocks run through cram3 from
# the root, with the host's binaries built and on PATH; a block marked
# <!-- file: PATH --> is PATH's text; every relative link resolves.
check-docs: all
	@sh tools/counted.sh docs python3 tools/check_docs.py

cppcheck:
	@sh tools/counted.sh cppcheck cppcheck --quiet --error-exitcode=1 --enable=warning,portability --std=c99 \
	  --inline-suppr -Icore -Iport -Itests/harness -Itests/lib -Itests/host/lib -Icli core port boards/host cli tests

# libFuzzer targets, each run FUZZ_TIME seconds from its corpus in
# tests/fuzz/corpus/ (tools/fuzz.sh); check-fuzz runs them all.
FUZZ_CC := clang
FUZZ_FLAGS := -std=c99 -Wall -Wextra -Wpedantic -Werror -g -O1 \
              -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
FUZZ_TIME ?= 30
check-fuzz: fuzz-statline fuzz-console fuzz-cli

# The monitor's line parser (cli/monitor/statline*.c) with the checksum it uses (core/text/cksum.c,
# which prints through core/text/fmt.c and its core/base/u64.c).
build/fuzz/fuzz_statline: tests/fuzz/fuzz_statline.c cli/monitor/statline.c cli/monitor/statline_plot.c \
                          cli/monitor/statline.h cli/monitor/statline_priv.h core/text/cksum.c \
                          core/text/fmt.c core/base/u64.c
	@mkdir -p $(dir $@)
	@echo "  FUZZCC  $@"
	@$(FUZZ_CC) $(FUZZ_FLAGS) -Icli -Icore $(filter %.c,$^) -o $@

fuzz-statline: build/fuzz/fuzz_statline
	@sh tools/counted.sh fuzz-statline sh tools/fuzz.sh statline $< tests/fuzz/corpus/statline $(FUZZ_TIME)

# The console's input: core/ as it is, with the host's capacity (ANTJAM_MAX_L).
build/fuzz/fuzz_console: tests/fuzz/fuzz_console.c $(CORE_SRC) $(wildcard core/*/*.h)
	@mkdir -p $(dir $@)
	@echo "  FUZZCC  $@"
	@$(FUZZ_CC) $(FUZZ_FLAGS) -Icore $(filter %.c,$^) -o $@

fuzz-console: build/fuzz/fuzz_console
	@sh tools/counted.sh fuzz-console sh tools/fuzz.sh console $< tests/fuzz/corpus/console $(FUZZ_TIME)

# The CLI's flag parsers: the option base (cli/cli.c) and the SCA's option
# layer (cli/scaopt.c), on core/ and the host's port.
FUZZ_CLI_SRC := tests/fuzz/fuzz_cli.c cli/cli.c cli/scaopt.c $(CORE_SRC) boards/host/port_host.c
build/fuzz/fuzz_cli: $(FUZZ_CLI_SRC) $(wildcard core/*/*.h cli/*.h cli/*/*.h)
	@mkdir -p $(dir $@)
	@echo "  FUZZCC  $@"
	@$(FUZZ_CC) $(FUZZ_FLAGS) -Icli -Icore -Iport $(FUZZ_CLI_SRC) -o $@

fuzz-cli: build/fuzz/fuzz_cli
	@sh tools/counted.sh fuzz-cli sh tools/fuzz.sh cli $< tests/fuzz/corpus/cli $(FUZZ_TIME) \
	  -close_fd_mask=3
