#!/bin/sh
# cli_jam_test.sh - antjam sweep --jam-fraction: the columns it adds and the
# ones it must leave alone, its jam_fraction against antjam lifetimes' at the
# same points (the scalar engines), the multispin engine's, its error
# column, its shards, merge and --resume, and its bad input.
#   usage: sh tests/scripts/cli_jam_test.sh build/host/antjam
# Prints "ok - name" or "FAIL - name" per check, then "N passed, M failed";
# exits 1 when any check failed.
set -eu

. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/cli_lib.sh"
need_antjam "$@"
scratch

BASE="L,N,rho,f,Q,q,mcs,burn,seed,init,engine,J,v,S,n_bar,T_leaving,flux_events,moves,leaving_events"
ERRS="replicas,batches,J_err,v_err,S_err,n_bar_err,T_leaving_err"
RUN="--L 40 --N 12,14,16,18 --f 0,0.5 --mcs 20000 --seed 5"

help_mentions "sweep --help lists --jam-fraction, --up and --down" "jam-fraction up down" \
    sweep --help

# same_cols NAME COLS A B: columns COLS (cut -f) of CSV files A and B are equal.
same_cols() {
    if [ "$(cut -d, -f"$2" "$3")" = "$(cut -d, -f"$2" "$4")" ]; then ok "$1"; else
        fail "$1" "$(cut -d, -f"$2" "$3" | head -n 3; cut -d, -f"$2" "$4" | head -n 3)"; fi
}

# --- the columns -------------------------------------------------------------------
# shellcheck disable=SC2086
"$AJ" sweep $RUN --jam-fraction >"$T/j"
# shellcheck disable=SC2086
"$AJ" sweep $RUN >"$T/p"
check "sweep --jam-fraction: the header adds up,down,jam_fraction" \
    [ "$(head -n 1 "$T/j")" = "$BASE,up,down,jam_fraction" ]
