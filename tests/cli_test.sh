#!/bin/sh
# cli_test.sh - the antjam host CLI's contract: help, bad input, exit statuses,
# determinism, and one physical sanity check.
#   usage: sh tests/cli_test.sh build/host/antjam
# Prints "ok - name" or "FAIL - name" per check, then "N passed, M failed";
# exits 1 when any check failed.
set -eu

. "$(dirname "$0")/lib.sh"
need_antjam "$@"
scratch

# run ARGS...: run antjam, leaving stdout in $T/out, stderr in $T/err, status in $rc.
run() {
    rc=0
    "$AJ" "$@" >"$T/out" 2>"$T/err" || rc=$?
}

# --- help ---------------------------------------------------------------------
# help_mentions NAME FLAGS ARGS...: antjam ARGS exits 0 and its stdout names every
# flag in the space-separated list FLAGS.
help_mentions() {
    name=$1 flags=$2
    shift 2
    run "$@"
    if [ "$rc" -ne 0 ]; then
        fail "$name" "exit status $rc"
        return
    fi
    for fl in $flags; do
        if ! grep -q -- "--${fl}[ =]" "$T/out" && ! grep -q -- "--$fl\$" "$T/out"; then
            fail "$name" "no --$fl in the help"
            return
        fi
    done
    ok "$name"
}
SCA_FLAGS="N rho f L Q q mcs burn seed init engine every json help"
SWEEP_FLAGS="rho N f L Q q mcs burn seed init engine jobs model Gamma dt steps help"
RNG_FLAGS="raw seed count help"
help_mentions "sca --help exits 0 and lists every flag" "$SCA_FLAGS" sca --help
help_mentions "sweep --help exits 0 and lists every flag" "$SWEEP_FLAGS" sweep --help
help_mentions "rng --help exits 0 and lists every flag" "$RNG_FLAGS" rng --help
help_mentions "help sca is sca --help" "$SCA_FLAGS" help sca
help_mentions "--help wins over bad flags around it" "$SCA_FLAGS" sca --f 2 --help
run help
if [ "$rc" -eq 0 ] && grep -q sca "$T/out" && grep -q sweep "$T/out" && grep -q rng "$T/out"; then
    ok "help lists every command"
else
    fail "help lists every command"
fi
run --help
check "--help exits 0" [ "$rc" -eq 0 ]
run --version
if [ "$rc" -eq 0 ] && grep -q '^antjam [0-9]' "$T/out"; then ok "--version prints the version"
else fail "--version prints the version"; fi

# --- bad input: exit 2, one message on stderr naming the flag, nothing on stdout
# bad NAME WANT ARGS...: antjam ARGS must exit 2 with an empty stdout and a
# one-line stderr that contains WANT.
bad() {
    name=$1 want=$2
    shift 2
    run "$@"
    if [ "$rc" -ne 2 ]; then
        fail "$name" "exit status $rc, not 2"
    elif [ -s "$T/out" ]; then
        fail "$name" "stdout not empty"
    elif [ "$(wc -l <"$T/err")" -ne 1 ]; then
        fail "$name" "stderr is not one line: $(cat "$T/err")"
    elif ! grep -q -- "$want" "$T/err"; then
        fail "$name" "stderr lacks '$want': $(cat "$T/err")"
    else
        ok "$name"
    fi
}
bad "--f 1.5 is out of [0, 1]" "antjam sca: --f: a probability must be in \[0, 1\] (got '1.5')" \
    sca --f 1.5
bad "--f -0.1 is out of [0, 1]" "--f: a probability" sca --f -0.1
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
bad "rng --count abc" "--count: not a number" rng --count abc

# --- output shape ---------------------------------------------------------------
run sca --L 100 --rho 0.1 --mcs 200 --seed 3
if [ "$rc" -eq 0 ] && tail -n 1 "$T/out" | grep -q '^end '; then
    ok "sca text output ends with the 'end ' summary"
else
    fail "sca text output ends with the 'end ' summary"
fi
if [ "$(grep -c '^t=[0-9]* J=[0-9.]* v=[0-9.]* S=[0-9.]* n=[0-9.]*$' "$T/out")" -eq 10 ]; then
    ok "sca prints mcs/10 MCS apart by default: 10 stats lines"
else
    fail "sca prints mcs/10 MCS apart by default: 10 stats lines"
fi

# lines ARGS...: the number of lines antjam ARGS prints.
lines() {
    "$AJ" "$@" | wc -l | tr -d ' '
}
check "--every 30 of 200 MCS gives 6 lines and the summary" \
    [ "$(lines sca --L 50 --N 10 --mcs 200 --every 30)" -eq 7 ]
check "--every 0 prints only the summary" [ "$(lines sca --L 50 --N 10 --mcs 200 --every 0)" -eq 1 ]
check "--every 1 prints one line per MCS" [ "$(lines sca --L 50 --N 10 --mcs 37 --every 1)" -eq 38 ]
check "--every above --mcs prints only the summary" \
    [ "$(lines sca --L 50 --N 10 --mcs 20 --every 21)" -eq 1 ]
check "--json --every 25 of 100 MCS gives 4 objects and the final one" \
    [ "$(lines sca --L 50 --N 10 --mcs 100 --every 25 --json)" -eq 5 ]

