#!/usr/bin/env bash
# Regenerates docs/gallery/*.png from samples/ with bspcsg itself (headless renderer).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/compiler/cli/bspcsg}
mkdir -p docs/gallery
for f in samples/*.bspcsg; do
  "$bin" "$f" -o "docs/gallery/$(basename "$f" .bspcsg).png" --imgsize=400,300
done
