#!/bin/sh
# deps.sh - the Debian packages antjam's build and tests use, by target, and
# their installation where missing. Runs apt-get as root, or through sudo;
# otherwise prints the command to run.
#
# Usage: tools/deps.sh [TARGET...]      install what TARGETs need (default:
#                                       every target; make deps, make check)
#        tools/deps.sh --list           each target and its packages
#        tools/deps.sh --packages TARGET  the packages TARGET needs, one line
# A board's target includes host's: its runners and identity check are host
# programs. The Makefile names a board's packages when its compiler is missing.
set -eu

# The table: target(s), a command or a file that shows the package is there (a
# file may be a glob: any match will do), the package.
table='
host                       cc                          gcc
host                       make                        make
check                      cppcheck                    cppcheck
check                      clang                       clang
check                      /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-*.a libclang-rt-dev
check                      arm-none-eabi-gcc           gcc-arm-none-eabi
check                      dieharder                   dieharder
check                      cram3                       python3-cram
check                      parallel                    parallel
check                      munged                      munge
check                      slurmctld                   slurmctld
check                      slurmd                      slurmd
check                      sbatch                      slurm-client
figures                    gnuplot                     gnuplot-nox
lm3s6965,microbit,bluepill arm-none-eabi-gcc           gcc-arm-none-eabi
lm3s6965,microbit,bluepill /usr/lib/arm-none-eabi/newlib/libc.a libnewlib-arm-none-eabi
lm3s6965,microbit,bluepill qemu-system-arm             qemu-system-arm
rv32virt                   riscv64-unknown-elf-gcc     gcc-riscv64-unknown-elf
rv32virt                   qemu-system-riscv32         qemu-system-misc
uno                        avr-gcc                     gcc-avr
uno                        /usr/lib/avr/include/avr/io.h avr-libc
uno                        simavr                      simavr
uno                        /usr/include/simavr/sim_avr.h libsimavr-dev
uno                        avrdude                     avrdude
check                      avrdude                     avrdude
check                      /usr/share/arduino/hardware/arduino/avr/bootloaders/optiboot/optiboot_atmega328.hex arduino-core-avr
check                      arduino-builder             arduino-builder
check                      zip                         zip
check                      unzip                       unzip
'
targets='host check figures lm3s6965 microbit bluepill rv32virt uno'

usage() {
    echo "usage: tools/deps.sh [--list | --packages TARGET | TARGET...]; targets: $targets" >&2
    exit 2
}

known() {
    case " $targets " in *" $1 "*) return 0 ;; esac
    return 1
}

# rows TARGET: the table's "what package" rows for TARGET.
rows() {
    printf '%s\n' "$table" | while read -r tg what pkg; do
        [ -n "$tg" ] || continue
        case ",$tg," in *",$1,"*) echo "$what $pkg" ;; esac
    done
}

packages() {
    rows "$1" | while read -r what pkg; do printf ' %s' "$pkg"; done
}

case ${1-} in
--list)
    [ $# = 1 ] || usage
    for t in $targets; do printf '%-9s%s\n' "$t" "$(packages "$t" | sed 's/^ //')"; done
    exit 0 ;;
--packages)
    [ $# = 2 ] && known "$2" || usage
    packages "$2" | sed 's/^ //'
    echo
    exit 0 ;;
-*) usage ;;
esac

[ $# -gt 0 ] || set -- $targets
want=
for t in "$@"; do
    known "$t" || usage
    case $t in host | check | figures) ;; *) want="$want host" ;; esac
    want="$want $t"
done

missing=
for t in $want; do
    need=$(rows "$t")
    while read -r what pkg; do
        case " $missing " in *" $pkg "*) continue ;; esac
        case $what in
        /*)
            # unquoted on purpose: a glob such as llvm-*/ matches any version
            for f in $what; do [ -e "$f" ] && continue 2; done ;;
        *) command -v "$what" >/dev/null 2>&1 && continue ;;
        esac
        missing="$missing $pkg"
    done <<EOF2
$need
EOF2
done

[ -n "$missing" ] || exit 0
echo "deps: installing:$missing"
if [ "$(id -u)" = 0 ]; then
    SUDO=
elif command -v sudo >/dev/null 2>&1; then
    SUDO=sudo
else
    echo "deps: not root and no sudo; run as root: apt-get install$missing" >&2
    exit 1
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $missing