run sca --L 50 --N 10 --mcs 100 --every 25 --json
if [ "$(grep -c '^{"t":[0-9]*,"J":[0-9.]*,"v":[0-9.]*,"S":[0-9.]*,"n":[0-9.]*}$' "$T/out")" -eq 4 ]
then ok "--json stats lines are {t, J, v, S, n}"
else fail "--json stats lines are {t, J, v, S, n}"; fi
tail -n 1 "$T/out" >"$T/final"
missing=""
for k in L N rho f Q q mcs burn seed init engine J v S n_bar T_leaving flux_events moves \
    leaving_events cluster_sum size_sum n_sum s_sum updates; do
    grep -q "\"$k\":" "$T/final" || missing="$missing $k"
done
if [ -z "$missing" ]; then ok "--json final line has every required key"
else fail "--json final line has every required key" "missing:$missing"; fi
if grep -q '"init":"random","engine":"sequential",' "$T/final" && grep -q '"Q":0.95,' "$T/final" &&
    grep -q '"q":0.25,' "$T/final" && grep -q '"rho":0.1,' "$T/final" &&
    grep -q '"updates":10000[,}]' "$T/final"; then
    ok "--json prints parameters back as given (0.95, not 0.949999999)"
else
    fail "--json prints parameters back as given (0.95, not 0.949999999)" "$(cat "$T/final")"
fi
run sca --init pbc --N 20 --mcs 3 --every 0 --json
if [ "$rc" -eq 0 ] && grep -q '"L":20,' "$T/out" && grep -q '"init":"pbc"' "$T/out"; then
    ok "--init pbc without --L takes L = (N + 20) / 2"
else
    fail "--init pbc without --L takes L = (N + 20) / 2" "$(cat "$T/out" "$T/err")"
fi
run sca --L 200 --N 2 --mcs 5 --every 0 --json
if [ "$rc" -eq 0 ] && grep -q '"T_leaving":null' "$T/out"; then
    ok "T_leaving is null without leaving events"
else
    fail "T_leaving is null without leaving events" "$(cat "$T/out")"
fi

"$AJ" sca --L 80 --N 30 --f 0.3 --mcs 300 --seed 9 >"$T/a"
"$AJ" sca --L=80 --N=30 --f=0.3 --mcs=300 --seed=9 >"$T/b"
check "--name=value is --name value" cmp -s "$T/a" "$T/b"
"$AJ" sca --L 80 --rho 0.05 --mcs 1e3 --every 0 >"$T/a"
"$AJ" sca --L 80 --N 8 --mcs 1000 --every 0 >"$T/b"
check "--rho 0.05 at L 80 is N 8, and --mcs 1e3 is 1000" cmp -s "$T/a" "$T/b"

# --- determinism ------------------------------------------------------------------
"$AJ" sca --L 300 --rho 0.1 --f 0.01 --mcs 2000 --seed 42 >"$T/a"
"$AJ" sca --L 300 --rho 0.1 --f 0.01 --mcs 2000 --seed 42 >"$T/b"
check "sca: the same command twice gives the same bytes" cmp -s "$T/a" "$T/b"
"$AJ" sca --L 300 --rho 0.1 --f 0.01 --mcs 2000 --seed 43 >"$T/b"
if cmp -s "$T/a" "$T/b"; then fail "sca: another seed gives another run"
else ok "sca: another seed gives another run"; fi
"$AJ" sca --L 300 --rho 0.1 --f 0.01 --mcs 2000 --seed 42 --json >"$T/b"
ja=$(tail -n 1 "$T/a" | sed 's/.* flux_events=\([0-9]*\).*/\1/')
jb=$(tail -n 1 "$T/b" | sed 's/.*"flux_events":\([0-9]*\).*/\1/')
check "sca: text and --json are the same run" [ "$ja" = "$jb" ]

SWEEP="sweep --L 200 --rho 0.02:0.1:0.04 --f 0,0.3 --mcs 500 --seed 7"
# shellcheck disable=SC2086
"$AJ" $SWEEP >"$T/s1"
# shellcheck disable=SC2086
"$AJ" $SWEEP >"$T/s2"
check "sweep: the same command twice gives the same bytes" cmp -s "$T/s1" "$T/s2"
check "sweep: header and one row per (f, N) point" [ "$(wc -l <"$T/s1")" -eq 7 ]
check "sweep: the header is the documented one" [ "$(head -n 1 "$T/s1")" = \
    "L,N,rho,f,Q,q,mcs,burn,seed,init,engine,J,v,S,n_bar,T_leaving,flux_events,moves,leaving_events" ]
# shellcheck disable=SC2086
"$AJ" $SWEEP --jobs 3 >"$T/s2"
check "sweep --jobs 3 gives the rows of --jobs 1" cmp -s "$T/s1" "$T/s2"
"$AJ" sweep --L 200 --rho 0.1 --f 0.3 --mcs 500 --seed 7 >"$T/s2"
check "sweep: a row does not depend on which other points ran" \
    [ "$(tail -n 1 "$T/s1")" = "$(tail -n 1 "$T/s2")" ]
