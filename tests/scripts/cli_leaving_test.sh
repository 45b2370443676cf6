#!/bin/sh
# cli_leaving_test.sh - antjam leaving: its help, plain CSV rows, the fit
# file of --fit (its columns, --fit-min, the fits of 2 and 1 points, weighted
# or not), --refit of a CSV giving the same bytes, and its bad input.
#   usage: sh tests/scripts/cli_leaving_test.sh build/host/antjam
# Prints "ok - name" or "FAIL - name" per check, then "N passed, M failed";
# exits 1 when any check failed.
set -eu

. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/cli_lib.sh"
need_antjam "$@"
scratch

HEAD="N,f,engine,n_bar,T_leaving,leaving_events"
ERRS="replicas,batches,n_bar_err,T_leaving_err"
# both NAME COND1 COND2: NAME passes when both shell conditions hold.
both() {
    if eval "$2" && eval "$3"; then ok "$1"; else fail "$1"; fi
}

FIT="f,n_bar_min,points,weighted,b,b_err,A,A_err,chi2_dof,b_paper,A_paper"

# --- help ---------------------------------------------------------------------
help_mentions "leaving --help exits 0 and lists every flag" \
    "N f Q q mcs burn seed jobs replicas batches engine fit fit-min refit help" leaving --help
# Every column of the CSV and of the fit file is named in the help's prose,
# not only in the lines that list the columns.
"$AJ" leaving --help | grep -v '^  [A-Za-z_]*,' >"$T/help"
missing=
for c in $(echo "$HEAD,$ERRS,$FIT" | tr , ' '); do
    grep -qw -- "$c" "$T/help" || missing="$missing $c"
done
check "leaving --help defines every column (missing:$missing)" [ -z "$missing" ]

# --- the CSV ------------------------------------------------------------------
run leaving --N 21 --mcs 10
both "leaving with an odd N: exit 2, nothing on stdout" '[ "$rc" -eq 2 ]' '[ ! -s "$T/out" ]'
run leaving --f 0 --mcs 10
check "leaving without --N: exit 2" [ "$rc" -eq 2 ]
"$AJ" leaving --N 20,40,60 --f 0,1 --mcs 2000 --jobs 1 --fit "$T/f1" >"$T/l1"
"$AJ" leaving --N 20,40,60 --f 0,1 --mcs 2000 --jobs 2 --fit "$T/f2" >"$T/l2"
both "leaving: --jobs 2 gives the bytes of --jobs 1, rows and fits" \
    'cmp -s "$T/l1" "$T/l2"' 'cmp -s "$T/f1" "$T/f2"'
"$AJ" leaving --N 20,40,60 --f 0,1 --mcs 2000 >"$T/l0"
check "leaving: --fit leaves the CSV as it is without it" cmp -s "$T/l0" "$T/l1"
lr=$(grep -cE '^[0-9]+,[0-9.]+,sequential,[0-9.]+,[0-9.]*,[0-9]+$' "$T/l1" || true)
check "leaving: the header and 6 rows, and nothing else (no comment lines)" \
    [ "$(head -n 1 "$T/l1"),$lr,$(wc -l <"$T/l1")" = "$HEAD,6,7" ]

# --- the fit file ---------------------------------------------------------------
check "leaving --fit: the fit file's header, then one row per f" \
    [ "$(head -n 1 "$T/f1"),$(cut -d, -f1 "$T/f1" | tail -n +2 | tr '\n' ' ')" = "$FIT,0 1 " ]
check "leaving --fit: n_bar > 20 by default, 2 points; the paper's b and A = 1 / (20 Q)" \
    grep -qE '^0,20,2,0,[0-9.]+,,[0-9.]+,,,1\.85,0\.0526316$' "$T/f1"
"$AJ" leaving --N 20,40,60 --f 0,1 --mcs 2000 --fit-min 10 --fit "$T/f3" >/dev/null
check "leaving --fit-min 10: 3 points, with b_err and A_err, no chi2_dof unweighted" \
    grep -qE '^1,10,3,0,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,,1\.85,0\.2$' "$T/f3"
# Two points leave no degree of freedom: b and A, no error (not 0), weighted
# or not; one point is no fit.
"$AJ" leaving --N 20,40,60,80 --mcs 300 --f 0,1 --fit-min 10 --fit "$T/f4" >/dev/null
check "leaving --fit: a fit of 2 points has b and A and no error" \
    grep -qx '0,10,2,0,4.53977,,1.60798e-05,,,1.85,0.0526316' "$T/f4"
