#!/usr/bin/env bash
# One-step set-up for quench on Debian 12: install the Debian packages that are missing
# (idempotent: apt runs only when something is absent), configure in Release and build.
# Used by both README commands and by .ci/run.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(g++ cmake make pkg-config libeigen3-dev libgsl-dev libnlopt-dev libnlopt-cxx-dev
          coinor-libipopt-dev catch2 libtomlplusplus-dev nlohmann-json3-dev libcli11-dev
          liblapack-dev libblas-dev libopenblas0-serial libbenchmark-dev gnuplot-nox pngquant libopenmpi-dev openmpi-bin)
# libopenblas0-serial: Ipopt's linear solver (MUMPS) factorises a dense block per iteration;
# Debian's reference BLAS made that 2-3x slower (README, "Optimisation"). Serial, so results do
# not depend on a thread count.
# pngquant: plots are re-encoded with a 256-colour palette (same look, ~35% of the file), which
# keeps the committed results/ under 5 MB (tests/results_size.sh).
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
if ! cmake --build build -j"$jobs" >build/build.log 2>&1; then
  tail -n 60 build/build.log >&2
  echo "setup: build failed (full log: build/build.log)" >&2
  exit 1
fi
echo "setup: build ok (build/quench)" >&2
