#!/bin/sh
# paper_numbers.sh - the numbers docs/results.md quotes, with their error
# bars, from a scale's CSVs (results/<scale>/sweep.csv and leaving.csv, made
# by tools/figures.sh with --replicas or --batches so they carry *_err), and
# leaving_fit.csv (antjam leaving --fit).
#   usage: sh tools/paper_numbers.sh results/paper
# Prints markdown: J / rho per f around the breaks, where each f leaves its
# linear law, the f = 0 / f = 0.3 crossover, S at low density and its jump,
# Fig. 6's fits against the paper's b and A, and the f = 1 / f = 0 time-scale
# ratios against Q / q. Definitions (so the numbers can be checked):
# - v0(f): the mean of J / rho over rho <= 0.05 (each density alike), the slope of
#   the linear law; a point is "on the law" while J / rho is within 3
#   standard errors (its own and v0's, combined) of v0 or above 0.9 v0.
#   The break is the first rho that is neither.
# - the crossover: the first rho at which J(f = 0.3) > J(f = 0) by more than
#   3 combined standard errors.
# - S's jump: the first rho at which S exceeds 10.
set -eu
D=${1:?usage: $0 results/<scale>}
S=$D/sweep.csv
LV=$D/leaving.csv
LF=$D/leaving_fit.csv
[ -r "$S" ] || { echo "paper_numbers: no $S" >&2; exit 1; }

# col NAME FILE: the column number of NAME in FILE's header.
col() { head -n 1 "$2" | tr ',' '\n' | grep -nx "$1" | cut -d: -f1; }
cr=$(col rho "$S") cf=$(col f "$S") cj=$(col J "$S") cs=$(col S "$S")
cje=$(col J_err "$S") cse=$(col S_err "$S") cq=$(col Q "$S") cql=$(col q "$S")
[ -n "$cje" ] || { echo "paper_numbers: $S has no J_err column (run with --replicas)" >&2; exit 1; }

awk -F, -v cr="$cr" -v cf="$cf" -v cj="$cj" -v cs="$cs" -v cje="$cje" -v cse="$cse" \
    -v cq="$cq" -v cql="$cql" '
