# Trajectory constraint types (docs/trajectory.md): sources of wbp::constraints.
target_sources(wbp_constraints PRIVATE
  trajectory_knots.cc
  trajectory_entry.cc
  knot_rows.cc
  surface_geometry.cc
  contact_constraint.cc
  friction_cone_constraint.cc
  grasp_limits_constraint.cc
  complementarity_constraint.cc
  periodic_constraint.cc)
