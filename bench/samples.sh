#!/usr/bin/env bash
# End-to-end compile time of every sample with bspcsg and with OpenSCAD 2021.01 (Debian), same
# script, STL output, side by side; prints a Markdown table (median of N runs, default 3).
# Usage: bench/samples.sh [BSPCSG] [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/compiler/cli/bspcsg}
runs=${2:-3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
timeit() {  # prints seconds of one run of "$@"
  local t0 t1
  t0=$(date +%s.%N); "$@" >/dev/null 2>&1; t1=$(date +%s.%N)
  python3 -c "print($t1 - $t0)"
}
echo "Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); $(openscad --version 2>&1 | head -1)"
echo
echo "| sample | bspcsg (s) | OpenSCAD 2021.01 (s) | speedup | bspcsg triangles |"
echo "|---|---|---|---|---|"
for f in samples/*.bspcsg; do
  n=$(basename "$f" .bspcsg)
  cp "$f" "$tmp/$n.scad"
  cp samples/*.off "$tmp/" 2>/dev/null || true
  ours=$(for i in $(seq "$runs"); do timeit "$bin" "$f" -o "$tmp/$n.stl"; done | median)
  theirs=$(for i in $(seq "$runs"); do timeit openscad -o "$tmp/$n.os.stl" "$tmp/$n.scad"; done | median)
  tris=$("$bin" "$f" -o "$tmp/$n.off" --stats 2>&1 | grep -o 'output [0-9]* triangles' | grep -o '[0-9]*')
  printf "| %s | %.3f | %.3f | %.0f× | %s |\n" "$n" "$ours" "$theirs" "$(python3 -c "print($theirs / $ours)")" "$tris"
done
