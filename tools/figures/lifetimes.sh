#!/bin/sh
# lifetimes.sh - Figs. 9 and 10's data: do the reduced model's first-passage
# times predict the SCA's jams? Sourced by tools/figures.sh (with $AJ, $R,
# $JOBS and tools/figures/params.sh's LIFE_* and DRIFT_* set); writes
# results/<scale>/:
#   lifetimes.csv       antjam lifetimes at every point of LIFE_GROUPS
#   lifetimes_hist.csv  the survival function of each state's spells there
#   drift/f<f>_N<N>.csv and .json   antjam drift at each point (lag DRIFT_TAU),
#                       the table and its run's record (--record)
#   drift/tau<k>.csv and .json      the same at DRIFT_TAU_POINT for each lag
#                       of DRIFT_TAUS (how the estimates move with the lag)
#   lifetimes_table.md  tools/lifetimes_table.sh's tables of all the above
#   mfpt.csv            model,f,N,Gamma,T_free,T_free_err,T_jam,T_jam_err,
#                       jam_fraction: antjam mfpt at every point for three
#                       reduced models: paper (the paper's D(n) and Gamma),
#                       drift (D_hat(n) and Gamma_hat(n) from the point's
#                       drift table) and drift_const (D_hat(n) with the
#                       run's Gamma_pooled, one constant as in the paper)
# A LIFE_GROUPS item is f:N,N,...:MCS_LIFETIMES:MCS_DRIFT. Every run has
# --seed $SEED, the rejection-free engine ($ENGINE_LIFE) and L = $LIFE_L.

D_DIR=$R/drift

# group_field ITEM K: field K (1 f, 2 the N list, 3 lifetimes MCS, 4 drift MCS).
group_field() { echo "$1" | cut -d: -f"$2"; }

# life_cmd F N MCS OUT: the lifetimes run of one point, rows and survival rows
# into OUT.csv and OUT.hist (one point of `lifetimes --N list`: the same bytes).
life_cmd() {
    echo "'$AJ' lifetimes --N $2 --f $1 --L $LIFE_L --mcs $3 --seed $SEED --engine $ENGINE_LIFE" \
         "--jobs 1 --hist '$4.hist' >'$4.csv'"
}

# drift_cmd F N MCS TAU OUT: one drift table and its record, OUT.csv and OUT.json.
drift_cmd() {
    echo "'$AJ' drift --N $2 --f $1 --L $LIFE_L --mcs $3 --tau $4 --bin $DRIFT_BIN" \
         "--seed $SEED --engine $ENGINE_LIFE --record '$5.json' >'$5.csv'"
}

