# Jump of the bundled quadruped (LittleDog-like, 2.5 kg) onto a 10 cm step: all four feet on
# the ground (knots 0-6), a flight phase (7-13), all four on the step (14-20); no periodicity
# (docs/plan_spec.md "Feet that change surface: the jump").
# Each foot has two contacts on the same frame, one per surface, with complementary
# schedules: `<foot>_ground` (the plane z = 0, clearance 0 when not in contact) and
# `<foot>_step` (the plane z = 0.1 m; its region starts at x = 0.2 m, 4 cm ahead of the front
# feet of the start posture; no clearance, which would hold the feet 10 cm up before it).
# The base starts at x = y = 0 and ends at x = 0.42 m (the hind feet 5 cm beyond the edge),
# level at both ends; the posture cost follows the nominal moved by `velocity` (forward, and
# 0.1 m up over T). The step's vertical face is not modelled: position entries keep the feet
# above its top at the flight knots where they pass over it (knots only, as every row).
model: ../../models/quadruped/quadruped.urdf
nominal: ../../models/quadruped/nominal_state.json
knots: 21
duration: 0.6
duration_tolerance: 0.2
velocity: [0.7, 0, 0.1667]
contacts:
  - {name: front_left_ground, frame: front_left_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: [[0, 6]], clearance: 0}
  - {name: front_right_ground, frame: front_right_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: [[0, 6]], clearance: 0}
  - {name: hind_left_ground, frame: hind_left_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: [[0, 6]], clearance: 0}
  - {name: hind_right_ground, frame: hind_right_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: [[0, 6]], clearance: 0}
  - name: front_left_step
    frame: front_left_foot_contact
    surface: &step_surface
      type: plane
      point: [0, 0, 0.1]
      normal: [0, 0, 1]
      region: [[0.2, -0.5, 0.1], [1.0, -0.5, 0.1], [1.0, 0.5, 0.1], [0.2, 0.5, 0.1]]
    friction: {mu: 1.0, cone: linear}
    schedule: [[14, 20]]
  - {name: front_right_step, frame: front_right_foot_contact, surface: *step_surface,
     friction: {mu: 1.0, cone: linear},
     schedule: [[14, 20]]}
  - {name: hind_left_step, frame: hind_left_foot_contact, surface: *step_surface,
     friction: {mu: 1.0, cone: linear},
     schedule: [[14, 20]]}
  - {name: hind_right_step, frame: hind_right_foot_contact, surface: *step_surface,
     friction: {mu: 1.0, cone: linear},
     schedule: [[14, 20]]}
constraints:
  - {type: position, name: start, frame: body, knots: [0, 0], lower: [0, 0, null],
     upper: [0, 0, null]}
  - {type: position, name: end, frame: body, knots: [20, 20], lower: [0.42, 0, null],
     upper: [0.42, 0, null]}
  - {type: orientation, name: start_level, frame: body, knots: [0, 0], tolerance_deg: 0}
  - {type: orientation, name: end_level, frame: body, knots: [20, 20], tolerance_deg: 0}
  - {type: position, name: front_left_over_step, frame: front_left_foot_contact,
     knots: [7, 13], lower: [null, null, 0.105]}
  - {type: position, name: front_right_over_step, frame: front_right_foot_contact,
     knots: [7, 13], lower: [null, null, 0.105]}
  - {type: position, name: hind_left_over_step, frame: hind_left_foot_contact,
     knots: [11, 13], lower: [null, null, 0.105]}
  - {type: position, name: hind_right_over_step, frame: hind_right_foot_contact,
     knots: [11, 13], lower: [null, null, 0.105]}
cost:
  posture: {base_position: 10, base_orientation: 10, joints: 1}
  velocity: 0.01
  com_acceleration: 0.001
  force: 0.01
solver: {name: ceres+ipopt, max_seconds: 60, tolerance: 1e-6}
