# Feet fixed by one exact frame_pose each; otherwise as feet_natural.yaml
# (tests/planning/CMakeLists.txt: wbp_ik_feet_frame_pose).
model: ../../../models/humanoid/humanoid.urdf
nominal: ../../../models/humanoid/nominal_state.json
cost: {base_position: 1, base_orientation: 1, joints: 1}
solver: {name: ceres, max_iterations: 500, feasibility_tolerance: 1.0e-6}
constraints:
  - {type: frame_pose, name: l_foot, frame: l_foot_sole, position: [0.024423266307654, 0.11, 0]}
  - {type: frame_pose, name: r_foot, frame: r_foot_sole, position: [0.024423266307654, -0.11, 0]}
  - {type: position, name: reach, frame: r_hand_grasp,
     lower: [0.449, -0.351, 1.149], upper: [0.451, -0.349, 1.151]}
  - {type: gaze_target, name: look, frame: head, axis: [1, 0, 0], target: [0.45, -0.35, 1.15],
     half_angle_deg: 30}
  - {type: com, name: balance, lower: [-0.075, -0.15, null], upper: [0.124, 0.15, null]}
