#!/bin/sh
# figures.sh - the paper's Figs. 3-8 (and 8b), and Figs. 9-10 (the reduced
# model's first-passage times against the SCA's lifetimes, and the drift and
# noise of n measured), and Fig. 11 (the (rho, f) plane), from the antjam
# CLI: CSV under results/<scale>/, then gnuplot into docs/figures/<scale>/*.png,
# *.svg and *.pdf (one style: tools/figures/common.gp).
#   usage: sh tools/figures.sh quick|paper [path-to-antjam]   (make figures [SCALE=paper])
#   JOBS=2 processes for the sweeps; PLOTS_ONLY=1 to redraw from existing CSVs;
#   ESTIMATE_ONLY=1 to print the expected wall time and stop.
# Every seed, grid, window and engine comes from tools/figures/params.sh.
# Figs. 3, 4 and 6 draw error bars when their CSV has error columns (sweep
# and leaving run with --replicas or --batches), plain points when not.
# Before the runs it prints their expected wall time, from a short
# calibration run of each phase (about 1/30 of quick's work, 1/2000 of
# paper's) scaled by the work of the real one.
set -eu

SCALE=${1:-quick}
AJ=${2:-build/host/antjam}
JOBS=${JOBS:-2}
. tools/figures/params.sh

R=results/$SCALE
D=docs/figures/$SCALE
G=tools/figures
mkdir -p "$R" "$D"
. tools/figures/lifetimes.sh
. tools/figures/phase.sh
. tools/stamp.sh
t0=$(date +%s)
# Each step's start, as "seconds label", for timing.md (the end of the file).
STEPS=$(mktemp)
step() {
    echo "figures: $1 ($(($(date +%s) - t0)) s)" >&2
    echo "$(date +%s) $1" >>"$STEPS"
}

