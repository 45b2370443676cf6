#!/bin/sh
# phase.sh - Fig. 11's data: the (rho, f) plane of the SCA, its flux J, mean
# cluster size S and fraction of time jammed at every density of PHASE_RHO
# and every f of PHASE_F, against the reduced model's saddle-node density
# N_c(f) / 2L. Sourced by tools/figures.sh (with $AJ, $R, $JOBS, $L, $SEED,
# the calibration's helpers and tools/figures/params.sh's PHASE_* set);
# writes results/<scale>/:
#   phase.csv          antjam sweep --jam-fraction at every point, PHASE_BURN
#                      MCS of burn-in and a window of PHASE_MCS on
#                      PHASE_ENGINE, with PHASE_ERRORS (antjam sweep --help
#                      gives the columns)
#   phase_saddle.csv   f,N_c,n_c,rho_c: antjam saddle-node at each f of
#                      PHASE_F (L = $L), rho_c = N_c / 2L; N_c, n_c and
#                      rho_c empty where the map has none

# phase_sweep RHO F MCS BURN [FLAGS...]: the sweep of the plane on RHO x F.
phase_sweep() {
    ph_rho=$1 ph_f=$2 ph_mcs=$3 ph_burn=$4
    shift 4
    "$AJ" sweep --rho "$ph_rho" --f "$ph_f" --L "$L" --mcs "$ph_mcs" --burn "$ph_burn" \
        --seed "$SEED" --engine "$PHASE_ENGINE" --jobs "$JOBS" --jam-fraction "$@"
}

# The saddle-node line: N_c=<x> n_c=<y> (or none) at each f.
phase_saddle() {
    echo "f,N_c,n_c,rho_c"
    for f in $(echo "$PHASE_F" | tr , ' '); do
        "$AJ" saddle-node --f "$f" --L "$L" |
            awk -v f="$f" -v L="$L" '{ split($1, a, "="); split($2, b, "=")
                if (a[2] == "none") print f ",,,"
                else printf "%s,%s,%s,%.9g\n", f, a[2], b[2], a[2] / (2 * L) }'
    done
}

phase_main() {
    # shellcheck disable=SC2086
    phase_sweep "$PHASE_RHO" "$PHASE_F" "$PHASE_MCS" "$PHASE_BURN" $PHASE_ERRORS >"$R/phase.csv"
    phase_saddle >"$R/phase_saddle.csv"
}

# phase_calibrate: the plane's expected wall time into e_phase (seconds),
# from the plane's sweep on every CAL_RHO_EVERY-th density and the paper's
# four f, CAL_BURN + CAL_MCS MCS, scaled by the work of the real one: its
# points (the scalar engines) or its multispin words, and its replicas.
phase_calibrate() {
    ph_cal_rho=$(echo "$PHASE_RHO" |
        awk -F: -v k="$CAL_RHO_EVERY" '{ printf "%s:%s:%.9g", $1, $2, $3 * k }')
    ph_np_full=$(($(rho_count "$PHASE_RHO") * $(echo "$PHASE_F" | awk -F, '{ print NF }')))
    ph_np_cal=$(($(rho_count "$ph_cal_rho") * $(echo "$F_LIST" | awk -F, '{ print NF }')))
    ph_reps=$(echo "${PHASE_ERRORS:-}" |
        awk '{ for (i = 1; i < NF; i++) if ($i == "--replicas") r = $(i + 1) }
             END { print r ? r : 1 }')
    if [ "$PHASE_ENGINE" = multispin ]; then
        # The real plane's word-runs (figures.sh's ms_plan), timed at its
        # width on the calibration grid in one process.
        ms_plan "$ph_np_full" "$ph_reps"
        ph_r_full=$ms_rounds ph_b_full=$ms_bits ph_wpi=$ms_wpi
        ms_plan "$ph_np_cal" "$ph_reps"
        ph_jobs=$JOBS
        JOBS=1
        # shellcheck disable=SC2086
        timed phase_sweep "$ph_cal_rho" "$F_LIST" "$CAL_MCS" "$CAL_BURN" \
            --word-bits "$ph_b_full" ${PHASE_ERRORS:-}
        JOBS=$ph_jobs
        e_phase=$(est "$cpu" $((ph_r_full * (PHASE_BURN + PHASE_MCS))) \
                      $((ms_items * ph_wpi * (CAL_BURN + CAL_MCS))))
    else
        timed phase_sweep "$ph_cal_rho" "$F_LIST" "$CAL_MCS" "$CAL_BURN"
        e_phase=$(est "$cpu" $((ph_np_full * (PHASE_BURN + PHASE_MCS) * ph_reps)) \
                      $((ph_np_cal * (CAL_BURN + CAL_MCS))) "$JOBS")
    fi
}

# fig11_vars: gnuplot assignments for Fig. 11: the columns of jam_fraction
# and jam_fraction_err in phase.csv (0 when it has none), the f of the plane
# and the paper's, space-separated, and L.
fig11_vars() {
    printf "jam_col=%s; jam_err_col=%s; phase_f='%s'; paper_f='%s'; phase_L=%s;" \
        "$(errcol "$R/phase.csv" jam_fraction)" "$(errcol "$R/phase.csv" jam_fraction_err)" \
        "$(echo "$PHASE_F" | tr , ' ')" "$(echo "$F_LIST" | tr , ' ')" "$L"
}
