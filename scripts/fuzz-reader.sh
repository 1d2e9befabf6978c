#!/usr/bin/env bash
# Fuzzes the proxy bundle reader (vtkProxyImageBundleReader) with libFuzzer for a bounded time.
# Not part of CI's default path. Installs clang if missing, builds the project with ASan/UBSan
# and coverage instrumentation into build-fuzz/, seeds the corpus with real bundles (written by
# TestBundleRoundTrip) and runs.
#
#   scripts/fuzz-reader.sh [seconds (default 120)] [build dir (default build-fuzz)]
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
SECONDS_TO_RUN="${1:-120}"
BUILD="${2:-$ROOT/build-fuzz}"

need=()
command -v clang++ >/dev/null 2>&1 || need+=(clang)
dpkg-query -W -f='${Status}' libclang-rt-14-dev 2>/dev/null | grep -q "install ok installed" || need+=(libclang-rt-14-dev)
if [ "${#need[@]}" -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${need[@]}"
fi
bash "$ROOT/scripts/install-deps.sh"

SAN="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$SAN -fsanitize=fuzzer-no-link" \
  -DCMAKE_EXE_LINKER_FLAGS="$SAN" -DCMAKE_SHARED_LINKER_FLAGS="$SAN" \
  -DPROXYIMAGES_FUZZ=ON
ninja -C "$BUILD" fuzz_bundle_reader TestBundleRoundTrip

CORPUS="$BUILD/fuzz/corpus"
mkdir -p "$CORPUS" "$BUILD/fuzz/artifacts" "$BUILD/Testing/Temporary"
if [ -z "$(ls -A "$CORPUS")" ]; then
  # Seeds: small real bundles of every camera, precision and compression.
  ASAN_OPTIONS=detect_leaks=0 PROXYIMAGES_TEST_OUTPUT="$BUILD/Testing/Temporary" \
    "$BUILD/bin/TestBundleRoundTrip" >/dev/null 2>&1 || true
  for f in "$BUILD"/Testing/Temporary/roundtrip_cam*_*.pxi.exr; do
    [ "$(stat -c %s "$f")" -lt 200000 ] && cp "$f" "$CORPUS/"
  done
fi
echo "[fuzz-reader] $(ls "$CORPUS" | wc -l) corpus files; running for ${SECONDS_TO_RUN}s"
ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 \
  "$BUILD/bin/fuzz_bundle_reader" "$CORPUS" -max_total_time="$SECONDS_TO_RUN" \
  -max_len=262144 -rss_limit_mb=3072 -timeout=20 -print_final_stats=1 \
  -artifact_prefix="$BUILD/fuzz/artifacts/"
echo "[fuzz-reader] no crash in ${SECONDS_TO_RUN}s; artifacts (if any) in $BUILD/fuzz/artifacts"
