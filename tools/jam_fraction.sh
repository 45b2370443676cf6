#!/bin/sh
# jam_fraction.sh - how much of the time the lattice is jammed across the
# jam threshold, finely in density, at several f, with error bars (a number
# the paper does not give; docs/results.md quotes it, by
# tools/jam_numbers.sh).
#   usage: sh tools/jam_fraction.sh quick|paper [path-to-antjam] >results/<scale>/jam_fraction.csv
#   JOBS (default 2) processes; MCS, BURN and REPLICAS, when set, replace the
#   scale's JAM_MCS, JAM_BURN and JAM_REPLICAS.
# The grid, window and replicas are tools/figures/params.sh's JAM_* (and its
# SEED and L). One run:
#   antjam sweep --rho JAM_RHO --f JAM_F --L L --mcs JAM_MCS --burn JAM_BURN
#     --seed SEED --engine multispin --jobs JOBS --replicas JAM_REPLICAS
#     --jam-fraction
# whose rows are cut down to the columns below (antjam sweep --help says
# how each is measured). A point's fraction of time jammed is, in each
# replica, the share of its window's MCS after which n(t), the path-blocking
# cluster's size, is in a jam by antjam lifetimes' hysteresis (a jam from
# n >= up N, free flow again from n < down N: the board's LED); the row is
# the replicas' mean, its error the standard error of the replicas' mean.
# The replicas are independent (each its own lanes and seeds); the points
# of one replica share a pick stream, so their errors are not independent
# of one another. Prints CSV, one row per point, f outer and rho inner:
#   rho,N,f,L,mcs,burn,replicas,up,down,n_bar,n_bar_err,J,J_err,jam_fraction,jam_fraction_err
#   rho, N, f, L       density N / 2L, particles, evaporation, lane length
#   mcs, burn          each replica's window and burn-in before it, in MCS
#   replicas           the independent runs of the point
#   up, down           the jam rule's thresholds, as fractions of N
#   n_bar, J           the mean PBC size and the flux over the windows
#   jam_fraction       the mean fraction of the windows' MCS in a jam
#   *_err              standard errors of the replicas' mean
# How often jams form and dissolve (the spells of each state and their mean
# lengths) is antjam lifetimes' to count, at a few of these points:
# results/<scale>/lifetimes.csv (tools/figures/lifetimes.sh).
set -eu
SCALE=${1:?usage: sh tools/jam_fraction.sh quick|paper [path-to-antjam]}
AJ=${2:-build/host/antjam}
JOBS=${JOBS:-2}
. "$(dirname "$0")/figures/params.sh"
MCS=${MCS:-$JAM_MCS}
BURN=${BURN:-$JAM_BURN}
REPLICAS=${REPLICAS:-$JAM_REPLICAS}
[ "$REPLICAS" -gt 1 ] || { echo "jam_fraction: REPLICAS must be 2 or more" >&2; exit 2; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT

"$AJ" sweep --rho "$JAM_RHO" --f "$JAM_F" --L "$L" --mcs "$MCS" --burn "$BURN" --seed "$SEED" \
    --engine multispin --jobs "$JOBS" --replicas "$REPLICAS" --jam-fraction --progress 3600 \
    >"$T/sweep.csv" 2>"$T/err" || { cat "$T/err" >&2; exit 1; }
awk -F, -v R="$REPLICAS" '
    BEGIN { n = split("rho N f L mcs burn replicas up down n_bar n_bar_err J J_err " \
                      "jam_fraction jam_fraction_err", want, " ") }
    NR == 1 {
        for (i = 1; i <= NF; i++) col[$i] = i
        for (k = 1; k <= n; k++) {
            if (!(want[k] in col)) { print "jam_fraction: sweep has no column " want[k] >"/dev/stderr"; bad = 1; exit 1 }
            printf "%s%s", want[k], k < n ? "," : "\n"
        }
        next
    }
    {
        # The sweep pools the replicas: its mcs is theirs summed.
        for (k = 1; k <= n; k++) {
            v = $(col[want[k]])
            if (want[k] == "mcs") v = sprintf("%d", v / R)
            printf "%s%s", v, k < n ? "," : "\n"
        }
    }
    END { if (bad) exit 1 }' "$T/sweep.csv"
