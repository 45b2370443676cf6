#!/bin/sh
# cli_drift_test.sh - antjam drift: its help, the CSV and JSON shapes, golden
# bytes, and the sums its rows must add up to (its bad input is in
# cli_errors_test.sh; the estimator itself is tests/host/test_drift.c's).
#   usage: sh tests/scripts/cli_drift_test.sh build/host/antjam
# Prints "ok - name" or "FAIL - name" per check, then "N passed, M failed";
# exits 1 when any check failed.
set -eu

. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/cli_lib.sh"
need_antjam "$@"
scratch

HEAD="n,count,D,D_err,Gamma,Gamma_err,D_paper,Gamma_paper,join,join_err,join_paper,leave,leave_err,leave_paper,jump_rate,jump_rate_err,jump_D,jump_Gamma,switch_rate"
RUN="--L 50 --N 30 --mcs 3000 --seed 3"

help_mentions "drift --help exits 0 and lists every flag" \
    "N rho f L Q q mcs burn seed init engine tau bin batches jump json record help" drift --help

# --- the CSV ------------------------------------------------------------------------
"$AJ" drift $RUN >"$T/d1"
"$AJ" drift $RUN >"$T/d2"
check "drift: the same flags give the same bytes" cmp -s "$T/d1" "$T/d2"
check "drift: the header names the columns" [ "$(head -n 1 "$T/d1")" = "$HEAD" ]
check "drift: every row has 19 fields, no comment line" \
    [ "$(awk -F, 'NR > 1 && NF == 19' "$T/d1" | wc -l)" -eq "$(($(wc -l <"$T/d1") - 1))" ]
check "drift: golden row at n = 29" grep -qx \
    '29,733,-0.0381992,0.0138013,0.074406,0.0163158,-0.0106778,0.245,0.0368349,0.00768818,0.0267606,0.047749,0.0138504,0.0374384,0.00818554,0.00376728,-0.0204638,0.0279673,0' \
    "$T/d1"
check "drift: a bin in one batch has no errors, and one sample no Gamma" grep -qx \
    '7,2,2,,0,,-0.00510753,0.245,1,,0.469892,0,,0.475,0.5,,1,1,0.5' "$T/d1"
check "drift: the counts add up to the window's start times, mcs - tau + 1" \
    [ "$(awk -F, 'NR > 1 { s += $2 } END { print s }' "$T/d1")" -eq 3000 ]
# The paper's columns are its model's: D = reaching rate - alpha.
check "drift: D_paper = join_paper - leave_paper in every row" \
    [ "$(awk -F, 'NR > 1 { d = $7 - ($11 - $14); if (d > 1e-5 || d < -1e-5) bad++ }
        END { print bad + 0 }' "$T/d1")" -eq 0 ]
"$AJ" drift $RUN --tau 5 >"$T/t5"
check "drift --tau 5: the counts add up to mcs - 4" \
    [ "$(awk -F, 'NR > 1 { s += $2 } END { print s }' "$T/t5")" -eq 2996 ]
"$AJ" drift $RUN --bin 5 >"$T/b5"
check "drift --bin 5: at most 7 rows, each n within 0 .. N" \
    [ "$(awk -F, 'NR > 1 && ($1 < 0 || $1 > 30) { bad++ } END { print NR - 1 <= 7 && !bad }' \
        "$T/b5")" -eq 1 ]
check "drift --bin 5: the same samples as --bin 1" \
    [ "$(awk -F, 'NR > 1 { s += $2 } END { print s }' "$T/b5")" -eq 3000 ]
"$AJ" drift $RUN --engine rejection-free >"$T/rf"
check "drift --engine rejection-free: the header and every start time" \
    [ "$(head -n 1 "$T/rf"),$(awk -F, 'NR > 1 { s += $2 } END { print s }' "$T/rf")" = "$HEAD,3000" ]
run drift --init pbc --N 40 --mcs 500
check "drift --init pbc: a jam of up to N = 40 from the start (L = (N + 20) / 2)" \
    [ "$rc,$(awk -F, 'NR > 1 && $1 > m { m = $1 } END { print (m > 30 && m <= 40) }' "$T/out")" = 0,1 ]

# --- the JSON, and the sums the rows must add up to ---------------------------------
"$AJ" drift $RUN --json >"$T/j"
check "drift --json: one object per CSV row, then the run's record" \
    [ "$(wc -l <"$T/j")" -eq "$(wc -l <"$T/d1")" ]
check "drift --json: a bin's object has the CSV's names, null where it is empty" grep -qx \
    '{"n":7,"count":2,"D":2,"D_err":null,"Gamma":0,"Gamma_err":null,"D_paper":-0.00510753,"Gamma_paper":0.245,"join":1,"join_err":null,"join_paper":0.469892,"leave":0,"leave_err":null,"leave_paper":0.475,"jump_rate":0.5,"jump_rate_err":null,"jump_D":1,"jump_Gamma":1,"switch_rate":0.5}' \
    "$T/j"
rec=$("$AJ" sca $RUN --json | tail -n 1 | sed 's/}$//')
check "drift --json: the last line is sca --json's record, then the totals" \
    [ "$(tail -n 1 "$T/j")" = "$rec"',"joining_events":236,"tau":1,"bin":1,"batches":10,"jump":2,"samples":3000,"jumps":78,"switches":5,"Gamma_pooled":0.315321,"Gamma_pooled_err":0.120208,"Gamma_paper":0.245}' ]
"$AJ" drift $RUN --record "$T/rec" >"$T/dr"
check "drift --record: the CSV on stdout as without it, --json's last line in the file" \
    [ "$(cmp "$T/dr" "$T/d1" && echo same),$(tail -n 1 "$T/j" | cmp - "$T/rec" && echo same)" = same,same ]
# At lag 1 every MCS of the window is one sample's, so count x join adds up to
# the window's joining events and count x leave to its leaving events.
sums=$(awk -F, 'NR > 1 { j += $2 * $9; l += $2 * $12 } END { printf "%.0f,%.0f", j, l }' "$T/d1")
check "drift: count x join and count x leave add up to the run's events, 236 and 175" \
    [ "$sums" = "236,175" ]
check "drift: 175 leaving events is the sca run's count" \
    [ "$(printf '%s' "$rec" | sed 's/.*"leaving_events":\([0-9]*\).*/\1/')" = 175 ]

tally
