#!/usr/bin/env bash
# Compiles one sample twice to OFF and once to GLB: the OFF must be a closed 2-manifold with
# positive volume, both OFF builds byte-identical, and the GLB non-empty.
set -euo pipefail
bin="$1"; sample="$2"; out="$3"
mkdir -p "$out"
name=$(basename "$sample" .bspcsg)
shift 3
"$bin" "$sample" -o "$out/$name.off" "$@"
"$bin" "$sample" -o "$out/$name.2.off" -j 2 "$@"
cmp "$out/$name.off" "$out/$name.2.off"
python3 "$(dirname "$0")/check_off.py" "$out/$name.off"
"$bin" "$sample" -o "$out/$name.glb" "$@"
test -s "$out/$name.glb"
