# wbp::planning — inverse kinematics (the IK problem builder, IK spec files, IK sequences) and
# trajectory plans (contacts, the plan file, the independent checker, playback, CSV export).
add_library(wbp_planning)
add_library(wbp::planning ALIAS wbp_planning)
set_target_properties(wbp_planning PROPERTIES EXPORT_NAME planning OUTPUT_NAME wbp_planning)
target_include_directories(wbp_planning PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${WBP_INCLUDE_INSTALL_DIR}>)
target_link_libraries(wbp_planning
  PUBLIC wbp_constraints wbp_solvers yaml-cpp
  PRIVATE $<BUILD_INTERFACE:wbp_options> nlohmann_json::nlohmann_json fcl)
target_sources(wbp_planning PRIVATE
  posture_cost.cc
  ik_problem.cc
  ik_spec.cc
  constraint_violations.cc
  ik_check.cc
  ik_sequence.cc
  contact_model.cc
  contact_geometry.cc
  file_hash.cc
  model_cache.cc
  plan_io.cc
  plan_model.cc
  plan_mirror.cc
  close_collision_pairs.cc
  collision_distance.cc
  plan_check.cc
  plan_playback.cc
  plan_csv.cc
  trajectory_spec.cc
  trajectory_cost.cc
  trajectory_problem.cc
  trajectory_planner.cc
  trajectory_guess.cc)

install(TARGETS wbp_planning EXPORT wbpTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${WBP_INCLUDE_INSTALL_DIR}/planning
  FILES_MATCHING PATTERN "*.h")
