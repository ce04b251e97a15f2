# Rotary gallop of the bundled quadruped: front_right, front_left, hind_left, hind_right in
# turn, with flight; a full stride. As in the original work: N = 41, 1.0 m/s, 0.65 m stride.
model: ../../models/quadruped/quadruped.urdf
nominal: ../../models/quadruped/nominal_state.json
knots: 41
duration: 0.65
duration_tolerance: 0.1
velocity: [1.0, 0, 0]
contacts:
  - {name: front_left, frame: front_left_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: [[7, 18]], clearance: 0}
  - {name: front_right, frame: front_right_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: [[3, 14]], clearance: 0}
  - {name: hind_left, frame: hind_left_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: [[24, 34]], clearance: 0}
  - {name: hind_right, frame: hind_right_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: [[26, 37]], clearance: 0}
periodic:
  stride: [0.65, 0, 0]
cost:
  posture: {base_position: 10, base_orientation: 10, joints: 1}
  velocity: 0.01
  com_acceleration: 0.001
  force: 0.01
solver: {name: ceres+ipopt, max_seconds: 120, tolerance: 1e-6}
