# The nlopt backend (built when WBP_WITH_NLOPT is on).
if(WBP_WITH_NLOPT)
  target_compile_definitions(wbp_solvers PRIVATE WBP_HAVE_NLOPT)
endif()
