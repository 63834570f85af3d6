#!/bin/sh
# The committed results stay small (issue: results under 5 MB in total): sums what `du` shows for
# results/ in a fresh clone -- every file git tracks there (or, outside a git checkout, every file
# but the ignored timings.json) rounded up to whole 4 KiB blocks, plus a block per directory -- and
# fails above the limit, naming the largest files. Blocks, not bytes: the folder holds ~300 small
# files (scripts, manifests), and its size on disk is what a clone costs. POSIX sh +
# git/find/wc/awk: a fresh Debian machine has no python3.
# Usage: results_size.sh SOURCE_DIR [LIMIT_BYTES]
set -eu
source=$1
limit=${2:-5242880}  # 5 MiB: what `du -sh` shows as 5.0M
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
files=$(printf '%s\n' "$sizes" | awk 'NF { n++ } END { printf "%d", n }')
dirs=$(sed -n 's|/[^/]*$||p' "$list" | sort -u | awk 'END { printf "%d", NR + 1 }')  # + results/ itself
total=$(printf '%s\n' "$sizes" | awk -v dirs="$dirs" 'NF { s += int(($1 + 4095) / 4096) * 4096 } END { printf "%d", s + 4096 * dirs }')
if [ "$total" -gt "$limit" ]; then
  echo "results/ takes $total bytes on disk (4 KiB blocks) in $files files and $dirs folders, over the limit of $limit; the largest:"
  printf '%s\n' "$sizes" | sort -n -r | head -n 15
  echo "(regenerate with the default, reduced output; full data: quench run --full-data, not committed)"
  exit 1
fi
echo "results/ takes $total bytes on disk (4 KiB blocks) in $files files and $dirs folders (limit $limit)"
