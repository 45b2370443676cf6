#!/bin/sh
# cli_lifetimes_test.sh - antjam lifetimes: its help, the CSV's shape, golden
# rows, what --jobs and --replicas 1 must not change, the sums a row must add
# up to, and the --hist survival functions (its bad input is in
# cli_errors_test.sh, its shards and --resume in shard_test.sh).
#   usage: sh tests/scripts/cli_lifetimes_test.sh build/host/antjam
# Prints "ok - name" or "FAIL - name" per check, then "N passed, M failed";
# exits 1 when any check failed.
set -eu

. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/cli_lib.sh"
need_antjam "$@"
scratch

HEAD="L,N,rho,f,Q,q,mcs,burn,seed,init,engine,up,down,replicas,T_free,T_free_err,T_jam,T_jam_err,spells_free,spells_jam,jam_fraction"
RUN="--L 40 --N 14,18 --f 0,0.5 --mcs 2e4 --seed 5"

help_mentions "lifetimes --help exits 0 and lists every flag" \
    "rho N f L Q q mcs burn seed init engine up down jobs replicas hist shard resume help" \
    lifetimes --help

"$AJ" lifetimes $RUN >"$T/l1"
"$AJ" lifetimes $RUN >"$T/l2"
check "lifetimes: the same flags give the same bytes" cmp -s "$T/l1" "$T/l2"
check "lifetimes: the header names the columns" [ "$(head -n 1 "$T/l1")" = "$HEAD" ]
check "lifetimes: 4 rows of 21 fields, f outer and N inner" \
    [ "$(awk -F, 'NR > 1 && NF == 21 { printf "%s/%s ", $2, $4 }' "$T/l1")" = \
      "14/0 18/0 14/0.5 18/0.5 " ]
check "lifetimes: golden row at N = 14, f = 0" grep -qx \
    '40,14,0.175,0,0.95,0.25,20000,0,8178383882443816205,random,sequential,3/4,1/3,1,399.139535,81.2548,19.977273,2.47599,43,44,0.043950' \
    "$T/l1"
check "lifetimes: golden row at N = 18, f = 0.5" grep -qx \
    '40,18,0.225,0.5,0.95,0.25,20000,0,1597002134142000854,random,sequential,3/4,1/3,1,457.969697,88.0894,120.878788,32.2023,33,33,0.202100' \
    "$T/l1"
# The states alternate: the complete spells of the two differ by at most one,
# and they fit in the window.
check "lifetimes: spells_free and spells_jam differ by at most 1" \
    [ "$(awk -F, 'NR > 1 { d = $19 - $20; if (d > 1 || d < -1) bad++ } END { print bad + 0 }' \
        "$T/l1")" -eq 0 ]
check "lifetimes: the complete spells last no longer than the window" \
    [ "$(awk -F, 'NR > 1 && $15 * $19 + $17 * $20 > $7 + 1 { bad++ } END { print bad + 0 }' \
        "$T/l1")" -eq 0 ]
# The seed column reproduces the point, as antjam sweep's does.
check "lifetimes: the seed column is antjam sweep's" \
    [ "$("$AJ" sweep $RUN | cut -d, -f1-11)" = "$(cut -d, -f1-11 "$T/l1" | sed 's/,up$//' |
        sed '1s/.*/L,N,rho,f,Q,q,mcs,burn,seed,init,engine/')" ]
"$AJ" lifetimes $RUN --jobs 3 >"$T/j3"
check "lifetimes --jobs 3: the bytes of --jobs 1" cmp -s "$T/l1" "$T/j3"
"$AJ" lifetimes $RUN --replicas 1 >"$T/r1"
check "lifetimes --replicas 1: the bytes of the plain run" cmp -s "$T/l1" "$T/r1"
"$AJ" lifetimes --L 40 --N 14 --mcs 2e4 --seed 5 --replicas 2 >"$T/r2"
check "lifetimes --replicas 2: golden row, mcs twice the window, spells pooled" grep -qx \
    '40,14,0.175,0,0.95,0.25,40000,0,8178383882443816205,random,sequential,3/4,1/3,2,432.180723,61.0071,18.305882,1.56905,83,85,0.038900' \
    "$T/r2"
check "lifetimes --engine rejection-free: golden row" [ "$("$AJ" lifetimes --L 40 --N 16 \
    --mcs 20000 --seed 5 --engine rejection-free | tail -n 1)" = \
    '40,16,0.2,0,0.95,0.25,20000,0,4470924623990035139,random,rejection-free,3/4,1/3,1,245.880000,27.1284,19.197368,2.76881,75,76,0.072950' ]
check "lifetimes --up 0.6 --down 0.4: the rule printed reduced, golden row" [ "$("$AJ" \
    lifetimes --L 40 --N 16 --mcs 20000 --seed 5 --up 0.6 --down 0.4 | tail -n 1)" = \
    '40,16,0.2,0,0.95,0.25,20000,0,4470924623990035139,random,sequential,3/5,2/5,1,53.157051,3.67755,10.843450,1.5208,312,313,0.169700' ]
# A jam from the start that never melts: its spell is the first and the last,
# so there is none to report.
check "lifetimes --init pbc: the initial jam is no spell, the means empty" [ "$("$AJ" \
    lifetimes --N 16 --mcs 3000 --seed 5 --init pbc | tail -n 1)" = \
    '18,16,0.444444444,0,0.95,0.25,3000,0,4470924623990035139,pbc,sequential,3/4,1/3,1,,,,,0,0,1.000000' ]

# --- --hist -------------------------------------------------------------------------
"$AJ" lifetimes $RUN --hist "$T/h" >"$T/lh"
check "lifetimes --hist: the rows do not change" cmp -s "$T/l1" "$T/lh"
check "lifetimes --hist: the header" \
    [ "$(head -n 1 "$T/h")" = "L,N,f,state,spells,t,survival,exponential" ]
check "lifetimes --hist: golden lines of the jams at N = 14, f = 0" [ "$(grep \
    '^40,14,0,jam,' "$T/h" | head -n 3 | tr '\n' ' ')" = \
    '40,14,0,jam,44,1,0.977273,0.951175 40,14,0,jam,44,2,0.954545,0.904734 40,14,0,jam,44,5,0.931818,0.778579 ' ]
check "lifetimes --hist: spells as the row counts them, for every point and state" \
    [ "$(awk -F, 'NR > 1 { print $2 "," $4 ",free," $19; print $2 "," $4 ",jam," $20 }' \
        "$T/l1" | sort)" = "$(awk -F, 'NR > 1 { print $2 "," $3 "," $4 "," $5 }' "$T/h" |
        sort -u)" ]
check "lifetimes --hist: the survival falls with t and ends at 0 in each series" \
    [ "$(awk -F, 'NR > 1 { k = $2 "," $3 "," $4
        if (k == prev && $7 > last) bad++
        if (k != prev && prev != "" && last != 0) bad++
        prev = k; last = $7 } END { if (last != 0) bad++; print bad + 0 }' "$T/h")" -eq 0 ]
check "lifetimes --hist: exponential is exp(-t / T) of the row's mean" \
    [ "$(awk -F, 'NR == FNR { if (FNR > 1) { T[$2 "," $4 ",free"] = $15; T[$2 "," $4 ",jam"] = $17 }
        next } FNR > 1 { e = exp(-$6 / T[$2 "," $3 "," $4]) - $8
        if (e > 1e-6 || e < -1e-6) bad++ } END { print bad + 0 }' "$T/l1" "$T/h")" -eq 0 ]

tally
