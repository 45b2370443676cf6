#!/bin/sh
# pace_test.sh - make run's pace: the emulated boards at their own clock
# rate (simavr_run --pace, tools/qemu_pace.c), with the same bytes as at full
# speed. A minute of the uno's power-on demo, paced, must take 60 +- 3 s of
# wall time, print exactly the bytes of an unpaced minute (its LED lines too:
# simavr_run --led), and report each change of the LED within a quarter of
# a second of its board time. Each QEMU board's demo, paced for PACE_S
# seconds of board time, must not finish sooner than that (a host too slow
# for the board may take longer, so only the lower bound is held), and must
# print the bytes of an unpaced run of the same length (the shorter a prefix
# of the longer: both stop within a few ms of the count). And make run must
# pace (with the LED on the uno), make FAST=1 run must not, and the
# commands the tests take (term-cmd, pty-cmd) run at full speed.
#   usage: sh tests/scripts/pace_test.sh SIMAVR_RUN UNO_DEMO_ELF QEMU_PACE BOARD...
# (the QEMU boards' commands come from `make -s BOARD=x pace-cmd`). Takes
# about two minutes. Prints "ok - name" or "FAIL - name" per check,
# then "N passed, M failed"; exits 1 when any check failed.
set -eu
if [ $# -lt 3 ]; then
    echo "usage: $0 SIMAVR_RUN UNO_DEMO_ELF QEMU_PACE BOARD..." >&2
    exit 2
fi
RUN=$1 DEMO=$2 PACER=$3
shift 3
LC_ALL=C
export LC_ALL
. "$(dirname "$0")/lib.sh"
scratch

HZ=16000000
MINUTE=$((60 * HZ))
PACE_S=${PACE_S:-3}
now_ms() { echo $(($(date +%s%N) / 1000000)); }

# --- make's commands ------------------------------------------------------------
cmd_of() { make -s -n BOARD="$1" ${2:+FAST=$2} "$3" | tail -n 1; }
uno_run=$(cmd_of uno '' run)
check "make BOARD=uno run paces the uno and shows its LED (simavr_run --pace --led-stderr)" \
    eval 'case "$uno_run" in *" --led-stderr --pace "*) true ;; *) false ;; esac'
uno_fast=$(cmd_of uno 1 run-pty)
check "make BOARD=uno FAST=1 run-pty: full speed, the LED still shown" \
    eval 'case "$uno_fast" in *--pace*) false ;; *--led-stderr*) true ;; *) false ;; esac'
for b in "$@"; do
    hz=$(make -s BOARD="$b" pace-cmd | tail -n 1 | cut -d " " -f 1)
    r=$(cmd_of "$b" '' run-pty) f=$(cmd_of "$b" 1 run)
    check "make BOARD=$b run-pty runs QEMU under qemu_pace at $hz Hz; FAST=1 run does not" \
        eval 'case "$r" in *"qemu_pace $hz qemu-system-"*) true ;; *) false ;; esac &&
              case "$f" in *qemu_pace*) false ;; *) true ;; esac'
done
tests_cmds=$(for b in uno "$@"; do make -s BOARD="$b" term-cmd pty-cmd; done)
check "the tests' commands (term-cmd, pty-cmd) run every emulator at full speed" \
    eval 'case "$tests_cmds" in *--pace*|*qemu_pace*|*--led*) false ;; *) true ;; esac'

# --- a minute of the uno's demo, paced --------------------------------------------
# Each LED line is stamped as it comes (ms since the start), the bytes kept.
t0=$(now_ms)
{ rc=0; "$RUN" --pace --led --max-cycles "$MINUTE" "$DEMO" </dev/null 2>"$T/paced.err" || rc=$?
  echo "$rc" >"$T/paced.rc"; } | tee "$T/paced" | while IFS= read -r line; do
    case $line in "# led "*) echo "$(($(now_ms) - t0)) $line" ;; esac
done >"$T/led.stamps"
t1=$(now_ms)
wall=$((t1 - t0))
check "the paced minute ends at its cycle limit (status 124)" [ "$(cat "$T/paced.rc")" = 124 ]
if [ "$wall" -ge 57000 ] && [ "$wall" -le 63000 ]; then
    ok "a paced minute of the uno's demo takes 60 +- 3 s of wall time ($wall ms)"
else
    fail "a paced minute of the uno's demo takes 60 +- 3 s of wall time ($wall ms)" \
        "$(grep -v '^Loaded' "$T/paced.err")"
