# The walk of examples/plans/humanoid_walk.yaml on the test humanoid mini_biped (a different
# tree: waist base, legs first, roll-yaw-pitch hips, knees about -y, no head camera, a
# 0.18 x 0.08 m foot, 39.6 kg). Only the spec's robot-specific entries differ: the model, the
# nominal posture, the sole-corner frame names and the numbers (step and time scaled by the
# leg length ratio s = 0.72 / 0.96 = 0.75: velocity x sqrt(s), time x sqrt(s), the same
# Froude number). Same schedule: 0-4 double support, 5-10 left single support, 11-13 double,
# 14-19 right single support, 20-24 double.
model: mini_biped.urdf
nominal: nominal_state.json
knots: 25
duration: 1.73
duration_tolerance: 0.1
velocity: [0.216, 0, 0]
contacts:
  - {name: left_front_in, frame: left_sole_front_in, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 13], [20, 24]], clearance: 0}
  - {name: left_front_out, frame: left_sole_front_out, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 13], [20, 24]], clearance: 0}
  - {name: left_back_in, frame: left_sole_back_in, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 13], [20, 24]], clearance: 0}
  - {name: left_back_out, frame: left_sole_back_out, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 13], [20, 24]], clearance: 0}
  - {name: right_front_in, frame: right_sole_front_in, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 4], [11, 24]], clearance: 0}
  - {name: right_front_out, frame: right_sole_front_out, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 4], [11, 24]], clearance: 0}
  - {name: right_back_in, frame: right_sole_back_in, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 4], [11, 24]], clearance: 0}
  - {name: right_back_out, frame: right_sole_back_out, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 4], [11, 24]], clearance: 0}
cost:
  posture: {base_position: 10, base_orientation: 10, joints: 1}
  velocity: 0.01
  com_acceleration: 0.001
  force: 0.01
# max_seconds is wall clock: generous, as on the shared 2-core machine wall was 3-8x CPU.
solver: {name: ceres+ipopt, max_seconds: 600, tolerance: 1e-6}