# x +- e with at least d decimals, and enough for two significant digits of e.
function pm(x, e, d,    k) {
    if (e > 0) { k = int(-log(e) / log(10)) + 2; if (k > d) d = (k > 8 ? 8 : k) }
    return sprintf("%." d "f +- %." d "f", x, e)
}
# A section title, then a markdown table head of the |-separated columns.
function table(title, cols,    n, c, sep, i) {
    n = split(cols, c, "|"); sep = "|"
    for (i = 1; i <= n; i++) sep = sep "---|"
    print "### " title; print ""; print "| " cols " |"; print sep
}
NR == 1 { next }
{
    f = $cf; r = $cr + 0
    if (!(f in seen)) { seen[f] = 1; fs[++nf] = f }
    key = f SUBSEP r
    rho[f, ++n[f]] = r; J[key] = $cj; Je[key] = $cje; Sv[key] = $cs; Se[key] = $cse
    Q = $cq; q = $cql
}
END {
    # v0 per f: the plain mean of J / rho over rho <= 0.05 (J / rho drifts
    # with rho there, so a mean weighted by the noisy errors of 4 replicas
    # would be a different average in every run).
    for (i = 1; i <= nf; i++) {
        f = fs[i]; m = 0; sx = 0; se2 = 0
        for (k = 1; k <= n[f]; k++) {
            r = rho[f, k]; if (r > 0.05 + 1e-9) continue
            e = Je[f, r] / r
            m++; sx += J[f, r] / r; se2 += e * e
        }
        v0[f] = sx / m; v0e[f] = sqrt(se2) / m
    }
    table("The linear law and where J leaves it", "f | v0 = J / rho for rho <= 0.05 | last rho on the law | J / rho there | first rho off it | J / rho there")
    for (i = 1; i <= nf; i++) {
        f = fs[i]; last = ""; brk = ""
        for (k = 1; k <= n[f]; k++) {
            r = rho[f, k]; x = J[f, r] / r; e = Je[f, r] / r
            on = (x > 0.9 * v0[f]) || (abs(x - v0[f]) <= 3 * sqrt(e * e + v0e[f] * v0e[f]))
            if (on && brk == "") last = r
            else if (!on && brk == "") brk = r
        }
        printf "| %s | %s | %s | %s | %s | %s |\n", f, pm(v0[f], v0e[f], 4), last,
            (last == "" ? "-" : pm(J[f, last] / last, Je[f, last] / last, 4)),
            (brk == "" ? "none" : brk), (brk == "" ? "-" : pm(J[f, brk] / brk, Je[f, brk] / brk, 4))
    }
    print ""
    print "### J / rho near the breaks (mean +- standard error of the replicas)"
    print ""
    line = "| rho |"; sep = "|---|"
    for (i = 1; i <= nf; i++) { line = line " f = " fs[i] " |"; sep = sep "---|" }
    print line; print sep
    for (k = 1; k <= n[fs[1]]; k++) {
        r = rho[fs[1], k]; if (r < 0.05 - 1e-9 || r > 0.16 + 1e-9) continue
        line = "| " r " |"
        for (i = 1; i <= nf; i++) { f = fs[i]; line = line " " pm(J[f, r] / r, Je[f, r] / r, 4) " |" }
        print line
    }
    print ""
    if (("0" in seen) && ("0.3" in seen)) {
        print "### The crossover of the f = 0 and f = 0.3 curves"
        print ""
        cross = ""
        for (k = 1; k <= n["0"]; k++) {
            r = rho["0", k]
            if (!(("0.3", r) in J)) continue
            d = J["0.3", r] - J["0", r]; e = sqrt(Je["0.3", r] ^ 2 + Je["0", r] ^ 2)
            if (d > 3 * e) { cross = r; break }
            prev = r
        }
        if (cross == "") print "J(f = 0.3) never exceeds J(f = 0) by 3 standard errors."
        else printf "First rho with J(f = 0.3) > J(f = 0) by more than 3 standard errors: %s (J = %s against %s; z = %.1f). At %s: J = %s (f = 0.3) against %s (f = 0).\n",
            cross, pm(J["0.3", cross], Je["0.3", cross], 5), pm(J["0", cross], Je["0", cross], 5),
            (J["0.3", cross] - J["0", cross]) / sqrt(Je["0.3", cross] ^ 2 + Je["0", cross] ^ 2),
            prev, pm(J["0.3", prev], Je["0.3", prev], 5), pm(J["0", prev], Je["0", prev], 5)
        print ""
    }
    table("S at low density and its jump", "f | S at rho = 0.01 | 0.02 | 0.05 | first rho with S > 10 | S there | S at the rho before")
    for (i = 1; i <= nf; i++) {
        f = fs[i]; jr = ""; pr = ""
        for (k = 1; k <= n[f]; k++) { r = rho[f, k]; if (Sv[f, r] > 10) { jr = r; break } pr = r }
        printf "| %s | %s | %s | %s | %s | %s | %s |\n", f, pm(Sv[f, 0.01], Se[f, 0.01], 2),
            pm(Sv[f, 0.02], Se[f, 0.02], 2), pm(Sv[f, 0.05], Se[f, 0.05], 2),
            (jr == "" ? "none" : jr), (jr == "" ? "-" : pm(Sv[f, jr], Se[f, jr], 1)),
            (pr == "" ? "-" : pm(Sv[f, pr], Se[f, pr], 2))
    }
    print ""
    if (("0" in seen) && ("1" in seen)) {
        rt = v0["0"] / v0["1"]
        rte = rt * sqrt((v0e["0"] / v0["0"]) ^ 2 + (v0e["1"] / v0["1"]) ^ 2)
        printf "Free-flow speed ratio v0(f = 0) / v0(f = 1) = %s; Q / q = %.4f.\n\n", pm(rt, rte, 4), Q / q
    }
}
function abs(x) { return x < 0 ? -x : x }' "$S"

[ -r "$LV" ] || exit 0
# Fig. 6's fits: the fit file of antjam leaving --fit (or --refit), by its
# column names (antjam leaving --help), over its n_bar_min.
if [ -r "$LF" ]; then
cb=$(col b "$LF") cbe=$(col b_err "$LF") cA=$(col A "$LF") cAe=$(col A_err "$LF")
cc=$(col chi2_dof "$LF") cp=$(col points "$LF") cAp=$(col A_paper "$LF")
cm=$(col n_bar_min "$LF") cff=$(col f "$LF")
echo "### Fig. 6: T_leaving = A n^b, fitted over n_bar > $(awk -F, -v c="$cm" 'NR == 2 { print $c }' "$LF")"
echo ""
echo "| f | b | (b - 1.85) / se | A | A (paper) | A / A (paper) | chi2/dof | points |"
echo "|---|---|---|---|---|---|---|---|"
awk -F, -v cf="$cff" -v cb="$cb" -v cbe="$cbe" -v cA="$cA" -v cAe="$cAe" -v cc="$cc" \
    -v cp="$cp" -v cAp="$cAp" '
