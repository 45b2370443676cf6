#!/bin/sh
# size.sh BOARD SIZE_TOOL ELF EMU_CMD [BUDGET] - one row of `make size`: flash
# (.text + .data), static RAM (.data + .bss), and the deepest peak stack
# that EMU_CMD's identity runs report ("# stack_peak=N"). BUDGET is "flash ram
# stack" in bytes; a row over it fails.
set -u
board=$1 sizetool=$2 elf=$3 emu=$4 budget=${5:-}
set -- $($sizetool -B "$elf" | awk 'NR == 2 { print $1, $2, $3 }')
text=$1 data=$2 bss=$3
flash=$((text + data))
ram=$((data + bss))
stack=$(sh -c "$emu" 2>/dev/null | tr -d '\r' | sed -n 's/^# stack_peak=//p' | sort -n | tail -n 1)
[ -n "$stack" ] || stack=?
printf '%-10s %8s %8s %8s' "$board" "$flash" "$ram" "$stack"
if [ -n "$budget" ]; then
    set -- $budget
    if [ "$flash" -le "$1" ] && [ "$ram" -le "$2" ] && [ "$stack" != ? ] && [ "$stack" -le "$3" ]; then
        printf '   within budget (flash %s, RAM %s, stack %s)\n' "$1" "$2" "$3"
    else
        printf '   OVER BUDGET (flash %s, RAM %s, stack %s)\n' "$1" "$2" "$3"
        exit 1
    fi
else
    printf '\n'
fi
