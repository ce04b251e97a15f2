# Walking trot of the bundled quadruped (LittleDog-like, 2.5 kg): half a stride, the diagonal
# pairs swapping stance, ending in the mirror image of its start (docs/plan_spec.md).
# As in the original work: N = 21, 0.4 m/s, 0.25 m stride (this half: 0.125 m in 0.3125 s),
# mu = 1, h in [T/(2N), 2T/N], duration within 10 % of T.
model: ../../models/quadruped/quadruped.urdf
nominal: ../../models/quadruped/nominal_state.json
knots: 21
duration: 0.3125
duration_tolerance: 0.1
velocity: [0.4, 0, 0]
contacts:
  - {name: front_left, frame: front_left_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: [[0, 10]], clearance: 0}
  - {name: front_right, frame: front_right_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: [[8, 20]], clearance: 0}
  - {name: hind_left, frame: hind_left_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: [[8, 20]], clearance: 0}
  - {name: hind_right, frame: hind_right_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: [[0, 10]], clearance: 0}
periodic:
  stride: [0.125, 0, 0]
  mirror:
    joints:
      - [front_left_hip_roll, front_right_hip_roll, -1]
      - [front_left_hip_pitch, front_right_hip_pitch, 1]
      - [front_left_knee, front_right_knee, 1]
      - [hind_left_hip_roll, hind_right_hip_roll, -1]
      - [hind_left_hip_pitch, hind_right_hip_pitch, 1]
      - [hind_left_knee, hind_right_knee, 1]
cost:
  posture: {base_position: 10, base_orientation: 10, joints: 1}
  velocity: 0.01
  com_acceleration: 0.001
  force: 0.01
solver: {name: ceres+ipopt, max_seconds: 60, tolerance: 1e-6}
