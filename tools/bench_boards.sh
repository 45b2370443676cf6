#!/bin/sh
# bench_boards.sh - the table of `make bench-boards`: exact cycles per
# elementary update on uno (simavr is cycle-accurate; Timer1 counts core
# clocks) and instructions per update on lm3s6965 (QEMU -icount shift=0: one
# virtual ns per instruction; SysTick ticks are turned into instructions by
# the firmware's calibration loop), with updates per second at each board's
# clock (for lm3s6965 at one instruction per cycle).
set -eu
rows() {
    board=$1
    make -s BOARD="$board" bench-row >"build/$board/bench.txt"
    awk -v board="$board" -v unit="$2" -v hz="$3" '
        /^calib / { for (i = 2; i <= NF; i++) { split($i, kv, "="); c[kv[1]] = kv[2] }
                    scale = c["instructions"] / c["cycles"] }
        /^bench / { for (i = 2; i <= NF; i++) { split($i, kv, "="); b[kv[1]] = kv[2] }
                    per = b["cycles"] * (scale ? scale : 1) / b["updates"]
                    printf "| %-9s | %-5s | %-4s | %8.1f %-12s | %9.0f |\n",
                        board, b["rho"], b["f"], per, unit, hz / per }
    ' "build/$board/bench.txt"
}
echo "| board     | rho   | f    | per elementary update | updates/s |"
echo "|-----------|-------|------|-----------------------|-----------|"
rows uno cycles 16000000
rows lm3s6965 instructions 8000000
