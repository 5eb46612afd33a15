#!/usr/bin/env bash
# tests/cli2/svg_dxf_openscad_reimport.sh BSPCSG WORKDIR — OpenSCAD 2021.01 reads bspcsg's .svg
# and .dxf of a 2D model (text with holes, an offset rectangle below the axis) back to the same
# place as its own exports of the same model: `bspcsg diff` of the extruded re-imports within
# 1e-4 (OpenSCAD's own files carry 6 digits). Prints "2 passed, 0 failed" on success.
set -euo pipefail
bspcsg="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"; cd "$work"
cat > m.scad <<'SCAD'
text("bspcsg %&@ 08", size = 10);
offset(r = 1, $fn = 12) translate([0, -20]) square([30, 5]);
SCAD
passed=0; failed=0
for ext in svg dxf; do
  "$bspcsg" m.scad -o "ours.$ext" -q
  openscad -o "theirs.$ext" m.scad 2>/dev/null
  for who in ours theirs; do
    echo "linear_extrude(1) import(\"$work/$who.$ext\");" > "i_$who.scad"
    openscad -o "i_$who.$ext.stl" "i_$who.scad" 2>/dev/null
  done
  if "$bspcsg" diff "i_ours.$ext.stl" "i_theirs.$ext.stl" --tolerance 1e-4 > "diff_$ext.json" 2>/dev/null; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1)); echo "FAIL: .$ext re-import differs: $(cat "diff_$ext.json")"
  fi
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
