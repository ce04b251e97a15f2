# The ipopt backend (built when WBP_WITH_IPOPT is on). IPOPT's headers (/usr/include/coin,
# -DHAVE_CSTDDEF) come with PkgConfig::IPOPT and are only included by ipopt_solver.cc.
if(WBP_WITH_IPOPT)
  target_compile_definitions(wbp_solvers PRIVATE WBP_HAVE_IPOPT)
  target_sources(wbp_solvers PRIVATE active_set_newton.cc ipopt_solver.cc ldl_ma27.cc mumps_guard.cc supernodal_ldl.cc)
  # SuiteSparse's AMD ordering (libsuitesparse-dev, which Ceres needs anyway): ldl_ma27.cc.
  find_library(WBP_AMD_LIBRARY amd REQUIRED)
  # The BLAS' dgemm for the LDL^T's larger products (supernodal_ldl.cc): the BLAS IPOPT and
  # MUMPS use too (libblas.so.3, docs/solvers.md "BLAS").
  find_package(BLAS REQUIRED)
  target_link_libraries(wbp_solvers PRIVATE PkgConfig::IPOPT ${WBP_AMD_LIBRARY} BLAS::BLAS)
endif()
