#!/usr/bin/env bash
# Installs the Khronos glTF Validator and the draco3d decoder (npm) into DEST/node_modules for the
# backend's CTest checks. Idempotent. Fails loudly (non-zero) when node/npm or the registry is
# missing: the validation tests must never pass without their checkers.
# Usage: setup_node.sh DEST
set -euo pipefail
dest="${1:?usage: setup_node.sh DEST}"
here="$(cd "$(dirname "$0")" && pwd)"
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  # A plain Debian 12 has neither: take Debian's (only when missing, so a newer Node.js stays).
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  if command -v apt-get >/dev/null; then
    echo "setup_node.sh: node/npm missing, installing Debian's nodejs and npm" >&2
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends nodejs npm \
      || { $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive \
           $SUDO apt-get install -y -qq --no-install-recommends nodejs npm; } || true
  fi
fi
command -v node >/dev/null || { echo "setup_node.sh: FAIL: node not found (install Node.js)" >&2; exit 1; }
command -v npm >/dev/null || { echo "setup_node.sh: FAIL: npm not found (install npm)" >&2; exit 1; }
mkdir -p "$dest"
dest="$(cd "$dest" && pwd)"  # absolute: node's require() needs it
cp "$here/node/package.json" "$here/node/check.mjs" "$dest/"
installed() {
  node -e '
    const want = require(process.argv[1] + "/package.json").dependencies;
    for (const [name, version] of Object.entries(want)) {
      const got = require(process.argv[1] + "/node_modules/" + name + "/package.json").version;
      if (got !== version) process.exit(1);
    }' "$dest" 2>/dev/null
}
if installed; then echo "setup_node.sh: checkers already installed in $dest"; exit 0; fi
(cd "$dest" && npm install --no-audit --no-fund --no-package-lock --loglevel=error)
installed || { echo "setup_node.sh: npm install did not give the pinned versions" >&2; exit 1; }
echo "setup_node.sh: installed gltf-validator and draco3d into $dest"
