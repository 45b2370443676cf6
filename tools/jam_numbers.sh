#!/bin/sh
# jam_numbers.sh - the numbers docs/results.md quotes of the fraction of
# time jammed across the threshold, from results/<scale>/jam_fraction.csv
# (tools/jam_fraction.sh), and the reduced model's saddle-node density from
# phase_saddle.csv beside it when there is one (tools/figures/phase.sh).
#   usage: sh tools/jam_numbers.sh results/paper
# One row per f, each density the first of the grid's from which the
# fraction of time jammed stays on that side at every larger density:
#   rho_05    where it is at least 0.05 from then on: jams start to matter
#   rho_half  where it crosses 1/2, by linear interpolation between that
#             first density at or above 1/2 and the one before it
#   rho_95    where it is above 0.95 from then on: nearly always jammed
#   width     rho_95 - rho_05, the coexistence region's extent
#   err_max   the largest jam_fraction_err of the f, and at which density
#   rho_c     the saddle-node density N_c(f) / 2L ("-" without phase_saddle.csv)
# Then the grid: densities, replicas and each replica's window.
set -eu
R=${1:?usage: sh tools/jam_numbers.sh results/<scale>}
J=$R/jam_fraction.csv
[ -r "$J" ] || { echo "jam_numbers: no $J" >&2; exit 1; }
S=$R/phase_saddle.csv
[ -r "$S" ] || S=/dev/null
awk -F, '
    FNR == 1 { for (i = 1; i <= NF; i++) col[FILENAME, $i] = i; next }
    FILENAME !~ /jam_fraction/ { rc[$1 + 0] = $4; next }
    {
        f = $(col[FILENAME, "f"]) + 0
        if (!(f in nr)) fs[++nf] = f
        k = ++nr[f]
        rho[f, k] = $(col[FILENAME, "rho"]) + 0
        jam[f, k] = $(col[FILENAME, "jam_fraction"]) + 0
        err[f, k] = $(col[FILENAME, "jam_fraction_err"]) + 0
        reps = $(col[FILENAME, "replicas"]); mcs = $(col[FILENAME, "mcs"])
        burn = $(col[FILENAME, "burn"]); L = $(col[FILENAME, "L"])
    }
    # from(f, x, strict): the first index from which every jam fraction of f
    # is at least x (above x when strict); nr[f] + 1 when the last is not.
    function from(f, x, strict,    k) {
        k = nr[f] + 1
        while (k > 1 && (jam[f, k - 1] > x || (!strict && jam[f, k - 1] == x))) k--
        return k
    }
    function at(f, k) { return k <= nr[f] ? sprintf("%.3f", rho[f, k]) : "none" }
    END {
        if (nf == 0) { print "jam_numbers: no rows" >"/dev/stderr"; exit 1 }
        printf "%-5s %-7s %-8s %-7s %-7s %-16s %s\n", "f", "rho_05", "rho_half", "rho_95",
               "width", "err_max", "rho_c"
        for (i = 1; i <= nf; i++) {
            f = fs[i]; n = nr[f]
            a = from(f, 0.05, 0); h = from(f, 0.5, 0); b = from(f, 0.95, 1)
            if (h > n) hs = "none"
            else if (h == 1) hs = "<" at(f, 1)
            else {
                t = (0.5 - jam[f, h - 1]) / (jam[f, h] - jam[f, h - 1])
                hs = sprintf("%.4f", rho[f, h - 1] + t * (rho[f, h] - rho[f, h - 1]))
            }
            w = a <= n && b <= n ? sprintf("%.3f", rho[f, b] - rho[f, a]) : "-"
            m = 1
            for (k = 2; k <= n; k++) if (err[f, k] > err[f, m]) m = k
            c = (f in rc) && rc[f] != "" ? sprintf("%.4f", rc[f]) : "-"
            printf "%-5s %-7s %-8s %-7s %-7s %-16s %s\n", f, at(f, a), hs, at(f, b), w,
                   sprintf("%.3f at %.3f", err[f, m], rho[f, m]), c
        }
        printf "grid: %d densities %.3f to %.3f at each f, L = %d, %d replicas of %d MCS after %d\n",
               nr[fs[1]], rho[fs[1], 1], rho[fs[1], nr[fs[1]]], L, reps, mcs, burn
    }' "$J" "$S"
