#!/bin/sh
# phase_numbers.sh - the numbers docs/results.md quotes of the (rho, f) plane
# (Fig. 11), from results/<scale>/phase.csv and phase_saddle.csv
# (tools/figures/phase.sh).
#   usage: sh tools/phase_numbers.sh results/paper
# One row per f of the plane:
#   J/rho     at rho = 0.01, 0.03, 0.05, 0.07 (the first +- its standard
#             error, when the CSV has J_err): constant on the linear law of
#             free flow
#   rho_Jmax  the density of the largest J
#   J_half    the least density from which J / rho is below half its value
#             at 0.01 at every larger density of the plane: where the flux
#             collapses
#   jam_01    the fraction of time jammed at rho = 0.01
#   dip       the least fraction of time jammed below the onset, and where
#   onset     the least density from which the fraction of time jammed is
#             at least 1/2 at every larger density of the plane
#   rho_c     the saddle-node density N_c(f) / 2L of the reduced model, and
#             onset / rho_c
# Then, over the whole plane, the points mostly free (fraction jammed below
# 0.05), mostly jammed (above 0.95) and between, and the largest error of
# the fraction jammed (with --replicas) and where.
set -eu
R=${1:-results/paper}
awk -F, '
    FNR == 1 { for (i = 1; i <= NF; i++) col[FILENAME, $i] = i; next }
    FILENAME ~ /phase_saddle/ { rc[$1 + 0] = $4; next }
    {
        f = $4 + 0; r = sprintf("%.2f", $3); J = $(col[FILENAME, "J"])
        jc = col[FILENAME, "jam_fraction"]; ec = col[FILENAME, "jam_fraction_err"]
        Je = col[FILENAME, "J_err"]
        if (!(f in seen)) { seen[f] = 1; fs[++nf] = f }
        nr[f]++; rho[f, nr[f]] = r; j[f, nr[f]] = J; jam[f, nr[f]] = $jc
        jerr[f, nr[f]] = Je ? $Je : ""
        if ($jc < 0.05) free++; else if ($jc > 0.95) jammed++; else mixed++
        if (ec && $ec != "" && $ec + 0 > maxe) { maxe = $ec + 0; at = "f = " $4 ", rho = " r }
    }
    END {
        printf "%-6s %-16s %-6s %-6s %-6s %-8s %-6s %-6s %-13s %-6s %s\n", "f", "J/rho 0.01",
               "0.03", "0.05", "0.07", "rho_Jmax", "J_half", "jam_01", "dip", "onset", "rho_c"
        for (k = 1; k <= nf; k++) {
            f = fs[k]; n = nr[f]
            v1 = j[f, 1] / rho[f, 1]
            v1s = sprintf("%.4f", v1)
            if (jerr[f, 1] != "") v1s = v1s sprintf(" +- %.4f", jerr[f, 1] / rho[f, 1])
            split("", ar)
            for (i = 1; i <= n; i++) ar[rho[f, i]] = sprintf("%.4f", j[f, i] / rho[f, i])
            im = 1
            for (i = 2; i <= n; i++) if (j[f, i] > j[f, im]) im = i
            h = n + 1
            while (h > 1 && j[f, h - 1] / rho[f, h - 1] < v1 / 2) h--
            on = n + 1
            while (on > 1 && jam[f, on - 1] >= 0.5) on--
            dip = 2; dr = ""
            for (i = 1; i < on; i++) if (jam[f, i] < dip) { dip = jam[f, i]; dr = rho[f, i] }
            o = on <= n ? rho[f, on] : "none"
            c = (f in rc) && rc[f] != "" ? sprintf("%.4f", rc[f]) : "none"
            printf "%-6s %-16s %-6s %-6s %-6s %-8s %-6s %-6s %-13s %-6s %s\n", f, v1s, ar["0.03"],
                   ar["0.05"], ar["0.07"], rho[f, im], h <= n ? rho[f, h] : "none",
                   sprintf("%.4f", jam[f, 1]), dr == "" ? "-" : sprintf("%.3f at %s", dip, dr), o,
                   c (o != "none" && c != "none" ? sprintf(" (onset %.2f of it)", o / c) : "")
        }
        printf "plane: %d points, %d mostly free (< 0.05 of the time jammed), %d mostly jammed" \
               " (> 0.95), %d between\n", free + jammed + mixed, free, jammed, mixed
        if (maxe > 0) printf "largest jam_fraction_err %.4f, at %s\n", maxe, at
    }' "$R/phase.csv" "$R/phase_saddle.csv"
