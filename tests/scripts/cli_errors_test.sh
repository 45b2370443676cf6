#!/bin/sh
# cli_errors_test.sh - the antjam host CLI's answer to bad input: exit 2, one
# message on stderr naming the flag, nothing on stdout; write errors.
#   usage: sh tests/scripts/cli_errors_test.sh build/host/antjam
# Prints "ok - name" or "FAIL - name" per check, then "N passed, M failed";
# exits 1 when any check failed.
set -eu

. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/cli_lib.sh"
need_antjam "$@"
scratch

# --- bad input: exit 2, one message on stderr naming the flag, nothing on stdout
bad "--f 1.5 is out of [0, 1]" "antjam sca: --f: a probability must be in \[0, 1\] (got '1.5')" \
    sca --f 1.5
bad "--f -0.1 is out of [0, 1]" "--f: a probability" sca --f -0.1
# Just outside [0, 1] is outside, at either end, though 9 decimals round it in.
bad "--f 1.0000000004 is out of [0, 1]" "--f: a probability must be in \[0, 1\]" sca --f 1.0000000004
bad "--q 1.0000000004 is out of [0, 1]" "--q: a probability must be in \[0, 1\]" sca --q 1.0000000004
bad "--q -0.0000000004 is out of [0, 1]" "--q: a probability must be in \[0, 1\]" sca --q -0.0000000004
bad "sweep --f 1.0000000004 is out of [0, 1]" "--f: a probability" sweep --f 0,1.0000000004
printf 'set Q 1.0000000004\nshow\n' | "$AJ" console >"$T/con" 2>&1 || :
check "console: set Q 1.0000000004 is out of range and Q stays 0.95" \
    [ "$(grep -c '^> set Q 1.0000000004$' "$T/con"),$(grep -c '^ERR 5 out of range$' "$T/con"),$(grep -c '^Q=0.95$' "$T/con")" = 1,1,1 ]
bad "--f abc is not a number" "--f: not a number (got 'abc')" sca --f abc
bad "--f nan is not a number" "--f: not a number" sca --f nan
bad "--L 0x10: no hexadecimal" "--L: not a number" sca --L 0x10
bad "--N 0 is no particle" "--N: N must be in" sca --N 0
bad "--L 1 is too short" "--L: L must be in" sca --L 1
bad "--L above ANTJAM_MAX_L" "--L: L must be in" sca --L 100000
bad "--N 2L is too many" "--N: N must be in" sca --L 10 --N 20
bad "--rho too small for one particle" "--rho: N must be in" sca --rho 0.0001
bad "--rho above 1" "--rho: number out of range" sca --rho 1.5
bad "--mcs 1e999 is out of range" "--mcs: number out of range" sca --mcs 1e999
bad "--mcs 0 is an empty window" "--mcs:" sca --mcs 0
bad "--mcs 1.5 is not whole" "--mcs: not a whole number" sca --mcs 1.5
bad "--seed of 20 digits is out of range" "--seed:" sca --seed 18446744073709551616
# The help says seeds are below 1e19: 1e19 itself and 1.8e19 are refused, and
# the message gives the real limit, 19 nines (not 2^64 - 1, which it refuses).
bad "--seed 1e19 is refused, as the help says" "at most 9999999999999999999)" sca --seed 1e19
bad "--seed 1.8e19 is refused" "at most 9999999999999999999)" sca --seed 1.8e19
bad "--seed 2^64 - 1 is refused with the real limit" "at most 9999999999999999999)" \
    rng --seed 18446744073709551615
run sca --seed 9999999999999999999 --mcs 1
if [ "$rc" -eq 0 ]; then ok "--seed 9999999999999999999 (19 digits) is taken"
else fail "--seed 9999999999999999999 (19 digits) is taken" "$(cat "$T/err")"; fi
bad "--L -5 says it cannot be negative" "--L: number out of range (got '-5'; it cannot be negative)" \
    sca --L -5
bad "--N -3 says it cannot be negative" "cannot be negative" sweep --N -3
bad "--rho -0.1 (a decimal) says it cannot be negative" \
    "--rho: number out of range (got '-0.1'; it cannot be negative)" sca --rho -0.1
