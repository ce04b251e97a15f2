# A trajectory request whose 3 cm self-collision clearance the bundled humanoid's own pairs
# make infeasible (hip pieces 1.5 cm, forearm-wrist 3 cm): the answer's message carries the
# planner's warning naming them (tests/lcm/test_lcm_serve.cc). One iteration: it fails fast.
model: ../../../models/humanoid/humanoid.urdf
nominal: ../../../models/humanoid/nominal_state.json
knots: 3
duration: 0.1
constraints:
  - {type: collision_avoidance, name: self_collision, min_distance: 0.03,
     influence_distance: 0.08}
solver: {name: ipopt, max_iterations: 1, max_seconds: 30}
