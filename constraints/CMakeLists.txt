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
target_sources(wbp_constraints PRIVATE posture_kinematics.cc posture_constraint.cc)

add_subdirectory(collision)

install(TARGETS wbp_constraints EXPORT wbpTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${WBP_INCLUDE_INSTALL_DIR}/constraints
  FILES_MATCHING PATTERN "*.h")
