# The ipopt backend (built when WBP_WITH_IPOPT is on).
if(WBP_WITH_IPOPT)
  target_compile_definitions(wbp_solvers PRIVATE WBP_HAVE_IPOPT)
endif()
