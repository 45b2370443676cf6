#!/bin/sh
# monitor_view_test.sh - what antjam monitor shows on a terminal and reads in
# plot format. The live view, with stdout on a pseudo-terminal (script(1)):
# t and the jam state by the LED's rule (4n >= 3N, then 3n < N), each --show
# field with its value, sparkline and scale, N from a show reply on the line
# or from the show the monitor sends itself before run. Plot format (no
# checksum, no end line) over antjam console --pty: its lines accepted as
# records, the CSV with their columns. And --show's bad values.
#   usage: sh tests/scripts/monitor_view_test.sh build/host/antjam
# Prints "ok - name" or "FAIL - name" per check, then "N passed, M failed";
# exits 1 when any check failed.
set -eu

USAGE="path-to-antjam"
. "$(dirname "$0")/monitor_lib.sh"

# The demo's lattice for 800 MCS, as view lines, after show's N=25: the jam
# forms and melts twice.
DEMO_SET='set L 64\nset N 25\nset seed 202\nset every 16\nset mcs 800\nset format view\n'
printf "${DEMO_SET}show\nrun\n" | "$AJ" console >"$T/demo"
# The state the view must show after each record: t and JAM or free.
sed -n 's/.* t=\([0-9]*\) J=[^ ]* S=[^ ]* n=\([0-9.]*\)\*.*/\1 \2/p' "$T/demo" |
    awk '{ if (4 * $2 >= 75) j = 1; else if (3 * $2 < 25) j = 0; print "t=" $1, (j ? "JAM" : "free") }' \
        >"$T/states.want"
# on_tty OUT CMD: CMD (a shell command line) with stdout on a terminal; what
# the terminal got into OUT.
on_tty() {
    script -qc "$2" /dev/null >"$1" 2>&1 </dev/null || :
}
# states OUT: the state after each record, as the first line of each view showed it.
states() {
    tr -d '\033' <"$1" | grep -a -o 't=[0-9]*  \(\[7mJAM\|free\)' | sed 's/\[7m//; s/  / /'
}
# has OUT PATTERN: a line of the view (after its ESC [K) matches PATTERN (grep, basic).
has() { grep -aq "$(printf '\033')\\[K$2" "$1"; }
SPARK=$(printf '\342\226')
rc=0
: >"$T/err"

if ! command -v script >/dev/null 2>&1; then
    echo "# skipped: the live view (no script(1) to give the monitor a terminal)"
else
    on_tty "$T/tty" "'$AJ' monitor - <'$T/demo'"
    expect "live: n with its value, a sparkline and its scale 0..N (N=25 from the show reply)" \
        'has "$T/tty" "n  *[0-9.]*  $SPARK.*  0\\.\\.25"'
    expect "live: J with its value, a sparkline and its scale 0..the greatest J shown" \
        'has "$T/tty" "J  *0\\.[0-9]\\{4\\}  $SPARK.*  0\\.\\.0\\.[0-9]\\{4\\}"'
    states "$T/tty" >"$T/states"
    expect "live: after each record the state (JAM or free) by the LED's rule on its n" \
        'cmp -s "$T/states" "$T/states.want" && grep -q JAM "$T/states" && grep -q free "$T/states"'
    expect "live: JAM in reverse video, seen at a glance" \
        'grep -aq "$(printf "\\033")\\[7mJAM$(printf "\\033")\\[27m" "$T/tty"'
    on_tty "$T/tty" "'$AJ' monitor - --show n,J,S <'$T/demo'"
    expect "live, --show n,J,S: S too, with its scale" \
        'has "$T/tty" "S  *[0-9.]*  $SPARK.*  0\\.\\.[0-9]*\\.[0-9][0-9]"'
    grep -v '^N=' "$T/demo" >"$T/demo.non"
    on_tty "$T/tty" "'$AJ' monitor - <'$T/demo.non'"
    expect "live, no show reply on the line: N not known, said in place of the state" \
        'has "$T/tty" "t=800  jam state: N not known  bad=0"'
    # With --send the monitor asks show itself before run, for N.
    if start_emu "'$AJ' console --pty"; then
        on_tty "$T/tty" "'$AJ' monitor '$PTY' --send 'set L 64' --send 'set N 25' \
            --send 'set seed 202' --send 'set every 16' --send 'set mcs 800' --send run \
            --timeout 20"
        expect "live over a pty, --send run: N=25 from the show it sent, the states by the rule" \
            'has "$T/tty" "t=800  .*N=25  bad=0" &&
             [ "$(states "$T/tty")" = "$(cat "$T/states.want")" ]'
    else
        fail "antjam console --pty prints its pty path" "$(cat "$T/emu.err")"
    fi
    stop_emu
fi

# --- plot format over a pty --------------------------------------------------------------
# The same run's plot lines from antjam console: J per 1000 MCS, v in hundredths.
{ echo "Jx1000,vx100,S,n"
  printf 'set format plot\nset mcs 200\nset every 20\nrun\n' | "$AJ" console |
      grep '^Jx1000:' | tr -d '\r' | head -n 10 |
      sed 's/^Jx1000:\([^ ]*\) vx100:\([^ ]*\) S:\([^ ]*\) n:\([^ ]*\)$/\1,\2,\3,\4/'; } >"$T/plot.csv"
if start_emu "'$AJ' console --pty"; then
    mon "$PTY" --send 'set format plot' --send 'set mcs 200' --send 'set every 20' --send run \
        --csv "$T/rec.csv" --timeout 20
    expect "plot format: 10 lines accepted, none other, exit 0 at OK done" \
        '[ $rc -eq 0 ] && summary 10 0 0 && [ "$(grep -c "" "$T/out")" -eq 10 ]'
    expect "plot format: the CSV's columns are the plot line's (Jx1000,vx100,S,n), the console's values" \
        'cmp -s "$T/rec.csv" "$T/plot.csv"'
fi
stop_emu
if command -v script >/dev/null 2>&1 && start_emu "'$AJ' console --pty"; then
    on_tty "$T/tty" "'$AJ' monitor '$PTY' --send 'set format plot' --send 'set mcs 200' \
        --send 'set every 20' --send run --timeout 20"
    expect "plot format, live: the line count for t, n and J with their scales, N from show" \
        'has "$T/tty" "line 10  free  N=75  bad=0" && has "$T/tty" "n  *4\\.9  $SPARK.*  0\\.\\.75" &&
         has "$T/tty" "J  *0\\.1000  $SPARK.*  0\\.\\.0\\.2000"'
fi
stop_emu

# --- --show and --duration refused ------------------------------------------------------
for v in '' 'n,,J' 'n,n' 'n,J,S,v,t' 'J;S'; do
    mon - --show "$v" </dev/null
    expect "--show '$v': refused, exit 2, a message naming --show" \
        '[ $rc -eq 2 ] && grep -q "^antjam monitor: --show: " "$T/err" && [ "$(grep -c "" "$T/err")" -eq 1 ]'
done
mon - --duration -1 </dev/null
expect "--duration -1: refused, exit 2, 'it cannot be negative'" \
    '[ $rc -eq 2 ] && grep -q "^antjam monitor: --duration: .*it cannot be negative" "$T/err"'

tally
