# A 3 cm self-collision clearance on the bundled humanoid, whose hip pieces (pelvis / lower
# glutes, 1.5 cm) and forearm-wrist pairs (3 cm) no joint moves apart: `wbp ik` names the four
# pairs in a warning before it solves (tests/planning/CMakeLists.txt: wbp_ik_close_pairs). The
# solve then fails: the clearance is infeasible.
model: ../../../models/humanoid/humanoid.urdf
nominal: ../../../models/humanoid/nominal_state.json
solver: {name: ceres, max_iterations: 50}
constraints:
  - {type: collision_avoidance, name: self_collision, min_distance: 0.03,
     influence_distance: 0.08}
