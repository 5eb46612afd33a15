#!/usr/bin/env bash
# Compiles one model with OpenSCAD 2021.01 and with bspcsg and compares the two solids with
# `bspcsg diff` (our exact booleans): the symmetric difference must be <= 1e-5 of the volume (OpenSCAD
# 2021.01 exports 6 significant digits).
# Usage: compare.sh BSPCSG MODEL.scad OUTDIR [TOLERANCE]
set -euo pipefail
bin="$1"; model="$2"; out="$3"; tol="${4:-1e-5}"
mkdir -p "$out"
name=$(basename "$model" .scad)
command -v openscad >/dev/null || { echo "openscad is not installed (scripts/setup.sh installs it)"; exit 1; }
openscad -q -o "$out/$name.openscad.off" "$model"
"$bin" "$model" -o "$out/$name.bspcsg.off"
"$bin" diff "$out/$name.openscad.off" "$out/$name.bspcsg.off" --tolerance "$tol"
