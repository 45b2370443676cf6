#!/bin/sh
# flash_test.sh - make flash: its errors, one per board and cause; the
# micro:bit's copy onto a drive; and the uno end to end under simavr. There
# the board runs Debian's optiboot from its boot section (simavr_run
# --bootloader), with the demo firmware as the application it already has;
# `make BOARD=uno flash PORT=<its pty>` writes build/uno/antjam.hex through
# it with avrdude; then the console firmware answers `status` on the same
# line and keeps running, and the flash holds antjam.hex byte for byte.
#   usage: sh tests/scripts/flash_test.sh SIMAVR_RUN OPTIBOOT_HEX MAKE
# Run at the top of the tree with the uno's and the micro:bit's firmware
# built. Prints "ok - name" or "FAIL - name" per check, avrdude's summary and
# the sessions on the line as "# " lines, then "N passed, M failed"; exits 1
# when any check failed.
set -u
if [ $# -ne 3 ]; then
    echo "usage: $0 SIMAVR_RUN OPTIBOOT_HEX MAKE" >&2
    exit 2
fi
RUN=$1 OB=$2 MK=$3
LC_ALL=C
export LC_ALL
. "$(dirname "$0")/lib.sh"
T=$(mktemp -d)
EMU_PID='' CAT_PID=''
stop() {
    [ -z "$CAT_PID" ] || { kill "$CAT_PID" 2>/dev/null; wait "$CAT_PID" 2>/dev/null; }
    [ -z "$EMU_PID" ] || { kill "$EMU_PID" 2>/dev/null; wait "$EMU_PID" 2>/dev/null; }
    CAT_PID='' EMU_PID=''
}
trap 'stop; rm -rf "$T"' EXIT
trap 'exit 1' HUP INT TERM
HEX=build/uno/antjam.hex
start=$(date +%s)

# --- the errors: status 2 and one line that names the cause ------------------
# refuses NAME WORDS MAKE-ARGS...: make MAKE-ARGS fails with status 2, and its
# first line on stderr is "make flash: ..." with each of WORDS in it.
refuses() {
    name=$1 words=$2
    shift 2
    rc=0
    $MK -s "$@" >"$T/out" 2>"$T/err" || rc=$?
    msg=$(head -n 1 "$T/err")
    good=1
    for w in $words; do
        case $msg in *"$w"*) ;; *) good=0 ;; esac
    done
    if [ "$rc" -eq 2 ] && [ "$good" = 1 ] && [ "${msg#make flash: }" != "$msg" ]; then
        ok "$name"
    else
        fail "$name" "status $rc: $(cat "$T/err")"
    fi
}
NOPATH=PATH=/nonexistent
refuses "host: nothing to flash" "BOARD=host nothing" BOARD=host flash
refuses "rv32virt: QEMU's machine, nothing to flash" "rv32virt QEMU nothing" BOARD=rv32virt flash
refuses "uno without PORT: PORT named, with an example" "PORT PORT=/dev/ttyACM0" BOARD=uno flash
refuses "uno, PORT not there: the port named" "PORT=$T/none" BOARD=uno flash "PORT=$T/none"
refuses "uno, no avrdude: the program and its package named" "avrdude apt-get" \
    BOARD=uno flash PORT=/dev/null "$NOPATH"
refuses "bluepill, no st-flash: the program and stlink-tools named" "st-flash stlink-tools" \
    BOARD=bluepill flash "$NOPATH"
refuses "bluepill, FLASH_WITH=openocd, no openocd: openocd named" "openocd" \
    BOARD=bluepill flash FLASH_WITH=openocd "$NOPATH"
refuses "bluepill, FLASH_WITH=jlink: the choices named" "FLASH_WITH=jlink st-flash openocd" \
    BOARD=bluepill flash FLASH_WITH=jlink
refuses "lm3s6965, no openocd: the program and its package named" "openocd apt-get" \
    BOARD=lm3s6965 flash "$NOPATH"
refuses "microbit, MICROBIT_DRIVE not a drive: the variable named" "MICROBIT_DRIVE=$T/none" \
    BOARD=microbit flash "MICROBIT_DRIVE=$T/none"
refuses "FIRMWARE=foo: the firmwares named" "FIRMWARE=foo antjam antjam-demo" \
    BOARD=uno flash FIRMWARE=foo PORT=/dev/null

# --- the micro:bit: the image onto its drive ---------------------------------
mkdir "$T/MICROBIT"
rc=0
$MK -s BOARD=microbit flash "MICROBIT_DRIVE=$T/MICROBIT" FIRMWARE=antjam-demo >"$T/out" 2>&1 ||
    rc=$?
check "microbit: make flash copies the image onto MICROBIT_DRIVE (FIRMWARE=antjam-demo)" \
    eval '[ "$rc" -eq 0 ] &&
          cmp -s build/microbit/antjam-demo.hex "$T/MICROBIT/antjam-demo.hex"'