fi
# Each LED change within 250 ms of its board time (cycle / HZ), and of the
# board time the runner gave up when the host fell behind (it says so).
lost=$(sed -n 's/^simavr_run: --pace: the host fell behind, \([0-9]*\) ms.*/\1/p' "$T/paced.err")
lost=${lost:-0}
late=$(awk -v hz="$HZ" -v slack=$((250 + lost)) '
    { c = substr($5, 7) / hz * 1000; d = $1 - c; if (d < 0) d = -d
      if (d > slack) printf "%s: at %d ms, board time %d ms\n", substr($0, index($0, "#")), $1, c }' \
    "$T/led.stamps")
n=$(grep -c '' "$T/led.stamps" || :)
if [ "$n" -ge 4 ] && [ -z "$late" ]; then
    ok "each of the $n LED changes is shown within 250 ms of its board time (+ $lost ms given up)"
else
    fail "each of the $n LED changes is shown within 250 ms of its board time (+ $lost ms given up)" "$late"
fi

# The same minute unpaced, meanwhile the QEMU boards below (which only
# must not be faster than their boards).
{ t0=$(now_ms); rc=0
  "$RUN" --led --max-cycles "$MINUTE" "$DEMO" </dev/null >"$T/fast" 2>/dev/null || rc=$?
  echo "$rc $(($(now_ms) - t0))" >"$T/fast.rc"; } &
fast_pid=$!

# --- the QEMU boards -----------------------------------------------------------------
# prefix A B: one file is the other's beginning.
prefix() {
    n1=$(wc -c <"$1") n2=$(wc -c <"$2")
    if [ "$n1" -le "$n2" ]; then head -c "$n1" "$2" | cmp -s - "$1"; else head -c "$n2" "$1" | cmp -s - "$2"; fi
}
for b in "$@"; do
    set -- $(make -s BOARD="$b" pace-cmd | tail -n 1)
    hz=$1
    shift
    t0=$(now_ms)
    rc=0
    "$PACER" --seconds "$PACE_S" "$hz" "$@" </dev/null >"$T/$b.paced" 2>"$T/$b.err" || rc=$?
    paced_ms=$(($(now_ms) - t0))
    t0=$(now_ms)
    "$PACER" --fast --seconds "$PACE_S" "$hz" "$@" </dev/null >"$T/$b.fast" 2>/dev/null || :
    fast_ms=$(($(now_ms) - t0))
    np=$(grep -ac ' t=[0-9]* J=' "$T/$b.paced" || :)
    nf=$(grep -ac ' t=[0-9]* J=' "$T/$b.fast" || :)
    check "$b: $PACE_S s of board time at $hz Hz, paced, end at the count (status $rc)" [ "$rc" = 124 ]
    check "$b: ... and take at least that long ($paced_ms ms; unpaced $fast_ms ms)" \
        [ "$paced_ms" -ge $((PACE_S * 1000 - 100)) ]
    check "$b: ... and print the bytes of the unpaced run ($np and $nf view lines)" \
        eval 'prefix "$T/$b.paced" "$T/$b.fast" && [ "$np" -ge 10 ] && [ "$nf" -ge 10 ]'
    echo "# $b: $np view lines in $PACE_S s of board time: $(awk -v n="$np" -v w="$paced_ms" \
        'BEGIN { printf "%.1f", n * 1000 / w }') lines/s paced, $(awk -v n="$nf" -v w="$fast_ms" \
        'BEGIN { printf "%.1f", n * 1000 / w }') unpaced"
done

# --- the uno: the same bytes unpaced ------------------------------------------------
wait "$fast_pid" || :
read -r rc fast_ms <"$T/fast.rc"
lines=$(grep -ac ' t=[0-9]* J=' "$T/fast" || :)
check "unpaced, the same minute ends the same way (status $rc) in $fast_ms ms" [ "$rc" = 124 ]
check "paced and unpaced print the same $(wc -c <"$T/fast") bytes ($lines view lines, the LED's)" \
    cmp -s "$T/paced" "$T/fast"
echo "# uno: $lines view lines in 60 s of board time: $(awk -v n="$lines" -v w="$wall" \
    'BEGIN { printf "%.1f", n * 1000 / w }') lines/s paced, $(awk -v n="$lines" -v w="$fast_ms" \
    'BEGIN { printf "%.1f", n * 1000 / w }') unpaced"
tally
