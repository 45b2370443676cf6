#!/bin/sh
# cli_docs.sh - docs/cli.md, made from antjam's own help: the command list of
# `antjam help`, then each command's `antjam <command> --help`, word for word.
# The flag tables in cli/ (cli/cli.h, cli/cmd_*.c, cli/scaopt.c, cli/redopt.c)
# are the one place each flag is described; this page is their print.
#   sh tools/cli_docs.sh ANTJAM >docs/cli.md          (make cli-docs)
#   sh tools/cli_docs.sh --check ANTJAM DOC OUT       (make check-cli-docs)
# --check writes the page into OUT and compares it with DOC: it fails, with
# the difference, when they disagree.
set -eu

if [ "${1:-}" = --check ]; then
    [ $# -eq 4 ] || { echo "usage: $0 --check ANTJAM DOC OUT" >&2; exit 2; }
    mkdir -p "$(dirname "$4")"
    sh "$0" "$2" >"$4"
    if diff -u "$3" "$4"; then
        echo "cli-docs: $3 is antjam's help: 1 passed, 0 failed"
    else
        echo "cli-docs: $3 differs from antjam's help (above); make cli-docs rewrites it"
        echo "cli-docs: 0 passed, 1 failed"
        exit 1
    fi
    exit 0
fi
[ $# -eq 1 ] || { echo "usage: $0 ANTJAM" >&2; exit 2; }
AJ=$1

# example ARGS...: a console block (the docs check runs it): antjam ARGS and
# what it prints.
example() {
    printf '\n```console\n$ antjam %s\n' "$*"
    "$AJ" "$@"
    printf '```\n'
}

# The commands, in the order antjam help lists them (help and --version are
# antjam's own words, not commands with flags).
cmds=$("$AJ" help | awk '/^commands:/ { on = 1; next } on && /^$/ { exit }
    on && $1 != "help" && $1 != "--version" { print $1 }')

cat <<'EOF'
# The antjam command line

<!-- Made by tools/cli_docs.sh from antjam's help (make cli-docs); make
check-cli-docs fails when the two disagree. Edit the flag tables in cli/,
then make cli-docs. -->

`antjam` is the host's program. It runs the model on the PC: the cellular
automaton once (`sca`), over a grid of densities and evaporation rates
(`sweep`, with `merge` for a sweep run in parts), as a space-time diagram
(`diagram`), from a full jam (`leaving`) and for the drift and noise of
the PBC's size (`drift`); the reduced model's Langevin
equation, map, fixed points, saddle-node and exact stationary answer; and,
for the boards, a recorder of a board's serial line (`monitor`) and the
board's console on the host (`console`). `antjam help` lists the commands
and `antjam <command> --help` (the same as `antjam help <command>`) a
command's flags, with their defaults; both are printed below.

Flags are `--name value` or `--name=value`; a flag given twice is refused,
and numbers may be written `1e6`. Probabilities are read exactly as
decimals and kept in fixed point with a resolution of 2^-31. The exit status
is 0 on success, 1 for a run that went wrong (a write error, a worker that
died, shards that do not make one sweep, a board that answered `ERR` or went
silent), and 2 for bad input: one line on stderr naming the flag, nothing on
stdout. Runs print the text stats lines a board prints (`t=1000 J=0.0712
v=0.9311 S=2.43 n=3.1`, then an `end` summary), or JSON lines with
`--json`; `sweep`, `leaving`, `drift` and `fixed-points` print CSV with a
header row. Every number printed is an exact ratio of integer counts, or a
Q32.32 fixed-point value of the reduced model, rounded half up, so the same
flags and seed give the same bytes on every build and every board; the
statistics of the host alone (error bars, fits, `drift`) are doubles to 6
significant digits. `sweep`, `lifetimes` and `leaving` report the points
done on stderr: a line redrawn in place when it is a terminal, else a plain
line every 60 s (a SLURM log), or with `--progress S` plain lines every S
seconds; stdout is the same bytes either way. For example:
EOF
example sca --mcs 2000 --every 1000
example sweep --rho 0.05:0.1:0.05 --f 0,0.3 --mcs 1000
cat <<'EOF'

The engines behind `--engine` are described in [model.md](model.md), the
serial protocol that `monitor` and `console` speak in
[protocol.md](protocol.md), and their use with a board in
[boards.md](boards.md). A sweep shared among processes and machines runs
in parts with `sweep --shard` and `--resume`, put back together by `merge`;
[tools/slurm/README.md](../tools/slurm/README.md) runs the parts as a SLURM
job array.

## Commands

EOF
for c in $cmds; do
    what=$("$AJ" help | awk -v c="$c" '$1 == c { sub(/^ *[^ ]+ +/, ""); print; exit }')
    printf -- '- [`%s`](#antjam-%s): %s\n' "$c" "$c" "$what"
done
printf '\n```text\n$ antjam help\n'
"$AJ" help
printf '```\n'
for c in $cmds; do
    printf '\n## antjam %s\n\n```text\n$ antjam %s --help\n' "$c" "$c"
    "$AJ" "$c" --help
    printf '```\n'
done