# --- the calibration: each phase on a small share of its work, timed --------
# The CPU time (user + system) of each calibration command and its workers,
# scaled by the real run's work and divided among the JOBS processes: the
# wall time on JOBS otherwise idle cores. (Wall clocks of short runs on a
# shared machine vary too much; the calibration's own wall time is printed
# beside it.)
TIMES=$(mktemp)
trap 'rm -f "$TIMES" "$STEPS"' EXIT
now_ms() { date +%s%3N; }
# cpu_ms: the CPU milliseconds of this shell's finished children so far, from
# the second line of `times` (run here, not in a subshell, whose children
# are not these), into $ms.
cpu_ms() {
    times >"$TIMES"
    ms=$(awk 'NR == 2 { split($1, u, /[ms]/); split($2, s, /[ms]/)
                        printf "%d\n", (u[1] * 60 + u[2] + s[1] * 60 + s[2]) * 1000 }' "$TIMES")
}
# timed CMD...: run CMD CAL_REPEAT times with its output dropped; the least
# CPU milliseconds of one run in $cpu (the others lost some to other work).
timed() {
    cpu=
    for rep in $(seq "$CAL_REPEAT"); do
        cpu_ms
        c=$ms
        "$@" >/dev/null
        cpu_ms
        if [ -z "$cpu" ] || [ $((ms - c)) -lt "$cpu" ]; then cpu=$((ms - c)); fi
    done
}
# The densities of a:b:step, and every CAL_RHO_EVERY-th of them.
rho_count() { echo "$1" | awk -F: '{ print int(($2 - $1) / $3 + 1e-9) + 1 }'; }
# The replicas of each sweep point (--replicas R in SWEEP_ERRORS), for the
# estimate: R times the work of one run.
REPLICAS=$(echo "${SWEEP_ERRORS:-}" | awk '{ for (i = 1; i < NF; i++) if ($i == "--replicas") r = $(i + 1) }
                                           END { print r ? r : 1 }')
CAL_RHO=$(echo "$RHO" | awk -F: -v k="$CAL_RHO_EVERY" '{ printf "%s:%s:%.9g", $1, $2, $3 * k }')
NR_FULL=$(rho_count "$RHO")
NR_CAL=$(rho_count "$CAL_RHO")
# est MS NUM DEN [K]: MS milliseconds scaled by NUM / DEN and shared by K
# processes (default 1), in whole seconds.
est() { awk -v t="$1" -v a="$2" -v b="$3" -v k="${4:-1}" 'BEGIN { printf "%.0f", t / 1000 * a / b / k }'; }
mmss() { printf '%dm%02ds' $(($1 / 60)) $(($1 % 60)); }

# ms_plan POINTS REPLICAS: how a multispin sweep of POINTS points with
# REPLICAS replicas runs in JOBS processes, as antjam sweep decides it
# (sweep --help): items of a lane's points (ms_lane, from the help), each
# replica a lane of its own, in words of ms_bits bits (the narrowest this
# CPU runs that holds the replicas of a process, else the widest), ms_wpi
# words an item; ms_rounds word-runs one after another in the busiest
# process.
ms_plan() {
    ms_lane=$("$AJ" sweep --help | sed -n 's/.*lanes of up to \([0-9][0-9]*\) points.*/\1/p')
    ms_items=$((($1 + ms_lane - 1) / ms_lane))
    ms_per=1
    [ "$ms_items" -lt "$JOBS" ] && ms_per=$((JOBS / ms_items))
    ms_want=$((($2 + ms_per - 1) / ms_per))
    ms_bits=
    for b in 64 128 256 512; do
        "$AJ" sweep --engine multispin --word-bits "$b" --L 10 --N 4 --mcs 1 >/dev/null 2>&1 || continue
        ms_bits=$b
        [ $((b / 64)) -ge "$ms_want" ] && break
    done
    ms_lanes=$((ms_bits / 64))
    [ "$ms_lanes" -ge 1 ] || ms_lanes=1
    ms_wpi=$((($2 + ms_lanes - 1) / ms_lanes))
    ms_rounds=$(((ms_items * ms_wpi + JOBS - 1) / JOBS))
}

calibrate() {
    w0=$(now_ms)
    nf=$(echo "$F_LIST" | awk -F, '{ print NF }')
    if [ "$SWEEP_ENGINE" = multispin ]; then
        # The word-runs of the real sweep, timed at its width: the
        # calibration grid's items with the same replicas, in one process.
        ms_plan $((NR_FULL * nf)) "$REPLICAS"
        r_full=$ms_rounds b_full=$ms_bits wpi=$ms_wpi
        ms_plan $((NR_CAL * nf)) "$REPLICAS"
        # shellcheck disable=SC2086
        timed "$AJ" sweep --rho "$CAL_RHO" --f "$F_LIST" --L "$L" --mcs "$CAL_MCS" --burn "$CAL_BURN" \
            --seed "$SEED" --engine multispin --jobs 1 --word-bits "$b_full" ${SWEEP_ERRORS:-}
        e_sweep=$(est "$cpu" $((r_full * (SWEEP_BURN + SWEEP_MCS))) $((ms_items * wpi * (CAL_BURN + CAL_MCS))))
    else
        timed "$AJ" sweep --rho "$CAL_RHO" --f "$F_LIST" --L "$L" --mcs "$CAL_MCS" --burn "$CAL_BURN" \
            --seed "$SEED" --engine "$SWEEP_ENGINE" --jobs "$JOBS"
        e_sweep=$(est "$cpu" $((NR_FULL * (SWEEP_BURN + SWEEP_MCS) * REPLICAS)) $((NR_CAL * (CAL_BURN + CAL_MCS))) "$JOBS")
    fi
    timed "$AJ" diagram --rho "$DIAG_A_RHO" --f "$DIAG_F" --L "$L" --seed "$DIAG_A_SEED" \
        --mcs "$CAL_MCS" --every "$DIAG_A_EVERY" --engine "$DIAG_ENGINE" --out -
    e_diag=$(est "$cpu" $((DIAG_A_BURN + DIAG_A_MCS)) "$CAL_MCS")
    timed "$AJ" diagram --rho "$DIAG_B_RHO" --f "$DIAG_F" --L "$L" --seed "$DIAG_B_SEED" \
        --mcs "$CAL_MCS" --every "$DIAG_B_EVERY" --engine "$DIAG_ENGINE" --out -
    e=$(est "$cpu" $((DIAG_B_BURN + DIAG_B_MCS)) "$CAL_MCS")
    # The two diagrams run side by side.
    if [ "$JOBS" -lt 2 ]; then e_diag=$((e_diag + e)); elif [ "$e" -gt "$e_diag" ]; then e_diag=$e; fi
    timed "$AJ" leaving --N "$LEAVING_N" --f "$F_LIST" --mcs "$CAL_MCS" --seed "$SEED" \
        --engine "$ENGINE" --jobs "$JOBS"
    e_leaving=$(est "$cpu" "$LEAVING_MCS" "$CAL_MCS" "$JOBS")
    timed "$AJ" sweep --model langevin --rho "$CAL_RHO" --f "$F_LIST" --L "$L" --Gamma "$GAMMA" \
        --steps "$CAL_STEPS" --seed "$SEED" --jobs "$JOBS"
    e_langevin=$(est "$cpu" $((NR_FULL * LANGEVIN_STEPS)) $((NR_CAL * CAL_STEPS)) "$JOBS")
    timed "$AJ" sweep --model stationary --rho "$CAL_RHO" --f "$F_LIST" --L "$L" --Gamma "$GAMMA" \
        --jobs "$JOBS"
    e_langevin=$((e_langevin + $(est "$cpu" "$NR_FULL" "$NR_CAL" "$JOBS")))
    # Figs. 9-10: each group's lifetimes on its N list, scaled by its
    # lifetimes and drift MCS; the lag scan at the first group's rate.
    e_life=0 e_tau=
    for g in $LIFE_GROUPS; do
        timed "$AJ" lifetimes --N "$(group_field "$g" 2)" --f "$(group_field "$g" 1)" \
            --L "$LIFE_L" --mcs "$CAL_MCS" --seed "$SEED" --engine "$ENGINE_LIFE" --jobs "$JOBS"
        if [ -z "$e_tau" ]; then
            np=$(group_field "$g" 2 | awk -F, '{ print NF }')
            e_tau=$(est "$cpu" $(($(echo "$DRIFT_TAUS" | wc -w) * DRIFT_TAU_MCS)) \
                        $((np * CAL_MCS)) "$JOBS")
        fi
        e_life=$((e_life + $(est "$cpu" $(($(group_field "$g" 3) + $(group_field "$g" 4))) "$CAL_MCS" "$JOBS")))
    done
    e_life=$((e_life + e_tau))
    phase_calibrate
    total=$((e_sweep + e_diag + e_leaving + e_langevin + e_life + e_phase))
    estimate="figures: $SCALE scale, expected wall time $(mmss "$total") on $JOBS idle cores:"
    estimate="$estimate Figs. 3-4 $(mmss "$e_sweep") ($SWEEP_ENGINE engine), Fig. 5 $(mmss "$e_diag")"
    estimate="$estimate ($DIAG_ENGINE), Fig. 6 $(mmss "$e_leaving") ($ENGINE), Figs. 8-8b $(mmss "$e_langevin"),"
    estimate="$estimate Figs. 9-10 $(mmss "$e_life") ($ENGINE_LIFE), Fig. 11 $(mmss "$e_phase") ($PHASE_ENGINE);"
    estimate="$estimate from a calibration of $(est $(($(now_ms) - w0)) 1 1) s"
    echo "$estimate" >&2
}

# PLOTS_ONLY=1 redraws the plots from the CSVs already in results/<scale>/.
if [ "${PLOTS_ONLY:-0}" != 1 ]; then
echo "$(date +%s) calibration" >>"$STEPS"
calibrate
if [ "${ESTIMATE_ONLY:-0}" = 1 ]; then exit 0; fi
# The stamp of timing.md, taken before the runs: the tree as it was built.
stamp="commit $(stamp_commit), on $(stamp_machine) with JOBS=$JOBS at nice $(nice)"
load0=$(cut -d' ' -f1 /proc/loadavg 2>/dev/null || echo "?")
cpu_ms
cpu0=$ms

step "Figs. 3, 4: sweep, $SWEEP_MCS MCS per point, $SWEEP_ENGINE engine"
"$AJ" sweep --rho "$RHO" --f "$F_LIST" --L "$L" --mcs "$SWEEP_MCS" --burn "$SWEEP_BURN" \
    --seed "$SEED" --engine "$SWEEP_ENGINE" --jobs "$JOBS" $SWEEP_ERRORS >"$R/sweep.csv"

step "Fig. 5: diagrams, $DIAG_ENGINE engine"
"$AJ" diagram --rho "$DIAG_A_RHO" --f "$DIAG_F" --L "$L" --seed "$DIAG_A_SEED" \
    --burn "$DIAG_A_BURN" --mcs "$DIAG_A_MCS" --every "$DIAG_A_EVERY" --engine "$DIAG_ENGINE" \
    --out "$R/diagram_a.txt" &
pa=$!
"$AJ" diagram --rho "$DIAG_B_RHO" --f "$DIAG_F" --L "$L" --seed "$DIAG_B_SEED" \
    --burn "$DIAG_B_BURN" --mcs "$DIAG_B_MCS" --every "$DIAG_B_EVERY" --engine "$DIAG_ENGINE" \
    --out "$R/diagram_b.txt"
wait "$pa"

step "Fig. 6: leaving, $LEAVING_MCS MCS per point, $ENGINE engine"
"$AJ" leaving --N "$LEAVING_N" --f "$F_LIST" --mcs "$LEAVING_MCS" --seed "$SEED" \
    --engine "$ENGINE" --jobs "$JOBS" $LEAVING_ERRORS --fit "$R/leaving_fit.csv" >"$R/leaving.csv"

step "Fig. 7: fixed points"
for f in $FP_F; do
    "$AJ" fixed-points --N "$FP_N" --L "$L" --f "$f" >"$R/fixed_points_f$f.csv"
done

step "Figs. 8, 8b: Langevin, $LANGEVIN_STEPS steps per point, and the stationary answer"
"$AJ" sweep --model langevin --rho "$RHO" --f "$F_LIST" --L "$L" --Gamma "$GAMMA" \
    --steps "$LANGEVIN_STEPS" --seed "$SEED" --jobs "$JOBS" >"$R/langevin.csv"
"$AJ" sweep --model stationary --rho "$RHO" --f "$F_LIST" --L "$L" --Gamma "$GAMMA" \
    --jobs "$JOBS" >"$R/stationary.csv"

step "Figs. 9, 10: lifetimes and drift, $ENGINE_LIFE engine, L = $LIFE_L; mfpt"
life_main

step "Fig. 11: the (rho, f) plane, $PHASE_MCS MCS per point, $PHASE_ENGINE engine"
phase_main
fi

step "plots"
# Fig. 6's fits, from leaving_fit.csv (antjam leaving --fit; its columns
# found by name in the header), as gnuplot assignments b0=..;be0=..;A0=..
# for f = 0, 0.01, 0.3, 1 (be the standard error of b) and fitmin=.., the
# n_bar above which they were fitted. Only numbers are passed on; a value the
# file leaves empty (no fit, no error) stays undefined, NaN in fig6.gp. A
# leaving.csv without its fit file (one made before --fit) is refitted with
# antjam leaving --refit.
if [ -f "$R/leaving.csv" ] && [ ! -f "$R/leaving_fit.csv" ] && [ -x "$AJ" ]; then
    "$AJ" leaving --refit "$R/leaving.csv" --fit "$R/leaving_fit.csv"
fi
fits=
if [ -f "$R/leaving_fit.csv" ]; then
    fits=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        {
            f = $c["f"]
            k = (f == "0") ? 0 : (f == "0.01") ? 1 : (f == "0.3") ? 2 : (f == "1") ? 3 : -1
            if (k < 0 || k in seen) next
            seen[k] = 1
            num = "^[-+]?[0-9.]+([eE][-+]?[0-9]+)?$"
            if ($c["b"] ~ num) printf "b%d=%s;", k, $c["b"]
            if ($c["b_err"] ~ num) printf "be%d=%s;", k, $c["b_err"]
            if ($c["A"] ~ num) printf "A%d=%s;", k, $c["A"]
            if (!m && $c["n_bar_min"] ~ num) { printf "fitmin=%s;", $c["n_bar_min"]; m = 1 }
        }' "$R/leaving_fit.csv")
fi
# The anchor of Fig. 6's line of the paper's slope b = 1.85: the f = 0 row
# of leaving.csv whose n_bar is nearest 100 (in ln n), as an=..;aT=...
if [ -f "$R/leaving.csv" ]; then
    fits="$fits$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        $c["f"] == "0" && $c["T_leaving"] != "" && $c["n_bar"] > 0 {
            d = log($c["n_bar"] / 100); if (d < 0) d = -d
            if (!got || d < best) { best = d; n = $c["n_bar"]; t = $c["T_leaving"]; got = 1 }
        }
        END { if (got) printf "an=%s;aT=%s;", n, t }' "$R/leaving.csv")"
