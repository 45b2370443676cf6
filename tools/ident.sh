#!/bin/sh
# ident.sh BOARD KIND HOST_CMD EMU_CMD - the cross-target identity check: the
# stats lines ("t=..." and "end ...") a board's console prints must carry a
# correct "*hhhh" checksum (the CRC-16 of docs/protocol.md, recomputed here
# apart from core/text/cksum.c) and, before it, equal the host's lines byte for byte
# (the board's CRLF line ends aside). KIND names the run (sca, lgv) in the
# messages and in the files kept in build/BOARD/ident-KIND-*.
set -u
. "$(dirname "$0")/../tests/scripts/lib.sh"
board=$1 kind=$2
dir=build/$board
pre=$dir/ident-$kind
mkdir -p "$dir"
sh -c "$3" >"$pre-host.txt"
sh -c "$4" >"$pre-board.raw" 2>"$pre-board.err"
status=$?
grep -E '^(t=|end )' "$pre-host.txt" >"$pre-host-lines.txt"
# Check and strip the checksums: a line without a good one is kept whole, so
# that it differs from the host's and shows in the diff.
tr -d '\r' <"$pre-board.raw" | grep -E '^(t=|end )' | perl -ne '
    chomp;
    if (/^(.*)\*([0-9A-F]{4})$/) {
        my ($text, $sum, $x) = ($1, hex($2), 0xFFFF);
        for my $b (unpack "C*", $text) {
            $x ^= $b << 8;
            $x = $x & 0x8000 ? (($x << 1) ^ 0x1021) & 0xFFFF : ($x << 1) & 0xFFFF for 1 .. 8;
        }
        if ($x == $sum) { print "$text\n"; next; }
    }
    print "$_   <- bad or missing checksum\n";
' >"$pre-board.txt"
if [ "$status" != 0 ]; then
    fail "$board ($kind): the identity firmware exited with status $status"
    cat "$pre-board.err"
    tally
    exit
fi
n=$(wc -l <"$pre-host-lines.txt")
if [ "$n" -gt 0 ] && cmp -s "$pre-host-lines.txt" "$pre-board.txt"; then
    ok "$board ($kind) prints the host's $n stats lines byte for byte, checksums good"
    tally
    exit
fi
fail "$board ($kind) differs from the host:"
diff "$pre-host-lines.txt" "$pre-board.txt" | head -n 10
tally