run sca --L -5
if grep -q 18446744073709551615 "$T/err"; then fail "--L -5 names no limit of 2^64 - 1" "$(cat "$T/err")"
else ok "--L -5 names no limit of 2^64 - 1"; fi
run langevin --help
if grep -q "32767u" "$T/out"; then fail "langevin --help says 32767, not 32767u" "$(grep 32767 "$T/out")"
else ok "langevin --help says 32767, not 32767u"; fi
# A write error ends a long run at once with a message and status 1: a run
# of 10^7 MCS (a minute) into /dev/full stops at its first stats line.
# wfail NAME WORD CMD...: CMD, with stdout on /dev/full unless it redirects
# itself, ends within 20 s with status 1 and WORD in its message.
wfail() {
    name=$1 word=$2
    shift 2
    rc=0
    timeout 20 "$@" 2>"$T/err" || rc=$?
    if [ "$rc" -eq 1 ] && grep -q -- "$word" "$T/err"; then ok "$name"
    else fail "$name" "status $rc: $(cat "$T/err")"; fi
}
wfail "sca into a full disk stops at its first line" "write error" \
    sh -c "exec '$AJ' sca --mcs 10000000 --every 1000 >/dev/full"
wfail "console into a full disk says so (status 1)" "write error on stdout" \
    sh -c "printf 'set mcs 100000\nset L 100\nset every 1\nrun\n' | '$AJ' console >/dev/full"
wfail "console with stdout closed says so (status 1)" "write error on stdout" \
    sh -c "printf 'set mcs 1000\nrun\n' | '$AJ' console >&-"
wfail "console --pty that cannot print its path does not wait for ever" "cannot print" \
    sh -c "exec '$AJ' console --pty >/dev/full"
# console --pty ends when its peer closes during a run: a run with no output
# due (it spun at 100% CPU) and one streaming a line every MCS (it blocked in
# write), each left by antjam monitor after 1 s.
# pty_left NAME SETTINGS...: the console's pid is gone within 5 s.
pty_left() {
    name=$1
    shift
    rm -f "$T/pty"
    "$AJ" console --pty >"$T/pty" &
    cpid=$!
    n=0
    while [ ! -s "$T/pty" ] && [ $n -lt 100 ]; do sleep 0.05; n=$((n + 1)); done
    sends=
    for c in "$@"; do sends="$sends --send '$c'"; done
    eval "\"\$AJ\" monitor \"$(head -n 1 "$T/pty")\" $sends --send run --timeout 1" \
        >/dev/null 2>&1 || true
    n=0
    while kill -0 "$cpid" 2>/dev/null && [ $n -lt 50 ]; do sleep 0.1; n=$((n + 1)); done
    if kill -0 "$cpid" 2>/dev/null; then
        kill "$cpid"
        wait "$cpid" 2>/dev/null || true
        fail "$name" "still running 5 s after its peer left"
    else
        wait "$cpid" 2>/dev/null || true
        ok "$name"
    fi
}
pty_left "console --pty ends when its peer leaves a run with no output due" \
    "set mcs 0" "set every 1e10"
pty_left "console --pty ends when its peer leaves a run streaming every MCS" \
    "set mcs 0" "set every 1"
# An argument of 100 kB is not echoed whole: its start, what was left out, the end.
big=$(head -c 100000 /dev/zero | tr '\0' 9)
bad "a 100 kB --L is refused in one short line" "characters ...\]" sca --L "$big"
if [ "$(wc -c <"$T/err")" -lt 600 ]; then ok "the message for a 100 kB --L is under 600 bytes"
else fail "the message for a 100 kB --L is under 600 bytes" "$(wc -c <"$T/err") bytes"; fi
# A range with a billion steps is refused at once, not walked for minutes.
bad "a --rho range of 9e8 steps is refused" "the range has 900000001 values, at most 1000000" \
    sweep --rho 0.05:0.95:0.000000001 --L 20 --mcs 1
bad "an unknown flag" "--bogus: unknown flag" sca --bogus 1
bad "a missing value at the end" "--f: missing value" sca --f
bad "a missing value before a flag" "--Q: missing value" sca --Q --f 0.3
bad "--N together with --rho" "--rho: cannot be used with --N" sca --N 10 --rho 0.1
bad "--init foo" "--init: init must be random or pbc (got 'foo')" sca --init foo
bad "--engine foo" "antjam sca: --engine: the engine must be sequential or rejection-free (got 'foo')" \
    sca --engine foo
bad "--engine is case-sensitive" "--engine: the engine must be" sca --engine Sequential
bad "--engine with nothing after it" "--engine: missing value" sca --engine
bad "--engine given twice" "--engine: given twice" sca --engine sequential --engine sequential
bad "sweep --engine foo" "antjam sweep: --engine: the engine must be" sweep --engine foo
bad "diagram --engine foo" "antjam diagram: --engine: the engine must be" \
    diagram --engine rejection --out -
bad "leaving --engine foo" "antjam leaving: --engine: the engine must be" \
    leaving --N 20 --engine rejection_free