# Every row, rerun as antjam sca with the row's seed, gives the row's J and flux.
# rows_are_sca NAME CSV: check that for every row of the sweep CSV.
rows_are_sca() {
    same=yes
    tail -n +2 "$2" >"$T/rows"
    while IFS=, read -r L N _rho f Q q mcs burn seed init eng J _v _S _nb _Tl flux _rest; do
        "$AJ" sca --L "$L" --N "$N" --f "$f" --Q "$Q" --q "$q" --mcs "$mcs" --burn "$burn" \
            --seed "$seed" --init "$init" --engine "$eng" --json --every 0 >"$T/one"
        grep -q "\"engine\":\"$eng\",\"J\":$J,.*\"flux_events\":$flux," "$T/one" ||
            same="no: N=$N f=$f seed=$seed engine=$eng"
    done <"$T/rows"
    if [ "$same" = yes ]; then ok "$1"; else fail "$1" "$same"; fi
}
rows_are_sca "sweep: each row is antjam sca --json with the row's seed" "$T/s1"
run sweep --L 500 --rho 0.001:0.003:0.0001 --mcs 10
check "sweep: a rho range drops points that round to the same N" [ "$(wc -l <"$T/out")" -eq 4 ]

# --- engines: --engine sequential is the default, rejection-free runs too -------------
# same_bytes NAME ARGS...: antjam ARGS prints the same bytes with and without
# --engine sequential (diagram: the same file).
same_bytes() {
    name=$1
    shift
    "$AJ" "$@" >"$T/e1"
    "$AJ" "$@" --engine sequential >"$T/e2"
    if cmp -s "$T/e1" "$T/e2" && [ -s "$T/e1" ]; then ok "$name"; else fail "$name"; fi
}
same_bytes "sca --engine sequential is byte-identical to the default" \
    sca --L 300 --rho 0.1 --f 0.01 --mcs 2000 --seed 42
same_bytes "sca --json --engine sequential is byte-identical to the default" \
    sca --L 100 --N 20 --f 0.3 --mcs 300 --every 50 --seed 4 --json
# shellcheck disable=SC2086
same_bytes "sweep --engine sequential is byte-identical to the default" $SWEEP
same_bytes "leaving --engine sequential is byte-identical to the default" \
    leaving --N 20,40 --f 0,0.3 --mcs 500
same_bytes "diagram --engine sequential is byte-identical to the default" \
    diagram --L 40 --rho 0.2 --mcs 30 --every 3 --seed 5 --out -
RF="--engine rejection-free"
run sca --L 50 --N 10 --mcs 100 --every 25 --json $RF
if [ "$rc" -eq 0 ] && tail -n 1 "$T/out" | grep -q '"init":"random","engine":"rejection-free",' &&
    [ "$(grep -c '^{"t":[0-9]*,"J":[0-9.]*,"v":[0-9.]*,"S":[0-9.]*,"n":[0-9.]*}$' "$T/out")" -eq 4 ]
then ok "sca --json --engine rejection-free names the engine in the last object"
else fail "sca --json --engine rejection-free names the engine in the last object" "$(cat "$T/out" "$T/err")"; fi
# shellcheck disable=SC2086
"$AJ" sca --L 300 --rho 0.1 --f 0.01 --mcs 2000 --seed 42 $RF >"$T/a"
# shellcheck disable=SC2086
"$AJ" sca --L 300 --rho 0.1 --f 0.01 --mcs 2000 --seed 42 $RF >"$T/b"
if cmp -s "$T/a" "$T/b" && [ "$(grep -c '^t=' "$T/a")" -eq 10 ] && tail -n 1 "$T/a" | grep -q '^end mcs=2000 '
then ok "sca $RF: stats lines and the summary, the same bytes twice"
else fail "sca $RF: stats lines and the summary, the same bytes twice"; fi
# shellcheck disable=SC2086
"$AJ" sca --L 300 --rho 0.1 --f 0.01 --mcs 2000 --seed 42 $RF --json >"$T/b"
ja=$(tail -n 1 "$T/a" | sed 's/.* moves=\([0-9]*\).*/\1/')
jb=$(tail -n 1 "$T/b" | sed 's/.*"moves":\([0-9]*\).*/\1/')
check "sca $RF: text and --json are the same run" [ "$ja" = "$jb" ]
# shellcheck disable=SC2086
"$AJ" $SWEEP $RF >"$T/s2"
if [ "$(wc -l <"$T/s2")" -eq 7 ] && [ "$(cut -d, -f11 "$T/s2" | sort -u | tr '\n' ' ')" = "engine rejection-free " ]
then ok "sweep $RF: one row per point, each naming the engine"
else fail "sweep $RF: one row per point, each naming the engine" "$(cat "$T/s2")"; fi

# --- sweep --engine multispin: words of points, the sequential sweep's rows ---------
# 17 N x 5 f = 85 points: a full word of 64 slots and one of 21.
MS="sweep --L 100 --N 10,20,30,40,50,60,70,80,90,100,110,120,130,140,150,160,170 --f 0,0.01,0.3,1,0.5 --mcs 300 --burn 20 --seed 9"
# shellcheck disable=SC2086
"$AJ" $MS --engine multispin --jobs 1 >"$T/m1"
# shellcheck disable=SC2086
"$AJ" $MS --engine multispin --jobs 2 >"$T/m2"
# shellcheck disable=SC2086
"$AJ" $MS >"$T/m0"
check "sweep --engine multispin: --jobs 2 gives the bytes of --jobs 1" cmp -s "$T/m1" "$T/m2"
check "sweep --engine multispin: the header and row count of the sequential sweep" \
    [ "$(head -n 1 "$T/m1"),$(wc -l <"$T/m1")" = "$(head -n 1 "$T/m0"),86" ]
