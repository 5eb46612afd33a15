#!/usr/bin/env bash
# Sets up (packages), builds bspcsg and compiles a sample model to a mesh. The README's first command.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target bspcsg
mkdir -p out
./build/compiler/cli/bspcsg samples/bracket.bspcsg -o out/bracket.glb --stats
echo "wrote out/bracket.glb"
