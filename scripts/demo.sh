#!/usr/bin/env bash
# The main job on a bundled model: print the humanoid's model summary and the kinematics of its
# nominal posture.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
wbp="$build/tools/wbp/wbp"
"$wbp" model-info "$root/models/humanoid/humanoid.urdf"
"$wbp" kinematics "$root/models/humanoid/humanoid.urdf" "$root/models/humanoid/nominal_state.json"
