#!/usr/bin/env bash
# tests/lang/make_expected.sh — regenerates tests/lang/expected/ with the real OpenSCAD 2021.01.
# For every cases/*.scad (and errors/*.scad) it runs, from the script's own folder,
#   openscad [// args: words] -o $TMP/out.csg NAME.scad
# (CSG export evaluates the whole program but renders no geometry), keeps OpenSCAD's stderr lines
# that run_case.py --normalise keeps, and appends `EXIT: <openscad exit code>`. Error scripts that
# bspcsg runs with `-o` also get expected/errors/NAME.stl.out from `-o $TMP/out.stl`.
# Usage: bash tests/lang/make_expected.sh [NAME...]   (no names: every case and error script)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
OPENSCAD="${OPENSCAD:-openscad}"
ver="$("$OPENSCAD" --version 2>&1)"
if [ "$ver" != "OpenSCAD version 2021.01" ]; then
  echo "make_expected.sh: need OpenSCAD 2021.01, found: $ver" >&2
  exit 1
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$here/expected/errors"

gen() {  # gen SCRIPT OUT [EXT]   (EXT: export format, default csg)
  local script="$1" out="$2" ext="${3:-csg}" rc=0
  local -a args=()
  while IFS= read -r -d '' w; do args+=("$w"); done \
    < <(python3 "$here/run_case.py" --openscad-args "$script")
  (cd "$(dirname "$script")" &&
    timeout "$limit" "$OPENSCAD" "${args[@]}" -o "$tmp/out.$ext" "$(basename "$script")" \
      >/dev/null 2>"$tmp/stderr") || rc=$?
  python3 "$here/run_case.py" --normalise <"$tmp/stderr" >"$out"
  echo "EXIT: $rc" >>"$out"
  rm -f "$tmp/out.$ext"
}

want=("$@")
selected() {
  [ ${#want[@]} -eq 0 ] && return 0
  local n; for n in "${want[@]}"; do [ "$n" = "$1" ] && return 0; done
  return 1
}
for f in "$here"/cases/*.scad; do
  n="$(basename "$f" .scad)"; selected "$n" || continue
  limit=60 gen "$f" "$here/expected/$n.out"
done
for f in "$here"/errors/*.scad; do
  [ -e "$f" ] || continue
  n="$(basename "$f" .scad)"; selected "$n" || continue
  limit=60 gen "$f" "$here/expected/errors/$n.out"
  # Scripts bspcsg runs with `-o` (bspcsg-args) also get the reference of a real STL export,
  # which builds the geometry; a hang there is cut at 20 s and recorded as EXIT: 124.
  if grep -q '^// bspcsg-args:.*-o' "$f"; then
    limit=20 gen "$f" "$here/expected/errors/$n.stl.out" stl
  fi
done
