#!/bin/sh
# cli_progress_test.sh - the progress of sweep, lifetimes and leaving on
# stderr: plain lines with the points done off a terminal (--progress S),
# nothing for a short run without it, the line redrawn in place on a
# terminal, a multispin lane counted as its points, and stdout the same
# bytes whatever the progress does. It asserts on what the lines say, never
# on when they come: the one check that needs a line between the first and
# the last reads the run's own elapsed time first.
#   usage: sh tests/scripts/cli_progress_test.sh build/host/antjam
# Prints "ok - name" or "FAIL - name" per check, then "N passed, M failed";
# exits 1 when any check failed.
set -eu

. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/cli_lib.sh"
need_antjam "$@"
scratch

CR=$(printf '\r')
ESC=$(printf '\033')
SEQ="--rho 0.02:0.3:0.02 --mcs 200"    # 15 points
MS="--L 60 --N $(seq -s, 2 2 80) --engine multispin --mcs 200"   # 40 points, one lane

# plain NAME POINTS: $T/err holds plain progress lines of POINTS points,
# the first at 0 done and the last at all of them, nothing else.
plain() {
    line="^[0-9][0-9]*/$2 points, [0-9][0-9]* s elapsed(, about [0-9][0-9]* s left)?\$"
    if grep -q "[$CR$ESC]" "$T/err"; then
        fail "$1" "a carriage return or an escape code: $(od -c "$T/err" | head -n 3)"
    elif grep -vEq "$line" "$T/err"; then
        fail "$1" "a line that is not progress: $(grep -vE "$line" "$T/err" | head -n 3)"
    elif ! head -n 1 "$T/err" | grep -Eq "^0/$2 points, [0-9]+ s elapsed\$"; then
        fail "$1" "first line: $(head -n 1 "$T/err")"
    elif ! tail -n 1 "$T/err" | grep -Eq "^$2/$2 points, [0-9]+ s elapsed\$"; then
        fail "$1" "last line: $(tail -n 1 "$T/err")"
    else
        ok "$1"
    fi
}

# same NAME FILE: the last run's stdout is FILE's bytes.
same() {
    if cmp -s "$T/out" "$2"; then ok "$1"; else fail "$1" "$(cmp "$T/out" "$2" 2>&1)"; fi
}

# --- off a terminal -------------------------------------------------------------
"$AJ" sweep $SEQ >"$T/seq" 2>"$T/seq.err"
check "sweep without --progress: a short run says nothing on stderr" [ ! -s "$T/seq.err" ]
run sweep $SEQ --progress 1
exited "sweep --progress 1 exits 0" 0 && plain "sweep --progress 1: plain lines, 0/15 to 15/15" 15
same "sweep --progress 1: stdout is the sweep's bytes" "$T/seq"
run sweep $SEQ --progress 1 --jobs 2
plain "sweep --progress 1 --jobs 2: plain lines, 0/15 to 15/15" 15
same "sweep --progress 1 --jobs 2: stdout is the sweep's bytes" "$T/seq"

"$AJ" sweep $MS >"$T/ms"
run sweep $MS --progress 1
plain "sweep --engine multispin --progress 1: a lane counts its 40 points" 40
same "sweep --engine multispin --progress 1: stdout is the sweep's bytes" "$T/ms"
run sweep $MS --progress 1 --replicas 4 --jobs 2
plain "multispin replicas in 2 processes: 0/40 to 40/40, the replicas silent" 40

"$AJ" lifetimes --L 40 --N 14,18 --f 0,0.5 --mcs 2000 >"$T/lt"
run lifetimes --L 40 --N 14,18 --f 0,0.5 --mcs 2000 --progress 1 --jobs 2
plain "lifetimes --progress 1: plain lines, 0/4 to 4/4" 4
same "lifetimes --progress 1: stdout is the rows' bytes" "$T/lt"
run leaving --N 40,60 --f 0,0.3 --mcs 200 --progress 1
plain "leaving --progress 1: plain lines, 0/4 to 4/4" 4

# A line while the one word runs: the timer's, not a point's. The run is
# made long enough to hold a tick; the check reads how long it took.
run sweep --L 400 --N "$(seq -s, 10 10 400)" --engine multispin --mcs 40000 --progress 1
took=$(tail -n 1 "$T/err" | sed -n 's/^40\/40 points, \([0-9]*\) s elapsed$/\1/p')
if [ -z "$took" ]; then
    fail "sweep --progress 1: a line every second while a word runs" "$(cat "$T/err")"
elif [ "$took" -lt 2 ]; then
    ok "sweep --progress 1: a line every second while a word runs (the run took $took s: none due)"
elif [ "$(grep -Ec '^0/40 points, [1-9][0-9]* s elapsed$' "$T/err")" -ge 1 ]; then
    ok "sweep --progress 1: a line every second while a word runs"
else
    fail "sweep --progress 1: a line every second while a word runs" "$(cat "$T/err")"
fi

# --- on a terminal --------------------------------------------------------------
on_pty sweep $MS
if [ "$rc" -ne 0 ]; then
    fail "sweep on a terminal: the line redrawn in place, 40/40 points" "status $rc"
elif printf '%s' "$(cat "$T/tty")" | grep -q "${CR}${ESC}\[K40/40 points, [0-9]* s elapsed${CR}\$" &&
    ! grep -q '1/1 points' "$T/tty"; then
    ok "sweep on a terminal: the line redrawn in place, 40/40 points"
else
    fail "sweep on a terminal: the line redrawn in place, 40/40 points" "$(od -c "$T/tty" | head -n 5)"
fi
same "sweep on a terminal: stdout is the sweep's bytes" "$T/ms"
on_pty sweep $SEQ --progress 1
tr -d "$CR" <"$T/tty" >"$T/err"
plain "sweep --progress 1 on a terminal: plain lines there too" 15
same "sweep --progress 1 on a terminal: stdout is the sweep's bytes" "$T/seq"

# --- bad input ------------------------------------------------------------------
bad "--progress 0 is refused" "--progress: at least 1 second" sweep --progress 0
bad "--progress above 3600 is refused" "--progress: number out of range" sweep --progress 3601
bad "--progress needs a number" "--progress: not a number" lifetimes --progress x

tally
