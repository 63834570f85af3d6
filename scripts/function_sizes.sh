#!/usr/bin/env bash
# Lists every function longer than 80 lines (clang-tidy's readability-function-size, which counts
# the lines of a function's body) in the project's own sources: src/, tests/ and bench/, headers
# included. Needs a configured build (compile_commands.json) and clang-tidy.
#   scripts/function_sizes.sh [BUILD_DIR] [LINES]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
lines=${2:-80}
files=$(git ls-files 'src/*.cpp' 'tests/*.cpp' 'bench/*.cpp' | grep -v '^src/python/')
config="{CheckOptions: [{key: readability-function-size.LineThreshold, value: ${lines}}]}"
printf '%s\n' $files | xargs -P "$(nproc)" -n 4 clang-tidy -p "$build" --quiet \
  -checks='-*,readability-function-size' -config="$config" \
  -header-filter="$PWD/(src|include)/.*" 2>/dev/null |
  grep -E "warning: function .* exceeds" | sed "s#^$PWD/##" | sort -u
