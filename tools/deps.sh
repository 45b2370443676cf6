#!/bin/sh
# deps.sh - install the Debian packages antjam's build and tests use, if missing.
# Runs apt-get as root, or through sudo; otherwise prints the command to run.
# Usage: tools/deps.sh   (make deps; make check runs it first)
set -eu

# command-or-file  package (a file may be a glob: any match will do)
need='
cc gcc
make make
cppcheck cppcheck
arm-none-eabi-gcc gcc-arm-none-eabi
/usr/lib/arm-none-eabi/newlib/libc.a libnewlib-arm-none-eabi
riscv64-unknown-elf-gcc gcc-riscv64-unknown-elf
clang clang
/usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-*.a libclang-rt-dev
dieharder dieharder
qemu-system-arm qemu-system-arm
qemu-system-riscv32 qemu-system-misc
avr-gcc gcc-avr
/usr/lib/avr/include/avr/io.h avr-libc
simavr simavr
gnuplot gnuplot-nox
/usr/include/simavr/sim_avr.h libsimavr-dev
arduino-builder arduino-builder
/usr/share/arduino/hardware/arduino/avr/platform.txt arduino-core-avr
zip zip
unzip unzip
parallel parallel
munged munge
slurmctld slurmctld
slurmd slurmd
sbatch slurm-client
'

missing=
while read -r what pkg; do
    [ -n "$what" ] || continue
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
