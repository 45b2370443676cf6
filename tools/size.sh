#!/bin/sh
# size.sh BOARD SIZE_TOOL EMU_RUN RUNS [BUDGET] - one row of `make size`.
# RUNS is "name=elf ..." of the identity firmwares: sca (the sequential
# engine), rf (the rejection-free engine), lgv (the Langevin model), con (the
# console's other commands). The row gives flash (.text + .data) and static
# RAM (.data + .bss), the largest over those ELFs, then the deepest peak
# stack and each run's own, as the run reports it ("# stack_peak=N") when
# EMU_RUN runs its ELF; "-" for a run the board does not have. BUDGET is
# "flash ram stack" in bytes; a row over any of them, or a run that reports
# no stack, fails.
set -u
board=$1 sizetool=$2 emu=$3 runs=$4 budget=${5:-}
flash=0 ram=0 stack=0 bad=0 cols=
for name in sca rf lgv con; do
    elf=
    for r in $runs; do
        [ "${r%%=*}" = "$name" ] && elf=${r#*=}
    done
    if [ -z "$elf" ]; then
        cols="$cols -"
        continue
    fi
    set -- $($sizetool -B "$elf" | awk 'NR == 2 { print $1, $2, $3 }')
    [ $(($1 + $2)) -gt "$flash" ] && flash=$(($1 + $2))
    [ $(($2 + $3)) -gt "$ram" ] && ram=$(($2 + $3))
    s=$(sh -c "$emu $elf" 2>/dev/null | tr -d '\r' | sed -n 's/^# stack_peak=//p' | tail -n 1)
    if [ -z "$s" ]; then
        s=? bad=1
    elif [ "$s" -gt "$stack" ]; then
        stack=$s
    fi
    cols="$cols $s"
done
[ "$bad" = 1 ] && stack=?
set -- $cols
printf '%-10s %8s %8s %8s %6s %6s %6s %6s' "$board" "$flash" "$ram" "$stack" "$1" "$2" "$3" "$4"
if [ -n "$budget" ]; then
    set -- $budget
    if [ "$flash" -le "$1" ] && [ "$ram" -le "$2" ] && [ "$stack" != ? ] && [ "$stack" -le "$3" ]; then
        printf '   within budget (flash %s, RAM %s, stack %s)\n' "$1" "$2" "$3"
    else
        printf '   OVER BUDGET (flash %s, RAM %s, stack %s)\n' "$1" "$2" "$3"
        exit 1
    fi
else
    printf '   no budget\n'
    exit 1
fi
