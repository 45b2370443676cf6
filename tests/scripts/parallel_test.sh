#!/bin/sh
# parallel_test.sh - the GNU parallel line for a sweep across cores
# (tools/slurm/README.md, "Without SLURM: GNU parallel"), run as it is written there:
# its shards merged must be the unsharded sweep byte for byte, and so after an
# interruption and a rerun of the same line; then the same with the shards
# written through '>', with the multispin engine, and antjam merge refusing
# a set with a part missing.
#   usage: sh tests/scripts/parallel_test.sh build/host/antjam
# Needs GNU parallel (tools/deps.sh installs it, as CI does): without it, it
# fails, it does not skip. Prints "ok - name" or "FAIL - name" per check,
# then "N passed, M failed"; exits 1 when any check failed.
set -eu

if [ $# -ne 1 ] || [ ! -x "$1" ]; then
    echo "usage: $0 path-to-antjam" >&2
    exit 2
fi
# Absolute: the lines run in the temporary directory.
AJ=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
. "$(dirname "$0")/lib.sh"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
trap 'exit 1' HUP INT TERM

if ! command -v parallel >/dev/null 2>&1 || ! parallel --version 2>/dev/null | grep -q '^GNU parallel'; then
    fail "parallel: GNU parallel is installed" "no GNU parallel (sh tools/deps.sh installs it)"
    tally || exit 1
fi

FLAGS="--rho 0.02:0.3:0.02 --f 0,0.3 --mcs 2000 --replicas 2"
# shellcheck disable=SC2086
"$AJ" sweep $FLAGS >"$T/whole.csv"
mkdir "$T/a" "$T/b" "$T/ms"
cd "$T/a"

# tools/slurm/README.md's line, with antjam and the sweep's flags as here.
readme_line() {
    # shellcheck disable=SC2086
    parallel "$AJ" sweep $FLAGS --shard {}/4 --resume part{}.csv ::: 0 1 2 3 &&
        "$AJ" merge part*.csv >all.csv
}
s=$(date +%s)
if readme_line 2>"$T/err" && cmp -s "$T/whole.csv" all.csv; then
    ok "parallel: the documented line over 4 shards gives the unsharded sweep's bytes ($(($(date +%s) - s)) s)"
else
    fail "parallel: the documented line over 4 shards gives the unsharded sweep's bytes" "$(cat "$T/err")"
fi
tags=$(for k in 0 1 2 3; do head -n 1 part$k.csv | cut -d' ' -f1-4; done | tr '\n' ';')
check "parallel: part{}.csv holds shard {}/4" [ "$tags" = \
    "# antjam shard 0/4;# antjam shard 1/4;# antjam shard 2/4;# antjam shard 3/4;" ]

# Interrupted: part1 complete, part2 cut in the middle of a row, part3 never
# started. The same line again finishes them and gives the same bytes.
cp part2.csv "$T/part2.full"
head -c "$(($(wc -c <"$T/part2.full") / 2))" "$T/part2.full" >part2.csv
rm part3.csv all.csv
if readme_line 2>"$T/err" && cmp -s "$T/whole.csv" all.csv && cmp -s "$T/part2.full" part2.csv; then
    ok "parallel: the same line again after an interruption finishes the parts, the same bytes"
else
    fail "parallel: the same line again after an interruption finishes the parts, the same bytes" \
        "$(cat "$T/err")"
fi

# The shards written through '>' instead of --resume.
cd "$T/b"
# shellcheck disable=SC2086
if parallel "$AJ" sweep $FLAGS --shard {}/4 '>' part{}.csv ::: 0 1 2 3 &&
    "$AJ" merge part*.csv >all.csv && cmp -s "$T/whole.csv" all.csv; then
    ok "parallel: the shards written through '>' merge to the same bytes"
else
    fail "parallel: the shards written through '>' merge to the same bytes"
fi
rm part3.csv
rc=0
"$AJ" merge part*.csv >"$T/out" 2>"$T/err" || rc=$?
if [ "$rc" = 1 ] && [ ! -s "$T/out" ] && [ -s "$T/err" ]; then
    ok "parallel: antjam merge refuses the parts with one missing: status 1, nothing on stdout"
else
    fail "parallel: antjam merge refuses the parts with one missing: status 1, nothing on stdout" \
        "status $rc; $(cat "$T/err")"
fi

# The multispin engine: 153 points in three lanes of 64 (five of 32), so
# some of the four shards have no item at all.
MS="--L 100 --N 10,20,30,40,50,60,70,80,90,100,110,120,130,140,150,160,170 --f 0,0.01,0.3,1,0.5,0.1,0.05,0.2,0.7 --mcs 300 --burn 20 --engine multispin"
# shellcheck disable=SC2086
"$AJ" sweep $MS >"$T/ms.csv"
cd "$T/ms"
# shellcheck disable=SC2086
if parallel "$AJ" sweep $MS --shard {}/4 --resume part{}.csv ::: 0 1 2 3 &&
    "$AJ" merge part*.csv >all.csv && cmp -s "$T/ms.csv" all.csv; then
    ok "parallel: multispin, its lanes over 4 shards, gives the unsharded sweep's bytes"
else
    fail "parallel: multispin, its lanes over 4 shards, gives the unsharded sweep's bytes"
fi

tally