bad "--init pbc with odd N" "--N: init pbc needs an even N" sca --init pbc --N 75
bad "--init pbc with the wrong --L" "--L: init pbc needs L" sca --init pbc --N 76 --L 500
bad "--init pbc with --rho and no --L" "--init:" sca --init pbc --rho 0.1
bad "--init pbc with --rho and no --L names --rho" "needs --N, not --rho (L is" \
    sca --init pbc --rho 0.1
bad "--init pbc alone needs --N, with no word of a --rho not given" \
    "antjam sca: --init: pbc without --L needs --N (L is then (N + 20) / 2)" sca --init pbc
bad "sweep --init pbc alone needs --N, with no word of a --rho not given" \
    "antjam sweep: --init: pbc without --L needs --N (L is then (N + 20) / 2)" sweep --init pbc
bad "--version takes no arguments" "antjam --version: takes no arguments (got 'extra')" \
    --version extra
bad "version takes no arguments" "antjam version: takes no arguments (got 'x')" version x
bad "--rho -0.1 says it cannot be negative, not 'at most 1'" \
    "--rho: number out of range (got '-0.1'; it cannot be negative)" sca --rho -0.1
bad "a flag given twice" "--f: given twice" sca --f 0 --f 0.3
bad "a value for a switch" "--json: takes no value" sca --json=yes
bad "--every 1.5" "--every: not a whole number" sca --every 1.5
bad "a stray argument" "unexpected argument" sca 500
bad "an unknown subcommand" "'frobnicate': unknown command" frobnicate
bad "no subcommand at all" "no command given"
bad "sweep --rho with two parts" "--rho: give a or a:b:step" sweep --rho 0.1:0.2
bad "sweep --rho with step 0" "--rho: the step must be above 0" sweep --rho 0.1:0.2:0
bad "sweep --rho with b < a" "--rho: the range is empty" sweep --rho 0.2:0.1:0.01
bad "sweep --rho range reaching N = 0" "--rho: N must be in" sweep --rho 0:0.1:0.05
bad "sweep --f list with a bad item" "--f: a probability" sweep --f 0,1.5
bad "sweep --N list with an empty item" "--N: not a number" sweep --N 10,,20
bad "sweep --jobs 0" "--jobs:" sweep --jobs 0
bad "sweep has no --json" "--json: unknown flag" sweep --json
bad "sweep --word-bits 100" "--word-bits: 100: this build has no multispin words that wide (widths built: " \
    sweep --engine multispin --L 10 --N 4 --word-bits 100
bad "sweep --word-bits without multispin" "--word-bits: only with --engine multispin" \
    sweep --L 10 --N 4 --word-bits 64
bad "sweep --word-bits x" "--word-bits: " sweep --engine multispin --L 10 --N 4 --word-bits x
bad "rng --count abc" "--count: not a number" rng --count abc
bad "mfpt without --N" "antjam mfpt: --N: required" mfpt
bad "mfpt --N 2L is too many" "--N: N must be at least 1 and below 2L (got '1000'; L = 500)" \
    mfpt --N 75,1000
bad "mfpt --N with an empty range" "--N: the range is empty" mfpt --N 70:60:1
bad "mfpt --f list with a bad item" "--f: a probability" mfpt --N 75 --f 0,2
bad "mfpt --Gamma 0" "--Gamma: Gamma must be in" mfpt --N 75 --Gamma 0
bad "mfpt --up above 1" "--up: a fraction of N above 0 and at most 1 (got '3/2')" \
    mfpt --N 75 --up 3/2
bad "mfpt --up 1/0" "--up: a fraction a/b of whole numbers, b 1 .. 10000 (got '1/0')" \
    mfpt --N 75 --up 1/0
bad "mfpt --up with 5 decimals" "--up: a fraction a/b or a decimal of at most 4 places" \
    mfpt --N 75 --up 0.33333
bad "mfpt --down 0" "--down: a fraction of N above 0" mfpt --N 75 --down 0
bad "mfpt --down at --up" "--down: must be below --up (got '3/4' and --up '0.75')" \
    mfpt --N 75 --down 3/4 --up 0.75
bad "mfpt: a T beyond a double" "--Gamma: T_free at N = 85, f = 0 is beyond a double" \
    mfpt --N 85 --Gamma 0.001
bad "mfpt --drift-table missing" "--drift-table: $T/none.csv: cannot open it" \
    mfpt --N 30 --drift-table "$T/none.csv"
bad "mfpt --drift-table with --f" "--f: only without --drift-table" \
    mfpt --N 30 --drift-table "$T/none.csv" --f 0.3
printf 'n,Gamma\n1,1\n2,1\n' >"$T/t.csv"
bad "mfpt --drift-table without a D column" "$T/t.csv: line 1: the header needs the columns n, D and Gamma" \
    mfpt --N 30 --drift-table "$T/t.csv"
