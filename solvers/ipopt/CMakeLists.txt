# The ipopt backend (built when WBP_WITH_IPOPT is on). IPOPT's headers (/usr/include/coin,
# -DHAVE_CSTDDEF) come with PkgConfig::IPOPT and are only included by ipopt_solver.cc.
if(WBP_WITH_IPOPT)
  target_compile_definitions(wbp_solvers PRIVATE WBP_HAVE_IPOPT)
  target_sources(wbp_solvers PRIVATE ipopt_solver.cc mumps_guard.cc)
  target_link_libraries(wbp_solvers PRIVATE PkgConfig::IPOPT)
endif()