fi
# The error columns of sweep.csv (J_err, S_err: sweep --replicas or
# --batches) and leaving.csv (T_leaving_err), found by name in the header;
# 0 when the file has none, and the figure draws plain points.
errcol() {
    if [ -f "$1" ]; then
        awk -F, -v name="$2" 'NR == 1 { c = 0; for (i = 1; i <= NF; i++) if ($i == name) { c = i; break }
                                        print c; exit }' "$1"
    else
        echo 0
    fi
}
errcols="J_err_col=$(errcol "$R/sweep.csv" J_err); S_err_col=$(errcol "$R/sweep.csv" S_err);"
errcols="$errcols T_err_col=$(errcol "$R/leaving.csv" T_leaving_err);"
# Fig. 7's branches as separate line blocks (a blank line where N jumps):
# free-flow n = 0, and stable and unstable each split at n = 10, where alpha
# jumps, since a stable point below 10 and one above can share an N.
for f in $FP_F; do
    [ -f "$R/fixed_points_f$f.csv" ] || continue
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
# The data each figure reads: a figure with a file missing is skipped, with
# a note (at the paper scale, Figs. 9-10's runs may not have been made).
fig_data() {
    case $1 in
    fig3 | fig4) echo "$R/sweep.csv" ;;
    fig5) echo "$R/diagram_a.txt $R/diagram_b.txt" ;;
    fig6) echo "$R/leaving.csv $R/leaving_fit.csv" ;;
    fig7) for f in $FP_F; do echo "$R/fixed_points_f$f.csv"; done ;;
    fig8) echo "$R/langevin.csv" ;;
    fig8b) echo "$R/langevin.csv $R/stationary.csv" ;;
    fig9) echo "$R/lifetimes.csv $R/mfpt.csv" ;;
    fig9b) echo "$R/lifetimes_hist.csv"; fig10_files ;;
    fig10) fig10_files ;;
    fig11) echo "$R/phase.csv $R/phase_saddle.csv" ;;
    esac
}
missing() {
    for file in $(fig_data "$1"); do
        [ -f "$file" ] || { echo "$file"; return; }
    done
}
life_vars="Lsize=$LIFE_L;"
[ -n "$(missing fig10)" ] || life_vars=$(fig10_vars)
[ -n "$(missing fig11)" ] || life_vars="$life_vars $(fig11_vars)"
for fig in fig3 fig4 fig5 fig6 fig7 fig8 fig8b fig9 fig9b fig10 fig11; do
    miss=$(missing "$fig")
    if [ -n "$miss" ]; then
        echo "figures: $fig skipped: no $miss" >&2
        continue
    fi
    for term in png svg pdf; do
        gnuplot -e "R='$R'; OUT='$D/$fig.$term'; TERM='$term'; $fits $errcols \
            ea=$DIAG_A_EVERY; eb=$DIAG_B_EVERY; t0a=$DIAG_A_BURN; t0b=$DIAG_B_BURN; \
            ma=$DIAG_A_MCS; mb=$DIAG_B_MCS; ra='$DIAG_A_RHO'; rb='$DIAG_B_RHO'; \
            scale='$SCALE'; $life_vars" \
            "$G/common.gp" "$G/$fig.gp"
    done
    # cairo stamps a PDF with the time it was drawn: a fixed stamp of the same
    # length keeps the offsets, and a redraw gives the same bytes.
    perl -0777 -pi -e 's{/CreationDate \(D:\d{14}Z\)}{/CreationDate (D:20000101000000Z)}' "$D/$fig.pdf"