check "leaving --fit: one point is no fit: only the count and the paper's" \
    grep -qx '1,10,1,0,,,,,,1.85,0.2' "$T/f4"
"$AJ" leaving --N 20,40,60,80 --mcs 300 --f 0,1 --replicas 3 --fit-min 10 --fit "$T/f5" >"$T/l5"
check "leaving --replicas: a weighted fit of 2 points has no error and no chi2_dof" \
    grep -qx '0,10,2,1,3.09018,,0.00169049,,,1.85,0.0526316' "$T/f5"
# T_leaving_err is that of the pooled ratio, the replicas or batches without
# a leaving event counted (their MCS, 0 events), and empty with no event.
check "leaving --replicas: the header, then the error columns" [ "$(head -n 1 "$T/l5")" = "$HEAD,$ERRS" ]
check "leaving --replicas: T_leaving_err from every replica, those without an event too" \
    grep -qx '40,0,sequential,39.923333333,150,6,3,1,0.0226895,43.3013' "$T/l5"
check "leaving --replicas: no leaving event at all, T_leaving and its error empty" \
    grep -qx '60,0,sequential,60,,0,3,1,0,' "$T/l5"
"$AJ" leaving --N 40 --mcs 300 --batches 3 >"$T/l6"
check "leaving --batches: one event in three batches, T_leaving 300 +- 300" \
    grep -qx '40,0,sequential,39.956666667,300,1,1,3,0.0433333,300' "$T/l6"
"$AJ" leaving --N 20,40,60,80,100 --f 0 --mcs 3000 --batches 4 --fit "$T/f7" >/dev/null
check "leaving --batches --fit: weighted, with b_err, A_err and chi2_dof" \
    grep -qE '^0,20,3,1,[0-9.]+,[0-9.e-]+,[0-9.e-]+,[0-9.e-]+,[0-9.e-]+,1\.85,0\.0526316$' "$T/f7"

# --- --refit ------------------------------------------------------------------
run leaving --refit "$T/l1"
both "leaving --refit: a run's CSV gives the bytes of its --fit file, on stdout" \
    '[ "$rc" -eq 0 ]' 'cmp -s "$T/out" "$T/f1"'
"$AJ" leaving --refit "$T/l5" --fit-min 10 --fit "$T/r5"
check "leaving --refit --fit: weighted by T_leaving_err, the run's --fit bytes" cmp -s "$T/r5" "$T/f5"
# A CSV with comment lines (as leaving printed its fits before) reads the same.
{ cat "$T/l1"; echo '# fit f=0: b=1.80 +- 0.03 A=0.061 (6 points); paper: b=1.85 A=0.0526'; } >"$T/l8"
run leaving --refit "$T/l8"
check "leaving --refit: lines starting with # are skipped" cmp -s "$T/out" "$T/f1"
run leaving --refit "$T/l1" --Q 0.9
check "leaving --refit --Q 0.9: the paper's A = 1 / (20 Q) = 0.0555556" \
    grep -q '^0,20,.*,1\.85,0\.0555556$' "$T/out"

# --- bad input ------------------------------------------------------------------
bad "leaving --refit refuses a run's flags" "antjam leaving: --refit: runs nothing: --N" \
    leaving --refit "$T/l1" --N 20
bad "leaving --refit: a file that is not there" "antjam leaving: --refit: '$T/none.csv': cannot open it" \
    leaving --refit "$T/none.csv"
bad "leaving --refit: a CSV without n_bar" "line 1: the header needs the columns f, n_bar and T_leaving" \
    leaving --refit "$T/f1"
printf '%s\n20,0,sequential,x,3,1\n' "$HEAD" >"$T/l9"
bad "leaving --refit: a row whose n_bar is not a number" "line 2: n_bar is not a number (got 'x')" \
    leaving --refit "$T/l9"
bad "leaving --fit-min without a fit" "antjam leaving: --fit-min: applies to a fit" \
    leaving --N 20 --fit-min 10
bad "leaving --fit-min -1" "antjam leaving: --fit-min: number out of range" \
    leaving --N 20 --fit-min -1 --fit "$T/f10"
check "leaving --fit-min -1 writes no fit file" [ ! -e "$T/f10" ]
bad "leaving --fit to a directory that is not there" "antjam leaving: --fit: cannot write" \
    leaving --N 20 --mcs 10 --fit "$T/no/such/dir"
bad "leaving --fit with a bad --mcs writes nothing" "antjam leaving: --mcs" \
    leaving --N 20 --mcs 0 --fit "$T/f11"
check "leaving --fit with a bad --mcs writes no fit file" [ ! -e "$T/f11" ]

tally