check "sweep --engine multispin: the points in the sequential sweep's order" \
    [ "$(cut -d, -f1-8,10 "$T/m1")" = "$(cut -d, -f1-8,10 "$T/m0")" ]
mr=$(grep -cE '^100,[0-9]+,[0-9.]+,[0-9.]+,0\.95,0\.25,300,20,[0-9]+,random,multispin,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,,[0-9]+,[0-9]+,$' "$T/m1" || true)
check "sweep --engine multispin: 85 rows naming the engine, T_leaving and leaving_events empty" \
    [ "$mr" = 85 ]
ms1=$(sed -n '2,65p' "$T/m1" | cut -d, -f9 | sort -u | wc -l)
ms2=$(sed -n '66,86p' "$T/m1" | cut -d, -f9 | sort -u | wc -l)
msd=$(sed 1d "$T/m1" | cut -d, -f9 | sort -u | wc -l)
check "sweep --engine multispin: one seed per word (64 rows, then 21), two words" \
    [ "$ms1,$ms2,$msd" = "1,1,2" ]
# shellcheck disable=SC2086
"$AJ" $MS --engine multispin --seed 10 >"$T/m3" 2>/dev/null || true
check "sweep --engine multispin: another --seed, other rows" \
    [ "$(sed 1d "$T/m3" | cut -d, -f9,12-)" != "$(sed 1d "$T/m1" | cut -d, -f9,12-)" ]
# The free flow: J at f = 0 close to the sequential engine's and to rho * Q.
"$AJ" sweep --L 500 --rho 0.05 --f 0,0.01 --mcs 100000 --seed 1 --engine multispin >"$T/m4"
"$AJ" sweep --L 500 --rho 0.05 --f 0,0.01 --mcs 100000 --seed 1 >"$T/m5"
Jm=$(sed -n 2p "$T/m4" | cut -d, -f12)
Js=$(sed -n 2p "$T/m5" | cut -d, -f12)
if awk -v m="$Jm" -v s="$Js" 'BEGIN { d = m / s - 1; e = m / 0.0475 - 1
    exit !(d < 0.05 && d > -0.05 && e < 0.03 && e > -0.03) }'
then ok "multispin, f = 0, rho = 0.05: J = $Jm within 5% of sequential's $Js, 3% of rho * Q"
else fail "multispin, f = 0, rho = 0.05: J = $Jm within 5% of sequential's $Js, 3% of rho * Q"; fi
run sweep --help
check "sweep --help: multispin, its shared seed and pick stream" \
    sh -c "grep -q 'multispin' '$T/out' && grep -q 'not independent of one' '$T/out'"
bad "sca --engine multispin is refused" \
    "antjam sca: --engine: multispin is a sweep engine (antjam sweep --engine multispin)" \
    sca --engine multispin
bad "diagram --engine multispin is refused" \
    "antjam diagram: --engine: multispin is a sweep engine" diagram --engine multispin --out -
bad "leaving --engine multispin is refused: no T_leaving" \
    "antjam leaving: --engine: multispin does not measure T_leaving" \
    leaving --N 20 --engine multispin
bad "sweep --engine multispin --init pbc without --L: one L is needed" \
    "antjam sweep: --init: pbc without --L gives each point its own L" \
    sweep --engine multispin --init pbc --N 20,40
bad "sweep --engine multispin --init pbc: an L that does not fit a point" \
    "antjam sweep: --L: init pbc needs L = (N + 20) / 2" \
    sweep --engine multispin --init pbc --L 30 --N 40,20
bad "sweep --model langevin refuses --engine multispin" "--engine: only with --model sca" \
    sweep --model langevin --engine multispin
# shellcheck disable=SC2086
"$AJ" $SWEEP $RF --jobs 3 >"$T/s3"
check "sweep $RF --jobs 3 gives the rows of --jobs 1" cmp -s "$T/s2" "$T/s3"
rows_are_sca "sweep $RF: each row is antjam sca $RF --json with the row's seed" "$T/s2"
# shellcheck disable=SC2086
"$AJ" diagram --L 40 --rho 0.2 --mcs 30 --every 3 --seed 5 --out - $RF >"$T/d1"
if grep -q '^# antjam diagram L=40 N=16 f=0 seed=5 burn=0 mcs=30 every=3 engine=rejection-free$' "$T/d1" &&
    [ "$(grep -v '^#' "$T/d1" | grep -cE '^[0-3]( [0-3]){39}$')" -eq 10 ]
then ok "diagram $RF: the comment names the engine, then mcs / every rows"
else fail "diagram $RF: the comment names the engine, then mcs / every rows" "$(head -n 3 "$T/d1")"; fi
# shellcheck disable=SC2086
"$AJ" leaving --N 20,40,60 --f 0,1 --mcs 2000 $RF >"$T/l1"
lr=$(grep -cE '^[0-9]+,[0-9.]+,rejection-free,[0-9.]+,[0-9.]*,[0-9]+$' "$T/l1" || true)
lf=$(grep -c '^# fit f=.*; paper: b=1.85 A=' "$T/l1" || true)
check "leaving $RF: the header, 6 rows naming the engine, 2 fit lines" \
    [ "$(head -n 1 "$T/l1"),$lr,$lf" = "N,f,engine,n_bar,T_leaving,leaving_events,6,2" ]
