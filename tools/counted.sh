#!/bin/sh
# counted.sh NAME CMD... - run a test command, keep its "N passed, M failed"
# closing line in build/results/NAME, and exit with the command's status.
# tools/total.sh adds the kept lines up for `make check`'s last line.
set -u
name=$1
shift
mkdir -p build/results
out=build/results/$name.log
"$@" >"$out" 2>&1
status=$?
cat "$out"
# The last line that counts passes and failures ("N passed, M failed", maybe
# with a "word: " before it or other counts between); a stage that prints none
# counts as one check.
line=$(grep -E '[0-9]+ passed, .*[0-9]+ failed' "$out" | tail -n 1)
p=$(printf '%s\n' "$line" | sed -nE 's/^(.*[^0-9])?([0-9]+) passed.*/\2/p')
f=$(printf '%s\n' "$line" | sed -nE 's/^(.*[^0-9])?([0-9]+) failed.*/\2/p')
if [ -z "$p" ] || [ -z "$f" ]; then
    if [ "$status" = 0 ]; then p=1 f=0; else p=0 f=1; fi
fi
[ "$status" = 0 ] || [ "$f" != 0 ] || f=1
echo "$p passed, $f failed" >"build/results/$name.count"
[ "$status" = 0 ] || echo "$name: FAILED (status $status)" >&2
exit "$status"
