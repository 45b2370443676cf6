# cli_lib.sh - what the CLI's shell checks (cli_test.sh, cli_errors_test.sh,
# cli_reduced_test.sh) share; sourced after lib.sh, need_antjam and scratch.

# run ARGS...: run antjam, leaving stdout in $T/out, stderr in $T/err, status in $rc.
run() {
    rc=0
    "$AJ" "$@" >"$T/out" 2>"$T/err" || rc=$?
}

# exited NAME WANT: the last run's status is WANT; if not, NAME fails and
# exited returns 1.
exited() {
    [ "$rc" -eq "$2" ] && return 0
    fail "$1" "exit status $rc, not $2"
    return 1
}

# help_mentions NAME FLAGS ARGS...: antjam ARGS exits 0 and its stdout names every
# flag in the space-separated list FLAGS.
help_mentions() {
    name=$1 flags=$2
    shift 2
    run "$@"
    exited "$name" 0 || return 0
    for fl in $flags; do
        if ! grep -q -- "--${fl}[ =]" "$T/out" && ! grep -q -- "--$fl\$" "$T/out"; then
            fail "$name" "no --$fl in the help"
            return
        fi
    done
    ok "$name"
}

# bad NAME WANT ARGS...: antjam ARGS must exit 2 with an empty stdout and a
# one-line stderr that contains WANT.
bad() {
    name=$1 want=$2
    shift 2
    run "$@"
    exited "$name" 2 || return 0
    if [ -s "$T/out" ]; then
        fail "$name" "stdout not empty"
    elif [ "$(wc -l <"$T/err")" -ne 1 ]; then
        fail "$name" "stderr is not one line: $(cat "$T/err")"
    elif ! grep -q -- "$want" "$T/err"; then
        fail "$name" "stderr lacks '$want': $(cat "$T/err")"
    else
        ok "$name"
    fi
}

# lines ARGS...: the number of lines antjam ARGS prints.
lines() {
    "$AJ" "$@" | wc -l | tr -d ' '
}

# on_pty ARGS...: run antjam ARGS with stderr on a pseudo-terminal and stdin
# empty, leaving stdout in $T/out, what the terminal got in $T/tty (its line
# ends made CR LF by the terminal), status in $rc.
on_pty() {
    rc=0
    python3 -c '
import os, subprocess, sys
master, slave = os.openpty()
child = subprocess.Popen(sys.argv[2:], stdin=subprocess.DEVNULL, stderr=slave)
os.close(slave)
got = []
while True:
    try:
        data = os.read(master, 4096)
    except OSError:  # EIO: the last writer closed the terminal
        break
    if not data:
        break
    got.append(data)
with open(sys.argv[1], "wb") as f:
    f.write(b"".join(got))
sys.exit(child.wait())
' "$T/tty" "$AJ" "$@" >"$T/out" || rc=$?
}
