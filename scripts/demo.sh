#!/usr/bin/env bash
# Fresh-machine entry point for the main job: installs what is missing, builds, and generates
# proxies of the built-in analytic volume (written out, with PNG views of each proxy kind), then
# renders a short turntable of the demo's bundle with the headless renderer (EGL, no X server).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PROXYIMAGES_BUILD="${PROXYIMAGES_BUILD:-$ROOT/build}"
bash "$ROOT/scripts/build.sh"
"$ROOT/scripts/xvfb-exec.sh" pvpython --force-offscreen-rendering "$ROOT/scripts/demo.py"

# The bundle demo.py wrote, turned in 8 steps of 45 degrees at its own size (512x512), relit
# with ParaView's light kit. DISPLAY is removed: the renderer makes its own EGL context.
DEMO_OUT="${PROXYIMAGES_DEMO_OUT:-$PROXYIMAGES_BUILD/demo}"
BUNDLE="$DEMO_OUT/nested_shells.pxi.exr"
ORBIT="$DEMO_OUT/orbit"
mkdir -p "$ORBIT"
env -u DISPLAY -u WAYLAND_DISPLAY "$PROXYIMAGES_BUILD/bin/proxyimages-render" "$BUNDLE" \
  -o "$ORBIT/nested_shells.png" --orbit 8 --lighting
echo "[demo] headless orbit of $BUNDLE (8 frames):"
echo "  $ORBIT/nested_shells_000.png ... $ORBIT/nested_shells_007.png"
