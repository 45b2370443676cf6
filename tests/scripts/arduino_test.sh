#!/bin/sh
# arduino_test.sh - the Arduino library (make arduino) as a maker gets it:
# its layout against the Arduino library specification and the tree (src/
# is core/ byte for byte); every example compiled by Debian's
# arduino-builder for the Uno and the Mega 2560, with its flash and RAM; the
# Uno's Demo under simavr, its lines the bytes `antjam console` prints for
# `demo` and its LED lighting where the jam rule says; the Uno's Plotter,
# nothing but plot lines, the console's for the same parameters; and the
# Mega's Demo running the Langevin model (which the Uno's leaves out) after
# Ctrl-C, its lines the console's.
#   usage: sh tests/scripts/arduino_test.sh ANTJAM SIMAVR_RUN OUT
# OUT is make arduino's build/arduino (antjam/ and antjam.zip); the builds
# go into OUT/build/. ARDUINO_HARDWARE and ARDUINO_BUILDER_DIR name the
# platform and the builder's own platform.txt (Debian's by default).
# Prints "ok - name" or "FAIL - name" per check, "# " lines with the sizes,
# then "N passed, M failed"; exits 1 when any check failed.
set -eu
if [ $# -ne 3 ]; then
    echo "usage: $0 ANTJAM SIMAVR_RUN OUT" >&2
    exit 2
fi
AJ=$1 RUN=$2
OUT=$(cd "$3" && pwd)
LIB=$OUT/antjam
HW=${ARDUINO_HARDWARE:-/usr/share/arduino/hardware}
BD=${ARDUINO_BUILDER_DIR:-/usr/share/arduino-builder}
LC_ALL=C
export LC_ALL
. "$(dirname "$0")/lib.sh"
scratch
TREE=$(cd "$(dirname "$0")/../.." && pwd)

# --- the layout -----------------------------------------------------------------
version=$(sed -n 's/^#define ANTJAM_VERSION "\(.*\)"$/\1/p' "$TREE/core/base/aj_config.h")
props_ok() {
    for key in name version author maintainer sentence paragraph category url architectures; do
        grep -q "^$key=" "$LIB/library.properties" || return 1
    done
    grep -qx 'name=antjam' "$LIB/library.properties" &&
        grep -qx "version=$version" "$LIB/library.properties"
}
check "library.properties: every field of the specification, name antjam, version $version" props_ok
# src/ is core/'s folders, file for file, and antjam.h; nothing else.
(cd "$TREE/core" && find . -type f \( -name '*.c' -o -name '*.h' \) | sort) >"$T/core.list"
(cd "$LIB/src" && find . -type f | sort) >"$T/src.list"
src_same() {
    printf './antjam.h\n' | sort -m - "$T/core.list" | cmp -s - "$T/src.list" || return 1
    while read -r f; do cmp -s "$TREE/core/$f" "$LIB/src/$f" || return 1; done <"$T/core.list"
    cmp -s "$TREE/boards/arduino/antjam.h" "$LIB/src/antjam.h"
}
check "src/ holds core/'s folders byte for byte, and antjam.h" src_same
EXAMPLES=$(cd "$TREE/boards/arduino/examples" && ls)
examples_ok() {
    [ "$(cd "$LIB/examples" && ls)" = "$EXAMPLES" ] || return 1
    for e in $EXAMPLES; do cmp -s "$TREE/boards/arduino/examples/$e/$e.ino" "$LIB/examples/$e/$e.ino" || return 1; done
}
check "examples/NAME/NAME.ino for each of boards/arduino/examples/: $(echo $EXAMPLES)" examples_ok
(cd "$OUT" && find antjam -type f | sort) >"$T/lib.list"
zip_same() {
    unzip -Z1 "$OUT/antjam.zip" | grep -v '/$' | sort | cmp -s - "$T/lib.list" || return 1
    mkdir "$T/unz" && (cd "$T/unz" && unzip -q "$OUT/antjam.zip") && diff -r "$T/unz/antjam" "$LIB" >/dev/null
}
check "antjam.zip: the folder antjam/ and nothing else, the same bytes" zip_same

# --- every example for the Uno and the Mega 2560 --------------------------------
# Debian's arduino-core-avr does not compile without DECIMAL_DIG (its
# packaging, not the library): given here, as no maker's IDE needs it.
build() { # EXAMPLE BOARD FQBN
    d=$OUT/build/$1-$2
    mkdir -p "$d"
    rm -f "$d/$1.ino.elf" # the runs below: never an old build's
    arduino-builder -compile -hardware "$HW" -hardware "$BD" -tools "$BD" -libraries "$OUT" \
        -fqbn "$3" -build-path "$d" -prefs compiler.cpp.extra_flags=-DDECIMAL_DIG=17 \
        "$LIB/examples/$1/$1.ino" >"$T/$1-$2.log" 2>&1
}
for e in $EXAMPLES; do
    for b in uno:arduino:avr:uno mega:arduino:avr:mega:cpu=atmega2560; do
        name=${b%%:*} fqbn=${b#*:}
        if build "$e" "$name" "$fqbn"; then
            ok "$e compiles for $fqbn"
        else
            fail "$e compiles for $fqbn" "$(tail -n 5 "$T/$e-$name.log")"
            continue
        fi
        flash=$(sed -n 's/^Sketch uses \([0-9]*\) bytes.*Maximum is \([0-9]*\) bytes.*/\1 \2/p' "$T/$e-$name.log")
        ram=$(sed -n 's/^Global variables use \([0-9]*\) bytes.*Maximum is \([0-9]*\) bytes.*/\1 \2/p' "$T/$e-$name.log")
        echo "# $e $name: flash ${flash% *} of ${flash#* } B, RAM ${ram% *} of ${ram#* } B"
        # The stack needs room beside the static RAM: the uno firmware's
        # stack budget (boards/uno/board.mk), 512 B.
        check "$e for $name leaves 512 B of RAM for the stack" \
            [ "$((${ram#* } - ${ram% *}))" -ge 512 ]
    done
done

# --- the Uno's Demo under simavr ------------------------------------------------
HZ=16000000
SECONDS_RUN=10
ELF=$OUT/build/Demo-uno/Demo.ino.elf
rc=0
"$RUN" --led --max-cycles $((SECONDS_RUN * HZ)) -m atmega328p -f $HZ "$ELF" </dev/null \
    >"$T/demo.raw" 2>"$T/demo.err" || rc=$?
check "the Uno's Demo runs $SECONDS_RUN s of board time (stopped by --max-cycles)" [ "$rc" -eq 124 ]
# The LED's lines may come in the middle of a line still in the UART: taken
# out, with the t of the view line they came in or after (0 before any).
tr -d '\r' <"$T/demo.raw" | TEXT=$T/demo.txt perl -0777 -ne '
    my ($text, @led) = ("");
    for my $part (split /(# led (?:on|off) cycle=\d+\n)/) {
        if ($part =~ /^# led (on|off)/) { push @led, [$1, length $text] } else { $text .= $part }
    }
    open my $v, ">", $ENV{TEXT} or die; print $v $text; close $v;
    for my $l (@led) {
        my ($state, $at) = @$l;
        my $from = $at > 0 && substr($text, $at - 1, 1) eq "\n" ? $at - 1 : $at;
        my $start = rindex($text, "\n", $from - 1) + 1;
        my $line = substr($text, $start, index($text, "\n", $start) - $start);
        my $t = $line =~ / t=(\d+) J=/ ? $1 : 0;
        print "$state $t\n";
    }' >"$T/led.seen"
# The complete lines, the banner aside (it names the board), against the host's.
k=$(tr -cd '\n' <"$T/demo.txt" | wc -c)
head -n "$k" "$T/demo.txt" | tail -n +2 >"$T/demo.lines"
printf 'demo\n' | "$AJ" console | head -n "$k" | tail -n +2 >"$T/host.lines" || :
n=$(grep -c ' t=[0-9]* J=' "$T/demo.lines" || :)
check "the Demo types demo at power-on and streams ($n view lines in $SECONDS_RUN s)" \
    eval '[ "$(sed -n 1p "$T/demo.lines")" = "> demo" ] && [ "$n" -ge 100 ]'
check "the Demo's $((k - 1)) lines after the banner are antjam console's for demo, byte for byte" \
    eval '[ "$n" -ge 100 ] && cmp -s "$T/demo.lines" "$T/host.lines"'
check "its banner: antjam $version board=arduino clock=$HZ max_l=500" \
    [ "$(head -n 1 "$T/demo.txt")" = "antjam $version board=arduino clock=$HZ max_l=500 protocol=2" ]
# The LED (PB5, LED_BUILTIN) against console_jam's rule for the host's n(t)
# of the demo's parameters (core/console/console.h's CONSOLE_DEMO_*), every
# MCS: a change at MCS m comes after the line of t = every floor(m / every).
H=$(dirname "$0")/../../core/console/console.h
param() { sed -n "s/^#define CONSOLE_DEMO_$(echo "$1" | tr a-z A-Z) \([0-9]*\)u.*/\1/p" "$H"; }
last=$(grep ' t=[0-9]* J=' "$T/demo.lines" | tail -n 1 | sed 's/.* t=\([0-9]*\) .*/\1/')
led_rule "$AJ" "$(param L)" "$(param N)" "$(param seed)" "$last" "$(param every)" >"$T/led.want"
led_before "$last" "$T/led.seen" "$T/led.seen.cut"
led_before "$last" "$T/led.want" "$T/led.want.cut"
ons=$(grep -c '^on' "$T/led.seen.cut" || :)
if [ "$ons" -ge 2 ] && cmp -s "$T/led.seen.cut" "$T/led.want.cut"; then
    ok "the LED lights where the PBC reaches 3N/4 and goes dark below N/3 ($ons jams)"
else
    fail "the LED lights where the PBC reaches 3N/4 and goes dark below N/3 ($ons jams)" \
        "$(diff "$T/led.want.cut" "$T/led.seen.cut" | head -n 10)"
fi

# --- the Uno's Plotter under simavr ---------------------------------------------
ino=$LIB/examples/Plotter/Plotter.ino
def() { sed -n "s/^#define $1 \"\\(.*\\)\"\$/\\1/p" "$ino"; }
L=$(def RING_L) RHO=$(def RING_RHO) EVERY=$(def LINE_EVERY)
rc=0
"$RUN" --max-cycles $((SECONDS_RUN * HZ)) -m atmega328p -f $HZ "$OUT/build/Plotter-uno/Plotter.ino.elf" \
    </dev/null >"$T/plot.raw" 2>"$T/plot.err" || rc=$?
tr -d '\r' <"$T/plot.raw" >"$T/plot.txt"
k=$(tr -cd '\n' <"$T/plot.txt" | wc -c)
head -n "$k" "$T/plot.txt" >"$T/plot.lines"
only_plot() {
    [ "$k" -ge 10 ] && ! grep -v '^Jx1000:[0-9.]* vx100:[0-9.]* S:[0-9.]* n:[0-9.]*$' "$T/plot.lines" | grep -q .
}
check "the Plotter (L=$L rho=$RHO every=$EVERY) prints plot lines alone ($k in $SECONDS_RUN s)" only_plot
# The host's run ends after the lines the board printed (mcs 0 would never end).
printf 'set L %s\nset rho %s\nset every %s\nset mcs %s\nset format plot\nrun\n' "$L" "$RHO" "$EVERY" \
    $(((k + 1) * EVERY)) | "$AJ" console | grep '^Jx1000:' | head -n "$k" >"$T/host.plot" || :
check "they are antjam console's for the same parameters, byte for byte" \
    eval '[ "$k" -ge 10 ] && cmp -s "$T/plot.lines" "$T/host.plot"'

# --- the Mega's Demo: the Langevin model ------------------------------------------
# Ctrl-C, then the run a line at a time (a reply of the console's keeps the
# sketch writing while Serial's 64-byte ring fills); the runner is stopped
# at the run's end.
CMDS='set model langevin|set L 500|set N 75|set Gamma 0.245|set dt 1|set seed 1|set mcs 300|set every 30|run'
{
    sleep 0.5
    printf '\003'
    echo "$CMDS" | tr '|' '\n' | while IFS= read -r c; do
        sleep 0.3
        printf '%s\r' "$c"
    done
} | "$RUN" --max-cycles $((60 * HZ)) -m atmega2560 -f $HZ "$OUT/build/Demo-mega/Demo.ino.elf" \
    >"$T/mega.raw" 2>"$T/mega.err" &
pid=$!
i=0
while [ $i -lt 600 ] && kill -0 "$pid" 2>/dev/null && ! grep -aq '^OK done' "$T/mega.raw"; do
    sleep 0.1
    i=$((i + 1))
done
kill "$pid" 2>/dev/null || :
wait "$pid" 2>/dev/null || :
tr -d '\r' <"$T/mega.raw" | grep -aE '^(t=|end steps=)' >"$T/mega.lines" || :
echo "$CMDS" | tr '|' '\n' | "$AJ" console | grep -E '^(t=|end steps=)' >"$T/host.lgv"
check "the Mega's Demo runs the Langevin model after Ctrl-C: antjam console's lines, byte for byte" \
    eval '[ "$(grep -c "" "$T/mega.lines")" -eq 11 ] && cmp -s "$T/mega.lines" "$T/host.lgv"'

tally
