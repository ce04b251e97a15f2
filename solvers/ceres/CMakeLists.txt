# The ceres backend (built when WBP_WITH_CERES is on).
if(WBP_WITH_CERES)
  target_compile_definitions(wbp_solvers PRIVATE WBP_HAVE_CERES)
endif()
