#!/bin/sh
# run_split.sh "EMU_RUN" ELF... - run several test images in the emulator one
# after another (a board whose flash holds one suite at a time) and add up
# their "N passed, M failed" lines into one.
set -u
emu=$1
shift
p=0 f=0 status=0
for elf in "$@"; do
    out=$(sh -c "$emu $elf" 2>/dev/null | tr -d '\r')
    st=$?
    printf '%s\n' "$out" | grep -v '^antjam tests on '
    line=$(printf '%s\n' "$out" | grep -E '^[0-9]+ passed, [0-9]+ failed$' | tail -n 1)
    if [ -z "$line" ]; then
        echo "FAIL - $elf printed no result line"
        f=$((f + 1))
        status=1
        continue
    fi
    set -- $line
    p=$((p + $1))
    f=$((f + $3))
    [ "$3" = 0 ] || status=1
done
echo "$p passed, $f failed"
exit $status
