#!/bin/sh
# input_test.sh - a board's serial input, end to end in its emulator: bursts
# over its pseudo-terminal (make BOARD=x run-pty), a script piped into make
# run, and a person at a terminal (make run under script(1)).
#   usage: sh tests/scripts/input_test.sh BOARD...   (from the top directory, with
#   "make BOARD=x pty-cmd term-cmd" built for each)
# Prints "ok - name" or "FAIL - name" per check, "# ..." lines with what was
# measured, then "N passed, M failed"; exits 1 when any check failed.
#
# On the uno, simavr_run --real-uart makes the line a real one: bytes come
# at line rate whether the firmware reads them or not, into a USART that
# holds 3 (tools/simavr_run.c), so a byte the firmware does not take in time
# is lost, as on the chip. QEMU's UART models never lose a byte: each takes
# the next from its character device only when its FIFO has room, so a slow
# firmware just makes the sender wait. There the bursts prove that the
# receive interrupt is wired (vector, NVIC or PLIC, the UART's interrupt
# enable: the firmware reads nothing but the ring the interrupt fills) and
# that a burst many times the hardware FIFO (1 to 16 bytes) arrives whole
# and in order through the ring, during a run as when idle.
set -eu

if [ $# -lt 1 ]; then
    echo "usage: $0 BOARD..." >&2
    exit 2
fi
LC_ALL=C
export LC_ALL
. "$(dirname "$0")/lib.sh"
T=$(mktemp -d)
EMU_PID=
CAT_PID=
BG_PID=
stop_bg() {
    for p in $CAT_PID $EMU_PID $BG_PID; do
        kill "$p" 2>/dev/null || :
        wait "$p" 2>/dev/null || :
    done
    CAT_PID= EMU_PID= BG_PID=
}
trap 'stop_bg; rm -rf "$T"' EXIT
trap 'exit 1' HUP INT TERM

# wait_for FILE PATTERN SECONDS: until a line of FILE (CRs removed) matches
# the basic regular expression PATTERN; false after SECONDS.
wait_for() {
    n=0
    while [ "$n" -lt $(($3 * 10)) ]; do
        if tr -d '\r' <"$1" | grep -q -- "$2"; then return 0; fi
        sleep 0.1
        n=$((n + 1))
    done
    return 1
}
# mark: where the pty's output ends now; since: what came after the mark,
# CRs removed; wait_since PATTERN SECONDS: wait_for in that.
mark() { off=$(wc -c <"$T/rx"); }
since() { tail -c +$((off + 1)) "$T/rx" | tr -d '\r'; }
wait_since() {
    n=0
    while [ "$n" -lt $(($2 * 10)) ]; do
        if since | grep -q -- "$1"; then return 0; fi
        sleep 0.1
        n=$((n + 1))
    done
    return 1
}
# wait_end TEXT SECONDS: until what came since the mark ends with TEXT
# (printf escapes; it must not end in a newline), as a reply's last lines and
# the prompt do.
wait_end() {
    want=$(printf "$1")
    n=0
    while [ "$n" -lt $(($2 * 10)) ]; do
        if [ "$(since | tail -c ${#want})" = "$want" ]; then return 0; fi
        sleep 0.1
        n=$((n + 1))
    done
    return 1
}
# quiet: until the pty's output has not grown for a second and a half: on a
# loaded host an emulator may answer the banner loop's last empty line late.
quiet() {
    n=0
    while [ "$n" -lt 40 ]; do
        a=$(wc -c <"$T/rx")
        sleep 1.5
        [ "$a" -ne "$(wc -c <"$T/rx")" ] || return 0
        n=$((n + 1))
    done
}
# send TEXT: TEXT (printf escapes) to the board in one write.
send() {
    printf "$1" >"$T/burst"
    cat "$T/burst" >"$PTY"
}
# line_no FILE PATTERN: the number of the first line matching, or 0.
line_no() {
    n=$(grep -n -- "$2" "$1" | head -n 1 | cut -d: -f1)
    echo "${n:-0}"
}


# A 4-line paste of 64 bytes, the last line `show`.
PASTE='set seed 123456789012345\r\nset every 2500\r\nset mcs 120000\r\nshow\r\n'

for b in "$@"; do
    start=$(date +%s)
    pty_cmd=$(make -s BOARD="$b" pty-cmd)
    term_cmd=$(make -s BOARD="$b" term-cmd)

    # --- over the board's pseudo-terminal -------------------------------------------
    if ! start_emu "$pty_cmd"; then
        fail "$b: the emulator prints its pty path" "$(cat "$T/emu.err")"
        stop_bg
        continue
    fi
    : >"$T/rx"
    cat "$PTY" >"$T/rx" &
    CAT_PID=$!
    # QEMU drops what the board sends while nobody has the pty open (and
    # notices an open within a second or so): ask until a banner comes.
    n=0
    while [ "$n" -lt 20 ] && ! grep -q "board=$b " "$T/rx"; do
        send '\r\n'
        wait_for "$T/rx" "board=$b " 1 || :
        n=$((n + 1))
    done
    wait_for "$T/rx" '^> $' 5 || :
    quiet
    mark
    send '\r\n'
    wait_since '^> $' 30 || :
    since >"$T/seg"
    if [ "$(sed -n 1p "$T/seg")" = "" ] &&
        sed -n 2p "$T/seg" | grep -q "^antjam [0-9.]* board=$b clock=[0-9]* max_l=[0-9]* protocol=2$" &&
        [ "$(sed -n 3p "$T/seg")" = "> " ] && [ "$(wc -l <"$T/seg")" -eq 2 ]; then
        ok "$b: an empty line when idle brings the banner back, then the prompt (a late terminal)"
    else
        fail "$b: an empty line when idle brings the banner back, then the prompt (a late terminal)" \
            "$(od -c "$T/seg" | head -n 8)"
    fi

    # A 4-line paste while idle, one write of 64 bytes.
    mark
    send "$PASTE"
    wait_end 'color=off\nOK\n> ' 60 || :
    since >"$T/seg"
    oks=$(grep -c '^OK$' "$T/seg" || :)
    echoed=$(printf "$PASTE" | tr -d '\r\n' | wc -c)
    got=$(grep -o -e 'set seed 123456789012345' -e 'set every 2500' -e 'set mcs 120000' \
        -e '> show' "$T/seg" | tr -d '\n' | wc -c)
    if [ "$oks" -eq 4 ] && grep -qx 'seed=123456789012345' "$T/seg" &&
        grep -qx 'every=2500' "$T/seg" && grep -qx 'mcs=120000' "$T/seg" &&
        ! grep -q '^ERR' "$T/seg" && [ "$(tail -n 1 "$T/seg")" = "> " ]; then
        ok "$b: a 4-line paste of 64 bytes while idle: every line echoed and carried out"
    else
        fail "$b: a 4-line paste of 64 bytes while idle: every line echoed and carried out" \
            "$(head -c 600 "$T/seg")"
    fi
    echo "# $b: paste: 64 bytes in one write, $echoed characters to echo, $((got - 2)) echoed in the four lines, $oks OK"

    # During a run: status in one write, then stop and show in one write.
    mark
    send 'reset\r\nset mcs 0\r\nset every 50\r\nrun\r\n'
    if wait_since '^t=50 ' 60; then
        mark
        send 'status\r\n'
        wait_since '^state=' 60 && wait_since '^OK$' 10 || :
        since >"$T/seg"
        if grep -q '^state=running t=[0-9]* rx_lost=0$' "$T/seg" &&
            [ "$(sed -n "$(($(line_no "$T/seg" '^state=') + 1))p" "$T/seg")" = OK ]; then
            ok "$b: status sent in one write during a run: state=running, rx_lost=0, OK"
        else
            fail "$b: status sent in one write during a run: state=running, rx_lost=0, OK" \
                "$(grep -v '^t=' "$T/seg" | head -n 8)"
        fi
        mark
        send 'stop\r\nshow\r\n'
        wait_end 'color=off\nOK\n> ' 60 || :
        since >"$T/seg"
        e=$(line_no "$T/seg" '^end mcs=')
        s=$(line_no "$T/seg" '^OK stopped$')
        m=$(line_no "$T/seg" '^model=sca$')
        f=$(line_no "$T/seg" '^color=off$')
        if [ "$e" -gt 0 ] && [ "$s" -eq $((e + 1)) ] && [ "$m" -gt "$s" ] && [ "$f" -gt "$m" ] &&
            [ "$(sed -n "$((f + 1))p" "$T/seg")" = OK ] && ! grep -q '^ERR' "$T/seg"; then
            ok "$b: stop and show in one write during a run: the end line, OK stopped, then show"
        else
            fail "$b: stop and show in one write during a run: the end line, OK stopped, then show" \
                "$(grep -v '^t=' "$T/seg" | head -n 12)"
        fi
        # As many status commands as the ring holds beside stop and show,
        # in one write during a run: all of them answered, then the stop.
        ring=$(sed -n 's/.*-DRX_RING_SIZE=\([0-9]*\).*/\1/p' "boards/$b/board.mk")
        k=$(((${ring:-64} - 12) / 8))
        burst=
        i=0
        while [ "$i" -lt "$k" ]; do burst="${burst}status\\r\\n"; i=$((i + 1)); done
        mark
        send 'run\r\n'
        if wait_since '^t=50 ' 60; then
            mark
            send "${burst}stop\\r\\nshow\\r\\n"
            wait_end 'color=off\nOK\n> ' 60 || :
            since >"$T/seg"
            n=$(grep -c '^state=running t=[0-9]* rx_lost=0$' "$T/seg" || :)
            e=$(line_no "$T/seg" '^end mcs=')
            s=$(line_no "$T/seg" '^OK stopped$')
            f=$(line_no "$T/seg" '^color=off$')
            if [ "$n" -eq "$k" ] && [ "$e" -gt 0 ] && [ "$s" -eq $((e + 1)) ] && [ "$f" -gt "$s" ] &&
                ! grep -q '^ERR' "$T/seg"; then
                ok "$b: $((k * 8 + 12)) bytes in one write during a run (ring ${ring}): $k status replies, then stop and show"
            else
                fail "$b: $((k * 8 + 12)) bytes in one write during a run (ring ${ring}): $k status replies, then stop and show" \
                    "$n status replies; $(grep -v '^t=' "$T/seg" | head -n 12)"
            fi
            echo "# $b: a burst of $((k * 8 + 12)) bytes during a run: $n of $k status replies"
        else
            fail "$b: a run restarted streams" "$(tail -c 300 "$T/rx")"
        fi
    else
        fail "$b: a run started by a burst of 4 commands streams" "$(tail -c 300 "$T/rx")"
    fi

    # The uno's ring holds 64 bytes: a long burst during a run overflows it,
    # and status says how many bytes were lost. (Under QEMU the bytes come as
    # fast as the interrupt takes them, at a pace the host sets, so how many
    # a burst loses is not fixed there: this test is the uno's.)
    case $b in
    uno)
        mark
        send 'run\r\n'
        if wait_since '^t=50 ' 60; then
            mark
            i=0
            xs=
            while [ "$i" -lt 60 ]; do xs="${xs}xxxxxxxxxx"; i=$((i + 1)); done
            send "$xs"
            # The 600 bytes take 56 ms at line rate; then the line end, alone
            # (again if it found the ring full too).
            n=0
            while [ "$n" -lt 20 ] && ! since | grep -q '^ERR 6 '; do
                sleep 1
                send '\r\n'
                wait_since '^ERR 6 ' 3 || :
                n=$((n + 1))
            done
            send 'stop\r\n'
            wait_since '^OK stopped$' 60 || :
            mark
            send 'status\r\n'
            wait_end 'OK\n> ' 60 || :
            lost=$(since | sed -n 's/^state=idle rx_lost=\([0-9]*\)$/\1/p')
            if [ -n "$lost" ] && [ "$lost" -gt 0 ] && [ "$lost" -lt 600 ]; then
                ok "$b: 600 bytes in one write during a run overflow the 64-byte ring: status counts them (rx_lost=$lost)"
            else
                fail "$b: 600 bytes in one write during a run overflow the 64-byte ring: status counts them" \
                    "$(since | grep -v '^t=' | head -n 5)"
            fi
            echo "# $b: 600 bytes sent during a run, rx_lost=$lost"
        else
            fail "$b: a second run streams" "$(tail -c 300 "$T/rx")"
        fi
        ;;
    esac
    mark
    send 'status\r\n'
    wait_end 'OK\n> ' 30 || :
    echo "# $b: at the end: $(since | grep '^state=')"
    kill "$CAT_PID" 2>/dev/null || :
    kill "$EMU_PID" 2>/dev/null || :
    wait "$EMU_PID" 2>/dev/null || :
    EMU_PID=
    if grep -q '^simavr_run: real UART:' "$T/emu.err"; then
        summary=$(grep '^simavr_run: real UART:' "$T/emu.err")
        echo "# $b: $summary"
        if printf '%s\n' "$summary" | grep -q ' 0 lost to overrun$'; then
            ok "$b: the USART never overran: its interrupt took every byte at line rate"
        else
            fail "$b: the USART never overran: its interrupt took every byte at line rate" "$summary"
        fi
    fi
    stop_bg

    # --- a script piped into make run: all its bytes there before the board starts --
    printf 'status\r\nset L 77\r\nshow\r\n' >"$T/script"
    : >"$T/pipe.out"
    sh -c "exec $term_cmd" <"$T/script" >"$T/pipe.out" 2>"$T/pipe.err" &
    BG_PID=$!
    wait_for "$T/pipe.out" '^format=' 60 || :
    stop_bg
    tr -d '\r' <"$T/pipe.out" >"$T/seg"
    if grep -q '^> status$' "$T/seg" && grep -q '^state=idle rx_lost=0$' "$T/seg" &&
        grep -qx 'L=77' "$T/seg" && ! grep -q '^ERR' "$T/seg"; then
        ok "$b: a script piped into make run loses none of its first bytes"
    else
        fail "$b: a script piped into make run loses none of its first bytes" \
            "$(head -n 8 "$T/seg"; cat "$T/pipe.err")"
    fi

    # --- make run at a terminal (script(1) gives it one) ------------------------------
    if command -v script >/dev/null 2>&1; then
        rm -f "$T/tty_in" "$T/rc" "$T/before" "$T/after"
        mkfifo "$T/tty_in"
        : >"$T/tty.out"
        script -qec "stty -g >'$T/before'; $term_cmd; echo rc=\$? >'$T/rc'; stty -g >'$T/after'" \
            /dev/null <"$T/tty_in" >"$T/tty.out" 2>&1 &
        BG_PID=$!
        exec 5>"$T/tty_in"
        wait_for "$T/tty.out" 'protocol=2' 60 || :
        printf 'set mcs 0\r' >&5
        wait_for "$T/tty.out" '^OK$' 30 || :
        printf 'run\r' >&5
        wait_for "$T/tty.out" '^t=100 ' 60 || :
        printf '\003' >&5
        wait_for "$T/tty.out" '^OK stopped$' 30 || :
        printf '\001x' >&5
        n=0
        while [ ! -s "$T/after" ] && [ "$n" -lt 100 ]; do sleep 0.1; n=$((n + 1)); done
        exec 5>&-
        wait "$BG_PID" 2>/dev/null || :
        BG_PID=
        tr -d '\r' <"$T/tty.out" >"$T/seg"
        echoes=$(grep -c 'set mcs 0' "$T/seg" || :)
        if grep -q '^OK stopped$' "$T/seg" && [ "$echoes" -eq 1 ] &&
            grep -qx 'rc=0' "$T/rc" 2>/dev/null && [ -s "$T/before" ] &&
            cmp -s "$T/before" "$T/after"; then
            ok "$b: make run at a terminal: Ctrl-C reaches the board, one echo, Ctrl-A x quits, the terminal restored"
        else
            fail "$b: make run at a terminal: Ctrl-C reaches the board, one echo, Ctrl-A x quits, the terminal restored" \
                "echoes of 'set mcs 0': $echoes; $(cat "$T/rc" 2>/dev/null); $(grep -v '^t=' "$T/seg" | tail -n 6)"
        fi
    else
        ok "$b: make run at a terminal: skipped (no script(1))"
    fi
    echo "# $b: $(($(date +%s) - start)) s"
done

tally
