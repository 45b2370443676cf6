#!/bin/sh
# monitor_leave_test.sh - antjam monitor leaves a board as it found it, over
# real pseudo-terminals, against `antjam console --pty` and the boards given:
# a monitor that ends while its own run or demo goes on (SIGINT, SIGTERM,
# --duration, an ERR to a later --send, --timeout) stops that run and waits
# for the board's reply, so that the next monitor finds the board idle and
# records the reference run as the host has it (no ERR 7 busy, no 10 s
# without a prompt); and a first --send stop, sent to a board in the middle
# of a run started elsewhere, gets stop's own reply and the commands after it
# go on.
#   usage: sh tests/scripts/monitor_leave_test.sh build/host/antjam [BOARD=PTY-COMMAND ...]
# Each BOARD=PTY-COMMAND starts that board's console firmware with its serial
# line on a pseudo-terminal and prints the pty's path ("make -s BOARD=x
# pty-cmd" gives it).
# Prints "ok - name" or "FAIL - name" per check, then "N passed, M failed";
# exits 1 when any check failed.
set -eu

USAGE="path-to-antjam [BOARD=PTY-COMMAND ...]"
. "$(dirname "$0")/monitor_lib.sh"

# antjam console --pty ends when its last peer closes the pty; a board does
# not. hold keeps the pty open (a process that reads nothing) so that the
# console outlives each monitor as a board would.
HOLD_PID=
hold() {
    sleep 3600 <"$PTY" &
    HOLD_PID=$!
}
stop_hold() {
    if [ -n "$HOLD_PID" ]; then
        kill "$HOLD_PID" 2>/dev/null || :
        wait "$HOLD_PID" 2>/dev/null || :
        HOLD_PID=
    fi
}
trap 'stop_hold; stop_emu; rm -rf "$T"' EXIT

said() { grep -qxF "antjam monitor: $1" "$T/err"; }
# first ARGS...: a monitor on $PTY in the background (MPID), its output in
# $T/first.out and $T/first.err; sig N SIGNAL: once it has printed N lines
# (30 s at most), send it SIGNAL; fin: its status into $rc, its stderr into
# $T/err.
first() {
    : >"$T/first.out" # there before sig looks, whenever the child opens it
    "$AJ" monitor "$PTY" "$@" >"$T/first.out" 2>"$T/first.err" &
    MPID=$!
}
sig() {
    n=0
    while [ "$(grep -c '' "$T/first.out")" -lt "$1" ] && [ "$n" -lt 300 ]; do
        sleep 0.1
        n=$((n + 1))
    done
    kill "-$2" "$MPID" 2>/dev/null || : # one that already ended fails its check
}
fin() {
    rc=0
    wait "$MPID" || rc=$?
    cp "$T/first.err" "$T/err"
}
stopped() { said "$PTY: stop sent to end the run it started: OK stopped"; }
# next_ok NAME TIMEOUT: the next monitor on $PTY finds the board idle: the
# reference run's parameters set (those a demo or run before may have left)
# and the run recorded as the host has it, without waiting 10 s for a prompt
# and without ERR 7 busy.
next_ok() {
    rc=0
    timeout 120 "$AJ" monitor "$PTY" --send 'set format text' --send 'set L 500' \
        --send 'set rho 0.075' --send 'set seed 1' --send 'set mcs 200' --send 'set every 20' \
        --send run --timeout "$2" >"$T/out" 2>"$T/err" || rc=$?
    if [ "$rc" -eq 0 ] && cmp -s "$T/out" "$T/host" && ! grep -q 'no prompt\|busy' "$T/err"; then
        ok "$1: then the next monitor finds the board idle and records the reference run"
    else
        fail "$1: then the next monitor finds the board idle and records the reference run" \
            "status $rc; $(cat "$T/err"; diff "$T/host" "$T/out" | head -n 5)"
    fi
}

# scenarios NAME TIMEOUT: each way of leaving, on $PTY, each followed by
# next_ok.
scenarios() {
    first --send demo --timeout 120
    sig 3 INT
    fin
    expect "$1: SIGINT to a monitor that sent demo: exit 1, stop sent, OK stopped awaited" \
        '[ $rc -eq 1 ] && said interrupted && stopped'
    next_ok "$1, demo and SIGINT" "$2"

    first --send 'set mcs 0' --send 'set every 20' --send run --timeout 120
    sig 3 TERM
    fin
    expect "$1: SIGTERM to a monitor that sent run (mcs 0): exit 1, stop sent, OK stopped awaited" \
        '[ $rc -eq 1 ] && said interrupted && stopped'
    next_ok "$1, run and SIGTERM" "$2"

    mon "$PTY" --send 'set mcs 0' --send 'set every 20' --send run --duration 1 --timeout 120
    expect "$1: --duration 1 on a run of mcs 0: exit 0 with the stopped run's end line" \
        '[ $rc -eq 0 ] && grep -q "^t=20 " "$T/out" && tail -n 1 "$T/out" | grep -q "^end mcs=" &&
         ! stopped'
    next_ok "$1, --duration" "$2"

    mon "$PTY" --send 'set mcs 0' --send 'set every 20' --send run --send 'set f 2' --timeout 120
    expect "$1: a --send after run gets ERR 7 busy: exit 1, the run stopped" \
        '[ $rc -eq 1 ] && grep -q "^antjam monitor: '"'"'set f 2'"'"': ERR 7 " "$T/err" && stopped'
    next_ok "$1, an ERR after run" "$2"

    mon "$PTY" --send 'set mcs 0' --send 'set every 20' --send run --timeout 2
    expect "$1: --timeout 2 during a run of mcs 0: exit 1, the run stopped" \
        '[ $rc -eq 1 ] && said "$PTY: timeout: no end line within 2 s" && stopped'
    next_ok "$1, --timeout" "$2"

    # A run started from another terminal, still going: stop first gets its
    # own reply (OK stopped), at once, and the commands after it go on.
    printf 'set mcs 0\r\nrun\r\n' >"$PTY"
    sleep 1
    rc=0
    timeout 120 "$AJ" monitor "$PTY" --send stop --send reset --send 'set mcs 200' \
        --send 'set every 20' --send run --timeout "$2" >"$T/out" 2>"$T/err" || rc=$?
    expect "$1: --send stop first, a run from elsewhere going: stop's reply, then the reference run" \
        '[ $rc -eq 0 ] && cmp -s "$T/out" "$T/host" && ! grep -q "no prompt\|busy" "$T/err"'
    next_ok "$1, --send stop first" "$2"
}

if start_emu "'$AJ' console --pty"; then
    hold
    start=$(date +%s)
    scenarios "antjam console --pty" 20
    echo "# antjam console --pty: $(($(date +%s) - start)) s"
else
    fail "antjam console --pty prints its pty path" "$(cat "$T/emu.err")"
fi
stop_emu
stop_hold

for spec in "$@"; do
    board=${spec%%=*}
    if start_emu "${spec#*=}"; then
        start=$(date +%s)
        scenarios "$board" 60
        echo "# $board: $(($(date +%s) - start)) s"
    else
        fail "$board: the emulator prints its pty path" "$(cat "$T/emu.err")"
    fi
    stop_emu
done

tally
