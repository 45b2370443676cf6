#!/bin/sh
# monitor_pty_test.sh - antjam monitor end to end over real pseudo-terminals
# against `antjam console --pty` and emulated boards, where it sends commands,
# records a run, and must get the host's values exactly.
#   usage: sh tests/scripts/monitor_pty_test.sh build/host/antjam [BOARD=PTY-COMMAND ...]
# Each BOARD=PTY-COMMAND starts that board's console firmware with its serial
# line on a pseudo-terminal and prints the pty's path ("make -s BOARD=x
# pty-cmd" gives it).
# Prints "ok - name" or "FAIL - name" per check, then "N passed, M failed";
# exits 1 when any check failed.
set -eu

USAGE="path-to-antjam [BOARD=PTY-COMMAND ...]"
. "$(dirname "$0")/monitor_lib.sh"

# --- end to end over pseudo-terminals ---------------------------------------------
# session NAME TIMEOUT: on $PTY, send the identity run's commands, record it,
# and compare with the host.
session() {
    mon "$PTY" --send 'set mcs 200' --send 'set every 20' --send run \
        --csv "$T/rec.csv" --timeout "$2"
    if [ "$rc" -eq 0 ] && cmp -s "$T/out" "$T/host" && cmp -s "$T/rec.csv" "$T/host.csv" &&
        summary 11 0 0; then
        ok "$1: set mcs 200, set every 20, run: the host's 10 records and end line, in CSV too"
    else
        fail "$1: set mcs 200, set every 20, run: the host's 10 records and end line, in CSV too" \
            "status $rc; $(cat "$T/err"; diff "$T/host" "$T/out" | head -n 5)"
    fi
}

# session_on NAME COMMAND TIMEOUT: start COMMAND (start_emu), run the session
# on its pty under NAME, stop it; a COMMAND that prints no pty path fails.
session_on() {
    if start_emu "$2"; then
        session "$1" "$3"
    else
        fail "$1: the emulator prints its pty path" "$(cat "$T/emu.err")"
    fi
    stop_emu
}