done
step "done: $R/*.csv, $D/*.png, $D/*.svg, $D/*.pdf"
# timing.md: the wall time of each step of this run, measured, beside the
# calibration's estimate; the CPU time of all the runs says how much of the
# JOBS cores they had (a shared machine gives them less).
if [ "${PLOTS_ONLY:-0}" != 1 ]; then
    cpu_ms
    {
        echo "# \`make figures SCALE=$SCALE\`: wall times"
        echo
        start=$(head -n 1 "$STEPS" | cut -d' ' -f1)
        echo "Made by tools/figures.sh at $stamp, from" \
             "$(date -u -d "@$start" '+%Y-%m-%d %H:%M UTC') to" \
             "$(date -u '+%Y-%m-%d %H:%M UTC'); the load average (1 min) was $load0 at the start" \
             "and $(cut -d' ' -f1 /proc/loadavg 2>/dev/null || echo "?") at the end."
        echo "The calibration's estimate, before the runs: ${estimate#figures: }."
        echo
        echo "| step | wall time |"
        echo "|---|---|"
        awk '
            function mmss(t) { return sprintf("%dm%02ds", int(t / 60), t % 60) }
            { t[NR] = $1; $1 = ""; sub(/^ /, ""); sub(/:.*/, ""); name[NR] = $0 }
            END { for (i = 1; i < NR; i++) printf "| %s | %s |\n", name[i], mmss(t[i + 1] - t[i])
                  printf "| all | %s |\n", mmss(t[NR] - t[1]) }' "$STEPS"
        echo
        awk -v c=$((ms - cpu0)) -v w=$(($(date +%s) - start)) -v j="$JOBS" \
            'BEGIN { printf "The runs took %dm%02ds of CPU time: %.0f%% of %d cores over the wall time.\n",
                     int(c / 60000), int(c / 1000) % 60, (w > 0 ? 100 * c / 1000 / w / j : 0), j }'
    } >"$R/timing.md"
    echo "figures: wall times in $R/timing.md" >&2
fi
