#!/bin/bash
# The installable package (issue 13): install the build tree to a fresh prefix, build
# examples/consumer against it with find_package(quench), run it, and check its numbers: the
# square wave's G_max = pi/2 and a_T^L = v2/sqrt(G_max^2 + <G^2>) = v2/(pi/sqrt(3)) for the
# square (pi^2/4 + pi^2/12 = pi^2/3), v2 = 0.198793... from the paper's Stribeck system.
# Usage: install_consumer.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -f "$work/prefix/lib/cmake/quench/quenchConfig.cmake"
test -f "$work/prefix/include/quench/version.hpp"
cmake -S "$source/examples/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
cmake --build "$work/consumer" > "$work/build.log"
out=$("$work/consumer/consumer")
echo "$out"
python3 - "$out" <<'PY'
import math, sys
words = sys.argv[1].split()
gmax, aL, v2 = float(words[1]), float(words[3]), float(words[5])
assert abs(gmax - math.pi / 2) < 1e-14, gmax
# (37) for the square: G_max^2 + <G^2> = pi^2/4 + pi^2/12 = pi^2/3, so a_T^L = v2 sqrt(3)/pi
assert v2 > 0 and abs(aL - v2 * math.sqrt(3) / math.pi) < 1e-12 * aL, (aL, v2)
PY
