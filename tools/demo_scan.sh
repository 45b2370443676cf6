#!/bin/sh
# demo_scan.sh - how the demo's seed was chosen (docs/boards.md, the demo): for
# each seed, the jam's transitions as console_jam sets them (on when the PBC
# holds 4n >= 3N particles at the end of an MCS, off when 3n < N), from
# `antjam sca --every 1` on the host (the same chain and bytes as the board),
# and their times in seconds of uno board time at MULTISPIN_PER_MCS milliseconds per
# MCS (measured under simavr with the view lines going out: tests/scripts/demo_test.sh
# prints it).
#   usage: sh tools/demo_scan.sh ANTJAM L N SEEDS MULTISPIN_PER_MCS [SECONDS]
# One line per seed, best first: the jams within SECONDS (default 60) that
# formed and dissolved, each lasting at least 1.5 s and (but the first)
# after at least 1.5 s of free flow ("cycles"), then the board times in
# seconds of every transition (+ on, - off).
set -eu
if [ $# -lt 5 ]; then
    echo "usage: $0 ANTJAM L N SEEDS MULTISPIN_PER_MCS [SECONDS]" >&2
    exit 2
fi
AJ=$1 L=$2 N=$3 SEEDS=$4 MS=$5 SECS=${6:-60}
MCS=$(awk -v s="$SECS" -v ms="$MS" 'BEGIN { printf "%d", s * 1000 / ms + 1 }')
seed=1
while [ "$seed" -le "$SEEDS" ]; do
    "$AJ" sca --L "$L" --N "$N" --f 0 --mcs "$MCS" --every 1 --seed "$seed" |
        awk -v seed="$seed" -v N="$N" -v ms="$MS" '
            /^t=/ {
                t = substr($1, 3) + 0; n = substr($5, 3) + 0
                if (!on && 4 * n >= 3 * N) { on = 1; start = t; ev = ev sprintf(" +%.1f", t * ms / 1000) }
                else if (on && 3 * n < N) {
                    on = 0; ev = ev sprintf(" -%.1f", t * ms / 1000)
                    if ((t - start) * ms >= 1500 && (!last || (start - last) * ms >= 1500)) good++
                    last = t
                }
            }
            END { printf "%d seed=%d%s\n", good, seed, ev }'
    seed=$((seed + 1))
done | sort -k1,1nr -s | sed 's/^\([0-9]*\) /cycles=\1 /'
