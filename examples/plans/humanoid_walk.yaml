# Walk of the bundled humanoid (Atlas-class, 150 kg): two steps on flat ground, the right foot
# first, then the left; N = 25 knots, 0.25 m/s over T = 2 s. Each foot touches the ground with
# its four sole corners (point contacts on the frames <l|r>_foot_<toe|heel>_<left|right>, 8 in
# all, as the original work's Atlas walk). Schedule (knots):
#   0-4 double support, 5-10 left single support (right swing), 11-13 double support,
#   14-19 right single support (left swing), 20-24 double support.
# Arms free (no constraint on them; the posture cost pulls them gently to the nominal).
model: ../../models/humanoid/humanoid.urdf
nominal: ../../models/humanoid/nominal_state.json
knots: 25
duration: 2.0
duration_tolerance: 0.1
velocity: [0.25, 0, 0]
contacts:
  - {name: l_toe_left, frame: l_foot_toe_left, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 13], [20, 24]], clearance: 0}
  - {name: l_toe_right, frame: l_foot_toe_right, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 13], [20, 24]], clearance: 0}
  - {name: l_heel_left, frame: l_foot_heel_left, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 13], [20, 24]], clearance: 0}
  - {name: l_heel_right, frame: l_foot_heel_right, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 13], [20, 24]], clearance: 0}
  - {name: r_toe_left, frame: r_foot_toe_left, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 4], [11, 24]], clearance: 0}
  - {name: r_toe_right, frame: r_foot_toe_right, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 4], [11, 24]], clearance: 0}
  - {name: r_heel_left, frame: r_foot_heel_left, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 4], [11, 24]], clearance: 0}
  - {name: r_heel_right, frame: r_foot_heel_right, surface: {type: plane},
     friction: {mu: 0.8, cone: linear}, schedule: [[0, 4], [11, 24]], clearance: 0}
cost:
  posture: {base_position: 10, base_orientation: 10, joints: 1}
  velocity: 0.01
  com_acceleration: 0.001
  force: 0.01
# max_seconds is wall clock: generous, as on the shared 2-core machine wall was 3-8x CPU.
# The four corners of a sole held on the ground repeat each other's rows (12 rows for the 6
# degrees of freedom of the foot), so the constraint Jacobian is rank-deficient by
# construction; a larger IPOPT Jacobian regularisation than IPOPT's 1e-8 handles that (docs/
# solvers.md "IPOPT's Jacobian regularisation"): 100 iterations instead of 142, 5.5 s instead of
# 12.3 s CPU (measured 2026-12-17).
solver: {name: ceres+ipopt, max_seconds: 600, tolerance: 1e-6, jacobian_regularization: 1e-4}