# Both engines hold the PBC of the pbc start: N = 100 in L = 60, 20 empty cells.
for eng in sequential rejection-free; do
    run sca --init pbc --N 100 --mcs 3000 --seed 2 --engine "$eng" --json --every 0
    nb=$(tail -n 1 "$T/out" | sed 's/.*"n_bar":\([0-9.]*\),.*/\1/')
    check "sca --init pbc --N 100 --engine $eng: the PBC holds, n_bar = $nb > 90" \
        awk -v n="$nb" 'BEGIN { exit !(n > 90 && n <= 100) }'
done

# --- rng --------------------------------------------------------------------------
run rng --raw --count 1000
check "rng --raw --count 1000 writes 4000 bytes" [ "$(wc -c <"$T/out")" -eq 4000 ]
"$AJ" rng --count 2 --seed 5 >"$T/dec"
"$AJ" rng --raw --count 2 --seed 5 | od -An -v -tu1 | tr -s ' ' '\n' | sed '/^$/d' >"$T/bytes"
want=$(awk 'NR <= 8 { b[NR] = $1 } END {
    printf "%.0f\n%.0f\n", b[1] + 256 * (b[2] + 256 * (b[3] + 256 * b[4])),
        b[5] + 256 * (b[6] + 256 * (b[7] + 256 * b[8])) }' "$T/bytes")
check "rng --raw is the decimal stream as little-endian words" [ "$want" = "$(cat "$T/dec")" ]
rc=$( ("$AJ" rng --raw 2>"$T/err"; echo $? >"$T/rc") | dd bs=1000 count=100 2>/dev/null |
    wc -c >/dev/null; cat "$T/rc")
if [ "$rc" -eq 0 ] && [ ! -s "$T/err" ]; then ok "rng --raw ends quietly with 0 when the reader closes"
else fail "rng --raw ends quietly with 0 when the reader closes" "status $rc $(cat "$T/err")"; fi

# --- physics: the free-flow flux at f = 0 is rho * Q, with either engine ----------
for eng in sequential rejection-free; do
    start=$(date +%s)
    run sca --L 500 --rho 0.05 --f 0 --mcs 100000 --seed 1 --json --engine "$eng"
    secs=$(($(date +%s) - start))
    J=$(tail -n 1 "$T/out" | awk -F'"J":' '{ split($2, a, ","); print a[1] }')
    if [ "$rc" -eq 0 ] && awk -v j="$J" 'BEGIN { d = j / 0.0475 - 1; exit !(d < 0.03 && d > -0.03) }'
    then ok "$eng, f = 0, rho = 0.05: J = $J is within 3% of rho * Q = 0.0475 (${secs}s)"
    else fail "$eng, f = 0, rho = 0.05: J = $J is within 3% of rho * Q = 0.0475"; fi
done

# --- the reduced model: langevin, map, fixed-points, saddle-node, stationary -------
MODEL_FLAGS="L f Q q help"
help_mentions "langevin --help exits 0 and lists every flag" \
    "N $MODEL_FLAGS Gamma dt steps seed every json" langevin --help
help_mentions "map --help exits 0 and lists every flag" "N n0 steps json $MODEL_FLAGS" map --help
help_mentions "fixed-points --help exits 0 and lists every flag" "N json $MODEL_FLAGS" \
    fixed-points --help
help_mentions "saddle-node --help exits 0 and lists every flag" "json $MODEL_FLAGS" \
    saddle-node --help
help_mentions "stationary --help exits 0 and lists every flag" "N Gamma json $MODEL_FLAGS" \
    stationary --help
run help
missing=""
for c in langevin map fixed-points saddle-node stationary; do
    grep -q "^  $c " "$T/out" || missing="$missing $c"
done
if [ -z "$missing" ]; then ok "help lists the reduced model's commands"
else fail "help lists the reduced model's commands" "missing:$missing"; fi

bad "langevin without --N" "antjam langevin: --N: required" langevin
bad "langevin --N 0 is below 1" "--N: N must be at least 1 and below 2L" langevin --N 0
bad "langevin --N 2L is too many" "--N: N must be at least 1 and below 2L" langevin --N 1000
bad "langevin --N abc is not a number" "--N: not a number (got 'abc')" langevin --N abc
bad "langevin --L 40000 is too long" "--L: L must be in 1 .. 32767" langevin --N 10 --L 40000
bad "langevin --Gamma 0 is too small" "--Gamma: Gamma must be in" langevin --N 10 --Gamma 0
bad "langevin --Gamma 2000 is too big" "--Gamma: number out of range" langevin --N 10 --Gamma 2000
bad "langevin --dt 0" "--dt: dt must be above 0" langevin --N 10 --dt 0
bad "langevin --dt 101" "--dt: number out of range" langevin --N 10 --dt 101
bad "langevin --steps 0" "--steps:" langevin --N 10 --steps 0
bad "langevin --steps 1.5 is not whole" "--steps: not a whole number" langevin --N 10 --steps 1.5
bad "langevin --f 2" "--f: a probability must be in" langevin --N 10 --f 2
bad "langevin --every -1" "--every:" langevin --N 10 --every -1
bad "langevin has no --mcs" "--mcs: unknown flag" langevin --N 10 --mcs 5
bad "map without --n0" "--n0: required" map --N 60
bad "map --n0 above N" "--n0: number out of range" map --N 60 --n0 61
bad "fixed-points without --N" "--N: required" fixed-points
bad "fixed-points --N with two parts" "--N: give a or a:b:step" fixed-points --N 1:2
bad "fixed-points --N with step 0" "--N: the step must be above 0" fixed-points --N 1:2:0
bad "fixed-points --N range past 2L" "--N: N must be at least 1 and below 2L" \
    fixed-points --N 990:1010:10
