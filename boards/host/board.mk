# boards/host: the host harness (antjam CLI, test runner, benchmarks).
CC ?= cc
BOARD_CFLAGS := -O2 -g -DANTJAM_MAX_L=4096 -DANTJAM_WORD_BITS=64
BOARD_LDFLAGS :=
APP_SRC := $(wildcard boards/host/*.c)
