# wbp::solvers — NLP backends behind solvers/solver.h. Each backend folder adds its sources
# when its option is on (and defines WBP_HAVE_<BACKEND>); Ceres/IPOPT/NLopt headers are
# confined to their backend's own files.
add_library(wbp_solvers)
add_library(wbp::solvers ALIAS wbp_solvers)
set_target_properties(wbp_solvers PROPERTIES EXPORT_NAME solvers OUTPUT_NAME wbp_solvers)
target_include_directories(wbp_solvers PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${WBP_INCLUDE_INSTALL_DIR}>)
target_link_libraries(wbp_solvers PUBLIC wbp_core PRIVATE $<BUILD_INTERFACE:wbp_options>
  ${CMAKE_DL_LIBS})
target_sources(wbp_solvers PRIVATE solver.cc solve_preparation.cc solve_run.cc
  unit_quaternion_rows.cc multipliers.cc solver_factory.cc pipeline_solver.cc blas_threads.cc)

add_subdirectory(nlopt)
add_subdirectory(ipopt)
add_subdirectory(ceres)

install(TARGETS wbp_solvers EXPORT wbpTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${WBP_INCLUDE_INSTALL_DIR}/solvers
  FILES_MATCHING PATTERN "*.h")
