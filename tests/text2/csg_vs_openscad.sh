#!/usr/bin/env bash
# `bspcsg --dump-csg` of MODEL must equal OpenSCAD 2021.01's `openscad -o x.csg` byte for byte,
# once both files' `timestamp = N` are written as 0 (bspcsg always prints 0: builds are
# deterministic). Usage: csg_vs_openscad.sh BSPCSG MODEL OUTDIR
set -euo pipefail
bin="$1"; model="$2"; out="$3"
mkdir -p "$out"
command -v openscad >/dev/null || { echo "openscad is not installed (scripts/setup.sh installs it)"; exit 1; }
openscad -q -o "$out/openscad.csg" "$model" 2>/dev/null
"$bin" "$model" --dump-csg > "$out/bspcsg.csg" 2>/dev/null
sed -i 's/timestamp = [0-9]*/timestamp = 0/g' "$out/openscad.csg" "$out/bspcsg.csg"
diff -u "$out/openscad.csg" "$out/bspcsg.csg"
