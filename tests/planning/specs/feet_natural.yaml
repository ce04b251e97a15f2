# Feet fixed the natural way (a position with lower = upper and an orientation with
# tolerance_deg 0.0573 = 1e-3 rad on each sole frame), the right hand within +-1 mm of a
# target, the head's +x axis within 30 degrees of it, the CoM in the foot box shrunk by 2 cm
# (tests/planning/CMakeLists.txt: wbp_ik_feet_natural).
model: ../../../models/humanoid/humanoid.urdf
nominal: ../../../models/humanoid/nominal_state.json
cost: {base_position: 1, base_orientation: 1, joints: 1}
solver: {name: ceres, max_iterations: 500, feasibility_tolerance: 1.0e-6}
constraints:
  - {type: position, name: l_foot_position, frame: l_foot_sole,
     lower: [0.024423266307654, 0.11, 0], upper: [0.024423266307654, 0.11, 0]}
  - {type: orientation, name: l_foot_orientation, frame: l_foot_sole, tolerance_deg: 0.0573}
  - {type: position, name: r_foot_position, frame: r_foot_sole,
     lower: [0.024423266307654, -0.11, 0], upper: [0.024423266307654, -0.11, 0]}
  - {type: orientation, name: r_foot_orientation, frame: r_foot_sole, tolerance_deg: 0.0573}
  - {type: position, name: reach, frame: r_hand_grasp,
     lower: [0.449, -0.351, 1.149], upper: [0.451, -0.349, 1.151]}
  - {type: gaze_target, name: look, frame: head, axis: [1, 0, 0], target: [0.45, -0.35, 1.15],
     half_angle_deg: 30}
  - {type: com, name: balance, lower: [-0.075, -0.15, null], upper: [0.124, 0.15, null]}
