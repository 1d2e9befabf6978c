#!/usr/bin/env bash
# Fresh-machine entry point for the main job: installs what is missing, builds, and generates
# proxies of the built-in analytic volume (written out, with PNG views of each proxy kind).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PROXYIMAGES_BUILD="${PROXYIMAGES_BUILD:-$ROOT/build}"
bash "$ROOT/scripts/build.sh"
exec xvfb-run -a -s "-screen 0 1280x1024x24" pvpython --force-offscreen-rendering "$ROOT/scripts/demo.py"
