#!/usr/bin/env bash
# Regenerates tests/data/geom/<name>.{scad,off,svg} from tests/data/geom/cases.txt with the real
# OpenSCAD 2021.01 (Debian 12 `openscad`). Run once by hand after changing cases.txt; the tests
# read the committed files and never need openscad. OFF/SVG export prints 6 significant digits.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
data="$here/../data/geom"
openscad --version 2>&1 | grep -q "2021.01" || { echo "need OpenSCAD 2021.01" >&2; exit 1; }
grep -v '^#' "$data/cases.txt" | while IFS='|' read -r name src; do
  [ -n "$name" ] || continue
  ext=off; case "$name" in 2d_*) ext=svg;; esac
  printf '%s\n' "$src" > "$data/$name.scad"
  openscad -o "$data/$name.$ext" "$data/$name.scad" >/dev/null 2>&1 || echo "openscad failed: $name" >&2
done
