# wbp::constraints — the constraint plugins and their registry (see README.md).
add_library(wbp_constraints)
add_library(wbp::constraints ALIAS wbp_constraints)
set_target_properties(wbp_constraints PROPERTIES EXPORT_NAME constraints OUTPUT_NAME wbp_constraints)
target_include_directories(wbp_constraints PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${WBP_INCLUDE_INSTALL_DIR}>)
target_link_libraries(wbp_constraints
  PUBLIC wbp_core yaml-cpp
  PRIVATE $<BUILD_INTERFACE:wbp_options> ${CMAKE_DL_LIBS})
target_sources(wbp_constraints PRIVATE
  posture_kinematics.cc
  tangent_jacobian_map.cc
  tangent_hessian_map.cc
  frame_pose_constraint.cc
  posture_constraint.cc
  two_posture_constraint.cc
  time_span.cc
  spec_reader.cc
  constraint_registry.cc
  builtin_constraints.cc
  position_constraint.cc
  orientation_constraint.cc
  gaze_direction_constraint.cc
  gaze_target_constraint.cc
  com_constraint.cc
  quasi_static_constraint.cc
  joint_bounds_constraint.cc
  posture_bounds_type.cc
  point_distance_constraint.cc
  fixed_position_constraint.cc
  fixed_orientation_constraint.cc)

add_subdirectory(collision)
add_subdirectory(trajectory)

install(TARGETS wbp_constraints EXPORT wbpTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${WBP_INCLUDE_INSTALL_DIR}/constraints
  FILES_MATCHING PATTERN "*.h")
