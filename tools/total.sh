#!/bin/sh
# total.sh - the closing line of `make check`: every stage's tests added up.
set -eu
p=0
f=0
for c in build/results/*.count; do
    [ -e "$c" ] || continue
    set -- $(sed 's/,//' "$c")
    p=$((p + $1))
    f=$((f + $3))
    printf '  %-16s %s\n' "$(basename "$c" .count)" "$(cat "$c")"
done
echo "check: $p passed, $f failed"
[ "$f" = 0 ]
