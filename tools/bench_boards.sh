#!/bin/sh
# bench_boards.sh - the table of `make bench-boards`: the SCA's elementary
# updates at L = 500 in steady state (boards/common/bench.c: 300 MCS of
# burn-in, then 100 MCS timed), at a free-flow point and a jammed one, on
# every board:
# - uno: exact core cycles per update (simavr is cycle-accurate; Timer1
#   counts core clocks);
# - lm3s6965, microbit, bluepill, rv32virt: instructions per update (QEMU
#   -icount shift=0 runs one virtual ns per instruction and models no cycle
#   timing; the firmware's calibration loop turns its timer's units, SysTick,
#   TIMER0 or mcycle, into instructions).
# updates/s is at the clock in the table: the uno's 16 MHz, the clock each
# QEMU board's firmware reports (port_clock_hz) at one instruction per cycle,
# except the bluepill's 72 MHz (its PLL clock on the chip; QEMU's STM32F100
# model stays at the 8 MHz crystal). rv32virt has no core clock: its 10 MHz
# is virt's timebase, so its updates/s is per 10 MHz at one instruction per
# cycle. n is the PBC's particles at the end of the timed MCS. Every board
# must make the same moves in the timed MCS (the host's, too: antjam sca
# --L 500 --rho R --f F --burn 300 --mcs 100); the script fails otherwise.
set -eu
moves_seen=$(mktemp)
trap 'rm -f "$moves_seen"' EXIT
rows() {
    board=$1
    mkdir -p "build/$board"
    make -s BOARD="$board" bench-row >"build/$board/bench.txt"
    awk -v board="$board" -v unit="$2" -v hz_set="${3:-0}" '
        /^calib / { for (i = 2; i <= NF; i++) { split($i, kv, "="); c[kv[1]] = kv[2] }
                    scale = c["cycles"] ? c["instructions"] / c["cycles"] : 1
                    hz = hz_set ? hz_set : c["hz"] }
        /^bench / { for (i = 2; i <= NF; i++) { split($i, kv, "="); b[kv[1]] = kv[2] }
                    per = b["cycles"] * scale / b["updates"]
                    printf "| %-9s | %-5s | %-4s | %3d | %8.1f %-12s | %4g MHz | %9.0f |\n",
                        board, b["rho"], b["f"], b["n"], per, unit, hz / 1e6, hz / per }
    ' "build/$board/bench.txt"
    awk -v board="$board" '/^bench / { print board, $2, $3, $NF }' "build/$board/bench.txt" \
        >>"$moves_seen"
}
echo "| board     | rho   | f    | n   | per elementary update | clock    | updates/s |"
echo "|-----------|-------|------|-----|-----------------------|----------|-----------|"
rows uno cycles
rows lm3s6965 instructions
rows microbit instructions
rows bluepill instructions 72000000
rows rv32virt instructions
# The same moves at each point on every board.
awk '{ k = $2 " " $3; if (k in m && m[k] != $4) { print "bench-boards: " $1 " " k " " $4 \
       ", but " b[k] " " m[k] > "/dev/stderr"; bad = 1 } else if (!(k in m)) { m[k] = $4; b[k] = $1 } }
     END { exit bad }' "$moves_seen"
