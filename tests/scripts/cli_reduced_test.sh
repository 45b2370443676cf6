#!/bin/sh
# cli_reduced_test.sh - the antjam host CLI's reduced model: langevin, map,
# fixed-points, saddle-node, stationary, mfpt, sweep --model langevin, and
# langevin --spells against mfpt.
#   usage: sh tests/scripts/cli_reduced_test.sh build/host/antjam
# Prints "ok - name" or "FAIL - name" per check, then "N passed, M failed";
# exits 1 when any check failed.
set -eu

. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/cli_lib.sh"
need_antjam "$@"
scratch

# --- the reduced model: langevin, map, fixed-points, saddle-node, stationary -------
MODEL_FLAGS="L f Q q help"
help_mentions "langevin --help exits 0 and lists every flag" \
    "N $MODEL_FLAGS Gamma dt steps seed every json spells up down" langevin --help
help_mentions "map --help exits 0 and lists every flag" "N n0 steps json $MODEL_FLAGS" map --help
help_mentions "fixed-points --help exits 0 and lists every flag" "N json $MODEL_FLAGS" \
    fixed-points --help
help_mentions "saddle-node --help exits 0 and lists every flag" "json $MODEL_FLAGS" \
    saddle-node --help
help_mentions "stationary --help exits 0 and lists every flag" "N Gamma json $MODEL_FLAGS" \
    stationary --help
help_mentions "mfpt --help exits 0 and lists every flag" \
    "N Gamma up down drift-table json $MODEL_FLAGS" mfpt --help
run help
missing=""
for c in langevin map fixed-points saddle-node stationary mfpt; do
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
# A value just over a range's top is over it, though 9 decimals round it in.
bad "langevin --Gamma 1000.0000000004 is above 1000" \
    "--Gamma: number out of range (got '1000.0000000004'; at most 1000)" \
    langevin --N 10 --Gamma 1000.0000000004
bad "langevin --dt 100.0000000004 is above 100" \
    "--dt: number out of range (got '100.0000000004'; at most 100)" \
    langevin --N 10 --dt 100.0000000004
bad "sweep --model langevin --Gamma 1000.0000000004 is above 1000" "--Gamma: number out of range" \
    sweep --model langevin --Gamma 1000.0000000004
bad "langevin --steps 0" "--steps:" langevin --N 10 --steps 0
bad "langevin --steps 1.5 is not whole" "--steps: not a whole number" langevin --N 10 --steps 1.5
bad "langevin --f 2" "--f: a probability must be in" langevin --N 10 --f 2
bad "langevin --every -1" "--every:" langevin --N 10 --every -1
bad "langevin has no --mcs" "--mcs: unknown flag" langevin --N 10 --mcs 5
bad "map without --n0" "--n0: required" map --N 60
bad "map --n0 above N" "--n0: number out of range" map --N 60 --n0 61
bad "map --n0 -1 gives the range, 0 to N" \
    "--n0: number out of range (got '-1'; n0 must be from 0 to N = 60)" map --N 60 --n0 -1
bad "map --n0 above N gives the range, 0 to N" \
    "--n0: number out of range (got '61'; n0 must be from 0 to N = 60.5)" map --N 60.5 --n0 61
bad "langevin --Gamma -1 says it cannot be negative, not 'at most 1000'" \
    "--Gamma: number out of range (got '-1'; it cannot be negative)" langevin --N 10 --Gamma -1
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

