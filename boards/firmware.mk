# firmware.mk - building and running a board's firmware (BOARD != host).
# A board.mk names ARCH, CPU_FLAGS, BOARD_SRC, LDSCRIPT, IMAGE and its emulator;
# boards/arch/$(ARCH)/arch.mk names the toolchain, startup and EMU_RUN.
#
#   build/<board>/antjam.elf (+ .hex or .bin)  the demo firmware, streams for ever
#   build/<board>/antjam-ident.elf             200 MCS of the default SCA, then exits
#   build/<board>/antjam-tests.elf             the unit tests that fit a board

FW_MAX_L ?= 500
FW_DEMO_EVERY ?= 100
BOARD_CFLAGS += -Os -g -DANTJAM_MAX_L=$(FW_MAX_L) -DANTJAM_BOARD -fno-tree-loop-distribute-patterns
CFLAGS_ALL = $(WARN) $(ARCH_CFLAGS) $(BOARD_CFLAGS) -Iboards/common -Iboards/arch/$(ARCH) \
             $(INC) -MMD -MP
FW_BASE_OBJ = $(CORE_OBJ) $(call obj,$(BOARD_SRC) $(ARCH_SRC))

# The identity run: the same as `antjam sca` with these flags on the host.
IDENT_MCS := 200
IDENT_EVERY := 20
IDENT_HOST_ARGS := sca --L 500 --rho 0.075 --f 0 --mcs $(IDENT_MCS) --every $(IDENT_EVERY) --seed 1

.PHONY: ident size-row bench-row run-pty pty-cmd
.SECONDARY:

all: $(BUILD)/antjam.elf $(BUILD)/antjam.$(IMAGE)

$(BUILD)/obj/fw/firmware.o: boards/common/firmware.c
	@mkdir -p $(dir $@)
	@echo "  CC      $@"
	@$(CC) $(CFLAGS_ALL) -DFW_EVERY=$(FW_DEMO_EVERY) -c $< -o $@

$(BUILD)/obj/fw-ident/firmware.o: boards/common/firmware.c
	@mkdir -p $(dir $@)
	@echo "  CC      $@"
	@$(CC) $(CFLAGS_ALL) -DFW_MCS=$(IDENT_MCS) -DFW_EVERY=$(IDENT_EVERY) -c $< -o $@

$(BUILD)/antjam.elf: $(FW_BASE_OBJ) $(BUILD)/obj/fw/firmware.o
	@echo "  LD      $@"
	@$(CC) $^ $(ARCH_LDFLAGS) -o $@

$(BUILD)/antjam-ident.elf: $(FW_BASE_OBJ) $(BUILD)/obj/fw-ident/firmware.o
	@echo "  LD      $@"
	@$(CC) $^ $(ARCH_LDFLAGS) -o $@

$(BUILD)/antjam-tests.elf: $(FW_BASE_OBJ) $(call obj,$(BOARD_TEST_SRC) tests/main_board.c)
	@echo "  LD      $@"
	@$(CC) $^ $(ARCH_LDFLAGS) -o $@

$(BUILD)/antjam-bench.elf: $(FW_BASE_OBJ) $(call obj,boards/common/bench.c)
	@echo "  LD      $@"
	@$(CC) $^ $(ARCH_LDFLAGS) -o $@

$(BUILD)/antjam.hex: $(BUILD)/antjam.elf
	$(OBJCOPY) -O ihex $< $@

$(BUILD)/antjam.bin: $(BUILD)/antjam.elf
	$(OBJCOPY) -O binary $< $@

# The demo on the terminal (Ctrl-C ends it).
run: $(BUILD)/antjam.elf $(EMU_DEPS)
	$(EMU_RUN) $<

# The demo with its serial line on a pseudo-terminal, for a terminal program
# or antjam monitor: the emulator prints "... redirected to /dev/pts/N" and
# runs until Ctrl-C.
run-pty: $(BUILD)/antjam.elf $(EMU_DEPS)
	$(EMU_PTY) $<

# The command run-pty runs, for scripts that start the emulator themselves
# (tests/monitor_test.sh): `make -s BOARD=x pty-cmd`, once all is built.
pty-cmd: $(BUILD)/antjam.elf $(EMU_DEPS)
	@echo "$(EMU_PTY) $(BUILD)/antjam.elf"

# The unit tests in the emulator: pass or fail is the emulator's exit status.
# TEST_MAX_L (board.mk): build the tests with a smaller ANTJAM_MAX_L, in
# $(BUILD)/t, to fit a small RAM; TEST_SPLIT = 1: one image per suite.
ifneq ($(TEST_MAX_L),)
test:
	@$(MAKE) BOARD=$(BOARD) BUILD=$(BUILD)/t FW_MAX_L=$(TEST_MAX_L) TEST_MAX_L= test
else ifeq ($(TEST_SPLIT),1)
TEST_SUITES := $(patsubst tests/test_%.c,%,$(filter tests/test_%.c,$(BOARD_TEST_SRC)))
TEST_ELFS := $(foreach s,$(TEST_SUITES),$(BUILD)/tests/$(s).elf)

$(BUILD)/obj/suites-one/%.o: tests/suites_one.c
	@mkdir -p $(dir $@)
	@echo "  CC      $@"
	@$(CC) $(CFLAGS_ALL) -DONLY_SUITE=suite_$* -c $< -o $@

$(BUILD)/tests/%.elf: $(FW_BASE_OBJ) $(call obj,tests/unit.c tests/main_board.c) \
                      $(BUILD)/obj/tests/test_%.o $(BUILD)/obj/suites-one/%.o
	@mkdir -p $(dir $@)
	@echo "  LD      $@"
	@$(CC) $^ $(ARCH_LDFLAGS) -o $@

test: $(TEST_ELFS) $(EMU_DEPS)
	@sh tools/counted.sh unit-$(BOARD) sh tools/run_split.sh "$(EMU_RUN)" $(TEST_ELFS)
else
test: $(BUILD)/antjam-tests.elf $(EMU_DEPS)
	@sh tools/counted.sh unit-$(BOARD) $(EMU_RUN) $<
endif

# Byte-for-byte the same stats lines as the host.
ident: $(BUILD)/antjam-ident.elf $(EMU_DEPS)
	@$(MAKE) BOARD=host build/host/antjam
	@sh tools/counted.sh ident-$(BOARD) sh tools/ident.sh "$(BOARD)" \
	  "build/host/antjam $(IDENT_HOST_ARGS)" "$(EMU_RUN) $<"

# One row of `make size`: flash, static RAM, peak stack of the identity run.
size-row: $(BUILD)/antjam-ident.elf $(EMU_DEPS)
	@sh tools/size.sh "$(BOARD)" "$(SIZE)" "$<" "$(EMU_RUN) $<" "$(SIZE_BUDGET)"

# The benchmark firmware's lines (BENCH_RUN: the emulator in its counting mode).
bench-row: $(BUILD)/antjam-bench.elf $(EMU_DEPS)
	@$(BENCH_RUN) $< 2>/dev/null | tr -d '\r' | grep -E '^(bench|calib) '
