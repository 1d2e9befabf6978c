#!/usr/bin/env bash
# Installs what is missing, configures and builds ProxyImages into build/ (or $PROXYIMAGES_BUILD).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${PROXYIMAGES_BUILD:-$ROOT/build}"
bash "$ROOT/scripts/install-deps.sh"
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=ON -DBUILD_TESTING=ON
cmake --build "$BUILD" -j "$(nproc)"
echo "[build] plugin: $BUILD/lib/ProxyImages/ProxyImages.so"
