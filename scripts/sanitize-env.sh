#!/usr/bin/env bash
# The sanitizer run's environment (Documentation/reliability.md). Sourced by
# `scripts/test.sh --sanitize`; by hand: `source scripts/sanitize-env.sh` before running a test of
# build-asan/ (ctest, a test executable, or pvpython through Testing/Sanitizers/bin).
#
# - Every process inherits ASAN_OPTIONS, UBSAN_OPTIONS and LSAN_OPTIONS; only sanitized ones read
#   them (our test executables, proxyimages-render, and ParaView's executables run through the
#   shims, which preload the runtime).
# - Testing/Sanitizers/bin goes first on PATH: pvpython, pvbatch, pvserver and paraview there
#   preload libasan + libubsan (scripts/test.sh --sanitize also configures the tests with them);
#   mpiexec there drops the preload (Open MPI's launcher is not ours).
# - LeakSanitizer reports leaks of the C++ tests and proxyimages-render, with the short
#   Testing/Sanitizers/lsan.supp. ParaView's processes (the shims) check memory errors and UB but
#   not leaks, unless PROXYIMAGES_SANITIZE_PARAVIEW_LEAKS=1 (then with lsan-paraview.supp). A leak, overflow or UB whose stack is in OUR code is a finding:
#   never suppress it (report it; reliability.md lists the findings).
_san_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
_san_dir="$_san_root/Testing/Sanitizers"
_san_cc="${PROXYIMAGES_SANITIZER_CC:-gcc}"
_san_asan="$("$_san_cc" -print-file-name=libasan.so)"
_san_ubsan="$("$_san_cc" -print-file-name=libubsan.so)"
if [ ! -e "$_san_asan" ] || [ ! -e "$_san_ubsan" ]; then
  echo "[sanitize-env] $_san_cc has no libasan.so/libubsan.so ($_san_asan, $_san_ubsan)" >&2
  return 1 2>/dev/null || exit 1
fi
export PROXYIMAGES_SANITIZE=1
export PROXYIMAGES_SANITIZER_PRELOAD="$(readlink -f "$_san_asan") $(readlink -f "$_san_ubsan")"
case ":$PATH:" in
  *":$_san_dir/bin:"*) ;;
  *) export PATH="$_san_dir/bin:$PATH" ;;
esac
# ASan: stop at the first error (halt_on_error; ASan's default), leaks on, symbolized stacks.
# fast_unwind_on_malloc=0: Debian's libraries (OpenEXR, VTK, libc) have no frame pointers, so the
#   fast unwinder cuts allocation stacks after one or two frames ("<unknown module>"): leaks
#   then neither show our caller nor match a suppression. The slow unwinder costs some speed.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:symbolize=1:fast_unwind_on_malloc=0:suppressions=$_san_dir/asan.supp"
export LSAN_OPTIONS="suppressions=$_san_dir/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$_san_dir/ubsan.supp"
unset _san_root _san_dir _san_cc _san_asan _san_ubsan
