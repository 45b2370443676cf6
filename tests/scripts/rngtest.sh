#!/bin/sh
# rngtest.sh - antjam's random stream through dieharder.
#   usage: sh tests/scripts/rngtest.sh build/host/antjam
# Pipes `antjam rng --raw` (little-endian 32-bit words) into dieharder's raw
# stdin generator. The full battery (dieharder -a) takes tens of minutes;
# RNGTEST_QUICK=1 runs a handful of tests (a minute or so), for CI.
# RNGTEST_SEED picks the seed (default 1); RNGTEST_STREAM the stream, picks
# (xoshiro128**, the default) or planes (the multispin engine's bit planes,
# 8 lanes interleaved: antjam rng --help).
# Exit status: 0 when no test FAILED (WEAK results are expected now and then
# in a battery of 100+ p-values and are only counted), 1 when one did,
# 2 when dieharder is missing or the arguments are wrong.
set -eu

if [ $# -ne 1 ] || [ ! -x "$1" ]; then
    echo "usage: $0 path-to-antjam" >&2
    exit 2
fi
AJ=$1
SEED=${RNGTEST_SEED:-1}
QUICK=${RNGTEST_QUICK:-0}
STREAM=${RNGTEST_STREAM:-picks}

if ! command -v dieharder >/dev/null 2>&1; then
    echo "rngtest: dieharder is not installed; on Debian or Ubuntu:" >&2
    echo "  sudo apt-get install dieharder" >&2
    exit 2
fi
# The number of the raw stdin generator differs between builds; ask for it.
GEN=$(dieharder -g -1 | tr '|' '\n' | awk '$2 == "stdin_input_raw" { print $1; exit }')
if [ -z "$GEN" ]; then
    echo "rngtest: this dieharder has no stdin_input_raw generator" >&2
    exit 2
fi

T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT HUP INT TERM
: >"$T/results"

# battery ARGS...: one dieharder run on a fresh stream, shown as it goes and
# its result lines appended to the list.
battery() {
    "$AJ" rng --raw --stream "$STREAM" --seed "$SEED" | dieharder -g "$GEN" "$@" | tee "$T/run"
    grep -E '\|[[:space:]]*(PASSED|WEAK|FAILED)[[:space:]]*$' "$T/run" >>"$T/results" || true
}

echo "rngtest: antjam rng --raw --stream $STREAM --seed $SEED | dieharder -g $GEN$([ "$QUICK" = 1 ] && echo ' (quick)')"
if [ "$QUICK" = 1 ]; then
    # Birthdays, OPERM5, 32x32 rank, STS monobit, runs and serial: quick, and
    # between them sensitive to bad low bits, short periods and linearity.
    for d in 0 1 2 100 101 102; do
        battery -d "$d"
    done
else
    battery -a
fi

passed=$(grep -c 'PASSED[[:space:]]*$' "$T/results" || true)
weak=$(grep -c 'WEAK[[:space:]]*$' "$T/results" || true)
failed=$(grep -c 'FAILED[[:space:]]*$' "$T/results" || true)
echo "rngtest ($STREAM): $passed passed, $weak weak, $failed failed"
if [ "$passed" -eq 0 ] && [ "$failed" -eq 0 ]; then
    echo "rngtest: dieharder reported no results" >&2
    exit 1
fi
if [ "$failed" -ne 0 ]; then
    grep 'FAILED[[:space:]]*$' "$T/results"
    exit 1
fi
exit 0
