#!/usr/bin/env bash
# Runs a command under its own Xvfb server. Unlike `xvfb-run -a`, which can hand the same display
# to two commands started at the same moment, Xvfb -displayfd picks a free display atomically.
# Usage: scripts/xvfb-exec.sh command [args...]
set -uo pipefail
tmp="$(mktemp -d)"
cleanup() {
  if [ -n "${xvfb_pid:-}" ]; then kill "$xvfb_pid" 2>/dev/null; wait "$xvfb_pid" 2>/dev/null; fi
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp -noreset 3>"$tmp/display" 2>"$tmp/xvfb.log" &
xvfb_pid=$!
for _ in $(seq 1 200); do
  [ -s "$tmp/display" ] && break
  if ! kill -0 "$xvfb_pid" 2>/dev/null; then
    echo "xvfb-exec: Xvfb failed to start:" >&2
    cat "$tmp/xvfb.log" >&2
    exit 1
  fi
  sleep 0.05
done
if [ ! -s "$tmp/display" ]; then
  echo "xvfb-exec: Xvfb did not report a display" >&2
  exit 1
fi
export DISPLAY=":$(head -n1 "$tmp/display" | tr -d '[:space:]')"
"$@"
exit $?
