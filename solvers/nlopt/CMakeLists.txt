# The nlopt backend (built when WBP_WITH_NLOPT is on). NLopt's header <nlopt.hpp> is used only
# in slsqp_solver.cc. The Debian package ships two configs (nlopt and nlopt_cxx) that share the
# name NLoptConfig.cmake; whichever is found provides one of these targets (STACK.md pitfall 2).
if(WBP_WITH_NLOPT)
  target_compile_definitions(wbp_solvers PRIVATE WBP_HAVE_NLOPT)
  target_sources(wbp_solvers PRIVATE slsqp_solver.cc)
  if(TARGET NLopt::nlopt)
    target_link_libraries(wbp_solvers PRIVATE NLopt::nlopt)
  elseif(TARGET NLopt::nlopt_cxx)
    target_link_libraries(wbp_solvers PRIVATE NLopt::nlopt_cxx)
  else()
    message(FATAL_ERROR "NLopt was found but defines neither NLopt::nlopt nor NLopt::nlopt_cxx")
  endif()
endif()
