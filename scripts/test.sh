#!/usr/bin/env bash
# Sets up (packages + Release build, see setup.sh) and runs the whole test suite with ctest;
# then runs the suite a second time in a clang ASan + UBSan build (build-sanitize/) and each
# libFuzzer target for FUZZ_SECONDS (docs/reliability.md). This is what CI runs (.ci/run).
#   WBP_TEST_SANITIZE   0: the Release configuration only (default 1: both, and the fuzz targets)
#   WBP_BUILD_DIR, WBP_SANITIZE_BUILD_DIR   build folders (default: build, build-sanitize)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${WBP_BUILD_DIR:-$root/build}"
sanitize="${WBP_TEST_SANITIZE:-1}"
jobs="$(nproc 2>/dev/null || echo 2)"
stamp() { date +%s; }

start="$(stamp)"
WBP_SKIP_DEMO=1 WBP_SANITIZE_TOOLS="$sanitize" bash "$root/scripts/setup.sh"
built="$(stamp)"
ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 900
tested="$(stamp)"
echo "wbp test: Release configuration: set-up and build $((built - start)) s, suite $((tested - built)) s"
[[ "$sanitize" == 1 ]] || exit 0

# Second configuration: every test again under ASan + UBSan (clang, so that the same build has
# the libFuzzer targets). Any report fails the test it happens in: no recovery, leaks checked
# at exit. Tests that cannot run sanitized skip and say why (docs/reliability.md).
sanitize_build="${WBP_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
cmake -S "$root" -B "$sanitize_build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DWBP_SANITIZE=address,undefined -DWBP_FUZZ=ON -DWBP_BUILD_BENCH=OFF
cmake --build "$sanitize_build" -j "$jobs"
sanitize_built="$(stamp)"
export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# Without the `long` label: its examples take 3-5x their Release time under ASan (the landing
# alone over 4.5 minutes), beyond their test's 900 s timeout (docs/reliability.md).
ctest --test-dir "$sanitize_build" --output-on-failure -j "$jobs" --timeout 1800 -LE "fuzz|long"
sanitize_tested="$(stamp)"
# Each fuzz target for FUZZ_SECONDS from its seeds; a crash, a sanitizer report or a leak
# fails it and leaves the input in build-sanitize/tests/fuzz/artifacts/.
ctest --test-dir "$sanitize_build" --output-on-failure -j "$jobs" -L fuzz
fuzzed="$(stamp)"
echo "wbp test: Release configuration: set-up and build $((built - start)) s, suite $((tested - built)) s"
echo "wbp test: sanitized configuration: build $((sanitize_built - tested)) s," \
  "suite $((sanitize_tested - sanitize_built)) s, fuzz targets $((fuzzed - sanitize_tested)) s"
echo "wbp test: both configurations passed in $((fuzzed - start)) s"
