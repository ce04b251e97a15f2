# The ceres backend (built when WBP_WITH_CERES is on). Ceres' static library and headers are
# private to wbp_solvers and only ceres_feasibility_solver.cc includes <ceres/...>.
if(WBP_WITH_CERES)
  target_compile_definitions(wbp_solvers PRIVATE WBP_HAVE_CERES)
  target_sources(wbp_solvers PRIVATE ceres_feasibility_solver.cc)
  target_link_libraries(wbp_solvers PRIVATE Ceres::ceres)
endif()
