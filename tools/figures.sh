#!/bin/sh
# figures.sh - the paper's Figs. 3-8 (and 8b) from the antjam CLI: CSV under
# results/<scale>/, then gnuplot into docs/figures/<scale>/*.png and *.svg.
#   usage: sh tools/figures.sh quick|paper [path-to-antjam]   (make figures [SCALE=paper])
#   JOBS=2 processes for the sweeps; PLOTS_ONLY=1 to redraw from existing CSVs.
# Every seed, grid and window comes from tools/figures/params.sh.
set -eu

SCALE=${1:-quick}
AJ=${2:-build/host/antjam}
JOBS=${JOBS:-2}
. tools/figures/params.sh

R=results/$SCALE
D=docs/figures/$SCALE
G=tools/figures
mkdir -p "$R" "$D"
t0=$(date +%s)
step() { echo "figures: $1 ($(($(date +%s) - t0)) s)" >&2; }

# PLOTS_ONLY=1 redraws the plots from the CSVs already in results/<scale>/.
if [ "${PLOTS_ONLY:-0}" != 1 ]; then
step "Figs. 3, 4: sweep, $SWEEP_MCS MCS per point"
"$AJ" sweep --rho "$RHO" --f "$F_LIST" --L "$L" --mcs "$SWEEP_MCS" --burn "$SWEEP_BURN" \
    --seed "$SEED" --jobs "$JOBS" >"$R/sweep.csv"

step "Fig. 5: diagrams"
"$AJ" diagram --rho "$DIAG_A_RHO" --f "$DIAG_F" --L "$L" --seed "$DIAG_A_SEED" \
    --burn "$DIAG_A_BURN" --mcs "$DIAG_A_MCS" --every "$DIAG_A_EVERY" --out "$R/diagram_a.txt" &
pa=$!
"$AJ" diagram --rho "$DIAG_B_RHO" --f "$DIAG_F" --L "$L" --seed "$DIAG_B_SEED" \
    --burn "$DIAG_B_BURN" --mcs "$DIAG_B_MCS" --every "$DIAG_B_EVERY" --out "$R/diagram_b.txt"
wait "$pa"

step "Fig. 6: leaving, $LEAVING_MCS MCS per point"
"$AJ" leaving --N "$LEAVING_N" --f "$F_LIST" --mcs "$LEAVING_MCS" --seed "$SEED" \
    --jobs "$JOBS" >"$R/leaving.csv"

step "Fig. 7: fixed points"
for f in $FP_F; do
    "$AJ" fixed-points --N "$FP_N" --L "$L" --f "$f" >"$R/fixed_points_f$f.csv"
done

step "Figs. 8, 8b: Langevin, $LGV_STEPS steps per point, and the stationary answer"
"$AJ" sweep --model langevin --rho "$RHO" --f "$F_LIST" --L "$L" --Gamma "$GAMMA" \
    --steps "$LGV_STEPS" --seed "$SEED" --jobs "$JOBS" >"$R/langevin.csv"
"$AJ" sweep --model stationary --rho "$RHO" --f "$F_LIST" --L "$L" --Gamma "$GAMMA" \
    --jobs "$JOBS" >"$R/stationary.csv"

fi

step "plots"
# Fig. 6's fit lines, as gnuplot assignments b0=..;A0=.. (f = 0, 0.01, 0.3, 1).
fits=$(awk -F'[ =:;]+' '/^# fit f=/ {
        k = ($4 == "0") ? 0 : ($4 == "0.01") ? 1 : ($4 == "0.3") ? 2 : 3
        for (i = 5; i < NF; i++) {
            if ($i == "b" && !("b" k in seen)) { printf "b%d=%s;", k, $(i + 1); seen["b" k] = 1 }
            if ($i == "A" && !("A" k in seen)) { printf "A%d=%s;", k, $(i + 1); seen["A" k] = 1 }
        }
    }' "$R/leaving.csv")
# Fig. 7's branches as separate line blocks (a blank line where N jumps):
# free-flow n = 0, and stable and unstable each split at n = 10, where alpha
# jumps, since a stable point below 10 and one above can share an N.
for f in $FP_F; do
    for kind in stable-lo stable-hi unstable-lo unstable-hi free-flow; do
        awk -F, -v k="$kind" 'NR > 1 {
                b = $3
                if (b != "free-flow") b = b (($2 > 10) ? "-hi" : "-lo")
                if (b != k) next
                if (seen && $1 != last + 1) print ""
                print $1, $2; last = $1; seen = 1 }' \
            "$R/fixed_points_f$f.csv" >"$R/fixed_points_f${f}_$kind.dat"
    done
done
for fig in fig3 fig4 fig5 fig6 fig7 fig8 fig8b; do
    for term in png svg; do
        gnuplot -e "R='$R'; OUT='$D/$fig.$term'; TERM='$term'; $fits \
            ea=$DIAG_A_EVERY; eb=$DIAG_B_EVERY; t0a=$DIAG_A_BURN; t0b=$DIAG_B_BURN; \
            ra='$DIAG_A_RHO'; rb='$DIAG_B_RHO'; scale='$SCALE'" \
            "$G/common.gp" "$G/$fig.gp"
    done
done
step "done: $R/*.csv, $D/*.png, $D/*.svg"
