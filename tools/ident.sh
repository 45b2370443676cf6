#!/bin/sh
# ident.sh BOARD HOST_CMD EMU_CMD - the cross-target identity check: the stats
# lines ("t=..." and "end ...") a board prints must equal the host's, byte for
# byte (the board's CRLF line ends aside).
set -u
board=$1
dir=build/$board
mkdir -p "$dir"
sh -c "$2" >"$dir/ident-host.txt"
sh -c "$3" >"$dir/ident-board.raw" 2>"$dir/ident-board.err"
status=$?
tr -d '\r' <"$dir/ident-board.raw" | grep -E '^(t=|end )' >"$dir/ident-board.txt"
grep -E '^(t=|end )' "$dir/ident-host.txt" >"$dir/ident-host-lines.txt"
if [ "$status" != 0 ]; then
    echo "FAIL - $board: the identity firmware exited with status $status"
    cat "$dir/ident-board.err"
    echo "0 passed, 1 failed"
    exit 1
fi
n=$(wc -l <"$dir/ident-host-lines.txt")
if [ "$n" -gt 0 ] && cmp -s "$dir/ident-host-lines.txt" "$dir/ident-board.txt"; then
    echo "ok - $board prints the host's $n stats lines byte for byte"
    echo "1 passed, 0 failed"
    exit 0
fi
echo "FAIL - $board differs from the host:"
diff "$dir/ident-host-lines.txt" "$dir/ident-board.txt" | head -n 10
echo "0 passed, 1 failed"
exit 1
