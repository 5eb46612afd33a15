#!/usr/bin/env bash
# Installs every Debian package the build, the tests and the benchmarks need.
# Idempotent; run as root (or with sudo available). Used by the README quick start and .ci/run.
set -euo pipefail
PKGS="build-essential cmake ninja-build pkg-config libopenmesh-dev libglm-dev libgtest-dev \
libboost-dev libpolyclipping-dev zlib1g-dev libdraco-dev libtinygltf-dev nlohmann-json3-dev libbenchmark-dev libstb-dev libfreetype-dev libharfbuzz-dev libfontconfig-dev fonts-dejavu-core openscad openscad-mcad python3"
missing=""
for p in $PKGS; do dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"; done
if [ -n "$missing" ]; then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends $missing
fi
