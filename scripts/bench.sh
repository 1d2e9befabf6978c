#!/usr/bin/env bash
# Accuracy against time (issue 6): one command that measures the whole trade-off and writes the
# report. Builds ProxyImages (scripts/build.sh, into $PROXYIMAGES_BUILD or build/), fetches MNI152
# and runs Testing/Benchmarks/accuracy_vs_time.py under pvpython in Xvfb.
#
#   scripts/bench.sh            full sweep; writes Documentation/accuracy-vs-time.md, its plots in
#                               Documentation/images/ and its tables in Documentation/accuracy-vs-time/
#   scripts/bench.sh --quick    tiny sizes, few points (CI smoke test); everything goes to
#                               $PROXYIMAGES_BENCH_OUT (default <build>/benchmarks/accuracy-vs-time)
#   scripts/bench.sh --recommend --psnr 35 --frame-ms 30 [--table points.csv] [--dataset MNI152]
#                               prints the cheapest measured settings meeting both budgets (no build;
#                               default table: Documentation/accuracy-vs-time/points.csv; exit
#                               status 1 when nothing measured meets both)
# Other options go to accuracy_vs_time.py (--sizes 256,512, --datasets MNI152, --scaling-factors 1,2).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
for arg in "$@"; do
  if [ "$arg" = "--recommend" ]; then
    exec python3 "$ROOT/Testing/Benchmarks/accuracy_report.py" "$@"
  fi
done
BUILD="${PROXYIMAGES_BUILD:-$ROOT/build}"
export PROXYIMAGES_BUILD="$BUILD"
bash "$ROOT/scripts/build.sh"
bash "$ROOT/scripts/fetch-data.sh" "$BUILD"
OUT="${PROXYIMAGES_BENCH_OUT:-$BUILD/benchmarks/accuracy-vs-time}"
mkdir -p "$OUT"
exec "$ROOT/scripts/xvfb-exec.sh" pvpython --force-offscreen-rendering \
  "$ROOT/Testing/Benchmarks/accuracy_vs_time.py" \
  --plugin "$BUILD/lib/ProxyImages/ProxyImages.so" --data "$BUILD/data" --out "$OUT" "$@"
