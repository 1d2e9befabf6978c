#!/usr/bin/env bash
# Fresh-machine entry point for the whole test suite: installs, builds, fetches MNI152, runs ctest.
#
#   scripts/test.sh [ctest args]              # Release build in build/ (or $PROXYIMAGES_BUILD)
#   scripts/test.sh --sanitize [ctest args]   # ASan+UBSan build in build-asan/ (or
#                                             # $PROXYIMAGES_ASAN_BUILD), the same suite under the
#                                             # sanitizers (Documentation/reliability.md)
# $PROXYIMAGES_JOBS: build and ctest parallelism (default: the number of cores).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
JOBS="${PROXYIMAGES_JOBS:-$(nproc)}"
SANITIZE=0
if [ "${1:-}" = "--sanitize" ]; then SANITIZE=1; shift; fi

if [ "$SANITIZE" = 0 ]; then
  BUILD="${PROXYIMAGES_BUILD:-$ROOT/build}"
  export PROXYIMAGES_BUILD="$BUILD"
  bash "$ROOT/scripts/build.sh"
  bash "$ROOT/scripts/fetch-data.sh" "$BUILD"
  cd "$BUILD"
  ctest --output-on-failure -j "$JOBS" "$@"
  exit
fi

# ---- --sanitize ------------------------------------------------------------------------------
# gcc's -fsanitize=address,undefined on our code; Debian's ParaView is not instrumented, so its
# executables get the runtime preloaded through Testing/Sanitizers/bin (see scripts/sanitize-env.sh).
BUILD="${PROXYIMAGES_ASAN_BUILD:-$ROOT/build-asan}"
bash "$ROOT/scripts/install-deps.sh"
# shellcheck source=sanitize-env.sh
source "$ROOT/scripts/sanitize-env.sh"
SHIMS="$ROOT/Testing/Sanitizers/bin"
SAN="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
start=$(date +%s)
# The tests find pvpython, pvbatch and paraview at configure time: point them at the shims.
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_SHARED_LIBS=ON \
  -DBUILD_TESTING=ON -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ \
  -DCMAKE_C_FLAGS="$SAN" -DCMAKE_CXX_FLAGS="$SAN" \
  -DCMAKE_EXE_LINKER_FLAGS="$SAN" -DCMAKE_SHARED_LINKER_FLAGS="$SAN" \
  -DCMAKE_MODULE_LINKER_FLAGS="$SAN" \
  -DPVPYTHON="$SHIMS/pvpython" -DPVBATCH="$SHIMS/pvbatch" -DPARAVIEW_GUI="$SHIMS/paraview"
cmake --build "$BUILD" -j "$JOBS"
built=$(date +%s)
echo "[test --sanitize] build: $((built - start)) s"
# The MNI152 template: reuse the normal build's copy when there is one (no second download).
NII=mni_icbm152_t1_tal_nlin_sym_09a_converted.nii
NORMAL="${PROXYIMAGES_BUILD:-$ROOT/build}"
if [ ! -s "$BUILD/data/$NII" ] && [ -s "$NORMAL/data/$NII" ]; then
  mkdir -p "$BUILD/data" && cp "$NORMAL/data/$NII" "$BUILD/data/"
fi
bash "$ROOT/scripts/fetch-data.sh" "$BUILD"
cd "$BUILD"
# proxyimages-render's drawing tests are left out: they render with Mesa's llvmpipe, whose LLVM
# shader compiler mallocs millions of times, and with the full unwinder that leak attribution
# needs (fast_unwind_on_malloc=0) a 2-second render ran past the tests' 300 s timeout; with the
# fast unwinder Mesa's exit-time leaks cannot be attributed. The headless tests that fail
# before drawing, and the two that draw from pvpython (SamePixelsAsParaView, ViewMatchesParaView,
# which run proxyimages-render with pvpython's fast-unwinding, leak-free options) still run.
# The pass library's own EGL test (TestRenderingEGL) is left out for a sharper reason: under the
# full unwinder it deadlocks (ASan's malloc unwinds through libgcc's _Unwind_Find_FDE while
# LLVM's JIT registers its EH frames under the same lock; seen on the shader compile).
# PROXYIMAGES_SANITIZE_EXCLUDE='' runs them too.
EXCLUDE="${PROXYIMAGES_SANITIZE_EXCLUDE-^headless\.(SingleFrame|Orbit4|OrbitSizedOrthographic|ExplicitCameraAllEffects|ExrOutput|PredictionPreset|PredictionPoints|Bench|SurfacelessMesa|UnwritableFile|TestRenderingEGL)\$}"
status=0
ctest --output-on-failure -j "$JOBS" ${EXCLUDE:+-E "$EXCLUDE"} "$@" || status=$?
echo "[test --sanitize] ctest: $(($(date +%s) - built)) s (exit $status)"
# Sanitizer reports that did not fail a test (e.g. in a child process whose exit code a test
# ignores) still count: show them.
if grep -l -E "ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:" \
    "$BUILD"/Testing/Temporary/LastTest*.log >/dev/null 2>&1; then
  echo "[test --sanitize] sanitizer reports in the test log:" >&2
  grep -n -E "ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:|SUMMARY: " \
    "$BUILD"/Testing/Temporary/LastTest*.log | head -50 >&2
  [ "$status" -ne 0 ] || status=1
fi
exit "$status"
