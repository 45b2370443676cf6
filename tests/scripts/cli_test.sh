#!/bin/sh
# cli_test.sh - the antjam host CLI's contract: help, output shape,
# determinism, the engines, rng, the console and diagram, and one physical
# sanity check (bad input: cli_errors_test.sh; the reduced model:
# cli_reduced_test.sh; leaving and its fit: cli_leaving_test.sh).
#   usage: sh tests/scripts/cli_test.sh build/host/antjam
# Prints "ok - name" or "FAIL - name" per check, then "N passed, M failed";
# exits 1 when any check failed.
set -eu

. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/cli_lib.sh"
need_antjam "$@"
scratch

# --- help ---------------------------------------------------------------------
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

# --- sweep --engine multispin: lanes of points, the sequential sweep's rows ---------
# 17 N x 9 f = 153 points: lanes of W slots (W, from the help: 64 on this
# host, 32 elsewhere), two full and one of 153 - 2W (W = 64).
MSW=$("$AJ" sweep --help | sed -n 's/.*lanes of up to \([0-9][0-9]*\) points.*/\1/p')
MS="sweep --L 100 --N 10,20,30,40,50,60,70,80,90,100,110,120,130,140,150,160,170 --f 0,0.01,0.3,1,0.5,0.1,0.05,0.2,0.7 --mcs 300 --burn 20 --seed 9"
# shellcheck disable=SC2086
"$AJ" $MS --engine multispin --jobs 1 >"$T/m1"
# shellcheck disable=SC2086
"$AJ" $MS --engine multispin --jobs 2 >"$T/m2"
# shellcheck disable=SC2086
"$AJ" $MS >"$T/m0"
check "sweep --engine multispin: --jobs 2 gives the bytes of --jobs 1" cmp -s "$T/m1" "$T/m2"
check "sweep --engine multispin: the header and row count of the sequential sweep" \
    [ "$(head -n 1 "$T/m1"),$(wc -l <"$T/m1")" = "$(head -n 1 "$T/m0"),154" ]
check "sweep --engine multispin: the points in the sequential sweep's order" \
    [ "$(cut -d, -f1-8,10 "$T/m1")" = "$(cut -d, -f1-8,10 "$T/m0")" ]
mr=$(grep -cE '^100,[0-9]+,[0-9.]+,[0-9.]+,0\.95,0\.25,300,20,[0-9]+,random,multispin,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,,[0-9]+,[0-9]+,$' "$T/m1" || true)
check "sweep --engine multispin: 153 rows naming the engine, T_leaving and leaving_events empty" \
    [ "$mr" = 153 ]
# one seed per lane: the distinct seeds of each lane's rows, in order
msl=$(sed 1d "$T/m1" | cut -d, -f9 | awk -v w="$MSW" '
    { k = int((NR - 1) / w); if (!((k, $0) in seen)) { seen[k, $0] = 1; n[k]++ } }
    END { for (i = 0; i in n; i++) printf "%s%d", i ? " " : "", n[i] }')
msd=$(sed 1d "$T/m1" | cut -d, -f9 | sort -u | wc -l)
msn=$(( (153 + MSW - 1) / MSW ))
check "sweep --engine multispin: one seed per lane of $MSW rows, $msn lanes ($msl)" \
    [ "$msl,$msd" = "$(awk -v n="$msn" 'BEGIN { for (i = 0; i < n; i++) printf "%s1", i ? " " : "" }'),$msn" ]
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
"$AJ" leaving --N 20,40,60 --f 0,1 --mcs 2000 $RF --fit-min 10 --fit "$T/l1.fit" >"$T/l1"
lr=$(grep -cE '^[0-9]+,[0-9.]+,rejection-free,[0-9.]+,[0-9.]*,[0-9]+$' "$T/l1" || true)
lf=$(grep -c '^[01],10,3,0,[0-9.]*,[0-9.]*,[0-9.]*,[0-9.e-]*,,1.85,0\.' "$T/l1.fit" || true)
check "leaving $RF: the header and 6 rows naming the engine; a fit of 3 points per f" \
    [ "$(head -n 1 "$T/l1"),$lr,$(wc -l <"$T/l1"),$lf" = "N,f,engine,n_bar,T_leaving,leaving_events,6,7,2" ]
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

"$AJ" sweep --rho 0.1 --L 50 --mcs 10 --batches 10 >"$T/s4"
check "sweep --batches 10: 2 of 10 batches with an event, T_leaving 5 +- 3.33333, not +- 0" \
    [ "$(tail -n 1 "$T/s4" | cut -d, -f16,19,26)" = "5,2,3.33333" ]


tally
