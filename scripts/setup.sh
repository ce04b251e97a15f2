#!/usr/bin/env bash
# Installs wbp's Debian 12 packages (idempotent), configures and builds a Release build in
# ./build, then runs the main job on a bundled model. Run as root or with sudo available.
#   WBP_SKIP_APT=1   skip the package step (packages already present)
#   WBP_SKIP_DEMO=1  build only
#   WBP_BUILD_DIR    build folder (default: build)
#   WBP_OPENBLAS=0   leave out OpenBLAS (libopenblas0-pthread, installed by default, which
#                    Debian then selects as BLAS; without it, ATLAS from libceres-dev's deps)
#   WBP_SANITIZE_TOOLS=1  also clang, its sanitizer and fuzzer runtimes and llvm-symbolizer
#                    (for the sanitized configuration of scripts/test.sh)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${WBP_BUILD_DIR:-$root/build}"

packages=(
  build-essential cmake ninja-build pkg-config ca-certificates
  libeigen3-dev libnlopt-cxx-dev libceres-dev liburdfdom-dev libtinyxml2-dev libfcl-dev
  libassimp-dev liblcm-dev liblcm-bin libglib2.0-dev libyaml-cpp-dev coinor-libipopt-dev
  libsuitesparse-dev  # AMD ordering of the LDL^T in solvers/ipopt (also a dependency of Ceres)
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev clang-format
  python3 python3-yaml iproute2
  chromium libjs-three
)
if [[ "${WBP_OPENBLAS:-1}" == 1 ]]; then
  packages+=(libopenblas0-pthread)  # docs/solvers.md "BLAS": 15-25 % less CPU than ATLAS
fi
if [[ "${WBP_SANITIZE_TOOLS:-0}" == 1 ]]; then
  packages+=(clang libclang-rt-14-dev llvm-14)
fi

if [[ "${WBP_SKIP_APT:-0}" != 1 ]]; then
  missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "wbp setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
    sudo=()
    if [[ $(id -u) != 0 ]]; then
      command -v sudo >/dev/null || { echo "wbp setup: need root or sudo to install packages" >&2; exit 1; }
      sudo=(sudo)
    fi
    export DEBIAN_FRONTEND=noninteractive
    "${sudo[@]}" apt-get update -qq
    "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
fi

jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DWBP_CHECK_NO_MALLOC=ON
cmake --build "$build" -j "$jobs"

if [[ "${WBP_SKIP_DEMO:-0}" != 1 ]]; then
  "$root/scripts/demo.sh" "$build"
fi
