# Monkey bars: the bundled humanoid (150 kg) hangs from two bars 0.45 m apart (capsules along
# the world y axis, 2.6 m up) and swings from the first to the second: the right hand lets go
# of bar A at knot 0 and grasps bar B at knot 12 (first swing, 12 knot intervals), then the left
# hand lets go of bar A and grasps bar B at knot 26 (second swing, 14 intervals); time steps in
# [0.05, 0.2] s, as in the original work. Each hand frame (`*_hand_grasp`, inside the hand)
# stays on the bar's axis within its length while it grasps (radius 0: the gap row holds the
# frame on the axis), with |F| <= 2000 N and |tau_i| <= 30 N m about the hand's axes; the
# feet stay 0.1 m above the ground.
#   wbp plan examples/plans/humanoid_monkey_bars.yaml -o bars.json
model: ../../models/humanoid/humanoid.urdf
nominal:
  base: {position: [-0.05, 0, 1.335], quaternion_wxyz: [1, 0, 0, 0]}
  joints: {l_arm_shx: 1.5, r_arm_shx: -1.5, l_arm_elx: 0.05, r_arm_elx: -0.05,
           l_leg_hpy: -0.2, r_leg_hpy: -0.2, l_leg_kny: 0.4, r_leg_kny: 0.4,
           l_leg_aky: -0.2, r_leg_aky: -0.2}
knots: 27
duration: 2.6
duration_tolerance: 0.5
time_step: {min: 0.05, max: 0.2}
velocity: [0.173077, 0, 0]
contacts:
  - name: right_bar_a
    frame: r_hand_grasp
    kind: grasp
    surface: {type: bar, end_a: [0, -0.6, 2.6], end_b: [0, 0.6, 2.6], radius: 0}
    grasp: {force_max: 2000, torque_max: [30, 30, 30]}
    schedule: [[0, 0]]
  - name: right_bar_b
    frame: r_hand_grasp
    kind: grasp
    surface: {type: bar, end_a: [0.45, -0.6, 2.6], end_b: [0.45, 0.6, 2.6], radius: 0}
    grasp: {force_max: 2000, torque_max: [30, 30, 30]}
    schedule: [[12, 26]]
  - name: left_bar_a
    frame: l_hand_grasp
    kind: grasp
    surface: {type: bar, end_a: [0, -0.6, 2.6], end_b: [0, 0.6, 2.6], radius: 0}
    grasp: {force_max: 2000, torque_max: [30, 30, 30]}
    schedule: [[0, 12]]
  - name: left_bar_b
    frame: l_hand_grasp
    kind: grasp
    surface: {type: bar, end_a: [0.45, -0.6, 2.6], end_b: [0.45, 0.6, 2.6], radius: 0}
    grasp: {force_max: 2000, torque_max: [30, 30, 30]}
    schedule: [[26, 26]]
constraints:
  - {type: position, name: left_foot_clear, frame: l_foot_sole, lower: [null, null, 0.1]}
  - {type: position, name: right_foot_clear, frame: r_foot_sole, lower: [null, null, 0.1]}
cost:
  posture: {base_position: 1, base_orientation: 10, joints: 1}
  velocity: 0.01
  com_acceleration: 0.001
  force: 0.01
  torque: 0.01
solver: {name: ceres+ipopt, max_seconds: 120, tolerance: 1e-6}
