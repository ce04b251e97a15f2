# A quick trajectory request for the LCM tests: a 0.2 s ballistic flight of the bundled
# quadruped (6 knots, no contact), as tests/planning/test_trajectory_planner.cc plans it.
model: ../../../models/quadruped/quadruped.urdf
nominal: ../../../models/quadruped/nominal_state.json
knots: 6
duration: 0.2
velocity: [0.4, 0, 0]
solver: {name: ceres+ipopt, max_seconds: 30}
