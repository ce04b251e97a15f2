#!/usr/bin/env bash
# Sets up (packages + Release build, see setup.sh) and runs the whole test suite with ctest.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${WBP_BUILD_DIR:-$root/build}"
WBP_SKIP_DEMO=1 bash "$root/scripts/setup.sh"
jobs="$(nproc 2>/dev/null || echo 2)"
ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 900
