# Jump of the bundled humanoid (Atlas-class, 150 kg): both feet push off together, a flight
# phase, both land together 0.2 m further forward and the landing is absorbed over the last
# knots. N = 25, T = 1.2 s (within 20 %); knots 0-8 on the ground (crouch and push-off),
# 9-14 in flight (no contact force: the CoM follows the ballistic parabola), 15-24 on the ground
# again (landing impact absorbed: the CoM decelerates over these knots, no impulse).
# Each foot touches the ground with its four sole corners (point contacts, as the walk).
# Start and end: pelvis at x = 0 and x = 0.2 m, level (constraints entries, as the quadruped
# jump); the posture cost follows the nominal moved forward by `velocity`.
model: ../../models/humanoid/humanoid.urdf
nominal: ../../models/humanoid/nominal_state.json
knots: 25
duration: 1.2
duration_tolerance: 0.2
velocity: [0.1667, 0, 0]
contacts:
  - {name: l_toe_left, frame: l_foot_toe_left, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 8], [15, 24]], clearance: 0}
  - {name: l_toe_right, frame: l_foot_toe_right, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 8], [15, 24]], clearance: 0}
  - {name: l_heel_left, frame: l_foot_heel_left, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 8], [15, 24]], clearance: 0}
  - {name: l_heel_right, frame: l_foot_heel_right, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 8], [15, 24]], clearance: 0}
  - {name: r_toe_left, frame: r_foot_toe_left, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 8], [15, 24]], clearance: 0}
  - {name: r_toe_right, frame: r_foot_toe_right, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 8], [15, 24]], clearance: 0}
  - {name: r_heel_left, frame: r_foot_heel_left, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 8], [15, 24]], clearance: 0}
  - {name: r_heel_right, frame: r_foot_heel_right, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 8], [15, 24]], clearance: 0}
constraints:
  - {type: position, name: start, frame: pelvis, knots: [0, 0], lower: [0, 0, null],
     upper: [0, 0, null]}
  - {type: position, name: end, frame: pelvis, knots: [24, 24], lower: [0.2, 0, null],
     upper: [0.2, 0, null]}
  - {type: orientation, name: start_level, frame: pelvis, knots: [0, 0], tolerance_deg: 0}
  - {type: orientation, name: end_level, frame: pelvis, knots: [24, 24], tolerance_deg: 0}
cost:
  posture: {base_position: 10, base_orientation: 10, joints: 1}
  velocity: 0.01
  com_acceleration: 0.001
  force: 0.01
# max_seconds is wall clock: generous, as on the shared 2-core machine wall was 3-8x CPU.
solver: {name: ceres+ipopt, max_seconds: 600, tolerance: 1e-6}
