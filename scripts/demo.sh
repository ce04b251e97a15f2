#!/usr/bin/env bash
# The main job on the bundled models: plan the quadruped's walking trot (centroidal dynamics +
# full kinematics), write the plan and verify it with the independent checker; then, as a
# second step, the humanoid's model summary, the kinematics of its nominal posture (abridged)
# and the humanoid reach IK example (feet fixed, right hand on a target, gaze, quasi-static
# balance, self-collision avoidance).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
wbp="$build/tools/wbp/wbp"
humanoid="$root/models/humanoid/humanoid.urdf"
echo "== trajectory: examples/plans/quadruped_walking_trot.yaml =="
"$wbp" plan "$root/examples/plans/quadruped_walking_trot.yaml" -o "$build/quadruped_walking_trot.plan.json" \
  --csv "$build/quadruped_walking_trot_csv"
echo
echo "== independent check of the plan =="
"$wbp" check "$build/quadruped_walking_trot.plan.json"
echo
"$wbp" model-info "$humanoid"
echo
echo "== kinematics of the nominal posture (mass, CoM, momentum; all frames: wbp kinematics) =="
"$wbp" kinematics "$humanoid" "$root/models/humanoid/nominal_state.json" > "$build/nominal_kinematics.json"
python3 - "$build/nominal_kinematics.json" <<'PY' 2>/dev/null || head -c 600 "$build/nominal_kinematics.json"
import json, sys
k = json.load(open(sys.argv[1]))
print("mass", k["mass"], "kg; com_world", k["com_world"])
print("centroidal momentum", k["centroidal_momentum"])
print(len(k["frames"]), "frames, e.g. l_foot_sole at", k["frames"]["l_foot_sole"]["position_world"])
PY
echo "(full output: $build/nominal_kinematics.json)"
echo
echo "== inverse kinematics: examples/ik/humanoid_reach.yaml =="
"$wbp" ik "$root/examples/ik/humanoid_reach.yaml" -o "$build/humanoid_reach_posture.json"
echo "posture written to $build/humanoid_reach_posture.json"
