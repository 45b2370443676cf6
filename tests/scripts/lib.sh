# lib.sh - what every test script shares: ok, fail and check print one line
# per check and count it; tally prints the closing "N passed, M failed"
# (the line tools/counted.sh reads, always a runner's last) and fails when a
# check did. Sourced, from tests/ or tools/:
#   . "$(dirname "$0")/lib.sh"          . "$(dirname "$0")/../tests/scripts/lib.sh"
passed=0
failed=0

# need_antjam "$@": a script whose one argument is the antjam binary; into $AJ,
# else the usage and exit 2.
need_antjam() {
    if [ $# -ne 1 ] || [ ! -x "$1" ]; then
        echo "usage: $0 path-to-antjam" >&2
        exit 2
    fi
    AJ=$1
}

# scratch: a temporary directory in $T, removed when the script ends, also
# when a signal ends it (the signal's trap exits, and exiting runs EXIT's).
scratch() {
    T=$(mktemp -d)
    trap 'rm -rf "$T"' EXIT
    trap 'exit 1' HUP INT TERM
}

ok() {
    passed=$((passed + 1))
    echo "ok - $1"
}

# fail NAME [DETAIL]: DETAIL's lines follow, indented by two spaces.
fail() {
    failed=$((failed + 1))
    echo "FAIL - $1"
    if [ $# -gt 1 ]; then printf '%s\n' "$2" | sed 's/^/  /'; fi
}

# check NAME CMD...: CMD must succeed.
check() {
    name=$1
    shift
    if "$@"; then ok "$name"; else fail "$name"; fi
}

tally() {
    echo "$passed passed, $failed failed"
    [ "$failed" -eq 0 ]
}

# start_emu CMD: start CMD (an emulator or antjam console --pty that prints its
# pty's path) in the background (EMU_PID); the path in $PTY, its output in
# $T/emu.out and $T/emu.err. Fails when no path shows within 10 s.
start_emu() {
    PTY=
    # Emptied here, not only by the redirection: that happens in the child,
    # which may come after the first look for the path.
    : >"$T/emu.out"
    : >"$T/emu.err"
    sh -c "exec $1" >"$T/emu.out" 2>"$T/emu.err" &
    EMU_PID=$!
    n=0
    while [ -z "$PTY" ] && [ "$n" -lt 100 ]; do
        PTY=$(cat "$T/emu.out" "$T/emu.err" | grep -o '/dev/pts/[0-9]*' | head -n 1) || :
        [ -n "$PTY" ] || sleep 0.1
        n=$((n + 1))
    done
    [ -n "$PTY" ]
}

# led_rule ANTJAM L N SEED LAST EVERY: where console_jam's rule (the PBC
# reaches 3N/4: on; below N/3: off) lights the LED for the host's n(t) of
# that run, every MCS up to LAST, as "on T" / "off T" lines: a change at MCS
# m comes after the stats line of t = EVERY * floor(m / EVERY). Then
# led_before LAST IN OUT keeps the changes before LAST, the ones a run's
# last line makes sure of.
led_rule() {
    "$1" sca --L "$2" --N "$3" --f 0 --seed "$4" --mcs "$5" --every 1 |
        awk -v N="$3" -v K="$6" '
            /^t=/ { m = substr($1, 3) + 0; n = substr($5, 3) + 0
                    if (!on && 4 * n >= 3 * N) { on = 1; print "on", K * int(m / K) }
                    else if (on && 3 * n < N) { on = 0; print "off", K * int(m / K) } }'
}
led_before() {
    awk -v last="$1" '$2 < last' "$2" >"$3"
}
