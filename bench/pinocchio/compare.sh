#!/bin/sh
# Opt-in comparison of wbp's kinematics timings with Pinocchio's (docs/benchmarks.md,
# "Kinematics against Pinocchio"). Not part of the CMake build or the test suite; needs network
# access to PyPI once (the `pin` wheel, which carries Pinocchio's C++ headers and libraries).
#
#   bench/pinocchio/compare.sh [BUILD_DIR] [ROUNDS]
#
# BUILD_DIR (default: build) is a Release build of wbp with the benchmarks; ROUNDS (default 3)
# alternates the two programs that many times, each run 5 repetitions, and the table shows the
# median over all runs of the per-run medians (CPU time). Pinocchio is built with the same
# compiler and flags as wbp's Release build (-O3 -DNDEBUG, no -march=native), every algorithm
# instantiated in the benchmark's own translation unit (no PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION),
# so the wheel's precompiled code is used only to parse the URDFs.
# Environment: WORK (default /tmp/wbp_pinocchio) holds the venv, the binary and the results;
# PIN_VERSION (default 4.1.0); CXX (default c++); MIN_TIME (default 0.1, seconds a repetition
# runs at least).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-build}
rounds=${2:-3}
work=${WORK:-/tmp/wbp_pinocchio}
pin_version=${PIN_VERSION:-4.1.0}
cxx=${CXX:-c++}
min_time=${MIN_TIME:-0.1}
case $build in /*) ;; *) build="$root/$build" ;; esac
mkdir -p "$work/configurations" "$work/results"

if [ ! -x "$work/venv/bin/python" ]; then
  python3 -m venv "$work/venv"
fi
"$work/venv/bin/pip" install --quiet "pin==$pin_version"
prefix=$(echo "$work"/venv/lib/python3*/site-packages/cmeel.prefix)
[ -d "$prefix/include/pinocchio" ] || { echo "compare.sh: no Pinocchio headers under $prefix" >&2; exit 1; }
[ -d /usr/include/eigen3 ] || { echo "compare.sh: needs Eigen headers (apt-get install libeigen3-dev)" >&2; exit 1; }

if [ ! -x "$work/pinocchio_bench" ] || [ "$here/pinocchio_bench.cc" -nt "$work/pinocchio_bench" ]; then
  echo "compare.sh: building pinocchio_bench (a few minutes)" >&2
  "$cxx" -std=c++17 -O3 -DNDEBUG \
    -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 \
    -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12 \
    -isystem "$prefix/include" -isystem /usr/include/eigen3 \
    "$here/pinocchio_bench.cc" -o "$work/pinocchio_bench" \
    -L"$prefix/lib" -Wl,-rpath,"$prefix/lib" -lpinocchio_parsers -lpinocchio_default \
    -lbenchmark -lpthread
fi

ninja -C "$build" bench_kinematics >&2
wbp_bench="$build/bench/kinematics/bench_kinematics"
"$wbp_bench" --write_configurations="$work/configurations" --benchmark_filter=NONE >/dev/null 2>&1 || true
filter='^(ForwardKinematics|ForwardKinematicsAllFrames|CenterOfMassJacobian|CentroidalMomentumMatrix|CentroidalMomentumDerivatives|FrameJacobian)/'
flags="--benchmark_repetitions=5 --benchmark_min_time=$min_time --benchmark_format=json"
flags="$flags --benchmark_filter=$filter"
i=1
while [ "$i" -le "$rounds" ]; do
  # Each program's stderr goes to a log, printed if it fails (set -e would otherwise exit 1
  # without a word).
  # shellcheck disable=SC2086
  "$wbp_bench" $flags > "$work/results/wbp_$i.json" 2> "$work/results/wbp_$i.log" ||
    { echo "compare.sh: $wbp_bench failed:" >&2; cat "$work/results/wbp_$i.log" >&2; exit 1; }
  # shellcheck disable=SC2086
  "$work/pinocchio_bench" "$work"/configurations/*.txt $flags > "$work/results/pinocchio_$i.json" \
    2> "$work/results/pinocchio_$i.log" ||
    { echo "compare.sh: pinocchio_bench failed:" >&2; cat "$work/results/pinocchio_$i.log" >&2; exit 1; }
  i=$((i + 1))
done
uptime >&2
python3 "$here/compare.py" --wbp "$work"/results/wbp_*.json --pinocchio "$work"/results/pinocchio_*.json