bad "saddle-node --L 0" "--L: L must be in 1 .. 32767" saddle-node --L 0
bad "stationary --Gamma 0.0001" "--Gamma: Gamma must be in" stationary --N 50 --Gamma 0.0001
bad "sweep --model foo" "--model: sca, langevin or stationary (got 'foo')" sweep --model foo
bad "sweep --model langevin refuses --mcs" "--mcs: only with --model sca" \
    sweep --model langevin --mcs 10
bad "sweep --model langevin refuses --engine" "--engine: only with --model sca" \
    sweep --model langevin --engine rejection-free
bad "sweep --model sca refuses --Gamma" "--Gamma: only with --model langevin or stationary" \
    sweep --Gamma 1
bad "sweep --model stationary refuses --steps" "--steps: only with --model langevin" \
    sweep --model stationary --steps 10
bad "sweep --model langevin --L above 32767" "--L: L must be in 1 .. 32767" \
    sweep --model langevin --L 40000

run langevin --N 100 --steps 2000 --seed 3
if [ "$rc" -eq 0 ] && [ "$(grep -c '^t=[0-9]* n=[0-9]*\.[0-9][0-9] J=[0-9]*\.[0-9]\{4\}$' "$T/out")" -eq 10 ] &&
    tail -n 1 "$T/out" | grep -q '^end steps=2000 n_bar=[0-9]*\.[0-9]\{6\} J=[0-9]*\.[0-9]\{6\}$'; then
    ok "langevin prints steps/10 stats lines by default and the summary"
else
    fail "langevin prints steps/10 stats lines by default and the summary" "$(cat "$T/out" "$T/err")"
fi
check "langevin --every 0 prints only the summary" \
    [ "$(lines langevin --N 100 --steps 500 --every 0)" -eq 1 ]
check "langevin --every 300 of 1000 steps gives 3 lines and the summary" \
    [ "$(lines langevin --N 100 --steps 1000 --every 300)" -eq 4 ]
run langevin --N 100 --steps 1000 --every 250 --json
if [ "$(grep -c '^{"t":[0-9]*,"n":[0-9.]*,"J":[0-9.]*}$' "$T/out")" -eq 4 ]; then
    ok "langevin --json stats lines are {t, n, J}"
else fail "langevin --json stats lines are {t, n, J}" "$(cat "$T/out")"; fi
tail -n 1 "$T/out" >"$T/final"
missing=""
for k in L N f Q q Gamma dt steps seed n_bar J; do
    grep -q "\"$k\":" "$T/final" || missing="$missing $k"
done
if [ -z "$missing" ]; then ok "langevin --json final line has the inputs, n_bar and J"
else fail "langevin --json final line has the inputs, n_bar and J" "missing:$missing"; fi
"$AJ" langevin --N 80 --L 300 --f 0.3 --Gamma 0.5 --dt 0.25 --steps 20000 --seed 7 >"$T/a"
"$AJ" langevin --N 80 --L 300 --f 0.3 --Gamma 0.5 --dt 0.25 --steps 20000 --seed 7 >"$T/b"
check "langevin: the same command twice gives the same bytes" cmp -s "$T/a" "$T/b"
"$AJ" langevin --N 80 --L 300 --f 0.3 --Gamma 0.5 --dt 0.25 --steps 20000 --seed 8 >"$T/b"
if cmp -s "$T/a" "$T/b"; then fail "langevin: another seed gives another run"
else ok "langevin: another seed gives another run"; fi
"$AJ" langevin --N 80 --L 300 --f 0.3 --Gamma 0.5 --dt 0.25 --steps 20000 --seed 7 --json >"$T/b"
na=$(tail -n 1 "$T/a" | sed 's/.* n_bar=\([0-9.]*\).*/\1/')
nb=$(tail -n 1 "$T/b" | sed 's/.*"n_bar":\([0-9.]*\).*/\1/')
check "langevin: text and --json are the same run" \
    awk -v a="$na" -v b="$nb" 'BEGIN { d = a - b; exit !(d < 5e-7 && d > -5e-7) }'

run map --N 60 --n0 50 --steps 3
check "map prints n0 and then one value per step" [ "$rc" -eq 0 ] && [ "$(wc -l <"$T/out")" -eq 4 ]
check "map starts at n0" [ "$(head -n 1 "$T/out")" = 50 ]
run map --N 60 --n0 0.5 --steps 4
check "map: free flow falls to 0 and stays" [ "$(tail -n 2 "$T/out" | tr '\n' ' ')" = "0 0 " ]
run map --N 60 --n0 50 --steps 2 --json
check "map --json lines are {t, n}" [ "$(grep -c '^{"t":[0-9]*,"n":[0-9.]*}$' "$T/out")" -eq 3 ]

run fixed-points --N 40:60:10
check "fixed-points prints the CSV header N,n,stability" [ "$(head -n 1 "$T/out")" = "N,n,stability" ]
check "fixed-points at N = 60: free flow, an unstable and a stable point" \
    [ "$(grep -c '^60,' "$T/out")" -eq 3 ]
