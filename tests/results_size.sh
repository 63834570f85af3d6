#!/bin/sh
# The committed results stay small (issue: results under 5 MB in total): sums the apparent size
# (bytes of content, not disk blocks) of every file git tracks under results/, or of every file
# there but the ignored timings.json outside a git checkout, and fails above the limit, naming
# the largest files. POSIX sh + git/find/wc/awk: a fresh Debian machine has no python3.
# Usage: results_size.sh SOURCE_DIR [LIMIT_BYTES]
set -eu
source=$1
limit=${2:-5000000}
cd "$source"
list=$(mktemp)
trap 'rm -f "$list"' EXIT
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  git ls-files -- results > "$list"
else
  find results -type f ! -name timings.json > "$list"
fi
# "size path" per file that exists (a tracked file deleted in the work tree counts nothing)
sizes=$(while IFS= read -r f; do [ -f "$f" ] && printf '%s %s\n' "$(wc -c < "$f" | tr -d ' ')" "$f"; done < "$list")
total=$(printf '%s\n' "$sizes" | awk '{ s += $1 } END { printf "%d", s }')
files=$(printf '%s\n' "$sizes" | awk 'NF { n++ } END { printf "%d", n }')
if [ "$total" -gt "$limit" ]; then
  echo "results/ holds $total bytes in $files files, over the limit of $limit; the largest:"
  printf '%s\n' "$sizes" | sort -n -r | head -n 15
  echo "(regenerate with the default, reduced output; full data: quench run --full-data, not committed)"
  exit 1
fi
echo "results/ holds $total bytes in $files files (limit $limit)"
