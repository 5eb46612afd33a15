#!/usr/bin/env bash
# bench/peers/run.sh — the peers comparison (see peers.py): installs what it needs into a cache
# folder (PyPI manifold3d + numpy in a venv, npm csg and @jscad/modeling; Debian openscad comes
# from scripts/setup.sh), then runs every tool on the same inputs and prints a Markdown table.
# Usage: bench/peers/run.sh [peers.py options: --timeout S --tools a,b --cases a,b --reps N]
# Env: BSPCSG (default build/compiler/cli/bspcsg), PEERS_CACHE (default build/peers-cache),
#      MESHES (default /work/shared/meshes; the real-mesh pairs are skipped without it).
set -euo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
cache="${PEERS_CACHE:-$repo/build/peers-cache}"
bspcsg="${BSPCSG:-$repo/build/compiler/cli/bspcsg}"
meshes="${MESHES:-/work/shared/meshes}"
mkdir -p "$cache"
if [ ! -x "$cache/venv/bin/python" ]; then
  python3 -m venv "$cache/venv"
fi
if ! "$cache/venv/bin/python" -c "import importlib.metadata as m, numpy; assert m.version('manifold3d') == '3.5.5'" 2>/dev/null; then
  "$cache/venv/bin/pip" install -q manifold3d==3.5.5 numpy
fi
if [ ! -d "$cache/npm/node_modules/csg" ] || [ ! -d "$cache/npm/node_modules/@jscad/modeling" ]; then
  mkdir -p "$cache/npm"
  npm install --silent --prefix "$cache/npm" csg @jscad/modeling >/dev/null
fi
command -v openscad >/dev/null || { echo "run.sh: error: openscad missing (run scripts/setup.sh)" >&2; exit 1; }
[ -x "$bspcsg" ] || { echo "run.sh: error: $bspcsg missing (build the bspcsg target or set BSPCSG)" >&2; exit 1; }
echo "Machine: $(nproc) threads, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'),"\
     "load $(cut -d' ' -f1-3 /proc/loadavg); openscad $(openscad --version 2>&1 | tail -1),"\
     "manifold3d $("$cache/venv/bin/python" -c 'import importlib.metadata as m; print(m.version("manifold3d"))'),"\
     "csg $(node -p "require('$cache/npm/node_modules/csg/package.json').version"),"\
     "@jscad/modeling $(node -p "require('$cache/npm/node_modules/@jscad/modeling/package.json').version")"
echo
exec "$cache/venv/bin/python" "$repo/bench/peers/peers.py" --cache "$cache" --bspcsg "$bspcsg" \
  --meshes "$meshes" "$@"