if grep -q '^60,0,free-flow$' "$T/out" && grep -q '^60,19\.4[0-9]*,unstable$' "$T/out" &&
    grep -q '^60,54\.1[0-9]*,stable$' "$T/out" && [ "$(grep -c '^40,' "$T/out")" -eq 1 ]; then
    ok "fixed-points: below N_c only free flow, above it the pair (paper Fig. 7)"
else fail "fixed-points: below N_c only free flow, above it the pair (paper Fig. 7)" "$(cat "$T/out")"; fi
run fixed-points --N 200 --json
if ! grep -q '"n":10[,.]' "$T/out" && [ "$(grep -c '^{"N":200,"n":[0-9.]*,"stability":"[a-z-]*"}$' "$T/out")" -ge 1 ]
then ok "fixed-points --json rows, and no root at the jump n = 10"
else fail "fixed-points --json rows, and no root at the jump n = 10" "$(cat "$T/out")"; fi

run saddle-node
check "saddle-node f = 0, L = 500: N_c = 47.874, n_c = 31.264" \
    [ "$(cat "$T/out")" = "N_c=47.874130186 n_c=31.264279023" ]
run saddle-node --f 0.3 --json
if grep -q '^{"L":500,"f":0.3,"Q":0.95,"q":0.25,"N_c":60.4476[0-9]*,"n_c":39.5399[0-9]*}$' "$T/out"
then ok "saddle-node --json f = 0.3: N_c = 60.448, n_c = 39.540"
else fail "saddle-node --json f = 0.3: N_c = 60.448, n_c = 39.540" "$(cat "$T/out")"; fi
run saddle-node --L 5
check "saddle-node with no interior minimum prints none" [ "$(cat "$T/out")" = "N_c=none n_c=none" ]

run stationary --N 100
if [ "$rc" -eq 0 ] && grep -q '^n_bar=90\.389260[0-9]* J=0\.0091302[0-9]* n_bar_err=0\.0000000[0-9]*$' "$T/out"
then ok "stationary f = 0, N = 100: n_bar = 90.38926 and its bound"
else fail "stationary f = 0, N = 100: n_bar = 90.38926 and its bound" "$(cat "$T/out")"; fi
run stationary --N 100 --json
missing=""
for k in L N f Q q Gamma n_bar J n_bar_err points; do
    grep -q "\"$k\":" "$T/out" || missing="$missing $k"
done
if [ -z "$missing" ]; then ok "stationary --json has the inputs, n_bar and J"
else fail "stationary --json has the inputs, n_bar and J" "missing:$missing"; fi

"$AJ" sweep --model stationary --rho 0.02:0.1:0.04 --f 0,1 >"$T/s1"
check "sweep --model stationary: the header and one row per point" \
    [ "$(head -n 1 "$T/s1")" = "L,N,rho,f,Q,q,Gamma,n_bar,J,n_bar_err" ] && [ "$(wc -l <"$T/s1")" -eq 7 ]
nb=$(grep '^500,100,0.1,0,' "$T/s1" | cut -d, -f8)
check "sweep --model stationary: a row is antjam stationary" \
    [ "$nb" = "$("$AJ" stationary --N 100 --json | sed 's/.*"n_bar":\([0-9.]*\),.*/\1/')" ]
LSWEEP="sweep --model langevin --L 200 --rho 0.05:0.15:0.05 --f 0,0.3 --steps 3000 --seed 5"
# shellcheck disable=SC2086
"$AJ" $LSWEEP >"$T/s1"
# shellcheck disable=SC2086
"$AJ" $LSWEEP --jobs 3 >"$T/s2"
check "sweep --model langevin: the header and one row per point" \
    [ "$(head -n 1 "$T/s1")" = "L,N,rho,f,Q,q,Gamma,dt,steps,seed,n_bar,J" ] && [ "$(wc -l <"$T/s1")" -eq 7 ]
check "sweep --model langevin --jobs 3 gives the rows of --jobs 1" cmp -s "$T/s1" "$T/s2"
same=yes
tail -n +2 "$T/s1" >"$T/rows"
while IFS=, read -r L N _rho f Q q G dt steps seed nbar J; do
    "$AJ" langevin --L "$L" --N "$N" --f "$f" --Q "$Q" --q "$q" --Gamma "$G" --dt "$dt" \
        --steps "$steps" --seed "$seed" --json --every 0 >"$T/one"
    grep -q "\"n_bar\":$nbar,\"J\":$J}" "$T/one" || same="no: N=$N f=$f seed=$seed"
done <"$T/rows"
if [ "$same" = yes ]; then ok "sweep --model langevin: each row is antjam langevin with the row's seed"
else fail "sweep --model langevin: each row is antjam langevin with the row's seed" "$same"; fi

