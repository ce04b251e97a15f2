# Trajectory constraint types (docs/trajectory.md): sources of wbp::constraints.
target_sources(wbp_constraints PRIVATE
  trajectory_knots.cc
  trajectory_support.cc
  centroidal_dynamics_constraint.cc
  momentum_constraint.cc
  configuration_integration_constraint.cc
  angular_momentum_integration_constraint.cc
  com_integration_constraint.cc
  integration_type.cc
  duration_constraint.cc
  trajectory_entry.cc
  knot_rows.cc
  surface_geometry.cc
  contact_constraint.cc
  friction_cone_constraint.cc
  grasp_limits_constraint.cc
  complementarity_constraint.cc
  periodic_constraint.cc
  interpolated_posture_constraint.cc)