# Every drift run of the figures, one "F N MCS TAU OUT" line each.
drift_runs() {
    for g in $LIFE_GROUPS; do
        f=$(group_field "$g" 1)
        for n in $(group_field "$g" 2 | tr , ' '); do
            echo "$f $n $(group_field "$g" 4) $DRIFT_TAU $D_DIR/f${f}_N$n"
        done
    done
    f=${DRIFT_TAU_POINT%%:*} n=${DRIFT_TAU_POINT#*:}
    for k in $DRIFT_TAUS; do
        echo "$f $n $DRIFT_TAU_MCS $k $D_DIR/tau$k"
    done
}

# Every run of Figs. 9-10, "MCS command" a line: each point's lifetimes and
# drift runs, and the lag scan.
life_jobs() {
    for g in $LIFE_GROUPS; do
        f=$(group_field "$g" 1)
        for n in $(group_field "$g" 2 | tr , ' '); do
            echo "$(group_field "$g" 3) $(life_cmd "$f" "$n" "$(group_field "$g" 3)" "$L_DIR/f${f}_N$n")"
        done
    done
    drift_runs | while read -r f n m tau out; do
        echo "$m $(drift_cmd "$f" "$n" "$m" "$tau" "$out")"
    done
}

life_main() {
    L_DIR=$R/lifetimes.parts
    mkdir -p "$D_DIR" "$L_DIR"
    # One queue of JOBS workers, the longest runs first, so that no core
    # waits for a group's last run while others are left.
    life_jobs | sort -k1,1nr -s | cut -d' ' -f2- |
        xargs -d '\n' -n 1 -P "$JOBS" sh -c 'eval "$1"' sh || {
        echo "figures: a run of Figs. 9-10 failed" >&2
        return 1
    }
    # lifetimes.csv and lifetimes_hist.csv in grid order, one header each.
    first=1
    for g in $LIFE_GROUPS; do
        f=$(group_field "$g" 1)
        for n in $(group_field "$g" 2 | tr , ' '); do
            if [ "$first" = 1 ]; then
                head -n 1 "$L_DIR/f${f}_N$n.csv" >"$R/lifetimes.csv"
                head -n 1 "$L_DIR/f${f}_N$n.hist" >"$R/lifetimes_hist.csv"
                first=0
            fi
            tail -n +2 "$L_DIR/f${f}_N$n.csv" >>"$R/lifetimes.csv"
            tail -n +2 "$L_DIR/f${f}_N$n.hist" >>"$R/lifetimes_hist.csv"
        done
    done
    rm -rf "$L_DIR"
    for g in $LIFE_GROUPS; do
        for n in $(group_field "$g" 2 | tr , ' '); do
            [ -s "$D_DIR/f$(group_field "$g" 1)_N$n.json" ] || {
                echo "figures: drift f=$(group_field "$g" 1) N=$n failed" >&2
                return 1
            }
        done
    done
    mfpt_main
    sh tools/lifetimes_table.sh "$R" "$AJ" >"$R/lifetimes_table.md"
}

# The pooled Gamma of a drift record.
pooled() { sed -n 's/.*"Gamma_pooled":\([^,}]*\).*/\1/p' "$1"; }

mfpt_main() {
    echo "model,f,N,Gamma,T_free,T_free_err,T_jam,T_jam_err,jam_fraction" >"$R/mfpt.csv"
    for g in $LIFE_GROUPS; do
        f=$(group_field "$g" 1)
        # mfpt's row: L,N,rho,f,Q,q,Gamma,up,down,T_free,...: model paper.
        "$AJ" mfpt --N "$(group_field "$g" 2)" --f "$f" --L "$LIFE_L" --Gamma "$GAMMA" |
            awk -F, -v OFS=, 'NR > 1 { print "paper", $4, $2, $7, $10, $11, $12, $13, $14 }' \
                >>"$R/mfpt.csv"
        # One block of rows per model, so that a figure's lines join up.
        for model in drift drift_const; do
            for n in $(group_field "$g" 2 | tr , ' '); do
                d=$D_DIR/f${f}_N$n
                # --drift-table's row: N,Gamma,up,down,T_free,...
                if [ "$model" = drift ]; then
                    "$AJ" mfpt --N "$n" --drift-table "$d.csv"
                else
                    "$AJ" mfpt --N "$n" --drift-table "$d.csv" --Gamma "$(pooled "$d.json")"
                fi | awk -F, -v OFS=, -v m="$model" -v f="$f" \
                         'NR > 1 { print m, f, $1, $2, $5, $6, $7, $8, $9 }' >>"$R/mfpt.csv"
            done
        done
    done
}

# The drift run at the middle N of group ITEM, without .csv or .json.
fig10_run() {
    echo "$D_DIR/f$(group_field "$1" 1)_N$(group_field "$1" 2 | awk -F, '{ print $(int((NF + 1) / 2)) }')"
}

# The files Fig. 10 reads: each group's middle drift table and its record.
fig10_files() {
    for g in $LIFE_GROUPS; do
        echo "$(fig10_run "$g").csv $(fig10_run "$g").json"
    done
}

# fig10_vars: gnuplot assignments for Fig. 10, the drift table at the middle
# N of each group (dr<i>, drf<i>, drN<i>, gp<i> for i = 1 .. 3) and the lag.
fig10_vars() {
    i=0
    for g in $LIFE_GROUPS; do
        i=$((i + 1))
        f=$(group_field "$g" 1)
        n=$(group_field "$g" 2 | awk -F, '{ print $(int((NF + 1) / 2)) }')
        printf "dr%d='%s'; drf%d='%s'; drN%d=%s; gp%d=%s; " "$i" "$D_DIR/f${f}_N$n" "$i" "$f" \
            "$i" "$n" "$i" "$(pooled "$D_DIR/f${f}_N$n.json")"
    done
    printf "tau=%s; Lsize=%s;" "$DRIFT_TAU" "$LIFE_L"
}
