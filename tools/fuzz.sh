#!/bin/sh
# fuzz.sh NAME BINARY CORPUS SECONDS [FLAG...] - run a libFuzzer target for a
# bounded time, starting from the corpus kept in the tree, with libFuzzer's
# FLAGs (e.g. -close_fd_mask=3 for a target that prints).
# The tree's corpus is only read: new inputs go to build/fuzz/NAME-corpus, a
# crashing input to build/fuzz/NAME-crash-*, the whole log to
# build/fuzz/NAME.log. Prints "ok - ..." or "FAIL - ...", then the closing
# "N passed, M failed" that tools/counted.sh counts.
set -u
. "$(dirname "$0")/../tests/scripts/lib.sh"
name=$1
bin=$2
corpus=$3
secs=$4
shift 4
dir=build/fuzz
rm -rf "$dir/$name-corpus"
mkdir -p "$dir/$name-corpus"
"$bin" "$@" -max_total_time="$secs" -artifact_prefix="$dir/$name-" \
    "$dir/$name-corpus" "$corpus" >"$dir/$name.log" 2>&1
status=$?
runs=$(sed -n 's/^Done \([0-9]*\) runs in \([0-9]*\) second.*/\1 runs in \2 s/p' "$dir/$name.log")
if [ "$status" = 0 ]; then
    ok "$name: $runs from $(find "$corpus" -type f | wc -l | tr -d ' ') seeds, no crash"
    tally
    exit
fi
fail "$name: libFuzzer exited with status $status (log: $dir/$name.log)"
grep -E '^(==[0-9]+==ERROR|SUMMARY|artifact_prefix|Test unit written)' "$dir/$name.log" | head -n 10
tally
