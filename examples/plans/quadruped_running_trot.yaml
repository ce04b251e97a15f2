# Running trot of the bundled quadruped: half a stride with a flight phase before and after
# the diagonal stance (front_right + hind_left), ending in the mirror image of its start.
# As in the original work: N = 21, 0.9 m/s, 0.55 m stride (this half: 0.275 m in 0.3056 s).
model: ../../models/quadruped/quadruped.urdf
nominal: ../../models/quadruped/nominal_state.json
knots: 21
duration: 0.305556
duration_tolerance: 0.1
velocity: [0.9, 0, 0]
contacts:
  - {name: front_left, frame: front_left_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: [], clearance: 0}
  - {name: front_right, frame: front_right_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: [[3, 16]], clearance: 0}
  - {name: hind_left, frame: hind_left_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: [[3, 16]], clearance: 0}
  - {name: hind_right, frame: hind_right_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: [], clearance: 0}
periodic:
  stride: [0.275, 0, 0]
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
solver: {name: ceres+ipopt, max_seconds: 120, tolerance: 1e-6}
