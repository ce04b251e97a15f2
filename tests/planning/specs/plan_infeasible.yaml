# `wbp plan` on an infeasible spec: the quadruped stands on all four feet (legs 0.17 m long)
# and is asked to hold its body 0.5 m above the ground at knot 3. Exits 2 with the violated
# rows; the plan written is marked unsolved and `wbp check` rejects it.
model: ../../../models/quadruped/quadruped.urdf
nominal: ../../../models/quadruped/nominal_state.json
knots: 6
duration: 0.2
contacts:
  - {name: front_left, frame: front_left_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: always}
  - {name: front_right, frame: front_right_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: always}
  - {name: hind_left, frame: hind_left_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: always}
  - {name: hind_right, frame: hind_right_foot_contact, surface: {type: plane},
     friction: {mu: 1.0, cone: linear}, schedule: always}
constraints:
  - {type: position, name: too_high, frame: body, knots: [3, 3], lower: [null, null, 0.5]}
# max_seconds: about 2 s in Release; a sanitized build (scripts/test.sh) needs 5-10 times that.
solver: {name: ceres+ipopt, max_seconds: 120, tolerance: 1e-6}
