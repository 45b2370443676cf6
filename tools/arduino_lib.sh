#!/bin/sh
# arduino_lib.sh OUT - the antjam library for the Arduino IDE, in the layout of
# the Arduino library specification (1.5 format), made from the tree:
#   OUT/antjam/library.properties  name, version (aj_config.h's), ...
#   OUT/antjam/src/                core/'s folders as they are, and antjam.h
#                                  (boards/arduino/): the IDE compiles src/
#                                  recursively with src/ on the include path,
#                                  where core's "base/aj_config.h" and the
#                                  like resolve
#   OUT/antjam/examples/NAME/NAME.ino  boards/arduino/examples/
#   OUT/antjam.zip                 the same folder, for Sketch > Include
#                                  Library > Add .ZIP Library
# Nothing of it is kept in the tree: `make arduino` makes it again whenever
# core/ or boards/arduino/ changes.
set -eu
if [ $# -ne 1 ]; then
    echo "usage: $0 OUT" >&2
    exit 2
fi
out=$1
lib=$out/antjam
version=$(sed -n 's/^#define ANTJAM_VERSION "\(.*\)"$/\1/p' core/base/aj_config.h)
[ -n "$version" ] || { echo "$0: no ANTJAM_VERSION in core/base/aj_config.h" >&2; exit 1; }
rm -rf "$lib" "$out/antjam.zip"
mkdir -p "$lib/src" "$lib/examples"
for d in core/*/; do
    name=$(basename "$d")
    mkdir "$lib/src/$name"
    cp "$d"*.c "$d"*.h "$lib/src/$name/"
done
cp boards/arduino/antjam.h "$lib/src/"
for d in boards/arduino/examples/*/; do
    cp -R "${d%/}" "$lib/examples/"
done
cp LICENSE "$lib/"
cat >"$lib/library.properties" <<PROPS
name=antjam
version=$version
author=the antjam developers
maintainer=the antjam developers
sentence=Jams in counter-flowing ant traffic: the antjam simulator and its serial console.
paragraph=The stochastic cellular automaton of ants on two lanes that jam and clear again, in fixed memory, behind the serial console of antjam's boards. Examples: Demo (the jam demo, the LED lit while a jam holds) and Plotter (a stats stream for the Serial Plotter).
category=Other
url=
architectures=avr
includes=antjam.h
PROPS
(cd "$out" && zip -qrX antjam.zip antjam)
echo "$lib/ and $out/antjam.zip: antjam $version, examples:" \
    $(cd "$lib/examples" && ls)
