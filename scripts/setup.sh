#!/usr/bin/env bash
# One-step set-up for quench on Debian 12: install the Debian packages that are missing
# (idempotent: apt runs only when something is absent), configure in Release and build.
#   bash scripts/setup.sh           the program build/quench and the libraries it links
#   bash scripts/setup.sh --tests   also everything the test suite runs: the test programs and the
#                                   Python module (target quench_suite); .ci/run uses this
# Both README commands use it. The build shows one line per compiled file on stderr; its full
# output is in build/build.log (shown from the end when the build fails).
set -euo pipefail
cd "$(dirname "$0")/.."

tests=0
case "${1-}" in
  "") ;;
  --tests) tests=1 ;;
  *) echo "usage: bash scripts/setup.sh [--tests]" >&2; exit 2 ;;
esac

# What the program needs to build, link and run: the compiler, CMake and Ninja (which, unlike make,
# compiles a target's sources before the libraries it links are archived, so both cores stay busy
# from the first minute; make stays for builds that ask for the default generator, such as the
# installed package's test), the numerical libraries,
# the header-only parsers, and at run time gnuplot (plots) and pngquant (plots are re-encoded with
# a 256-colour palette, same look, ~35% of the file, which keeps the committed results/ under
# 5 MB: tests/results_size.sh). libopenblas0-serial: Ipopt's linear solver (MUMPS) factorises a
# dense block per iteration; Debian's reference BLAS made that 2-3x slower
# (docs/guide/optimal-waveforms.md). Serial, so results do not depend on a thread count.
# OpenMPI: the program links it for sweeps over ranks (docs/guide/cluster.md); coinor-libipopt-dev
# pulls it in anyway (through MUMPS).
packages=(g++ cmake ninja-build make pkg-config libeigen3-dev libgsl-dev libnlopt-dev libnlopt-cxx-dev
          coinor-libipopt-dev libtomlplusplus-dev nlohmann-json3-dev libcli11-dev
          liblapack-dev libblas-dev libopenblas0-serial gnuplot-nox pngquant libopenmpi-dev openmpi-bin)
# The test suite adds Catch2, the Python module's build and its tests (python3-*, pybind11-dev; a
# fresh Debian 12 has no python3 at all: the scene fuzzer needs it too) and Google Benchmark for
# bench/micro_bench (built by `cmake --build build`, not by the suite).
if [ "$tests" -eq 1 ]; then
  packages+=(catch2 libbenchmark-dev python3 python3-dev pybind11-dev python3-pybind11 python3-numpy
             python3-matplotlib python3-pytest)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
mkdir -p build
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]} (with what they need; log: build/apt.log)" >&2
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  apt_started=$SECONDS
  # apt's output goes to the log; its status lines (APT::Status-Fd, on the same stdout: sudo
  # passes no other descriptor) become one line per 10 % of the download and of the installation.
  # env: sudo would drop DEBIAN_FRONTEND from the environment. --force-unsafe-io: dpkg does not
  # sync each unpacked file to disk, which was 40 % of the installation on a fresh 2-core Debian 12
  # (73 s -> 45 s); what a crash in the middle could leave half-written is a package, which
  # apt-get install --reinstall mends.
  : >build/apt.log
  if ! { "${sudo_cmd[@]}" apt-get update -qq &&
         "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
           -o APT::Status-Fd=1 -o Dpkg::Options::=--force-unsafe-io "${missing[@]}"; } 2>>build/apt.log | awk -F: -v logfile=build/apt.log '
         $1 == "dlstatus" || $1 == "pmstatus" {
           step = int($3 / 10) * 10
           if (!($1 in last) || step > last[$1]) {
             last[$1] = step
             printf "setup: apt %s %3d%%\n", ($1 == "dlstatus" ? "downloading" : "installing"), step
             fflush()
           }
           next
         }
         { print >> logfile }' >&2; then
    tail -n 30 build/apt.log >&2
    echo "setup: apt failed (full log: build/apt.log)" >&2
    exit 1
  fi
  echo "setup: packages installed in $(( (SECONDS - apt_started) / 60 ))m$(( (SECONDS - apt_started) % 60 ))s" >&2
fi

started=$SECONDS
echo "setup: configuring build/ (Release)" >&2
configure=(-DCMAKE_BUILD_TYPE=Release)
# Ninja for a new build/; one that make configured stays with make (CMake cannot switch a build
# folder's generator), and the progress lines below read both.
[ -f build/CMakeCache.txt ] || configure+=(-G Ninja)
[ "$tests" -eq 1 ] && configure+=(-DQUENCH_BUILD_TESTS=ON)  # AUTO would too, now that Catch2 is in
if ! cmake -S . -B build "${configure[@]}" >build/configure.log 2>&1; then
  tail -n 40 build/configure.log >&2
  echo "setup: configure failed (full log: build/configure.log)" >&2
  exit 1
fi

target=quench
[ "$tests" -eq 1 ] && target=quench_suite
jobs=$(nproc 2>/dev/null || echo 2)
echo "setup: building $target with $jobs jobs" >&2
# The build tool's progress lines, shortened: "[12/58] src/simulate/simulate.cpp",
# "[57/58] linking quench" (make's are "[ 42%] ..."); a unity unit is named by its target. Ninja
# prints a line when a step ends, and one unit can take two minutes: a line every 30 s says how
# long the build has run.
(
  trap 'kill "$nap" 2>/dev/null; exit 0' TERM
  while :; do
    sleep 30 & nap=$!
    wait "$nap"
    echo "setup: still building, $(( (SECONDS - started) / 60 ))m$(( (SECONDS - started) % 60 ))s so far" >&2
  done
) &
ticker=$!
trap 'kill "$ticker" 2>/dev/null' EXIT
set +e
cmake --build build --target "$target" -j"$jobs" 2>&1 | tee build/build.log | sed -u -n \
  -e 's#^\(\[[ 0-9/%]*\]\) Building CXX object .*/\([^/]*\)\.dir/Unity/unity_[0-9]*_cxx\.cxx\.o$#setup: \1 \2 (its sources as one unit)#p' \
  -e 's#^\(\[[ 0-9/%]*\]\) Building CXX object .*/\([^/]*\)\.dir/cmake_pch\.hxx\.gch$#setup: \1 \2 (precompiled headers)#p' \
  -e 's#^\(\[[ 0-9/%]*\]\) Building CXX object .*\.dir/\(.*\)\.o$#setup: \1 \2#p' \
  -e 's#^\(\[[ 0-9/%]*\]\) Linking CXX [a-z ]* \([^ ]*\)$#setup: \1 linking \2#p' >&2
status=${PIPESTATUS[0]}
set -e
kill "$ticker" 2>/dev/null
trap - EXIT
if [ "$status" -ne 0 ]; then
  tail -n 60 build/build.log >&2
  echo "setup: build failed (full log: build/build.log)" >&2
  exit 1
fi
warnings=$(grep -c "warning:" build/build.log || true)
[ "$warnings" -eq 0 ] || echo "setup: $warnings compiler warnings (build/build.log)" >&2
elapsed=$((SECONDS - started))
echo "setup: build ok in $((elapsed / 60))m$((elapsed % 60))s (build/quench$([ "$tests" -eq 1 ] && echo ", the test programs"))" >&2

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
