#!/bin/sh
# fuzz.sh NAME BINARY CORPUS SECONDS - run a libFuzzer target for a bounded
# time, starting from the corpus kept in the tree.
# The tree's corpus is only read: new inputs go to build/fuzz/NAME-corpus, a
# crashing input to build/fuzz/NAME-crash-*, the whole log to
# build/fuzz/NAME.log. Prints "ok - ..." or "FAIL - ...", then the closing
# "N passed, M failed" that tools/counted.sh counts.
set -u
name=$1
bin=$2
corpus=$3
secs=$4
dir=build/fuzz
rm -rf "$dir/$name-corpus"
mkdir -p "$dir/$name-corpus"
"$bin" -max_total_time="$secs" -artifact_prefix="$dir/$name-" \
    "$dir/$name-corpus" "$corpus" >"$dir/$name.log" 2>&1
status=$?
runs=$(sed -n 's/^Done \([0-9]*\) runs in \([0-9]*\) second.*/\1 runs in \2 s/p' "$dir/$name.log")
if [ "$status" = 0 ]; then
    echo "ok - $name: $runs from $(find "$corpus" -type f | wc -l | tr -d ' ') seeds, no crash"
    echo "1 passed, 0 failed"
    exit 0
fi
echo "FAIL - $name: libFuzzer exited with status $status (log: $dir/$name.log)"
grep -E '^(==[0-9]+==ERROR|SUMMARY|artifact_prefix|Test unit written)' "$dir/$name.log" | head -n 10
echo "0 passed, 1 failed"
exit 1
