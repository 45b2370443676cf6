#!/bin/sh
# lifetimes_table.sh - the numbers docs/results.md quotes on the reduced
# model's dynamics, from a scale's Figs. 9-10 data (results/<scale>/
# lifetimes.csv, mfpt.csv and drift/, made by tools/figures.sh).
#   usage: sh tools/lifetimes_table.sh results/paper [path-to-antjam]
# Prints markdown:
# - per f and N, T_free and T_jam of the SCA (mean +- standard error, the
#   spells counted, and their coefficient of variation sd / mean, 1 for the
#   exponential lengths of memoryless flips) beside the mean first-passage times of three reduced
#   models (mfpt.csv: paper, drift = D_hat(n) and Gamma_hat(n), drift_const
#   = D_hat(n) and Gamma_hat one constant) and each model's ratio to the SCA;
# - T(f = 1) / T(f = 0) at each N that both have, against Q / q (the
#   paper: f = 1 is f = 0 slowed by Q / q), with its standard error;
# - per point, Gamma_hat as one constant (drift's Gamma_pooled +- its error);
# - at the lag-scan point, Gamma_pooled and the drift model's T_free, T_jam
#   for each lag (antjam mfpt --drift-table on each lag's table), so that the
#   lag's effect can be read off.
set -eu
D=${1:?usage: $0 results/<scale> [antjam]}
AJ=${2:-build/host/antjam}
for f in lifetimes.csv mfpt.csv; do
    [ -r "$D/$f" ] || { echo "lifetimes_table: no $D/$f (make figures)" >&2; exit 1; }
done

# x +- e with two significant digits of e (both in the same format).
awk -F, '
function sig(x) { return (x == "") ? "-" : (x >= 1e5 || x < 1) ? sprintf("%.3g", x) : sprintf("%.0f", x) }
function pm(x, e) { return (x == "") ? "- (no spell)" : sig(x) ((e == "") ? "" : " +- " sig(e)) }
function cv(x, e, c) { return (x == "" || e == "" || x == 0) ? "-" : sprintf("%.2f", e * sqrt(c) / x) }
function ratio(m, s) { return (s == "" || s == 0 || m == "") ? "-" : sprintf("%.2g", m / s) }
FNR == 1 { file++; next }
file == 1 {   # mfpt.csv: model,f,N,Gamma,T_free,T_free_err,T_jam,T_jam_err,jam_fraction
    tf[$1, $2, $3] = $5; tj[$1, $2, $3] = $7; next
}
{             # lifetimes.csv: 2 N, 4 f, 15-21 T_free .. jam_fraction
    k = ++n; F[k] = $4; N[k] = $2
    sf[k] = $15; sfe[k] = $16; sj[k] = $17; sje[k] = $18; cf[k] = $19; cj[k] = $20; jf[k] = $21
}
END {
    split("paper drift drift_const", M, " ")
    for (s = 1; s <= 2; s++) {
        print "### T_" (s == 1 ? "free" : "jam") " (MCS): SCA against the reduced models"
        print ""
        print "| f | N | SCA | spells | sd / mean | paper | ratio | D_hat, Gamma_hat(n) | ratio | D_hat, Gamma_hat const | ratio |"
        print "|---|---|---|---|---|---|---|---|---|---|---|"
        for (k = 1; k <= n; k++) {
            x = (s == 1) ? sf[k] : sj[k]; e = (s == 1) ? sfe[k] : sje[k]
            c = (s == 1) ? cf[k] : cj[k]
            line = "| " F[k] " | " N[k] " | " pm(x, e) " | " c " | " cv(x, e, c)
            for (m = 1; m <= 3; m++) {
                t = (s == 1) ? tf[M[m], F[k], N[k]] : tj[M[m], F[k], N[k]]
                line = line " | " sig(t) " | " ratio(t, x)
            }
            print line " |"
        }
        print ""
    }
}' "$D/mfpt.csv" "$D/lifetimes.csv"

# f = 1 against f = 0 at equal N: T(1) / T(0) +- its propagated error.
awk -F, 'NR == 1 { next }
{ k = $4 SUBSEP $2; tf[k] = $15; tfe[k] = $16; tj[k] = $17; tje[k] = $18; Qq = $5 / $6
  if ($4 == 0) n0[$2] = 1 }
function r(a, ae, b, be) { return (a == "" || b == "" || b == 0) ? "-" : \
    sprintf("%.2f +- %.2f", a / b, a / b * sqrt((ae / a) ^ 2 + (be / b) ^ 2)) }
END {
    printf "### f = 1 against f = 0 at equal N (Q / q = %.2f)\n\n", Qq
    print "| N | T_free(1) / T_free(0) | T_jam(1) / T_jam(0) |"
    print "|---|---|---|"
    for (N in n0) if ((1 SUBSEP N) in tf) list[++m] = N + 0
    for (i = 1; i <= m; i++) for (j = i + 1; j <= m; j++) if (list[j] < list[i]) { t = list[i]; list[i] = list[j]; list[j] = t }
    for (i = 1; i <= m; i++) {
        a = 1 SUBSEP list[i]; b = 0 SUBSEP list[i]
        printf "| %d | %s | %s |\n", list[i], r(tf[a], tfe[a], tf[b], tfe[b]), r(tj[a], tje[a], tj[b], tje[b])
    }
    print ""
}' "$D/lifetimes.csv"

# Gamma_hat as one constant, per point.
# field FILE NAME: a number or string of a drift record (antjam drift --record).
field() { sed -n "s/.*\"$2\":\([^,}]*\).*/\1/p" "$1"; }
echo "### Gamma_hat as one constant (drift's Gamma_pooled; the paper's Gamma is 0.245)"
echo ""
echo "| f | N | lag (MCS) | Gamma_hat | ratio to 0.245 |"
echo "|---|---|---|---|---|"
for j in "$D"/drift/f*_N*.json; do
    b=$(basename "$j" .json)
    f=${b#f}; f=${f%%_N*}; nn=${b#*_N}
    g=$(field "$j" Gamma_pooled); ge=$(field "$j" Gamma_pooled_err)
    echo "$f $nn $(field "$j" tau) $g $ge"
done | sort -k1,1g -k2,2n | awk '{ printf "| %s | %s | %s | %.3g +- %.2g | %.2g |\n", $1, $2, $3, $4, $5, $4 / 0.245 }'
echo ""

# The lag scan.
tp=$(ls "$D"/drift/tau*.json 2>/dev/null | head -n 1)
[ -n "$tp" ] || exit 0
N=$(field "$tp" N)
echo "### The lag: Gamma_hat and the drift model's times at one point (f = $(field "$tp" f), N = $N)"
echo ""
echo "Each lag's table is its own run (tau<k>.csv, and the point's own table for lag $(field "$D/drift/f$(field "$tp" f)_N$N.json" tau), $(field "$D/drift/f$(field "$tp" f)_N$N.json" mcs) MCS); the others' windows: $(field "$tp" mcs) MCS."
echo ""
echo "| lag (MCS) | Gamma_hat | T_free, D_hat and Gamma_hat(n) | T_jam |"
echo "|---|---|---|---|"
for j in "$D"/drift/tau*.json "$D/drift/f$(field "$tp" f)_N$N.json"; do
    t=$(field "$j" tau)
    "$AJ" mfpt --N "$N" --drift-table "${j%.json}.csv" |
        awk -F, -v t="$t" -v g="$(field "$j" Gamma_pooled)" \
            'NR == 2 { printf "%s | %.3g | %.3g | %.3g\n", t, g, $5, $7 }'
done | sort -t'|' -k1,1n | sed 's/^/| /; s/$/ |/'
