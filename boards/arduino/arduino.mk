# boards/arduino/arduino.mk - the antjam library for the Arduino IDE and its
# check. Included by the top Makefile for BOARD=host only.
#
#   make arduino        build/arduino/antjam/ (library.properties, src/ from
#                       core/, examples/ from boards/arduino/examples/) and
#                       build/arduino/antjam.zip (tools/arduino_lib.sh)
#   make check-arduino  Debian's arduino-builder compiles every example for
#                       the Uno and the Mega 2560, printing each one's flash
#                       and RAM; the Uno's builds run under simavr against
#                       antjam console, and the Mega's Demo a Langevin run
#                       (tests/scripts/arduino_test.sh)

ARDUINO_OUT := build/arduino
ARDUINO_LIB_SRC := $(wildcard core/*/*.c core/*/*.h boards/arduino/antjam.h \
                     boards/arduino/examples/*/*) LICENSE tools/arduino_lib.sh
# Where Debian's arduino-core-avr and arduino-builder keep the platform and
# the builder's own platform.txt (its ctags recipe).
ARDUINO_HARDWARE ?= /usr/share/arduino/hardware
ARDUINO_BUILDER_DIR ?= /usr/share/arduino-builder

.PHONY: arduino check-arduino

arduino: $(ARDUINO_OUT)/antjam.zip

$(ARDUINO_OUT)/antjam.zip: $(ARDUINO_LIB_SRC)
	@sh tools/arduino_lib.sh $(ARDUINO_OUT)

check-arduino: $(ARDUINO_OUT)/antjam.zip $(BUILD)/antjam
	@$(MAKE) BOARD=uno build/tools/simavr_run >/dev/null
	@ARDUINO_HARDWARE="$(ARDUINO_HARDWARE)" ARDUINO_BUILDER_DIR="$(ARDUINO_BUILDER_DIR)" \
	  sh tools/counted.sh arduino sh tests/scripts/arduino_test.sh $(BUILD)/antjam \
	  build/tools/simavr_run $(ARDUINO_OUT)
