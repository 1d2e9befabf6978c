#!/usr/bin/env bash
# Fresh-machine entry point for the main job: installs what is missing, builds, and generates
# proxies of the built-in analytic volume (written out, with PNG views of each proxy kind).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PROXYIMAGES_BUILD="${PROXYIMAGES_BUILD:-$ROOT/build}"
bash "$ROOT/scripts/build.sh"
exec "$ROOT/scripts/xvfb-exec.sh" pvpython --force-offscreen-rendering "$ROOT/scripts/demo.py"