NR == 1 { next }
{
    f = $cf; b = $cb; be = $cbe; A = $cA; Ae = $cAe; c = $cc; np = $cp; Ap = $cAp
    if (b == "") { printf "| %s | no fit | | | | | | |\n", f; next }
    if (be == "") { printf "| %s | %s (no error) | | %s | %s | | | %s |\n", f, b, A, Ap, np; next }
    Af[f] = A; Aef[f] = Ae
    printf "| %s | %.3f +- %.3f | %.1f | %.4f +- %.4f | %.4f | %.2f +- %.2f | %s | %s |\n",
        f, b, be, (b - 1.85) / be, A, Ae, Ap, A / Ap, Ae / Ap, (c == "" ? "-" : sprintf("%.3g", c)), np
}
END {
    if (("0" in Af) && ("1" in Af) && Aef["0"] > 0) {
        r = Af["1"] / Af["0"]; e = r * sqrt((Aef["1"] / Af["1"]) ^ 2 + (Aef["0"] / Af["0"]) ^ 2)
        printf "\nA(f = 1) / A(f = 0) = %.2f +- %.2f (the paper: Q / q, the two time scales).\n", r, e
    }
}' "$LF"
else
    echo "paper_numbers: no $LF (antjam leaving --refit $LV --fit $LF makes it)" >&2
fi
# The two time scales point by point: T_leaving(f = 1) / T_leaving(f = 0) at
# each N both ran with n_bar > 10, and their error-weighted mean in ln.
cn=$(col N "$LV") cfl=$(col f "$LV") cnb=$(col n_bar "$LV") ct=$(col T_leaving "$LV")
cte=$(col T_leaving_err "$LV")
[ -n "$cte" ] || exit 0
awk -F, -v cn="$cn" -v cf="$cfl" -v cnb="$cnb" -v ct="$ct" -v cte="$cte" '
NR == 1 || /^#/ { next }
$cnb > 10 && $ct > 0 && $cte > 0 { T[$cf, $cn] = $ct; Te[$cf, $cn] = $cte; Ns[$cn] = 1 }
END {
    sw = 0; swx = 0; m = 0
    for (N in Ns) {
        if (!(("0", N) in T) || !(("1", N) in T)) continue
        x = log(T["1", N] / T["0", N])
        e2 = (Te["1", N] / T["1", N]) ^ 2 + (Te["0", N] / T["0", N]) ^ 2
        sw += 1 / e2; swx += x / e2; m++
        chi[m] = x; w[m] = 1 / e2
    }
    if (!m) exit
    mean = swx / sw; c2 = 0
    for (i = 1; i <= m; i++) c2 += w[i] * (chi[i] - mean) ^ 2
    printf "T_leaving(f = 1) / T_leaving(f = 0) at equal N (%d values of N with n_bar > 10): %.3f +- %.3f (weighted mean in ln; chi2/dof %.2f).\n",
        m, exp(mean), exp(mean) * sqrt(1 / sw), (m > 1 ? c2 / (m - 1) : 0)
}' "$LV"

# The fit again from the rows over n_bar > nmin for several nmin, by the
# formulas of cli/fit.c's fit_power_weighted (weights 1 / (T_err / T)^2 in
# ln T; errors multiplied by sqrt(chi2/dof) when it is above 1). nmin = 20
# repeats antjam leaving's fit file (--fit-min 20, its default), a check of
# both.
echo ""
echo "### Fig. 6 refitted over n_bar > nmin (the same weighted fit)"
echo ""
echo "| nmin | f | b | (b - 1.85) / se | A | chi2/dof | points |"
echo "|---|---|---|---|---|---|---|"
for nmin in 10 20 30; do
    awk -F, -v nmin="$nmin" -v cnb="$cnb" -v ct="$ct" -v cte="$cte" -v cf="$cfl" '
    NR == 1 || /^#/ { next }
    $cnb > nmin && $ct > 0 && $cte > 0 {
        f = $cf; if (!(f in W)) fs[++nf] = f
        x = log($cnb); y = log($ct); s = $cte / $ct; w = 1 / (s * s)
        W[f] += w; Sx[f] += w * x; Sy[f] += w * y; m[f]++
        X[f, m[f]] = x; Y[f, m[f]] = y; Wt[f, m[f]] = w
    }
    END {
        for (k = 1; k <= nf; k++) {
            f = fs[k]; if (m[f] < 3) continue
            xb = Sx[f] / W[f]; yb = Sy[f] / W[f]; suu = 0; suv = 0
            for (i = 1; i <= m[f]; i++) {
                suu += Wt[f, i] * (X[f, i] - xb) ^ 2; suv += Wt[f, i] * (X[f, i] - xb) * (Y[f, i] - yb)
            }
            b = suv / suu; a = yb - b * xb; c2 = 0
            for (i = 1; i <= m[f]; i++) c2 += Wt[f, i] * (Y[f, i] - a - b * X[f, i]) ^ 2
            dof = c2 / (m[f] - 2); se = sqrt(1 / suu) * (dof > 1 ? sqrt(dof) : 1)
            sa = sqrt(1 / W[f] + xb * xb / suu) * (dof > 1 ? sqrt(dof) : 1)
            printf "| %s | %s | %.3f +- %.3f | %.1f | %.4f +- %.4f | %.2f | %d |\n",
                nmin, f, b, se, (b - 1.85) / se, exp(a), exp(a) * sa, dof, m[f]
        }
    }' "$LV"
done
