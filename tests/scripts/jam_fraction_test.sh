#!/bin/sh
# jam_fraction_test.sh - tools/jam_fraction.sh at the quick scale's grid with
# a tiny window: its header, one row per point of the grid, each replica's
# window, the sweep's own jam fractions; its refusals; and
# tools/jam_numbers.sh on a table of known answer and on the script's CSV.
#   usage: sh tests/scripts/jam_fraction_test.sh build/host/antjam
# Prints "ok - name" or "FAIL - name" per check, then "N passed, M failed";
# exits 1 when any check failed.
set -eu

. "$(dirname "$0")/lib.sh"
need_antjam "$@"
scratch
TOOLS=$(dirname "$0")/../../tools
HEAD="rho,N,f,L,mcs,burn,replicas,up,down,n_bar,n_bar_err,J,J_err,jam_fraction,jam_fraction_err"

# --- the CSV ------------------------------------------------------------------------
if MCS=3000 BURN=1000 REPLICAS=2 JOBS=2 sh "$TOOLS/jam_fraction.sh" quick "$AJ" >"$T/j.csv" 2>"$T/err"
then ok "jam_fraction.sh quick, MCS=3000: exits 0"; else fail "jam_fraction.sh quick, MCS=3000: exits 0" "$(cat "$T/err")"; fi
check "jam_fraction.sh: the header" [ "$(head -n 1 "$T/j.csv")" = "$HEAD" ]
check "jam_fraction.sh: 123 rows (N = 40 to 120 in steps of 2, at f = 0, 0.3, 1), 15 fields each" \
    [ "$(awk -F, 'NR > 1 { r++; if (NF == 15) g++ } END { print r + 0, g + 0 }' "$T/j.csv")" = "123 123" ]
check "jam_fraction.sh: f outer, N inner, rho = N / 1000, L = 500" \
    [ "$(awk -F, 'NR > 1 { k = NR - 2; if ($2 != 40 + 2 * (k % 41) || $1 * 1000 != $2 || $4 != 500 ||
                                       $3 != (k < 41 ? 0 : k < 82 ? 0.3 : 1)) bad++ }
                  END { print bad + 0 }' "$T/j.csv")" -eq 0 ]
check "jam_fraction.sh: each replica's mcs and burn, 2 replicas, the rule 3/4, 1/3" \
    [ "$(awk -F, 'NR > 1 && $5 == 3000 && $6 == 1000 && $7 == 2 && $8 == "3/4" && $9 == "1/3"' \
        "$T/j.csv" | wc -l)" -eq 123 ]
check "jam_fraction.sh: a fraction of 6 decimals in [0, 1] and its error at every point" \
    [ "$(awk -F, 'NR > 1 && $14 ~ /^[01]\.[0-9][0-9][0-9][0-9][0-9][0-9]$/ && $14 <= 1 && $15 ~ /^[0-9.e+-]+$/' \
        "$T/j.csv" | wc -l)" -eq 123 ]
"$AJ" sweep --rho 0.04:0.12:0.002 --f 0,0.3,1 --L 500 --mcs 3000 --burn 1000 --seed 1 \
    --engine multispin --replicas 2 --jam-fraction >"$T/s.csv" 2>/dev/null
check "jam_fraction.sh: n_bar, J, jam_fraction and their errors are the sweep's" \
    [ "$(cut -d, -f10-15 "$T/j.csv")" = \
      "$(awk -F, '{ print $15 "," $25 "," $12 "," $22 "," $29 "," $30 }' "$T/s.csv")" ]

# --- refusals -----------------------------------------------------------------------
if REPLICAS=1 sh "$TOOLS/jam_fraction.sh" quick "$AJ" >"$T/o" 2>"$T/e"; then
    fail "jam_fraction.sh REPLICAS=1: refused (no error bar)"
else check "jam_fraction.sh REPLICAS=1: refused (no error bar)" grep -q 'REPLICAS' "$T/e"; fi
if MCS=100 sh "$TOOLS/jam_fraction.sh" quick /bin/false >"$T/o" 2>"$T/e"; then
    fail "jam_fraction.sh: a failing antjam fails it"
else ok "jam_fraction.sh: a failing antjam fails it"; fi
if sh "$TOOLS/jam_fraction.sh" huge "$AJ" >"$T/o" 2>"$T/e"; then
    fail "jam_fraction.sh: an unknown scale is refused"
else ok "jam_fraction.sh: an unknown scale is refused"; fi

# --- jam_numbers.sh -------------------------------------------------------------------
# f = 0 rises with a dip (0.6 then 0.3): its crossing of 1/2 is the last
# one, between 0.06 (0.3) and 0.07 (0.7); f = 1 never reaches 0.95.
mkdir -p "$T/r"
{
    echo "$HEAD"
    for row in 0.03:0 0.04:0.1 0.05:0.6 0.06:0.3 0.07:0.7 0.08:1; do
        echo "${row%:*},0,0,500,1000,0,4,3/4,1/3,1,0,1,0,${row#*:},0.01"
    done
    for row in 0.03:0 0.04:0.01 0.05:0.2 0.06:0.5 0.07:0.9 0.08:0.94; do
        echo "${row%:*},0,1,500,1000,0,4,3/4,1/3,1,0,1,0,${row#*:},0.02"
    done
} >"$T/r/jam_fraction.csv"
printf 'f,N_c,n_c,rho_c\n0,47.9,30,0.0479\n1,,,\n' >"$T/r/phase_saddle.csv"
sh "$TOOLS/jam_numbers.sh" "$T/r" >"$T/n" 2>&1 || :
check "jam_numbers.sh: f = 0's onset 0.04, crossing 0.065, full from 0.08, rho_c 0.0479" \
    grep -qx '0     0.040   0.0650   0.080   0.040   0.010 at 0.030   0.0479' "$T/n"
check "jam_numbers.sh: f = 1 crosses 1/2 at 0.06 itself and never stays above 0.95" \
    grep -qx '1     0.050   0.0600   none    -       0.020 at 0.030   -' "$T/n"
check "jam_numbers.sh: the grid line" \
    grep -qx 'grid: 6 densities 0.030 to 0.080 at each f, L = 500, 4 replicas of 1000 MCS after 0' "$T/n"
cp "$T/j.csv" "$T/r/jam_fraction.csv"
rm "$T/r/phase_saddle.csv"
sh "$TOOLS/jam_numbers.sh" "$T/r" >"$T/n" 2>&1 || :
check "jam_numbers.sh on jam_fraction.sh's CSV: a head, a row per f, the grid" \
    [ "$(awk '$1 == "f" || $1 == "0" || $1 == "0.3" || $1 == "1" || /^grid: 41 densities 0.040 to 0.120/' \
        "$T/n" | wc -l)" -eq 5 ]
if sh "$TOOLS/jam_numbers.sh" "$T/none" >"$T/o" 2>&1; then fail "jam_numbers.sh: no CSV, an error"
else ok "jam_numbers.sh: no CSV, an error"; fi

tally
