#!/bin/sh
# flash_microbit.sh HEX [DRIVE] - make BOARD=microbit flash: copy HEX onto
# the MICROBIT drive, which the micro:bit's interface chip mounts when it is
# plugged in; the chip then writes it into the nRF51's flash, unmounts the
# drive and mounts it again, and the board restarts. DRIVE (MICROBIT_DRIVE)
# is the drive's mount point; empty, it is the mounted file system labelled
# MICROBIT, else the one of /media/*/MICROBIT, /run/media/*/MICROBIT and
# /media/MICROBIT that exists. Exits with 2 when there is none.
set -u
hex=$1
drive=${2:-}
if [ -z "$drive" ]; then
    drive=$(findmnt -rn -o TARGET -S LABEL=MICROBIT 2>/dev/null | head -n 1) || drive=
    for d in /media/*/MICROBIT /run/media/*/MICROBIT /media/MICROBIT; do
        [ -n "$drive" ] || [ ! -d "$d" ] || drive=$d
    done
    if [ -z "$drive" ]; then
        echo "make flash: no MICROBIT drive is mounted: plug the micro:bit in, or name" \
            "its mount point: make BOARD=microbit flash MICROBIT_DRIVE=/media/$(id -un)/MICROBIT" >&2
        exit 2
    fi
elif [ ! -d "$drive" ] || [ ! -w "$drive" ]; then
    echo "make flash: MICROBIT_DRIVE=$drive: not a drive that can be written (is the" \
        "micro:bit plugged in and its drive mounted?)" >&2
    exit 2
fi
cp "$hex" "$drive/" && sync || exit 1
echo "flash: $hex copied to $drive/; the micro:bit writes it into its flash and restarts"
