#!/bin/sh
# monitor_state_test.sh - antjam monitor's states (docs/protocol.md, "Recording
# a run"), each way into and out of them, over pseudo-terminals: against a
# scripted board (fake_board.py) that plays what no real board sends on cue
# (the end of an earlier run, a reset, a corrupted end line), and against
# `antjam console --pty`.
#   usage: sh tests/scripts/monitor_state_test.sh build/host/antjam
# Prints "ok - name" or "FAIL - name" per check, then "N passed, M failed";
# exits 1 when any check failed.
set -eu

USAGE="path-to-antjam"
. "$(dirname "$0")/monitor_lib.sh"

FAKE=$(dirname "$0")/fake_board.py
BANNER='antjam 0.1.0 board=fake clock=1 max_l=500 protocol=2'
END=$(tail -n 1 "$T/host")
# Steps of a fake board's script (fake_board.py): step LINE...: the lines as
# they are; greet: the banner and the prompt, as a board sends them at reset;
# answer CMD [REPLY]: wait for CMD, echo it, then REPLY (OK) and the prompt;
# the_run [N]: wait for run, then OK running, the host's first N lines (all),
# OK done and the prompt.
step() { printf '%s\n' "$@"; }
greet() { step "> $BANNER\\r\\n> "; }
answer() { step "< $1" "> $1\\r\\n${2:-OK}\\r\\n> "; }
setup() { answer 'set mcs 200'; answer 'set every 20'; }
the_run() {
    step "< run" "> run\\r\\nOK running\\r\\n"
    head -n "${1:-11}" "$T/host" | sed 's/^/= /'
    step "> OK done\\r\\n> "
}
# bad TEXT: TEXT as a stats line whose checksum does not hold (that of TEXT
# with one more byte, as if a byte was lost on the way).
bad() { step "> $1*$(ck "${1}x" | tr -d '\r\n' | sed 's/.*\*//')\\r\\n"; }
# fake NAME: the fake board playing $T/NAME.play (what the monitor sends in
# $T/NAME.log), its pty in $PTY.
fake() {
    : >"$T/$1.log"
    start_emu "python3 '$FAKE' '$T/$1.play' '$T/$1.log'"
}
# mon ARGS...: as monitor_lib.sh's, but stopped by timeout(1) after 60 s, so
# that a monitor that would wait for ever fails its check (status 124)
# rather than hold up the suite.
mon() {
    rc=0
    timeout 60 "$AJ" monitor "$@" >"$T/out" 2>"$T/err" || rc=$?
}
# std ARGS...: on $PTY, the reference run's commands, as monitor_pty_test.sh sends them.
std() { mon "$PTY" --send 'set mcs 200' --send 'set every 20' --send run "$@"; }
# said TEXT: the monitor's stderr has the line "antjam monitor: TEXT".
said() { grep -qxF "antjam monitor: $1" "$T/err"; }
host_run() { cmp -s "$T/out" "$T/host" && summary 11 0 0; }

if ! command -v python3 >/dev/null 2>&1; then
    echo "# skipped: the scripted board (no python3)"
    tally
    exit
fi

