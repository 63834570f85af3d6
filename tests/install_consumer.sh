#!/bin/bash
# The installable package: install the build tree to a fresh prefix, build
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
test -f "$work/prefix/include/quench/core/version.hpp"
cmake -S "$source/examples/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
cmake --build "$work/consumer" > "$work/build.log"
out=$("$work/consumer/consumer")
echo "$out"
# awk (not python: a fresh machine has none) in double precision
echo "$out" | awk '{
  pi = atan2(0, -1); gmax = $2; aL = $4; v2 = $6
  d = gmax - pi / 2; if (d < 0) d = -d
  if (d > 1e-14) { print "G_max " gmax " is not pi/2"; exit 1 }
  # (37) for the square: G_max^2 + <G^2> = pi^2/4 + pi^2/12 = pi^2/3, so a_T^L = v2 sqrt(3)/pi
  e = aL - v2 * sqrt(3) / pi; if (e < 0) e = -e
  if (!(v2 > 0) || e > 1e-12 * aL) { print "a_T^L " aL " is not v2 sqrt(3)/pi for v2 = " v2; exit 1 }
}'
