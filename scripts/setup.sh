#!/usr/bin/env bash
# One-step set-up for quench on Debian 12: install the Debian packages that are missing
# (idempotent: apt runs only when something is absent), configure in Release and build.
# Used by both README commands and by .ci/run.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(g++ cmake make pkg-config libeigen3-dev libgsl-dev libnlopt-dev libnlopt-cxx-dev
          coinor-libipopt-dev catch2 libtomlplusplus-dev nlohmann-json3-dev libcli11-dev
          liblapack-dev libblas-dev libopenblas0-serial libbenchmark-dev gnuplot-nox pngquant libopenmpi-dev openmpi-bin
          python3 python3-dev pybind11-dev python3-pybind11 python3-numpy python3-matplotlib python3-pytest)
# libopenblas0-serial: Ipopt's linear solver (MUMPS) factorises a dense block per iteration;
# Debian's reference BLAS made that 2-3x slower (docs/guide/optimal-waveforms.md). Serial, so results do
# not depend on a thread count. python3-* and pybind11-dev: the Python module (src/python/), its
# tests and example; a fresh Debian 12 has no python3 at all.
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

# `import quench` without PYTHONPATH: a quench.pth in the user site-packages of the interpreter
# the module was built for (CMake's Python3_EXECUTABLE, Debian's /usr/bin/python3 unless another
# was named) lists build/python/. Rewritten on every run, so it follows the checkout; delete that
# file to undo (docs/guide/python.md).
py=$(sed -n 's/^_\{0,1\}Python3_EXECUTABLE:[A-Z]*=//p' build/CMakeCache.txt | head -n 1)
if [ -n "$py" ] && [ -x "$py" ] && compgen -G "build/python/quench*.so" >/dev/null; then
  site=$("$py" -m site --user-site)
  mkdir -p "$site"
  echo "$PWD/build/python" >"$site/quench.pth"
  echo "setup: python module ok (build/python, listed in $site/quench.pth)" >&2
fi
