#!/usr/bin/env bash
# Builds ProxyImages (scripts/build.sh, into $PROXYIMAGES_BUILD or build/), fetches MNI152 and
# runs the generator benchmark (Testing/Benchmarks/bench_generator.py) under pvpython in Xvfb:
# generation time of every proxy and of each alone at 256, 512 and 1024 pixels, beside ParaView's
# own volume-rendered frame of the same view. Prints a markdown table and writes it as CSV and
# markdown to $PROXYIMAGES_BENCH_OUT (default <build>/benchmarks).
# Usage: scripts/benchmark.sh [bench_generator.py options, e.g. --sizes 256,512 --runs 3]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${PROXYIMAGES_BUILD:-$ROOT/build}"
export PROXYIMAGES_BUILD="$BUILD"
bash "$ROOT/scripts/build.sh"
bash "$ROOT/scripts/fetch-data.sh" "$BUILD"
OUT="${PROXYIMAGES_BENCH_OUT:-$BUILD/benchmarks}"
mkdir -p "$OUT"
"$ROOT/scripts/xvfb-exec.sh" pvpython --force-offscreen-rendering \
  "$ROOT/Testing/Benchmarks/bench_generator.py" \
  --plugin "$BUILD/lib/ProxyImages/ProxyImages.so" \
  --data "$BUILD/data/mni_icbm152_t1_tal_nlin_sym_09a_converted.nii" \
  --out "$OUT" "$@"