# --- waiting for the prompt ------------------------------------------------------
# The end of a run started from another terminal: what it said waits in the
# line's buffer (its echoes, each after a "> "; a reply ERR to it), then its
# last lines come while the monitor waits.
{
    greet
    step "> set mcs 100\\r\\nOK\\r\\n> set f 2\\r\\n$E_RANGE\\r\\n> run\\r\\nOK running\\r\\n"
    step "= t=50 J=0.0000 v=0.4264 S=2.63 n=5.3" "~ 0.5" "= t=100 J=0.0600 v=0.7707 S=2.96 n=5.7"
    step "= end mcs=100 J=0.030000 v=0.598533 S=2.7912 n_bar=5.470 T_leaving=2.273" \
        "> OK done\\r\\n> "
    setup
    the_run
} >"$T/stale.play"
if fake stale; then
    std --csv "$T/rec.csv" --timeout 30
    expect "waiting for the prompt: another run's lines, its ERR, its end line are not taken" \
        '[ $rc -eq 0 ] && host_run && cmp -s "$T/rec.csv" "$T/host.csv" &&
         said "$PTY: 3 stats lines came before the run'"'"'s OK running (another run'"'"'s) and were not taken"'
fi
stop_emu
# The same while the board still answers commands pasted there: each "> "
# is followed by the next echo 20 ms later, so it is no prompt yet. (The
# board's first answer waits for the monitor's first empty line, so that the
# monitor is reading.)
{
    step "<" "> > set mcs 100\\r\\nOK\\r\\n> " "~ 0.02" "> set every 50\\r\\nOK\\r\\n> " "~ 0.02"
    step "> run\\r\\nOK running\\r\\n" "~ 0.3" "= t=50 J=0.0000 v=0.4264 S=2.63 n=5.3"
    step "= end mcs=100 J=0.030000 v=0.598533 S=2.7912 n_bar=5.470 T_leaving=2.273" \
        "> OK done\\r\\n> "
    setup
    the_run
} >"$T/paste.play"
if fake paste; then
    std --timeout 30
    expect "waiting for the prompt: a '> ' that an echo follows within 0.1 s is not the prompt" \
        '[ $rc -eq 0 ] && host_run &&
         said "$PTY: 2 stats lines came before the run'"'"'s OK running (another run'"'"'s) and were not taken"'
fi
stop_emu
# A board that never sends its prompt (and ignores empty lines) but answers.
{ setup; the_run; } >"$T/mute.play"
if fake mute; then
    std --timeout 30
    expect "waiting for the prompt, none in 10 s: the commands sent anyway, the run recorded" \
        '[ $rc -eq 0 ] && host_run && said "$PTY: no prompt within 10 s; sending anyway"'
fi
stop_emu
step "~ 0.5" "!" >"$T/gone.play"
if fake gone; then
    std --timeout 30
    expect "waiting for the prompt, the device closes: exit 1, 'device closed before the prompt'" \
        '[ $rc -eq 1 ] && said "$PTY: device closed before the prompt" && ! grep -q set "$T/gone.log"'
fi
stop_emu
: >"$T/silent.play"
if fake silent; then
    std --timeout 0.5
    expect "waiting for the prompt, --timeout 0.5: exit 1, 'no prompt within 0.5 s'" \
        '[ $rc -eq 1 ] && said "$PTY: timeout: no prompt within 0.5 s"'
fi
stop_emu

# --- commands sent -----------------------------------------------------------------
# The answer to an empty line (echo, banner, prompt) may come just after the
# prompt, before the first command's reply: not a reset.
{ greet; step "< set mcs 200" "> \\r\\n$BANNER\\r\\n> set mcs 200\\r\\nOK\\r\\n> "
  answer 'set every 20'; the_run; } >"$T/nudge.play"
if fake nudge; then
    std --timeout 30
    expect "commands sent: a banner before the first reply (an empty line's answer) changes nothing" \
        '[ $rc -eq 0 ] && host_run'
fi
stop_emu
# A stats line between run and its OK running is not the run's yet.
{ greet; setup; step "< run" "> run\\r\\n"; step "= t=5 J=0.0000 v=0.1 S=2.0 n=4.0"
  step "> OK running\\r\\n"; sed 's/^/= /' "$T/host"; step "> OK done\\r\\n> "; } >"$T/early.play"
if fake early; then
    std --timeout 30
    expect "commands sent: a stats line before the run's OK running is not taken" \
        '[ $rc -eq 0 ] && host_run && said "$PTY: 1 stats lines came before the run'"'"'s OK running (another run'"'"'s) and were not taken"'
fi
stop_emu
# A board that starts again between two commands has lost what was set.
{ greet; answer 'set mcs 200'; step "< set every 20" "> set every 20\\r\\n$BANNER\\r\\n> "
  the_run; } >"$T/reset.play"
if fake reset; then
    std --timeout 30
    expect "commands sent, a banner after a reply: exit 1, 'what was set is lost', run not sent" \
        '[ $rc -eq 1 ] && [ ! -s "$T/out" ] && ! grep -q "^run" "$T/reset.log" &&
         said "$PTY: the board started again (its banner came) after '"'"'set mcs 200'"'"': what was set is lost"'
fi
stop_emu
{ greet; answer 'set f 0.3'; step "< show" "> show\\r\\nf=0.3\\r\\nOK\\r\\n> "; } >"$T/setup.play"
if fake setup; then
    mon "$PTY" --send 'set f 0.3' --send show --timeout 5
    expect "commands sent, set-up only: exit 0 once the last reply has come" \
        '[ $rc -eq 0 ] && [ ! -s "$T/out" ] && summary 0 0 0'
fi
stop_emu
{ greet; answer 'set f 0.3'; } >"$T/noreply.play"
if fake noreply; then
    mon "$PTY" --send 'set f 0.3' --send show --timeout 20
    expect "commands sent, set-up only, the last unanswered for 5 s: exit 1, 'no reply'" \
        '[ $rc -eq 1 ] && said "no reply to '"'"'show'"'"' within 5 s" && ! grep -q timeout "$T/err"'
fi
stop_emu
{ greet; step "< set mcs 200" "~ 1" "!"; } >"$T/gone2.play"
if fake gone2; then
    std --timeout 30
    expect "commands sent, the device closes: exit 1, 'device closed before the reply to ...'" \
        '[ $rc -eq 1 ] && said "$PTY: device closed before the reply to '"'"'set mcs 200'"'"'"'
fi
stop_emu
if start_emu "'$AJ' console --pty"; then
    mon "$PTY" --send 'set f 0.3' --send 'set L 100' --send show --timeout 20
    expect "antjam console --pty, set-up commands only: exit 0 after the replies" \
        '[ $rc -eq 0 ] && [ ! -s "$T/out" ] && summary 0 0 0'
fi
stop_emu

# --- replies paired with their commands by the echo --------------------------------
# A run going when the monitor opens the port, which ends on its own just as
# the monitor's stop arrives: its end line and OK done come before stop's
# echo and are no reply to stop (stop's own, idle, is OK, 0.3 s later: read
# apart). The stop goes as soon as the run is seen streaming, not after 10 s
# without a prompt.
{ step "= t=50 J=0.0000 v=0.4264 S=2.63 n=5.3" "< stop"
  step "= end mcs=100 J=0.030000 v=0.598533 S=2.7912 n_bar=5.470 T_leaving=2.273"
  step "> OK done\\r\\n> " "~ 0.3" "> stop\\r\\nOK\\r\\n> "; setup; the_run; } >"$T/cross.play"
if fake cross; then
    mon "$PTY" --send stop --send 'set mcs 200' --send 'set every 20' --send run --timeout 30
    expect "paired: an earlier run's OK done before stop's echo is not stop's reply; the run recorded" \
        '[ $rc -eq 0 ] && host_run && ! grep -q "no prompt" "$T/err" &&
         said "$PTY: 2 stats lines came before the run'"'"'s OK running (another run'"'"'s) and were not taken"'
fi
stop_emu
# A reply that comes after its 5 s, once the next command is sent, is not
# the next command's (each reply comes 0.3 s after the one before: read apart).
{ greet; step "< set f 0.3" "~ 5.5" "> set f 0.3\\r\\nOK\\r\\n> " "~ 0.3"
  answer 'set mcs 200'; step "~ 0.3"; answer 'set every 20'; step "~ 0.3"; the_run; } >"$T/late.play"
if fake late; then
    mon "$PTY" --send 'set f 0.3' --send 'set mcs 200' --send 'set every 20' --send run --timeout 40
    expect "paired: a reply late for its command is not taken for the next one; the run recorded" \
        '[ $rc -eq 0 ] && host_run && said "no reply to '"'"'set f 0.3'"'"' within 5 s"'
fi
stop_emu

# --- leaving: the run it started is stopped ----------------------------------------------
# bg_mon ARGS...: the monitor in the background on $PTY; lines_then N SIGNAL:
# once its stdout has N lines (10 s at most), SIGNAL to it; fin: its status
# into $rc.
bg_mon() {
    : >"$T/out" # emptied now: lines_then must not count an earlier check's lines
    "$AJ" monitor "$PTY" "$@" >"$T/out" 2>"$T/err" &
    mpid=$!
}
fin() {
    rc=0
    wait "$mpid" || rc=$?
}
lines_then() {
    n=0
    while [ "$(grep -c '' "$T/out")" -lt "$1" ] && [ "$n" -lt 100 ]; do sleep 0.1; n=$((n + 1)); done
    kill "-$2" "$mpid" 2>/dev/null || : # one that already ended fails its check
}
{ greet; setup; the_run 6 | sed '$d'; step "< stop" "> stop\\r\\n" "= $END" "> OK stopped\\r\\n> "; } >"$T/int.play"
if fake int; then
    bg_mon --send 'set mcs 200' --send 'set every 20' --send run --timeout 30
    lines_then 6 INT
    fin
    expect "leaving on SIGINT: stop sent, its OK stopped awaited, exit 1, the records before it kept" \
        '[ $rc -eq 1 ] && said interrupted && grep -q "^stop" "$T/int.log" &&
         said "$PTY: stop sent to end the run it started: OK stopped" &&
         [ "$(cat "$T/out")" = "$(head -n 6 "$T/host")" ]'
fi
stop_emu
{ greet; setup; the_run 6 | sed '$d'; } >"$T/deaf.play"
if fake deaf; then
    bg_mon --send 'set mcs 200' --send 'set every 20' --send run --timeout 30
    lines_then 6 TERM
    fin
    expect "leaving on SIGTERM, stop unanswered: exit 1 after 5 s, 'may still be going'" \
        '[ $rc -eq 1 ] && grep -q "^stop" "$T/deaf.log" &&
         said "$PTY: no reply to '"'"'stop'"'"' within 5 s: the run it started may still be going"'
fi
stop_emu
{ greet; setup; the_run 6 | sed '$d'; step "< stop" "> stop\\r\\n" "= $END" "> OK stopped\\r\\n> "; } >"$T/dur.play"
{ head -n 6 "$T/host"; echo "$END"; } >"$T/dur.want"
if fake dur; then
    std --duration 1 --csv "$T/rec.csv" --timeout 30
    expect "--duration 1: stop sent after 1 s of the run, its end line printed, exit 0" \
        '[ $rc -eq 0 ] && cmp -s "$T/out" "$T/dur.want" && summary 7 0 0 &&
         [ "$(cat "$T/rec.csv")" = "$(head -n 7 "$T/host.csv")" ] && grep -q "^stop" "$T/dur.log"'
fi
stop_emu
{ greet; setup; the_run 6 | sed '$d'; step "< stop" "> stop\\r\\n"; bad "$END"; step "> OK stopped\\r\\n> "; } >"$T/dur2.play"
if fake dur2; then
    std --duration 1 --timeout 30
    expect "--duration 1, the end line corrupted: exit 1 at OK stopped, 'no end line read'" \
        '[ $rc -eq 1 ] && said "$PTY: the run ended (OK stopped) with no end line read: it was corrupted or lost"'
fi
stop_emu

# --- its run ---------------------------------------------------------------------------
# The end line, the CSV header corrupted; the run's OK done or its prompt follow.
{ greet; setup; step "< run" "> run\\r\\nOK running\\r\\n"; sed '$d; s/^/= /' "$T/host"
  bad "$END"; step "> OK done\\r\\n> "; } >"$T/noend.play"
grep -v '^end ' "$T/host" >"$T/host.noend"
if fake noend; then
    std --csv "$T/rec.csv" --timeout 20
    expect "its run, the end line corrupted, then OK done: exit 1 at OK done, the records kept" \
        '[ $rc -eq 1 ] && cmp -s "$T/out" "$T/host.noend" && summary 10 1 0 &&
         cmp -s "$T/rec.csv" "$T/host.csv" &&
         said "$PTY: the run ended (OK done) with no end line read: it was corrupted or lost"'
fi
stop_emu
{ greet; answer 'set format csv'; setup; step "< run" "> run\\r\\nOK running\\r\\n"
  bad "t,J,v,S,n"
  to_csv "$T/host" | sed '1d; s/^/= /'; step "= end,0.075000,0.766333,2.7855,5.170" "> OK done\\r\\n> "
} >"$T/nohdr.play"
if fake nohdr; then
    mon "$PTY" --send 'set format csv' --send 'set mcs 200' --send 'set every 20' --send run \
        --timeout 20
    expect "its run, the CSV header corrupted: rows not data, exit 1 at OK done" \
        '[ $rc -eq 1 ] && [ ! -s "$T/out" ] && summary 0 1 11 &&
         said "$PTY: the run ended (OK done) with no end line read: it was corrupted or lost"'
fi
stop_emu
{ greet; setup; step "< run" "> run\\r\\nOK running\\r\\n"; sed '$d; s/^/= /' "$T/host"
  bad "$END"; step "> OK dxne\\r\\n> "; } >"$T/prompt.play"
if fake prompt; then
    std --timeout 20
    expect "its run, end line and OK done corrupted: exit 1 at the prompt" \
        '[ $rc -eq 1 ] && cmp -s "$T/out" "$T/host.noend" && summary 10 1 0 &&
         said "$PTY: the board'"'"'s prompt came (the run is over) with no end line read: it was corrupted or lost"'
fi
stop_emu
# A board that starts again mid-run (into a run of its own, as the demo
# firmware does at power-on): its lines are not joined to the run's.
{ greet; setup; the_run 5 | sed '$d'; greet; sed -n '6,$s/^/= /p' "$T/host"; } >"$T/reboot.play"
if fake reboot; then
    std --timeout 20
    expect "its run, a banner mid-run: exit 1, the records before it only, nothing joined" \
        '[ $rc -eq 1 ] && [ "$(cat "$T/out")" = "$(head -n 5 "$T/host")" ] && summary 5 0 0 &&
         said "$PTY: the board started again (its banner came) during the run: the recording ends there, without the end line"'
fi
stop_emu
{ greet; setup; the_run 6 | sed '$d'; } >"$T/slow.play"
if fake slow; then
    std --timeout 2
    expect "its run, --timeout 2: exit 1, 'no end line within 2 s', the records kept" \
        '[ $rc -eq 1 ] && [ "$(cat "$T/out")" = "$(head -n 6 "$T/host")" ] &&
         said "$PTY: timeout: no end line within 2 s"'
fi
stop_emu
if start_emu "'$AJ' console --pty"; then
    "$AJ" monitor "$PTY" --send 'set mcs 0' --send run --timeout 20 >"$T/out" 2>"$T/err" &
    mpid=$!
    sleep 1
    kill -INT "$mpid"
    rc=0
    wait "$mpid" || rc=$?
    expect "its run, SIGINT: exit 1, 'interrupted'" '[ $rc -eq 1 ] && said "interrupted"'
fi
stop_emu

# --- listening (no --send) -------------------------------------------------------------
{ greet; step "~ 0.5" "> run\r\nOK running\r\n"; sed '$d; s/^/= /' "$T/host"; bad "$END"
  step "> OK done\r\n> "; } >"$T/listen.play"
if fake listen; then
    mon "$PTY" --timeout 10
    expect "listening, the end line corrupted: exit 1 at OK done, not a wait for ever" \
        '[ $rc -eq 1 ] && cmp -s "$T/out" "$T/host.noend" && summary 10 1 0 &&
         said "$PTY: the run ended (OK done) with no end line read: it was corrupted or lost"'
fi
stop_emu

tally
