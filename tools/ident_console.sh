#!/bin/sh
# ident_console.sh BOARD ANTJAM EMU_CMD - the console's identity with the
# host: the console firmware (antjam-ident-con.elf, FW_IDENT = 4 in
# boards/common/firmware.c) types its script into the board's console; the
# same script typed into `antjam console` on the host must give the same
# transcript, every echo, reply, show line and stats line, but for what
# tells the two apart: the banner, status's rx_lost (the host cannot lose
# input), the full help where a board has the terse one, L's greatest in
# `help L` (the build's ANTJAM_MAX_L), and the peak stack the firmware
# reports. The files are kept in build/BOARD/ident-con-*.
set -u
. "$(dirname "$0")/../tests/scripts/lib.sh"
board=$1 aj=$2
pre=build/$board/ident-con
mkdir -p "build/$board"
# The script: the C string of firmware.c's FW_IDENT == 4 branch, unescaped.
perl -0ne 'print $1 if /#if FW_IDENT == 4\s+static const char script\[\] ANTJAM_ROM =\s*(.*?);/s' \
    "$(dirname "$0")/../boards/common/firmware.c" |
    perl -0pe 's/"\s*"//g; s/^\s*"//; s/"\s*$//; s/\\r/\r/g; s/\\n/\n/g' >"$pre-script.txt"
# The same for both: no banner, no rx_lost, no help text, no L maximum, no
# stack line (and the blank line before it), no line ends but LF.
same_form() {
    tr -d '\r' | grep -v '^antjam \|^# stack_peak=\|^$' |
        sed 's/ rx_lost=[0-9]*$//; s/^L: 2\.\.[0-9]*,/L: 2..MAX_L,/' |
        awk '/^> help$/ { print; skip = 1; next } skip && /^OK$/ { skip = 0 } !skip'
}
# The firmware types a byte and polls until idle: a run ends before the
# next command is typed. So the host gets the script a line at a time, and
# after a run waits for its OK done.
cr=$(printf '\r')
feed() {
    runs=0
    while IFS= read -r line; do
        printf '%s\n' "$line"
        [ "$line" = "run$cr" ] || continue
        runs=$((runs + 1)) i=0
        while [ "$(grep -c '^OK done' "$pre-host.raw")" -lt "$runs" ] && [ "$i" -lt 200 ]; do
            sleep 0.05
            i=$((i + 1))
        done
    done <"$pre-script.txt"
}
: >"$pre-host.raw"
feed | "$aj" console >"$pre-host.raw"
same_form <"$pre-host.raw" >"$pre-host.txt"
sh -c "$3" 2>"$pre-board.err" | same_form >"$pre-board.txt"
n=$(grep -c '' "$pre-host.txt")
if [ "$n" -gt 20 ] && cmp -s "$pre-host.txt" "$pre-board.txt"; then
    ok "$board (console) answers its $n lines of commands as antjam console does, byte for byte"
else
    fail "$board (console) differs from antjam console:" \
        "$(diff "$pre-host.txt" "$pre-board.txt" | head -n 10)"
fi
tally