printf '# from antjam drift\nn,D,Gamma\n1,0.1,1\n1,0.2,1\n' >"$T/t.csv"
bad "mfpt --drift-table: n must increase" "$T/t.csv: line 4: n must increase from row to row" \
    mfpt --N 30 --drift-table "$T/t.csv"
printf 'n,D,Gamma\n1,0.1,1\n2,0.2,-1\n' >"$T/t.csv"
bad "mfpt --drift-table: Gamma at most 0" "$T/t.csv: line 3: Gamma must be above 0 (got '-1')" \
    mfpt --N 30 --drift-table "$T/t.csv"
printf 'n,D,Gamma\n1,0.1x,1\n2,0.2,1\n' >"$T/t.csv"
bad "mfpt --drift-table: D not a number" "$T/t.csv: line 2: D is not a number (got '0.1x')" \
    mfpt --N 30 --drift-table "$T/t.csv"
printf 'n,D,Gamma\n1,0.1,1\n2,,1\n' >"$T/t.csv"
bad "mfpt --drift-table with one row of data" "$T/t.csv: fewer than 2 rows with data" \
    mfpt --N 30 --drift-table "$T/t.csv"
bad "langevin --up without --spells" "--up: only with --spells" langevin --N 30 --up 0.7
bad "langevin --spells --down above --up" "--down: must be below --up" \
    langevin --N 30 --spells --down 0.8
bad "drift --tau 0" "antjam drift: --tau: must be 1 .. 1000000 (got '0')" drift --tau 0
bad "drift --tau above 1e6" "--tau: must be 1 .. 1000000" drift --tau 2e6
bad "drift --tau longer than the window" \
    "antjam drift: --tau: the lag must be at most the window, --mcs 100 (got '101')" \
    drift --mcs 100 --tau 101
bad "drift --batches 1 gives no error" "--batches: must be 2 .. 100 (got '1')" drift --batches 1
bad "drift --batches 101" "--batches: must be 2 .. 100" drift --batches 101
bad "drift --batches more than start times" \
    "--batches: each batch needs a start time: at most mcs - tau + 1 = 6 (got '10')" \
    drift --mcs 10 --tau 5
bad "drift --bin 0" "--bin: must be 1 .. 65535 (got '0')" drift --bin 0
bad "drift --bin 1.5" "--bin: not a whole number" drift --bin 1.5
bad "drift --record where nothing can be written" \
    "antjam drift: --record: cannot write '$T/none/r.json'" drift --record "$T/none/r.json"
bad "drift --jump 0" "--jump: must be 1 .. 65535" drift --jump 0
bad "drift --engine multispin" "antjam drift: --engine: multispin is a sweep engine" \
    drift --engine multispin
bad "drift --N 1000 at L = 500" "antjam drift: --N: N must be in" drift --N 1000
bad "drift --N with --rho" "--rho: cannot be used with --N" drift --N 10 --rho 0.1
bad "drift --json=1" "--json: takes no value" drift --json=1


bad "lifetimes --engine multispin" \
    "--engine: multispin's slots share their lane's stream of picks, so their spells are not independent" \
    lifetimes --N 20 --engine multispin
bad "lifetimes --batches (not a flag of it)" "--batches: unknown flag" lifetimes --batches 2
bad "lifetimes --model (not a flag of it)" "--model: unknown flag" lifetimes --model sca
bad "lifetimes --down at --up" "--down: must be below --up (got '3/4' and --up '3/4')" \
    lifetimes --N 20 --down 3/4
bad "lifetimes --up above 1" "--up" lifetimes --N 20 --up 5/4
bad "lifetimes --replicas 0" "--replicas: at least 1 is needed (got '0')" \
    lifetimes --N 20 --replicas 0
bad "lifetimes --N beyond 2L - 1" "--N: N must be in 1 .. 2L-1 (got '80'; L = 40)" \
    lifetimes --L 40 --N 80
bad "lifetimes --init pbc at another L" "--L: init pbc needs L = (N + 20) / 2" \
    lifetimes --L 40 --N 16 --init pbc
bad "lifetimes --N with --rho" "--rho: cannot be used with --N" lifetimes --N 20 --rho 0.1
bad "lifetimes --shard 3/3" "--shard" lifetimes --N 20 --shard 3/3
bad "lifetimes --mcs 0" "--mcs" lifetimes --N 20 --mcs 0
bad "lifetimes --hist in no directory" "--hist: cannot write '$T/none/h.csv'" \
    lifetimes --N 20 --mcs 10 --hist "$T/none/h.csv"

tally
