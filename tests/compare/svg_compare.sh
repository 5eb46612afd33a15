#!/usr/bin/env bash
# tests/compare/svg_compare.sh BSPCSG MODEL.scad OUTDIR [TOLERANCE] — an SVG import model
# (tests/compare/svg/) compiled by OpenSCAD 2021.01 and by bspcsg: `bspcsg diff` of the solids
# within TOLERANCE (default 1e-6; OpenSCAD's 3MF carries 6 decimals, enough for it), and the 2D
# shape alone (the model without its linear_extrude) exported to SVG by both must have exactly
# the same number of vertices (libsvg's segment counts, strokes through Clipper's offset).
set -euo pipefail
bin="$1"; model="$2"; out="$3"; tol="${4:-1e-6}"
command -v openscad >/dev/null || { echo "openscad is not installed (scripts/setup.sh installs it)"; exit 1; }
mkdir -p "$out"
name=$(basename "$model" .scad)
dir=$(cd "$(dirname "$model")" && pwd)
openscad -q -o "$out/$name.openscad.3mf" "$model"
"$bin" "$model" -o "$out/$name.bspcsg.off" -q
"$bin" diff "$out/$name.openscad.3mf" "$out/$name.bspcsg.off" --tolerance "$tol"
echo
# The 2D shape: the same file with linear_extrude(...) removed and the import made absolute.
flat="$out/$name.flat.scad"
sed -E -e 's/linear_extrude\([^)]*\) *//' -e "s|import\(\"|import(\"$dir/|" "$model" > "$flat"
openscad -q -o "$out/$name.openscad.svg" "$flat"
"$bin" "$flat" -o "$out/$name.bspcsg.svg" -q
count() { grep -o '[-0-9.e]*,[-0-9.e]*' "$1" | wc -l; }
theirs=$(count "$out/$name.openscad.svg"); ours=$(count "$out/$name.bspcsg.svg")
echo "2D vertices: openscad $theirs, bspcsg $ours"
[ "$theirs" -eq "$ours" ] || { echo "FAIL: vertex counts differ"; exit 1; }