# stale_run NAME COMMAND: a run started from another terminal (which read
# what the board said, up to OK running, and closed) is still going when the
# monitor opens the port: its records and end line from then on are not the
# monitor's run, which must be the host's. Under simavr the uno runs 400 MCS
# at L = 500 in about 2 s; the monitor opens the port within 0.1 s or so of
# that run's OK running.
stale_run() {
    if start_emu "$2"; then
        cat "$PTY" >"$T/first.out" &
        cat_pid=$!
        printf 'set mcs 400\r\nset every 100\r\nrun\r\n' >"$PTY"
        n=0
        while ! grep -q 'OK running' "$T/first.out" && [ "$n" -lt 200 ]; do
            sleep 0.05
            n=$((n + 1))
        done
        kill "$cat_pid"
        wait "$cat_pid" 2>/dev/null || :
        mon "$PTY" --send 'set L 64' --send 'set N 25' --send 'set mcs 40' --send 'set every 10' \
            --send run --csv "$T/rec.csv" --timeout 90
        "$AJ" sca --L 64 --N 25 --f 0 --mcs 40 --every 10 --seed 1 >"$T/want"
        to_csv "$T/want" >"$T/want.csv"
        expect "$1: a run from another terminal still going: its lines left out, the own run recorded" \
            '[ $rc -eq 0 ] && cmp -s "$T/out" "$T/want" && cmp -s "$T/rec.csv" "$T/want.csv" &&
             grep -qx "antjam monitor: $PTY: [1-5] stats lines came before the run'"'"'s OK running (another run'"'"'s) and were not taken" "$T/err"'
    else
        fail "$1: the emulator prints its pty path" "$(cat "$T/emu.err")"
    fi
    stop_emu
}

if "$AJ" console --help >/dev/null 2>&1; then
    start=$(date +%s)
    session_on "antjam console --pty" "'$AJ' console --pty" 30
    if start_emu "'$AJ' console --pty"; then
        mon "$PTY" --send 'set format csv' --send 'set mcs 200' --send 'set every 20' --send run \
            --csv "$T/rec.csv" --timeout 30
        grep '^t=' "$T/host" >"$T/host.t"
        if [ "$rc" -eq 0 ] && summary 12 0 0 && cmp -s "$T/rec.csv" "$T/host.csv" &&
            [ "$(grep '^t=' "$T/out")" = "$(cat "$T/host.t")" ] &&
            [ "$(tail -n 1 "$T/out")" = "end J=0.075000 v=0.766333 S=2.7855 n=5.170" ]; then
            ok "antjam console --pty, set format csv: header, the host's values, the end row"
        else
            fail "antjam console --pty, set format csv: header, the host's values, the end row" \
                "status $rc; $(cat "$T/err" "$T/out")"
        fi
    fi
    stop_emu
    if "$AJ" langevin --help >/dev/null 2>&1 && start_emu "'$AJ' console --pty"; then
        "$AJ" langevin --L 500 --N 75 --f 0 --Gamma 0.245 --dt 1 --seed 1 --steps 3000 \
            --every 300 >"$T/host.lgv"
        mon "$PTY" --send 'set model langevin' --send 'set mcs 3000' --send 'set every 300' \
            --send run --timeout 30
        if [ "$rc" -eq 0 ] && summary 11 0 0 && cmp -s "$T/out" "$T/host.lgv"; then
            ok "antjam console --pty, model langevin: antjam langevin's lines"
        else
            fail "antjam console --pty, model langevin: antjam langevin's lines" \
                "status $rc; $(cat "$T/err"; diff "$T/host.lgv" "$T/out" | head -n 5)"
        fi
    else
        echo "# skipped: model langevin (no antjam langevin to compare with yet)"
    fi
    stop_emu
    if start_emu "'$AJ' console --pty"; then
        # 63 characters, the most a command may have: sent whole and obeyed.
        mon "$PTY" --send "$(printf 'set seed %054d' 1)" --send 'set mcs 200' \
            --send 'set every 20' --send run --timeout 30
        if [ "$rc" -eq 0 ] && cmp -s "$T/out" "$T/host"
        then ok "antjam console --pty: a --send of 63 characters is sent whole and obeyed"
        else fail "antjam console --pty: a --send of 63 characters is sent whole and obeyed" \
            "status $rc; $(cat "$T/err")"; fi
    fi
    stop_emu
    if start_emu "'$AJ' console --pty"; then
        mon "$PTY" --send 'set f 2' --send run --timeout 10
        if [ "$rc" -eq 1 ] && [ ! -s "$T/out" ] &&
            grep -qx "antjam monitor: 'set f 2': $E_RANGE" "$T/err"
        then ok "antjam console --pty: ERR to --send 'set f 2' on stderr, exit 1 before any record"
        else fail "antjam console --pty: ERR to --send 'set f 2' on stderr, exit 1 before any record" \
            "status $rc; $(cat "$T/err")"; fi
    fi
    stop_emu
    if start_emu "'$AJ' console --pty"; then
        (sleep 1; kill "$EMU_PID" 2>/dev/null) &
        mon "$PTY" --send 'set mcs 0' --send run --timeout 20
        if [ "$rc" -eq 1 ] && grep -qx "antjam monitor: $PTY: device closed before the end line" "$T/err"
        then ok "antjam console --pty killed mid-run: 'device closed', exit 1"
        else fail "antjam console --pty killed mid-run: 'device closed', exit 1" \
            "status $rc; $(cat "$T/err")"; fi
        wait
    fi
    stop_emu
    echo "# antjam console --pty: $(($(date +%s) - start)) s"
else
    fail "antjam console exists (for the end-to-end test over a pty)"
fi

for spec in "$@"; do
    board=${spec%%=*}
    start=$(date +%s)
    session_on "$board over its pty" "${spec#*=}" 90
    echo "# $board: $(($(date +%s) - start)) s"
    # An Uno whose port, once opened, resets it: its bootloader throws away
    # what comes in the first 1.5 s (simavr_run --boot-ms). The monitor must
    # wait for the prompt before its first command, or that command is lost.
    cmd=${spec#*=}
    case ${cmd%% *} in
    *simavr_run)
        session_on "$board, its first 1.5 s swallowed as by a bootloader" \
            "${cmd%% *} --boot-ms 1500 ${cmd#* }" 90
        stale_run "$board" "$cmd"
        ;;
    esac
done


tally
