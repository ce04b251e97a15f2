#!/usr/bin/env bash
# Sets up (packages + Release build, see setup.sh) and runs the whole test suite with ctest;
# WBP_TEST_SANITIZE=1 also runs it in an ASan + UBSan build (docs/reliability.md).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${WBP_BUILD_DIR:-$root/build}"
WBP_SKIP_DEMO=1 bash "$root/scripts/setup.sh"
jobs="$(nproc 2>/dev/null || echo 2)"
ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 900

# Optional second configuration: the suite under ASan + UBSan (docs/reliability.md). Any report
# fails the test it happens in (no recovery, leaks checked at exit).
if [[ "${WBP_TEST_SANITIZE:-0}" == 1 ]]; then
  sanitize_build="${WBP_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
  cmake -S "$root" -B "$sanitize_build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DWBP_SANITIZE=address,undefined -DWBP_BUILD_BENCH=OFF
  cmake --build "$sanitize_build" -j "$jobs"
  ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1 \
    UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    ctest --test-dir "$sanitize_build" --output-on-failure -j "$jobs" --timeout 1800 -LE long
fi
