#!/usr/bin/env bash
# Fuzzes the proxy bundle reader (vtkProxyImageBundleReader) with libFuzzer for a bounded time,
# with the reader's default limits. Installs clang and its sanitizer runtimes if missing, builds
# the reader and the harness (Testing/Fuzz/) with ASan/UBSan and coverage instrumentation into
# build-fuzz/, and runs it on the committed seed corpus (Testing/Fuzz/corpus, read-only) plus a
# working corpus that keeps what the fuzzer finds between runs.
#
#   scripts/fuzz-reader.sh [seconds (default 120)] [build dir (default build-fuzz)]
#   scripts/fuzz-reader.sh --smoke      # CI: 60 s, fresh working corpus, seeds only
#
# Exit status: 0 when no crash or leak; every finding's input is written to <build>/fuzz/artifacts/
# (crash-*, leak-*, timeout-*, oom-*). Record long runs in Documentation/reliability.md.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
SMOKE=0
if [ "${1:-}" = "--smoke" ]; then SMOKE=1; shift; set -- 60 "$@"; fi
SECONDS_TO_RUN="${1:-120}"
BUILD="${2:-$ROOT/build-fuzz}"
JOBS="${PROXYIMAGES_JOBS:-$(nproc)}"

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
  -DBUILD_TESTING=OFF -DPROXYIMAGES_FUZZ=ON >/dev/null
ninja -C "$BUILD" -j "$JOBS" fuzz_bundle_reader

SEEDS="$ROOT/Testing/Fuzz/corpus"
CORPUS="$BUILD/fuzz/corpus"
if [ "$SMOKE" = 1 ]; then CORPUS="$BUILD/fuzz/smoke-corpus"; rm -rf "$CORPUS"; fi
ARTIFACTS="$BUILD/fuzz/artifacts"
mkdir -p "$CORPUS" "$ARTIFACTS"
count() { find "$@" -type f | wc -l; }
bytes() { find "$@" -type f -printf '%s\n' | awk '{s += $1} END {print s + 0}'; }
echo "[fuzz-reader] seeds: $(count "$SEEDS") files, $(bytes "$SEEDS") bytes; working corpus:" \
  "$(count "$CORPUS") files, $(bytes "$CORPUS") bytes; running for ${SECONDS_TO_RUN}s"
# Leaks are findings (detect_leaks=1); libFuzzer's -malloc_limit_mb defaults to -rss_limit_mb,
# so one allocation over 4 GiB is reported as an out-of-memory finding with its stack.
# -fork=1: the inputs run in a child process, so that a timeout or an out-of-memory (both known
# in OpenEXR's header parsing, Documentation/reliability.md) is recorded as an artifact and the
# run goes on. Crashes (ASan, UBSan, leaks, the harness's abort()) end the run and fail it, unless
# PROXYIMAGES_FUZZ_KEEP_GOING=1 (long runs: collect every finding, then fail).
keep="${PROXYIMAGES_FUZZ_KEEP_GOING:-0}"
status=0
ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1:handle_abort=1" \
UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
  "$BUILD/bin/fuzz_bundle_reader" "$CORPUS" "$SEEDS" -max_total_time="$SECONDS_TO_RUN" \
  -max_len=65536 -rss_limit_mb=4096 -timeout=10 -print_final_stats=1 \
  -fork=1 -ignore_timeouts=1 -ignore_ooms=1 -ignore_crashes="$keep" \
  -artifact_prefix="$ARTIFACTS/" || status=$?
echo "[fuzz-reader] working corpus now $(count "$CORPUS") files, $(bytes "$CORPUS") bytes"
slow="$(find "$ARTIFACTS" -type f \( -name 'timeout-*' -o -name 'oom-*' -o -name 'slow-unit-*' \) | sort)"
bad="$(find "$ARTIFACTS" -type f \( -name 'crash-*' -o -name 'leak-*' \) | sort)"
if [ -n "$slow" ]; then
  echo "[fuzz-reader] timeouts / out-of-memory inputs (recorded, not fatal):" $slow >&2
fi
if [ -n "$bad" ] || [ "$status" -ne 0 ]; then
  echo "[fuzz-reader] FINDING (libFuzzer exit $status):" $bad >&2
  exit 1
fi
echo "[fuzz-reader] no crash or leak in ${SECONDS_TO_RUN}s"
