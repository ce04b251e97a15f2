# Walking trot of Solo 12 (2.5 kg, legs 0.16 + 0.16 m, foot discs of radius 0.016 m
# (solo_foot.stl)): the spec of quadruped_walking_trot.yaml with this robot's numbers only
# (docs/plan_spec.md "Other robots"): its nominal posture (solo12_nominal_state.json: the SRDF's
# standing posture, base height with the feet on the ground), its foot links as contact frames
# (the foot centres: the ground plane for them is the plane z = r, r the foot radius, which is
# exact for a round foot), the mirror joint map, and the stride and time scaled from the bundled
# quadruped by the leg length to the foot bottom, s = 0.336 / 0.17 = 1.98: stride x s, time x
# sqrt(s) (the same Froude number), so half a stride of 0.2471 m in 0.4393 s (0.5623 m/s). The
# model is read from ../shared/models, not part of the repo (README "Trajectory planning").
model: ../../../shared/models/solo12/robots/solo12.urdf
nominal: solo12_nominal_state.json
knots: 21
duration: 0.4393
duration_tolerance: 0.1
velocity: [0.5623, 0, 0]
contacts:
  - {name: front_left, frame: FL_FOOT, surface: {type: plane, point: [0, 0, 0.016]},
     friction: {mu: 1.0, cone: linear}, schedule: [[0, 10]], clearance: 0}
  - {name: front_right, frame: FR_FOOT, surface: {type: plane, point: [0, 0, 0.016]},
     friction: {mu: 1.0, cone: linear}, schedule: [[8, 20]], clearance: 0}
  - {name: hind_left, frame: HL_FOOT, surface: {type: plane, point: [0, 0, 0.016]},
     friction: {mu: 1.0, cone: linear}, schedule: [[8, 20]], clearance: 0}
  - {name: hind_right, frame: HR_FOOT, surface: {type: plane, point: [0, 0, 0.016]},
     friction: {mu: 1.0, cone: linear}, schedule: [[0, 10]], clearance: 0}
periodic:
  stride: [0.2471, 0, 0]
  mirror:
    joints:
      - [FL_HAA, FR_HAA, -1]
      - [FL_HFE, FR_HFE, 1]
      - [FL_KFE, FR_KFE, 1]
      - [HL_HAA, HR_HAA, -1]
      - [HL_HFE, HR_HFE, 1]
      - [HL_KFE, HR_KFE, 1]
cost:
  posture: {base_position: 10, base_orientation: 10, joints: 1}
  velocity: 0.01
  com_acceleration: 0.001
  force: 0.01
# The solver section is the bundled quadruped's. Solo 12's URDF is not exactly mirror symmetric
# (the upper legs' inertial origins are +-1.377e-5 m along x where a mirror needs equal values),
# so `wbp plan` warns and `periodic` mirrors q, v and the CoM velocity, not the CoM and the
# angular momentum (docs/trajectory.md "Periodicity and mirror symmetry").
solver: {name: ceres+ipopt, max_seconds: 120, tolerance: 1e-6}
