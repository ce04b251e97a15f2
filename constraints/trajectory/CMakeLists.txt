# Trajectory constraint types (docs/trajectory.md): sources of wbp::constraints.
target_sources(wbp_constraints PRIVATE
  trajectory_knots.cc)
