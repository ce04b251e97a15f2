# Walking trot of HyQ (86.8 kg, legs 0.35 + 0.346 m, foot spheres of radius 0.02175 m): the spec
# of quadruped_walking_trot.yaml with this robot's numbers (docs/plan_spec.md "Other robots"):
# its nominal posture (hyq_nominal_state.json: the SRDF's standing posture, base height with the
# feet on the ground), its foot links as contact frames (the foot centres: the ground plane for
# them is the plane z = r, r the foot radius, which is exact for a round foot), and the stride
# and time scaled from the bundled quadruped by the leg length to the foot bottom,
# s = 0.718 / 0.17 = 4.22: stride x s, time x sqrt(s) (the same Froude number), so a stride of
# 1.0556 m in 1.2842 s (0.8219 m/s). HyQ's trunk CoM is 0.0215 m off the mid-plane, so a
# mirror-image half stride is not a gait of HyQ (its mirror image is off by 3 cm; `wbp plan`
# warns): this is a full stride, periodic with the stride and no mirror (N = 41), the walking
# trot's schedules repeated for the second half with the diagonal pairs swapped. The model is
# read from ../shared/models, not part of the repo (README "Trajectory planning").
model: ../../../shared/models/hyq/robots/hyq_no_sensors.urdf
nominal: hyq_nominal_state.json
knots: 41
duration: 1.2842
duration_tolerance: 0.1
velocity: [0.8219, 0, 0]
contacts:
  - {name: front_left, frame: lf_foot, surface: {type: plane, point: [0, 0, 0.02175]},
     friction: {mu: 1.0, cone: linear}, schedule: [[0, 10], [28, 40]], clearance: 0}
  - {name: front_right, frame: rf_foot, surface: {type: plane, point: [0, 0, 0.02175]},
     friction: {mu: 1.0, cone: linear}, schedule: [[8, 30]], clearance: 0}
  - {name: hind_left, frame: lh_foot, surface: {type: plane, point: [0, 0, 0.02175]},
     friction: {mu: 1.0, cone: linear}, schedule: [[8, 30]], clearance: 0}
  - {name: hind_right, frame: rh_foot, surface: {type: plane, point: [0, 0, 0.02175]},
     friction: {mu: 1.0, cone: linear}, schedule: [[0, 10], [28, 40]], clearance: 0}
periodic:
  stride: [1.0556, 0, 0]
cost:
  posture: {base_position: 10, base_orientation: 10, joints: 1}
  velocity: 0.01
  com_acceleration: 0.001
  force: 0.01
solver: {name: ceres+ipopt, max_seconds: 120, tolerance: 1e-6}