same_cols "sweep --jam-fraction: the plain sweep's 19 columns, unchanged" 1-19 "$T/p" "$T/j"
check "sweep --jam-fraction: 8 rows of 22 fields, the LED's rule, a fraction of 6 decimals" \
    [ "$(awk -F, 'NR > 1 && NF == 22 && $20 == "3/4" && $21 == "1/3" &&
                  $22 ~ /^[01]\.[0-9][0-9][0-9][0-9][0-9][0-9]$/ && $22 <= 1' "$T/j" | wc -l)" -eq 8 ]
check "sweep --jam-fraction: golden row at N = 18, f = 0.5" grep -qx \
    '40,18,0.225,0.5,0.95,0.25,20000,0,1597002134142000854,random,sequential,0.0496,0.287891667,4.592143376,7.94825,6.854009596,992,103641,2918,3/4,1/3,0.202100' \
    "$T/j"
# shellcheck disable=SC2086
"$AJ" sweep $RUN --jam-fraction --jobs 3 >"$T/j3"
check "sweep --jam-fraction --jobs 3: the bytes of --jobs 1" cmp -s "$T/j" "$T/j3"

# --- the scalar engines: antjam lifetimes' jam_fraction ---------------------------
# jam_of CSV COL: "N f value" per row, the value from column COL.
jam_of() { awk -F, -v c="$2" 'NR > 1 { print $2, $4, $c }' "$1"; }
# vs_lifetimes NAME FLAGS...: sweep --jam-fraction FLAGS and lifetimes FLAGS
# give each point the same jam fraction, to the last digit.
vs_lifetimes() {
    name=$1
    shift
    "$AJ" sweep --jam-fraction "$@" >"$T/vs"
    "$AJ" lifetimes "$@" >"$T/vl"
    col=$(head -n 1 "$T/vs" | tr , '\n' | grep -nx jam_fraction | cut -d: -f1)
    if [ "$(wc -l <"$T/vs")" -gt 1 ] && [ "$(jam_of "$T/vs" "$col")" = "$(jam_of "$T/vl" 21)" ]; then
        ok "$name"
    else
        fail "$name" "$(jam_of "$T/vs" "$col" | head -n 4; jam_of "$T/vl" 21 | head -n 4)"
    fi
}
# shellcheck disable=SC2086
vs_lifetimes "sweep --jam-fraction: lifetimes' jam_fraction at each point, sequential" $RUN
# shellcheck disable=SC2086
vs_lifetimes "sweep --jam-fraction: lifetimes' jam_fraction, rejection-free, after a burn-in" \
    $RUN --engine rejection-free --burn 3000
# shellcheck disable=SC2086
vs_lifetimes "sweep --jam-fraction --replicas 3: lifetimes' pooled over its 3 replicas" \
    $RUN --replicas 3 --engine rejection-free
vs_lifetimes "sweep --jam-fraction --up 0.6 --down 0.4: lifetimes' with that rule" \
    --L 40 --N 14,16,20 --f 0,1 --mcs 20000 --seed 8 --up 0.6 --down 0.4
vs_lifetimes "sweep --jam-fraction --init pbc: lifetimes' from the jammed start" \
    --N 40,60,80 --f 0,0.01 --mcs 5000 --seed 3 --init pbc
vs_lifetimes "sweep --jam-fraction at L = 500 near f = 0's threshold: lifetimes'" \
    --L 500 --N 70,75 --f 0 --mcs 30000 --burn 2000 --seed 1 --engine rejection-free

# --- error bars --------------------------------------------------------------------
# shellcheck disable=SC2086
"$AJ" sweep $RUN --jam-fraction --replicas 3 >"$T/r"
# shellcheck disable=SC2086
"$AJ" sweep $RUN --replicas 3 >"$T/rp"
check "sweep --jam-fraction --replicas 3: the header ends in jam_fraction,jam_fraction_err" \
    [ "$(head -n 1 "$T/r")" = "$BASE,$ERRS,up,down,jam_fraction,jam_fraction_err" ]
same_cols "sweep --jam-fraction --replicas 3: the error sweep's 26 columns, unchanged" 1-26 \
    "$T/rp" "$T/r"
# The error of the replicas' mean, from each replica's own fraction: replica
# r of point P is lifetimes at the row's seed with --replicas r + 1, its
# fraction the difference of their pooled sums.
seed=$(awk -F, 'NR > 1 && $2 == 16 && $4 == 0 { print $9 }' "$T/r")
for k in 1 2 3; do
    "$AJ" lifetimes --L 40 --N 16 --f 0 --mcs 20000 --seed 5 --replicas "$k" | tail -n 1 |
        cut -d, -f21
done >"$T/pooled"
want=$(awk '{ s[NR] = $1 * NR - t; t += s[NR] } END {
            m = (s[1] + s[2] + s[3]) / 3
            for (i = 1; i <= 3; i++) v += (s[i] - m) ^ 2
            print sqrt(v / 2 / 3) }' "$T/pooled")
got=$(awk -F, -v seed="$seed" '$9 == seed { print $30 }' "$T/r")
# (lifetimes' 6 decimals leave each replica's fraction within 2e-6)
check "sweep --jam-fraction --replicas 3: jam_fraction_err is the replicas' standard error" \
    awk -v g="$got" -v w="$want" 'BEGIN { d = g - w; exit !(g != "" && w > 0.001 &&
                                                       d < 1e-5 && d > -1e-5) }'
# shellcheck disable=SC2086
"$AJ" sweep $RUN --jam-fraction --batches 4 >"$T/b"
check "sweep --jam-fraction --batches 4: the row's jam fraction is the plain run's" \
    [ "$(cut -d, -f1-11,29 "$T/b" | tail -n +2)" = "$(cut -d, -f1-11,22 "$T/j" | tail -n +2)" ]
check "sweep --jam-fraction --batches 4: an error at every point with a jam" \
    [ "$(awk -F, 'NR > 1 && $29 > 0 && $30 == "" { bad++ } END { print bad + 0 }' "$T/b")" -eq 0 ]

# --- the multispin engine ------------------------------------------------------------
MS="--L 100 --rho 0.02:0.3:0.02 --f 0,0.01,0.3,1 --mcs 3000 --burn 200 --seed 9 --engine multispin"
# shellcheck disable=SC2086
"$AJ" sweep $MS --jam-fraction >"$T/m"
# shellcheck disable=SC2086
"$AJ" sweep $MS >"$T/mp"
same_cols "sweep --engine multispin --jam-fraction: the plain rows' 19 columns, unchanged" 1-19 \
    "$T/mp" "$T/m"
