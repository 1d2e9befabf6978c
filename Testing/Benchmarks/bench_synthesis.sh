#!/usr/bin/env bash
# Layer synthesis benchmark (issue: synthesis is most of a frame on llvmpipe): several
# proxyimages-render binaries side by side, alternated REPEATS times per case (each run: the
# median of FRAMES frames turning 1 degree a frame, relighting + AO + enhancement on), each
# binary's median of those medians for the synthesis pass and the whole frame; then each
# binary's picture (azimuth 10) against the first one's (PSNR, inf = identical).
# Usage: bench_synthesis.sh BUNDLE_DIR LABEL=BINARY[:ENV=VALUE] ...
#   BUNDLE_DIR holds mni152_{384,512}{,_1layer}.pxi.exr (make_synthesis_bundles.py).
# Environment: SIZES ("384 512"), REPEATS (5), FRAMES (10).
set -euo pipefail
DIR="$1"; shift
SIZES="${SIZES:-384 512}"; REPEATS="${REPEATS:-5}"; FRAMES="${FRAMES:-10}"
TMP="$(mktemp -d)"; trap 'rm -rf "$TMP"' EXIT
run() { # binary env bundle size coloring -> "synth frame"
  local bin="$1" envs="$2" bundle="$3" n="$4" col="$5"
  env $envs "$bin" "$bundle" -o "$TMP/b.png" --size "${n}x${n}" --bench --bench-frames "$FRAMES" \
    --bench-step 1 --quiet --coloring "$col" --lighting --ao --enhance |
    awk '/^layer synthesis/ {s=$4} /^frame  / {f=$3} END {print s, f}'
}
cat > "$TMP/psnr.py" <<'PY'
import sys
import numpy as np
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy
def load(p):
    r = vtkPNGReader(); r.SetFileName(p); r.Update()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())[:, :3].astype(np.float64)
m = np.mean((load(sys.argv[1]) - load(sys.argv[2])) ** 2)
print("inf" if m == 0 else "%.1f" % (10 * np.log10(255.0 ** 2 / m)))
PY
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
printf "%-5s %-7s %-10s %-14s %12s %12s %8s\n" size layers coloring binary "synth ms" "frame ms" "PSNR dB"
for n in $SIZES; do
  for layers in 2 1; do
    suffix=""; if [ "$layers" = 1 ]; then suffix=_1layer; fi
    bundle="$DIR/mni152_${n}${suffix}.pxi.exr"
    for col in layers reference; do
      for r in $(seq "$REPEATS"); do
        for spec in "$@"; do
          label="${spec%%=*}"; rest="${spec#*=}"; bin="${rest%%:*}"; envs=""
          if [ "$rest" != "$bin" ]; then envs="${rest#*:}"; fi
          run "$bin" "$envs" "$bundle" "$n" "$col" >> "$TMP/$label.times"
        done
      done
      first=""
      for spec in "$@"; do
        label="${spec%%=*}"; rest="${spec#*=}"; bin="${rest%%:*}"; envs=""
        if [ "$rest" != "$bin" ]; then envs="${rest#*:}"; fi
        env $envs "$bin" "$bundle" -o "$TMP/$label.png" --size "${n}x${n}" --azimuth 10 --quiet \
          --coloring "$col" --lighting --ao --enhance
        if [ -z "$first" ]; then first="$TMP/$label.png"; fi
        psnr=$(pvpython "$TMP/psnr.py" "$first" "$TMP/$label.png" 2>/dev/null | tail -1)
        s=$(awk '{print $1}' "$TMP/$label.times" | median); f=$(awk '{print $2}' "$TMP/$label.times" | median)
        printf "%-5s %-7s %-10s %-14s %12.1f %12.1f %8s\n" "${n}^2" "$layers" "$col" "$label" "$s" "$f" "$psnr"
        rm -f "$TMP/$label.times"
      done
    done
  done
done