# --- the uno through Debian's optiboot ---------------------------------------
# open_line FILE: open the board's line once (which resets it, as a terminal
# program's open resets an Uno), raw, what comes in copied into FILE.
open_line() {
    : >"$1"
    exec 3<>"$PTY"
    stty raw -echo <&3
    cat <&3 >"$1" &
    CAT_PID=$!
}
close_line() {
    kill "$CAT_PID" 2>/dev/null
    wait "$CAT_PID" 2>/dev/null
    CAT_PID=
    exec 3<&-
}
# wait_for FILE PATTERN SECONDS: PATTERN (grep -E) shows in FILE within SECONDS.
wait_for() {
    n=0
    until tr -d '\r' <"$1" | grep -a -q -E "$2"; do
        [ "$n" -lt $(($3 * 10)) ] || return 1
        sleep 0.1
        n=$((n + 1))
    done
}
# show FILE: FILE's lines as "# " lines, CR removed (and a line end after
# a last line without one, the prompt).
show() {
    tr -d '\r' <"$1" | sed 's/^/#   /'
    [ -z "$(tail -c 1 "$1")" ] || echo
}

# reply_to FILE COMMAND: the two lines after the echo "> COMMAND" in FILE,
# joined by a space.
reply_to() {
    awk -v c="> $2" '$0 == c { n = 2; next } n > 0 { printf "%s%s", $0, --n ? " " : ""; }' "$1"
}

# The number of bytes antjam.hex gives (its data records).
BYTES=$(perl -ne '$n += hex(substr($_, 1, 2)) if /^:.{6}00/; END { print $n + 0 }' "$HEX")
# The board: optiboot in its boot section, the demo firmware as its application.
BOARD_CMD="$RUN --pty --real-uart --bootloader $OB --check-flash $HEX -m atmega328p -f 16000000"
if start_emu "$BOARD_CMD build/uno/antjam-demo.elf"; then
    sed -n 's/^simavr_run: /# /p' "$T/emu.err"
    check "optiboot goes into the Uno's boot section: 256 words at 0x7E00, the reset vector" \
        grep -q 'bytes at 0x7E00-0x7FFF (BOOTSZ 256 words), the reset vector at 0x7E00' \
        "$T/emu.err"

    open_line "$T/before"
    check "before: opening the line starts the board's demo firmware after the bootloader" \
        wait_for "$T/before" '^OK running$' 15
    close_line

    rc=0
    $MK -s BOARD=uno flash "PORT=$PTY" >"$T/avrdude" 2>&1 || rc=$?
    echo "# make BOARD=uno flash PORT=$PTY:"
    grep -a -E '^avrdude|bytes|Writing|Reading' "$T/avrdude" | tr '\r' '\n' | grep -a . |
        sed 's/^/#   /'
    check "make BOARD=uno flash: avrdude writes antjam.hex's $BYTES bytes through optiboot" \
        eval '[ "$rc" -eq 0 ] && grep -q "^avrdude: $BYTES bytes of flash written" "$T/avrdude"'
    check "avrdude reads them back: its verify pass" \
        grep -q "^avrdude: $BYTES bytes of flash verified" "$T/avrdude"

    open_line "$T/after"
    if wait_for "$T/after" 'board=uno' 15; then
        printf 'status\r' >&3
        wait_for "$T/after" '^OK$' 10 || :
        sleep 0.5 # a board that restarts shows a second banner by now
    fi
    close_line
    echo "# then the line, opened again:"
    show "$T/after"
    tr -d '\r' <"$T/after" >"$T/after.txt"
    check "after: the flashed console firmware's banner names the board (board=uno)" \
        grep -q '^antjam [^ ]* board=uno ' "$T/after.txt"
    check "after: it answers status: state=idle rx_lost=0, then OK" \
        eval '[ "$(reply_to "$T/after.txt" status)" = "state=idle rx_lost=0 OK" ]'
    check "after: it keeps running (one banner: no watchdog restarts)" \
        eval '[ "$(grep -o "antjam [^ ]* board=" "$T/after.txt" | wc -l)" -eq 1 ]'
    stop
    sed -n 's/^simavr_run: /# /p' "$T/emu.err" | grep -E 'reset|flash|UART'
    check "each open of the line reset the board: three external resets" \
        eval '[ "$(grep -c "external reset .*: the line was opened" "$T/emu.err")" -eq 3 ]'
    check "the board's flash holds antjam.hex: all $BYTES bytes (simavr_run --check-flash)" \
        grep -q "flash holds $HEX: all $BYTES bytes" "$T/emu.err"
else
    fail "simavr_run --bootloader prints its pty" "$(cat "$T/emu.err")"
fi

# --check-flash itself sees a flash that is not the image.
if start_emu "$RUN --pty --bootloader $OB --check-flash build/uno/antjam-demo.hex \
    build/uno/antjam.elf"; then
    stop
    check "simavr_run --check-flash sees a flash that differs from its image" \
        grep -q 'flash differs from build/uno/antjam-demo.hex' "$T/emu.err"
else
    fail "simavr_run --bootloader prints its pty" "$(cat "$T/emu.err")"
fi
echo "# $(($(date +%s) - start)) s"
tally
