#!/usr/bin/env bash
# Fresh-machine entry point for the whole test suite: installs, builds, fetches MNI152, runs ctest.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${PROXYIMAGES_BUILD:-$ROOT/build}"
export PROXYIMAGES_BUILD="$BUILD"
bash "$ROOT/scripts/build.sh"
bash "$ROOT/scripts/fetch-data.sh" "$BUILD"
cd "$BUILD"
ctest --output-on-failure -j "$(nproc)" "$@"
