#!/bin/sh
# demo_test.sh - the demo on the uno under simavr against the host: the
# power-on demo firmware for a minute of board time, its view lines the bytes
# `antjam console` prints for `demo` (plain, and in colour or as plot lines
# from the console firmware after `set color on` or `set format plot`), what
# show says before and after it, and the LED on PB5, watched by the runner
# (simavr_run --led), lighting and going dark exactly where console_jam's rule
# puts it for the host's n(t) of the same run; and the demo's promise, jams
# that form and dissolve at least twice in the first minute.
#   usage: sh tests/scripts/demo_test.sh ANTJAM SIMAVR_RUN DEMO_ELF CONSOLE_ELF
# Prints "ok - name" or "FAIL - name" per check, the demo's board times, then
# "N passed, M failed"; exits 1 when any check failed.
set -eu
if [ $# -ne 4 ]; then
    echo "usage: $0 ANTJAM SIMAVR_RUN DEMO_ELF CONSOLE_ELF" >&2
    exit 2
fi
AJ=$1 RUN=$2 DEMO=$3 CONSOLE=$4
LC_ALL=C
export LC_ALL
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
trap 'exit 1' HUP INT TERM
. "$(dirname "$0")/lib.sh"

HZ=16000000
MINUTE=$((60 * HZ))
# view_lines FILE: the view lines of a capture, CR removed.
view_lines() {
    tr -d '\r' <"$1" | grep -a ' t=[0-9]* J=' || :
}

# --- a minute of the power-on demo on the uno --------------------------------
rc=0
"$RUN" --led --max-cycles "$MINUTE" "$DEMO" </dev/null >"$T/uno" 2>"$T/uno.err" || rc=$?
check "the demo firmware runs a minute of board time (stopped by --max-cycles)" [ "$rc" -eq 124 ]
tr -d '\r' <"$T/uno" >"$T/uno.txt"
starts_demo() {
    [ "$(sed -n 2p "$T/uno.txt")" = "> demo" ] && [ "$(sed -n 3p "$T/uno.txt")" = "OK running" ]
}
check "it types demo at power-on: the banner, then > demo and OK running" starts_demo
view_lines "$T/uno" >"$T/uno.view"
n=$(grep -c '' "$T/uno.view" || :)
last=$(tail -n 1 "$T/uno.view" | sed 's/.* t=\([0-9]*\) .*/\1/')
check "view lines stream all minute ($n lines, to t=$last)" [ "$n" -ge 100 ]

# The demo's parameters, from the console's header (it runs them without
# setting them: show before and after the demo is the same).
H=$(dirname "$0")/../../core/console/console.h
param() { sed -n "s/^#define CONSOLE_DEMO_$1 \([0-9]*\)u.*/\1/p" "$H"; }
L=$(param L) N=$(param N) seed=$(param SEED) every=$(param EVERY)
check "the demo's parameters in console.h: L=$L N=$N seed=$seed every=$every" \
    eval '[ -n "$L" ] && [ -n "$N" ] && [ -n "$seed" ] && [ -n "$every" ]'
printf 'set L 40\nset f 0.3\nset format csv\nshow\ndemo\nstop\nshow\n' | "$AJ" console |
    awk -v d="$T" '/^> show$/ { k++; on = 1; next } /^OK/ { on = 0 } on { print >(d "/show" k) }'
same_show() {
    grep -q '^L=40$' "$T/show1" && grep -q '^format=csv$' "$T/show1" && cmp -s "$T/show1" "$T/show2"
}
check "show after demo and stop is show before it (L=40, f=0.3, format=csv)" same_show

# --- the same bytes as the host -----------------------------------------------
printf 'demo\n' | "$AJ" console | grep -a -m "$n" ' t=[0-9]* J=' >"$T/host.view" || :
check "the uno's $n view lines are the host's antjam console demo, byte for byte" \
    cmp -s "$T/uno.view" "$T/host.view"
# Each is the picture (L characters of . > < X), a space, t J S n and the checksum.
well_formed() {
    ! grep -av "^[.<>X]\{$L\} t=[0-9]* J=[0-9.]* S=[0-9.]* n=[0-9.]*\*[0-9A-F]\{4\}\$" \
        "$T/uno.view" | grep -q .
}
check "each view line: $L column characters, then t, J, S, n and *hhhh" well_formed

# In colour, from the console firmware: set color on, then demo (typed
# after the banner, a line at a time: the UART holds a byte or two), until
# 20 view lines have come.
NC=20
{ sleep 0.5; printf 'set color on\r'; sleep 0.5; printf 'demo\r'; } |
    "$RUN" --max-cycles $((60 * HZ)) "$CONSOLE" 2>/dev/null | tr -d '\r' |
    grep -a -m "$NC" ' t=[0-9]* J=' >"$T/color.view" || :
printf 'set color on\ndemo\n' | "$AJ" console | grep -a -m "$NC" ' t=[0-9]* J=' >"$T/host.color" || :
same_color() {
    [ "$(grep -c '' "$T/color.view")" -eq "$NC" ] && cmp -s "$T/color.view" "$T/host.color"
}
check "set color on, demo: the uno's first $NC coloured view lines are the host's" same_color
E=$(printf '\033')
colours() {
    grep -aq "$E\[41m>" "$T/color.view" && grep -aq "$E\[44m<" "$T/color.view" &&
        grep -aq "$E\[42mX" "$T/color.view" && grep -aq "$E\[49m\." "$T/color.view"
}
check "the colours are ANSI SGR backgrounds: 41 red >, 44 blue <, 42 green X, 49 ." colours
# Without the colours they are the plain lines but for their checksums.
sed "s/$E\[4[0-9]m//g; s/\*....\$//" "$T/color.view" >"$T/color.plain"
sed 's/\*....$//' "$T/host.view" | head -n "$NC" >"$T/plain.head"
check "stripped of its colours a coloured line is the plain one" cmp -s "$T/color.plain" "$T/plain.head"

# In plot format the demo streams plot lines, the same bytes as the host's.
NP=20
{ sleep 0.5; printf 'set format plot\r'; sleep 0.5; printf 'demo\r'; } |
    "$RUN" --max-cycles $((60 * HZ)) "$CONSOLE" 2>/dev/null | tr -d '\r' |
    grep -a -m "$NP" '^Jx1000:' >"$T/plot.uno" || :
printf 'set format plot\ndemo\n' | "$AJ" console | grep -a -m "$NP" '^Jx1000:' >"$T/plot.host" || :
same_plot() {
    [ "$(grep -c '' "$T/plot.uno")" -eq "$NP" ] && cmp -s "$T/plot.uno" "$T/plot.host"
}
check "set format plot, demo: the uno's first $NP plot lines are the host's" same_plot

# The recorded sessions of docs/demo/ (docs/boards.md) are still what the uno prints: their view
# lines, the first of the uno's minute (how many lines a minute holds and
# the LED lines' cycle counts move with any change to the firmware's timing;
# the lines do not).
DOCS=$(dirname "$0")/../../docs/demo
view_lines "$DOCS/uno-demo.txt" >"$T/rec.view"
NR=$(grep -c '' "$T/rec.view" || :)
head -n "$NR" "$T/uno.view" >"$T/uno.head"
check "docs/demo/uno-demo.txt: its $NR view lines are the uno's first now" \
    eval '[ "$NR" -ge 100 ] && cmp -s "$T/rec.view" "$T/uno.head"'
view_lines "$DOCS/uno-demo-color.txt" >"$T/rec.color"
printf 'set color on\ndemo\n' | "$AJ" console |
    grep -a -m "$(grep -c '' "$T/rec.color")" ' t=[0-9]* J=' >"$T/host.rec.color" || :
check "docs/demo/uno-demo-color.txt: its view lines are the console's now" \
    cmp -s "$T/rec.color" "$T/host.rec.color"

# --- the LED -----------------------------------------------------------------
# Where the runner saw PB5 change: after which view line (t; 0 before the first).
awk '/ t=[0-9]* J=/ { sub(/.* t=/, ""); sub(/ .*/, ""); t = $0 }
     /^# led / { print ($3 == "on" ? "on" : "off"), t + 0 }' "$T/uno.txt" >"$T/led.seen"
# Where console_jam's rule puts it for the host's n(t), every MCS of the run
# (lib.sh's led_rule), and of those only the changes before the last line.
led_rule "$AJ" "$L" "$N" "$seed" "$last" "$every" >"$T/led.want"
led_before "$last" "$T/led.seen" "$T/led.seen.cut"
led_before "$last" "$T/led.want" "$T/led.want.cut"
ons=$(grep -c '^on' "$T/led.seen.cut" || :)
offs=$(grep -c '^off' "$T/led.seen.cut" || :)
if cmp -s "$T/led.seen.cut" "$T/led.want.cut"; then
    ok "PB5 lights where the PBC reaches 3N/4 and goes dark where it falls below N/3 ($ons on, $offs off)"
else
    fail "PB5 lights where the PBC reaches 3N/4 and goes dark where it falls below N/3" \
        "$(diff "$T/led.want.cut" "$T/led.seen.cut" | head -n 10)"
fi
check "the LED is dark at power-on: its first change is on" \
    [ "$(head -n 1 "$T/led.seen" | cut -d ' ' -f 1)" = on ]
check "in the first minute jams form and dissolve at least twice" [ "$offs" -ge 2 ]

# The board times, for docs/boards.md's demo_scan.sh (its MS_PER_MCS).
awk -v hz="$HZ" -v last="$last" '
    /^# led on/ && !first_on { first_on = substr($4, 7) / hz }
    /^# led off/ && !first_off { first_off = substr($4, 7) / hz }
    /^# led on/ { on++ } /^# led off/ { off++ }
    END { printf "# first jam at %.2f s, dissolved at %.2f s; %d formed and %d dissolved in 60 s;", first_on, first_off, on, off
          printf " t=%d in 60 s, %.2f ms per MCS\n", last, 60000 / last }' "$T/uno.txt"
grep '^# led' "$T/uno.txt" | awk -v hz="$HZ" '{ printf "%s%.2f ", $3 == "on" ? "+" : "-", substr($4, 7) / hz }
    END { print "" }' | sed 's/^/# LED (s): /'
tally
