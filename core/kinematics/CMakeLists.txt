# Sources of wbp::core's kinematics part: forward kinematics, Jacobians, centre of mass,
# centroidal momentum and its derivatives, configuration operations.
target_sources(wbp_core PRIVATE kinematics_data.cc kinematics.cc configuration.cc second_order.cc
                               mirror_symmetry.cc)
