# boards/host: the host port (POSIX stdio for the serial line). The antjam
# application that runs on it is cli/ (cli/cli.mk); the test runner and the
# host's checks are tests/host.mk.
# 64-bit lattice words (the PBC tracker's window is one word). Functions are
# aligned to 64 bytes so that a hot loop's speed does not depend on where the
# linker happens to place it (up to 8% either way otherwise).
CC ?= cc
BOARD_CFLAGS := -O2 -g -falign-functions=64 -DANTJAM_MAX_L=4096 -DANTJAM_WORD_BITS=64
BOARD_LDFLAGS :=
BOARD_SRC := boards/host/port_host.c
