#!/bin/sh
# ident_builds.sh - same seed, same bytes: the reduced model's output and the
# multispin engine's must not depend on the compiler, its optimisation level,
# the 128-bit path, the bit intrinsics or the multispin word's width (built
# in, or chosen at run time with --word-bits).
#   usage: sh tests/scripts/ident_builds.sh ANTJAM1 ANTJAM2 ...
# Runs each command below with every binary and compares the outputs byte for
# byte with the first binary's. Prints "ok - ..." or "FAIL - ..." per command,
# then "N passed, M failed"; exits 1 when any differ.
set -u

if [ $# -lt 2 ]; then
    echo "usage: $0 antjam-binary antjam-binary..." >&2
    exit 2
fi
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT HUP INT TERM
. "$(dirname "$0")/lib.sh"

# Each line one command: the default run, the bistable point (many wedge and
# tail draws), a coarse step that reflects often, walls hit at every step,
# JSON, and the deterministic commands; then multispin sweeps of at most 32
# points (one word at either width: slot s sees the same bits in both), with
# both initial conditions, and one's jam fraction (--jam-fraction).
cat >"$T/cmds" <<'EOF'
langevin --N 100 --steps 200000 --every 20000
langevin --N 35 --L 100 --Gamma 2 --dt 0.05 --steps 200000 --every 25000 --seed 9
langevin --N 80 --L 300 --f 0.3 --dt 3 --steps 50000 --every 10000 --json
langevin --N 2.5 --L 2 --Gamma 50 --f 1 --steps 20000 --every 5000 --seed 12345678901234567
langevin --N 600 --f 0.01 --Gamma 0.001 --dt 0.5 --steps 30000 --every 6000
map --N 60 --n0 50 --steps 300
fixed-points --N 1:400:3.5 --f 0.3
saddle-node --f 0.01 --json
stationary --N 35 --L 100 --Gamma 2 --json
stationary --N 150 --f 0.3
sweep --model langevin --rho 0.05:0.2:0.05 --f 0,1 --steps 20000 --seed 3
sweep --model stationary --L 100 --rho 0.1:0.4:0.1 --f 0.3
sweep --engine multispin --L 100 --rho 0.02:0.3:0.02 --f 0,0.3 --mcs 400 --seed 5
sweep --engine multispin --L 37 --rho 0.1:0.8:0.1 --f 0.01,1 --Q 0.6 --q 0.4 --mcs 300 --burn 100
sweep --engine multispin --init pbc --L 40 --N 60 --f 0,0.01,0.3,1 --mcs 500
sweep --engine multispin --L 60 --rho 0.05:0.3:0.05 --f 0,0.01,0.3,1 --mcs 2000 --jam-fraction --replicas 2
EOF

i=0
while read -r cmd; do
    i=$((i + 1))
    first=""
    bad=""
    for aj in "$@"; do
        # shellcheck disable=SC2086
        if ! "$aj" $cmd >"$T/out.$i" 2>"$T/err.$i"; then
            bad="$bad $aj (exit status)"
            continue
        fi
        if [ -z "$first" ]; then
            first=$aj
            cp "$T/out.$i" "$T/want.$i"
        elif ! cmp -s "$T/out.$i" "$T/want.$i"; then
            bad="$bad $aj"
        fi
    done
    if [ -z "$bad" ] && [ -s "$T/want.$i" ]; then
        ok "antjam $cmd: $# builds, the same $(wc -c <"$T/want.$i" | tr -d ' ') bytes"
    else
        fail "antjam $cmd: differs from $first in:$bad"
    fi
done <"$T/cmds"

# The multispin word's width, chosen at run time (--word-bits): every width a
# build runs here, against the first build's own choice, on sweeps of more
# than one lane's points with replicas that fill a word, part of one and
# more than one (the 32-bit build's lanes hold 32 points, so only builds
# with 64-slot lanes, which run --word-bits 128, take part).
cat >"$T/wide" <<'EOF'
sweep --engine multispin --L 100 --rho 0.01:0.65:0.01 --f 0.3,1 --mcs 300 --seed 7 --replicas 3
sweep --engine multispin --L 50 --rho 0.02:0.5:0.04 --f 0,0.01 --mcs 400 --replicas 8 --jam-fraction
sweep --engine multispin --L 80 --rho 0.05:0.3:0.05 --f 0,0.3 --mcs 200 --replicas 5 --burn 50
sweep --engine multispin --L 40 --rho 0.1:0.3:0.1 --f 0.3 --mcs 600 --batches 4
EOF
widths_of() {
    for b in 64 128 256 512; do
        "$1" sweep --engine multispin --word-bits "$b" --L 10 --N 4 --mcs 1 >/dev/null 2>&1 && printf ' %s' "$b"
    done
}
i=0
while read -r cmd; do
    i=$((i + 1))
    # shellcheck disable=SC2086
    "$1" $cmd >"$T/wwant.$i" 2>/dev/null
    bad="" runs=0
    for aj in "$@"; do
        ws=$(widths_of "$aj")
        case "$ws" in *128*) ;; *) continue ;; esac
        for b in $ws; do
            runs=$((runs + 1))
            # shellcheck disable=SC2086
            if ! "$aj" $cmd --word-bits "$b" >"$T/wout" 2>/dev/null || ! cmp -s "$T/wout" "$T/wwant.$i"; then
                bad="$bad $aj@$b"
            fi
        done
    done
    if [ -z "$bad" ] && [ -s "$T/wwant.$i" ] && [ "$runs" -ge 2 ]; then
        ok "antjam $cmd: $runs runs at --word-bits$(widths_of "$1") and more builds, the same $(wc -c <"$T/wwant.$i" | tr -d ' ') bytes"
    else
        fail "antjam $cmd: differs at:$bad ($runs runs)"
    fi
done <"$T/wide"

tally
