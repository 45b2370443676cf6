#!/bin/sh
# results_table.sh KIND OUT CMD... - run a benchmark or footprint command as
# the terminal always shows it, then write its tables as Markdown into OUT,
# under a line naming the commit, date, machine and tools that made them.
# KIND says what CMD prints and which `make` target it is:
#   host    make bench         (tests/bench/bench.c: text tables)
#   boards  make bench-boards  (tools/bench_boards.sh: a Markdown table)
#   size    make size          (tools/size.sh: one text row per board)
# An empty OUT runs CMD alone. The exit status is CMD's; OUT is written
# either way (a target NOT MET or a board over budget is part of the table),
# and says so when CMD failed.
set -u
kind=$1 out=$2
shift 2
[ -n "$out" ] || exec "$@"
case $kind in
    host) target="make bench" tools="${CC:-cc}" ;;
    boards) target="make bench-boards"
            tools="avr-gcc arm-none-eabi-gcc riscv64-unknown-elf-gcc qemu-system-arm" ;;
    size) target="make size" tools="avr-gcc arm-none-eabi-gcc riscv64-unknown-elf-gcc" ;;
    *) echo "results_table.sh: unknown kind '$kind' (host, boards or size)" >&2; exit 2 ;;
esac

# The stamp, taken before the run: the tree as it was built.
. "$(dirname "$0")/stamp.sh"
commit=$(stamp_commit)
when=$(date -u '+%Y-%m-%d %H:%M UTC')
machine=$(stamp_machine)
versions=
for t in $tools; do
    v=$($t --version 2>/dev/null | head -n 1)
    [ -n "$v" ] && versions="$versions${versions:+; }$v"
done
if [ "$kind" = boards ]; then
    v=$(dpkg-query -W -f '${Version}' simavr 2>/dev/null)
    [ -n "$v" ] && versions="$versions; simavr $v"
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Line by line, as on a terminal, where stdbuf can.
command -v stdbuf >/dev/null 2>&1 && set -- stdbuf -oL "$@"
{ "$@"; echo $? >"$tmp/status"; } | tee "$tmp/out"
status=$(cat "$tmp/status")

{
    echo "# \`$target\`"
    echo
    echo "Made by \`$target\` at commit $commit, $when, on $machine; $versions."
    echo "[docs/performance.md](../../docs/performance.md) says what each number means."
    [ "$status" = 0 ] || { echo; echo "\`$target\` exited with status $status."; }
    echo
    case $kind in
    boards)
        grep '^|' "$tmp/out" ;;
    size)
        awk '$1 == "board" { print "| board | flash | static RAM | stack | sca | rf | lgv | con | budget (flash, RAM, stack) | verdict |"
                             print "|---|---|---|---|---|---|---|---|---|---|"; next }
             NF >= 9 { verdict = $9; for (i = 10; i <= NF; i++) verdict = verdict " " $i
                       budget = verdict; sub(/ *\(.*/, "", verdict)
                       sub(/^[^(]*\(/, "", budget); sub(/\)$/, "", budget)
                       gsub(/(flash|RAM|stack) /, "", budget)
                       printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
                              $1, $2, $3, $4, $5, $6, $7, $8, budget, verdict }' "$tmp/out" ;;
    host)
        # bench.c's sections: a title line, a header, rows; then its targets.
        awk 'function row(first, last,   s, i) { s = "|"
                 for (i = first; i <= last; i++) s = s " " $i " |"; return s }
             function rule(n,   s) { s = "|"; while (n-- > 0) s = s "---|"; return s }
             /^$/ { if (mode != "") print ""; mode = ""; next }
             /^(agreement|target): / { if (mode != "list") print ""; print "- " $0; mode = "list"; next }
             /^baseline against/ { print $0; print ""
                 print "| point | rho | f | J sequential | J baseline | z | S sequential | S baseline | z |"
                 print rule(9); mode = "skiphead"; next }
             /^elementary updates/ || /^Langevin steps/ || /^multispin,/ { print $0; print ""
                 mode = "head"; name = /^Langevin/ ? "lgv" : "plain"; next }
             mode == "skiphead" { mode = "rows"; name = "plain"; next }
             mode == "head" { print row(1, NF); print rule(NF); cols = NF; mode = "rows"; next }
             mode == "rows" { gsub(/\+- +/, "+-") }
             mode == "rows" && name == "lgv" { s = $1
                 for (i = 2; i <= NF - cols + 1; i++) s = s " " $i
                 printf "| %s %s\n", s, row(NF - cols + 2, NF); next }
             mode == "rows" { print row(1, NF); next }
             { print }' "$tmp/out" ;;
    esac
} >"$tmp/md"
mkdir -p "$(dirname "$out")"
mv "$tmp/md" "$out"
echo "$target: tables written to $out"
exit "$status"
