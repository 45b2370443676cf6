#!/bin/sh
# jam_fraction.sh - how much of the time the f = 0 lattice is jammed near the
# threshold density, and how often a jam forms and dissolves (a number the
# paper does not give; docs/results.md quotes it).
#   usage: sh tools/jam_fraction.sh [path-to-antjam] >results/paper/jam_fraction.csv
#   MCS (default 1e7), SEEDS (default "1 2 3 4"), RHOS (default "0.07 0.075 0.08"),
#   JOBS (default 2) processes.
# Each run: L = 500, f = 0, the rejection-free engine, a stats line every 100
# MCS. An interval counts as jammed when its mean PBC size n is at least N/2
# (free flow has n of about 5, a jam 55-70 at these densities, so any
# threshold from 10 to 50 gives nearly the same answer). Prints CSV:
#   rho,N,seed,mcs,intervals,jammed_fraction,jams_formed,jams_dissolved
# (a jam forms when an interval is jammed and the one before was not).
set -eu
AJ=${1:-build/host/antjam}
MCS=${MCS:-10000000}
SEEDS=${SEEDS:-1 2 3 4}
RHOS=${RHOS:-0.07 0.075 0.08}
JOBS=${JOBS:-2}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT

one() {
    rho=$1 seed=$2
    N=$(awk -v r="$rho" 'BEGIN { printf "%d", r * 1000 + 0.5 }')
    "$AJ" sca --L 500 --rho "$rho" --f 0 --mcs "$MCS" --every 100 --json --seed "$seed" \
        --engine rejection-free |
        awk -F'[:,}]' -v rho="$rho" -v N="$N" -v seed="$seed" -v mcs="$MCS" '
            /^\{"t":/ && /"n":/ && !/"L":/ {
                for (i = 1; i < NF; i++) if ($i == "\"n\"") n = $(i + 1)
                j = (n >= N / 2); k++; jam += j
                if (k > 1 && j && !was) up++
                if (k > 1 && !j && was) down++
                was = j
            }
            END { printf "%s,%d,%s,%s,%d,%.6f,%d,%d\n", rho, N, seed, mcs, k, jam / k, up, down }'
}

i=0
for rho in $RHOS; do
    for seed in $SEEDS; do
        one "$rho" "$seed" >"$T/$i.csv" &
        i=$((i + 1))
        if [ $((i % JOBS)) -eq 0 ]; then wait; fi
    done
done
wait
echo "rho,N,seed,mcs,intervals,jammed_fraction,jams_formed,jams_dissolved"
j=0
while [ $j -lt $i ]; do
    cat "$T/$j.csv"
    j=$((j + 1))
done