# --- mfpt: exact first-passage times ---------------------------------------------
MFPT_HEAD="L,N,rho,f,Q,q,Gamma,up,down,T_free,T_free_err,T_jam,T_jam_err,jam_fraction"
run mfpt --N 75
if [ "$rc" -eq 0 ] && [ "$(cat "$T/out")" = "$MFPT_HEAD
500,75,0.075,0,0.95,0.25,0.245,3/4,1/3,19086511.7,1.39,253683.1498,0.0164,0.013116887" ]
then ok "mfpt L = 500, f = 0, N = 75: T_free = 1.9087e7, T_jam = 2.5368e5 and their bounds"
else fail "mfpt L = 500, f = 0, N = 75: T_free = 1.9087e7, T_jam = 2.5368e5 and their bounds" \
    "$(cat "$T/out" "$T/err")"; fi
run mfpt --N 65:85:5
if [ "$(wc -l <"$T/out")" -eq 6 ] && tail -n +2 "$T/out" | awk -F, '
    NR > 1 && !($10 < f && $12 > j) { bad = 1 } { f = $10; j = $12 } END { exit bad }'
then ok "mfpt --N 65:85:5: the jam forms faster and lasts longer as N grows"
else fail "mfpt --N 65:85:5: the jam forms faster and lasts longer as N grows" "$(cat "$T/out")"; fi
run mfpt --N 70,75 --f 0,1
check "mfpt --f 0,1 --N 70,75: f outer, N inner" \
    [ "$(tail -n +2 "$T/out" | cut -d, -f2,4 | tr '\n' ' ')" = "70,0 75,0 70,1 75,1 " ]
run mfpt --N 75 --up 0.75 --down 2/6
check "mfpt: --up 0.75 --down 2/6 is the default rule, printed reduced" \
    [ "$(tail -n 1 "$T/out")" = "$("$AJ" mfpt --N 75 | tail -n 1)" ]
run mfpt --N 75 --json
missing=""
for k in L N rho f Q q Gamma up down T_free T_free_err T_jam T_jam_err jam_fraction steps; do
    grep -q "\"$k\":" "$T/out" || missing="$missing $k"
done
if [ -z "$missing" ] && grep -q '"up":"3/4","down":"1/3"' "$T/out"; then
    ok "mfpt --json has the inputs, both times, their bounds and the steps"
else fail "mfpt --json has the inputs, both times, their bounds and the steps" "missing:$missing"; fi

# A flat table, D = 0 and Gamma = 0.5 on n = 0 .. 30: T = difference of squares / (2 Gamma),
# T_free = (22.5^2 - 10^2) / 1 = 406.25, T_jam = (20^2 - 7.5^2) / 1 = 343.75.
{ echo "n,D,D_err,Gamma,Gamma_err"; i=0
  while [ $i -le 30 ]; do echo "$i,0,0.001,0.5,0.01"; i=$((i + 1)); done
  echo "# a comment line"; } >"$T/flat.csv"
run mfpt --N 30 --drift-table "$T/flat.csv"
if [ "$(head -n 1 "$T/out")" = "N,Gamma,up,down,T_free,T_free_err,T_jam,T_jam_err,jam_fraction" ] &&
    tail -n 1 "$T/out" | grep -q '^30,,3/4,1/3,406\.25,[0-9.e-]*,343\.75,[0-9.e-]*,0\.458333333$'
then ok "mfpt --drift-table: a flat potential gives (b^2 - a^2) / (2 Gamma)"
else fail "mfpt --drift-table: a flat potential gives (b^2 - a^2) / (2 Gamma)" "$(cat "$T/out" "$T/err")"; fi
run mfpt --N 30 --drift-table "$T/flat.csv" --Gamma 1
if tail -n 1 "$T/out" | grep -q '^30,1,3/4,1/3,203\.125,[0-9.e-]*,171\.875,'; then
    ok "mfpt --drift-table --Gamma 1 replaces the Gamma column: half the times"
else fail "mfpt --drift-table --Gamma 1 replaces the Gamma column: half the times" "$(cat "$T/out")"; fi
{ echo "N,n,D,Gamma"; i=0
  while [ $i -le 40 ]; do echo "30,$i,0,0.5"; echo "40,$i,,"; echo "40,$i,0,1"; i=$((i + 1)); done; } \
    >"$T/two.csv"
run mfpt --N 30,40 --drift-table "$T/two.csv"
if tail -n 1 "$T/out" | grep -q '^40,,3/4,1/3,361\.1111111,' && [ "$(wc -l <"$T/out")" -eq 3 ]; then
    ok "mfpt --drift-table with a column N takes each N's rows, leaving out empty ones"
else fail "mfpt --drift-table with a column N takes each N's rows, leaving out empty ones" \
    "$(cat "$T/out" "$T/err")"; fi

# --- langevin --spells against mfpt -------------------------------------------------
run langevin --N 34 --L 100 --steps 1000 --every 500 --spells
if [ "$(grep -c '^t=' "$T/out")" -eq 2 ] && sed -n 3p "$T/out" | grep -q '^end steps=1000 ' &&
    sed -n 4p "$T/out" | grep -q '^spells T_free=[0-9.a-z]* T_free_err=[0-9.a-z]* spells_free=[0-9]* T_jam=[0-9.a-z]* T_jam_err=[0-9.a-z]* spells_jam=[0-9]* jam_fraction=[0-9.]*$' &&
    [ "$(head -n 3 "$T/out")" = "$("$AJ" langevin --N 34 --L 100 --steps 1000 --every 500)" ]
then ok "langevin --spells adds one line after the same run"
else fail "langevin --spells adds one line after the same run" "$(cat "$T/out" "$T/err")"; fi
run langevin --N 34 --L 100 --steps 1000 --spells --json --every 0
if grep -q '"J":[0-9.]*,"up":"3/4","down":"1/3","T_free":[0-9.nul]*,"T_free_err":' "$T/out" &&
    grep -q '"spells_jam":[0-9]*,"jam_fraction":[0-9.]*}$' "$T/out"
then ok "langevin --spells --json adds the rule and the spells to the last object"
else fail "langevin --spells --json adds the rule and the spells to the last object" "$(cat "$T/out")"; fi

# L = 100, N = 34, Gamma = 1 hops between free flow and a jam every few hundred
# time units (T_free = 401.5, T_jam = 360.0). A run sees a level only at its
# steps, so its spells are those of levels d = 0.5826 sqrt(2 Gamma dt) further
# apart (the continuity correction of Brownian motion): the comparison is with
# mfpt at down N - d and up N + d, within 4 standard errors (2500 spells of
# each, 2.3%). Without the correction the spells at dt = 1 are 10% and 14% (4
# and 6 errors) longer than mfpt's.
spells_agree() {
    dt=$1 steps=$2
    "$AJ" langevin --N 34 --L 100 --Gamma 1 --dt "$dt" --steps "$steps" --every 0 --spells \
        >"$T/lgv" || return 1
    levels=$(awk -v dt="$dt" 'BEGIN { d = 0.5826 * sqrt(2 * dt)
        printf "--up %.4f --down %.4f", (25.5 + d) / 34, (34 / 3 - d) / 34 }')
    # shellcheck disable=SC2086
    "$AJ" mfpt --N 34 --L 100 --Gamma 1 $levels >"$T/mf" || return 1
    tail -n 1 "$T/lgv" | cut -d ' ' -f 2- | tr ' =' '\n\n' | paste - - >"$T/kv"
    awk -F, -v kv="$T/kv" 'NR == 2 { while ((getline l < kv) > 0) { split(l, p, "\t"); v[p[1]] = p[2] }
        zf = (v["T_free"] - $10) / v["T_free_err"]; zj = (v["T_jam"] - $12) / v["T_jam_err"]
        printf "z_free=%.2f z_jam=%.2f\n", zf, zj
        exit !(zf < 4 && zf > -4 && zj < 4 && zj > -4 && v["spells_free"] > 1000) }' "$T/mf"
}
if spells_agree 0.05 4e7 >"$T/z"; then ok "langevin --spells, dt = 0.05: T_free, T_jam are mfpt's ($(cat "$T/z"))"
else fail "langevin --spells, dt = 0.05: T_free, T_jam are mfpt's" "$(cat "$T/z" "$T/lgv" "$T/mf")"; fi
if spells_agree 1 2e6 >"$T/z"; then ok "langevin --spells, dt = 1: T_free, T_jam are mfpt's ($(cat "$T/z"))"
else fail "langevin --spells, dt = 1: T_free, T_jam are mfpt's" "$(cat "$T/z" "$T/lgv" "$T/mf")"; fi

tally