# --- console: the board's serial console on stdin/stdout -------------------------
# both NAME CMD1 CMD2: both commands must succeed.
both() {
    if eval "$2" && eval "$3"; then ok "$1"; else fail "$1"; fi
}
run console --help
both "console --help exits 0 and names --pty" '[ "$rc" -eq 0 ]' "grep -q -- '--pty' \"\$T/out\""
run console --baud 9600
both "console with an unknown flag: exit 2, nothing on stdout" '[ "$rc" -eq 2 ]' '[ ! -s "$T/out" ]'
printf 'set L 100\nset mcs 30\nset every 10\nset seed 4\nrun\n' | "$AJ" console >"$T/c1"
"$AJ" sca --L 100 --mcs 30 --every 10 --seed 4 >"$T/c2"
grep -E '^(t=|end )' "$T/c1" | sed 's/\*[0-9A-F]\{4\}$//' >"$T/c3"
check "console: a run typed on stdin prints antjam sca's lines before the checksums" \
    cmp -s "$T/c2" "$T/c3"
ver=$("$AJ" --version | cut -d' ' -f2)
both "console: the banner, the prompt and the echo first, OK done and the prompt last" \
    '[ "$(head -n 2 "$T/c1")" = "antjam $ver board=host clock=1000000000 max_l=4096 protocol=2
> set L 100" ]' '[ "$(tail -n 2 "$T/c1")" = "OK done
> " ]'
printf 'set f -0.1\nset L 0x10\nfrob\n' | "$AJ" console | grep '^ERR' >"$T/c1"
check "console: bad input gets ERR 5, ERR 4, ERR 1" [ "$(cat "$T/c1")" = "ERR 5 out of range
ERR 4 invalid number
ERR 1 unknown command" ]
# N, L and rho checked together at set: set N 900 then set L 10 (N would be
# above 2L - 1 = 19) is refused with the reason, and show is unchanged.
printf 'set N 900\nset L 10\nset rho 0.0001\nshow\n' | "$AJ" console >"$T/c1"
both "console: set L 10 after set N 900, set rho 0.0001 (N = 0): ERR 8 with the reason, nothing changed" \
    '[ "$(grep "^ERR" "$T/c1")" = "ERR 8 N must be in 1 .. 2L-1
ERR 8 N must be in 1 .. 2L-1" ]' 'grep -q "^L=500$" "$T/c1" && grep -q "^N=900$" "$T/c1" &&
    grep -q "^rho=0.9$" "$T/c1"'

# --- diagram: the space-time matrix ---------------------------------------------
help_mentions "diagram --help exits 0 and lists every flag" \
    "N rho f L Q q mcs burn seed init engine every out help" diagram --help
run diagram --rho 0.075
both "diagram without --out: exit 2, nothing on stdout" '[ "$rc" -eq 2 ]' '[ ! -s "$T/out" ]'
run diagram --rho 0.075 --every 0 --out "$T/d0"
both "diagram --every 0: exit 2, no file" '[ "$rc" -eq 2 ]' '[ ! -e "$T/d0" ]'
run diagram --rho 2 --out "$T/d0"
check "diagram --rho 2: exit 2" [ "$rc" -eq 2 ]
"$AJ" diagram --L 40 --rho 0.2 --mcs 30 --every 3 --seed 5 --out "$T/d1"
"$AJ" diagram --L 40 --rho 0.2 --mcs 30 --every 3 --seed 5 --out "$T/d2"
check "diagram: the same flags give the same bytes" cmp -s "$T/d1" "$T/d2"
check "diagram: the first comment line gives the parameters and the engine" \
    [ "$(head -n 1 "$T/d1")" = "# antjam diagram L=40 N=16 f=0 seed=5 burn=0 mcs=30 every=3 engine=sequential" ]
check "diagram: mcs / every rows of L states 0 .. 3" [ "$(grep -v '^#' "$T/d1" | \
    grep -cE '^[0-3]( [0-3]){39}$')" -eq 10 ]
occ=$(grep -v '^#' "$T/d1" | head -n 1 | tr ' ' '\n' | grep -c '[123]')
both "diagram: the first row has at most N = 16 occupied columns, and some" \
    '[ "$occ" -ge 8 ]' '[ "$occ" -le 16 ]'

# --- leaving: T_leaving against n_bar, with the fit -------------------------------
help_mentions "leaving --help exits 0 and lists every flag" \
    "N f Q q mcs burn seed jobs engine help" leaving --help
run leaving --N 21 --mcs 10
both "leaving with an odd N: exit 2, nothing on stdout" '[ "$rc" -eq 2 ]' '[ ! -s "$T/out" ]'
run leaving --f 0 --mcs 10
check "leaving without --N: exit 2" [ "$rc" -eq 2 ]
"$AJ" leaving --N 20,40,60 --f 0,1 --mcs 2000 --jobs 1 >"$T/l1"
"$AJ" leaving --N 20,40,60 --f 0,1 --mcs 2000 --jobs 2 >"$T/l2"
check "leaving: --jobs 2 gives the bytes of --jobs 1" cmp -s "$T/l1" "$T/l2"
lh=$(head -n 1 "$T/l1")
lr=$(grep -cE '^[0-9]+,[0-9.]+,sequential,[0-9.]+,[0-9.]*,[0-9]+$' "$T/l1" || true)
lf=$(grep -c '^# fit f=.*: b=.* +- .* A=.*; paper: b=1.85 A=' "$T/l1" || true)
check "leaving: the header, 6 rows, then one fit line per f with the paper's b" \
    [ "$lh,$lr,$lf" = "N,f,engine,n_bar,T_leaving,leaving_events,6,2" ]
check "leaving: the paper's A at f = 0 is 1 / (20 Q) = 0.0526316" \
    grep -q '^# fit f=0: .*paper: b=1.85 A=0.0526316$' "$T/l1"

tally
