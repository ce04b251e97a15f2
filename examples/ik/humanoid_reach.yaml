# Humanoid reach: both feet flat on the ground where the nominal posture has them, the right
# hand's grasp point at a target, the head camera looking at it (within 30 degrees), the CoM
# over the support polygon (quasi-static, shrunk by 0.9) and no self-collision.
#   wbp ik examples/ik/humanoid_reach.yaml -o reach_posture.json
#
# Feet: a foot's pose has 6 degrees of freedom; 4 sole corners x 3 coordinates would give 12
# equality rows of rank 6, and SQP solvers (SLSQP's least-squares subproblem in particular)
# fail on linearly dependent equalities. So each foot fixes 6 independent corner coordinates
# (toe_left x y z, heel_left y z, toe_right z), which pins the foot exactly; the fourth corner
# (within 1 mm of the ground) and the sole orientation (within 0.5 deg of level) are guards
# that are met with margin at the solution.
model: ../../models/humanoid/humanoid.urdf
nominal: ../../models/humanoid/nominal_state.json
cost: {base_position: 10, base_orientation: 10, joints: 1}
constraints:
  # ---- left foot (nominal: toe x 0.14442, heel x -0.09558, y 0.05 / 0.17) ----
  - {type: position, name: l_toe_left, frame: l_foot_toe_left,
     lower: [0.144423266307654, 0.17, 0], upper: [0.144423266307654, 0.17, 0]}
  - {type: position, name: l_heel_left, frame: l_foot_heel_left,
     lower: [null, 0.17, 0], upper: [null, 0.17, 0]}
  - {type: position, name: l_toe_right, frame: l_foot_toe_right,
     lower: [null, null, 0], upper: [null, null, 0]}
  - {type: position, name: l_heel_right, frame: l_foot_heel_right,
     lower: [null, null, -0.001], upper: [null, null, 0.001]}
  - {type: orientation, name: l_foot_flat, frame: l_foot_sole, tolerance_deg: 0.5}
  # ---- right foot ----
  - {type: position, name: r_toe_left, frame: r_foot_toe_left,
     lower: [0.144423266307654, -0.05, 0], upper: [0.144423266307654, -0.05, 0]}
  - {type: position, name: r_heel_left, frame: r_foot_heel_left,
     lower: [null, -0.05, 0], upper: [null, -0.05, 0]}
  - {type: position, name: r_toe_right, frame: r_foot_toe_right,
     lower: [null, null, 0], upper: [null, null, 0]}
  - {type: position, name: r_heel_right, frame: r_foot_heel_right,
     lower: [null, null, -0.001], upper: [null, null, 0.001]}
  - {type: orientation, name: r_foot_flat, frame: r_foot_sole, tolerance_deg: 0.5}
  # ---- reach, gaze, balance, self-collision ----
  - {type: position, name: reach, frame: r_hand_grasp,
     lower: [0.55, -0.35, 1.05], upper: [0.55, -0.35, 1.05]}
  - {type: gaze_target, name: look_at_target, frame: head_camera, axis: [0, 0, 1],
     target: [0.55, -0.35, 1.05], half_angle_deg: 30}
  - type: quasi_static
    name: balance
    shrink_factor: 0.9
    contacts: [l_foot_toe_left, l_foot_toe_right, l_foot_heel_left, l_foot_heel_right,
               r_foot_toe_left, r_foot_toe_right, r_foot_heel_left, r_foot_heel_right]
  - {type: collision_avoidance, name: no_self_collision, min_distance: 0.01,
     influence_distance: 0.05}
solver: {name: ceres, max_iterations: 500, feasibility_tolerance: 1.0e-7}