check "sweep --engine multispin --jam-fraction: f = 0 never jams at N = 8 .. 24, always at 60" \
    [ "$(awk -F, 'NR > 1 && $4 == 0 && $2 >= 8 && $2 <= 24 && $22 == 0 { k++ }
                  NR > 1 && $4 == 0 && $2 == 60 && $22 == 1 { k++ } END { print k }' "$T/m")" -eq 6 ]
check "sweep --engine multispin --jam-fraction: golden row at N = 36, f = 0" grep -qx \
    '100,36,0.18,0,0.95,0.25,3000,200,1068851546857980318,random,multispin,0.067666667,0.730759259,11.588050547,23.576666667,,203,78922,,3/4,1/3,0.647667' \
    "$T/m"
# shellcheck disable=SC2086
"$AJ" sweep $MS --jam-fraction --replicas 4 >"$T/m1"
# shellcheck disable=SC2086
"$AJ" sweep $MS --jam-fraction --replicas 4 --jobs 2 >"$T/m2"
check "sweep --engine multispin --jam-fraction --replicas 4: --jobs 2 gives the bytes of 1" \
    cmp -s "$T/m1" "$T/m2"

# --- shards, merge, --resume ----------------------------------------------------------
A="--L 40 --rho 0.1:0.4:0.05 --f 0,0.5 --mcs 3000 --replicas 2 --jam-fraction --up 0.7"
# shellcheck disable=SC2086
"$AJ" sweep $A >"$T/a"
for k in 0 1 2; do
    # shellcheck disable=SC2086
    "$AJ" sweep $A --shard "$k/3" >"$T/a$k"
done
check "sweep --jam-fraction --shard: the tag names the switch and the rule" \
    grep -q ' --model=sca --jam-fraction --up=7/10 --down=1/3$' "$T/a1"
"$AJ" merge "$T/a2" "$T/a0" "$T/a1" >"$T/am"
check "sweep --jam-fraction in 3 shards, merged: the unsplit sweep" cmp -s "$T/a" "$T/am"
# shellcheck disable=SC2086
"$AJ" sweep $MS --jam-fraction --shard 0/1 >"$T/ms0"
"$AJ" merge "$T/ms0" >"$T/msm"
check "sweep --engine multispin --jam-fraction, one shard merged: the unsplit sweep" \
    cmp -s "$T/m" "$T/msm"
{ head -n 5 "$T/a"; sed -n 6p "$T/a" | head -c 30; } >"$T/cut"
# shellcheck disable=SC2086
"$AJ" sweep $A --resume "$T/cut"
check "sweep --jam-fraction --resume: a file cut within a row ends as the whole run" cmp -s "$T/a" "$T/cut"
head -n 5 "$T/a" >"$T/other"
rc=0
"$AJ" sweep --L 40 --rho 0.1:0.4:0.05 --f 0,0.5 --mcs 3000 --replicas 2 --jam-fraction \
    --resume "$T/other" 2>"$T/err" || rc=$?
check "sweep --jam-fraction --resume: a file of another --up is refused, left as it was" \
    [ "$rc" -eq 1 ] && grep -q 'up 7/10, where this sweep has 3/4' "$T/err" &&
    [ "$(cat "$T/other")" = "$(head -n 5 "$T/a")" ]
rc=0
"$AJ" sweep --L 40 --rho 0.1:0.4:0.05 --f 0,0.5 --mcs 3000 --replicas 2 \
    --resume "$T/other" 2>"$T/err" || rc=$?
check "sweep --resume without --jam-fraction refuses a file with its columns" [ "$rc" -eq 1 ]
"$AJ" sweep --L 40 --rho 0.1:0.4:0.05 --f 0,0.5 --mcs 3000 --replicas 2 --jam-fraction \
    --shard 1/3 >"$T/b1"
rc=0
"$AJ" merge "$T/a0" "$T/b1" "$T/a2" >"$T/bm" 2>"$T/err" || rc=$?
check "merge refuses shards of two --up" [ "$rc" -eq 1 ] && [ ! -s "$T/bm" ]

# --- bad input -----------------------------------------------------------------------
bad "sweep --up without --jam-fraction" "antjam sweep: --up: only with --jam-fraction" \
    sweep --N 10 --L 20 --up 0.5
bad "sweep --down without --jam-fraction" "antjam sweep: --down: only with --jam-fraction" \
    sweep --N 10 --L 20 --down 0.2
bad "sweep --jam-fraction --model langevin" "antjam sweep: --jam-fraction: only with --model sca" \
    sweep --N 10 --L 20 --jam-fraction --model langevin
bad "sweep --jam-fraction takes no value" "antjam sweep: --jam-fraction: takes no value" \
    sweep --N 10 --L 20 --jam-fraction=1
bad "sweep --jam-fraction: --down must be below --up" "antjam sweep: --down: must be below --up" \
    sweep --N 10 --L 20 --jam-fraction --up 0.3 --down 0.5
bad "sweep --jam-fraction --up 2" "antjam sweep: --up: a fraction" \
    sweep --N 10 --L 20 --jam-fraction --up 2

tally
