# Solver backend tests: every backend on the shared problems (tests/nlp) and on the solvers
# tests' own small problems.
add_library(wbp_solver_test_problems STATIC solver_test_problems.cc)
target_link_libraries(wbp_solver_test_problems PUBLIC wbp_core PRIVATE wbp_options)

wbp_add_test(solvers_factory_test SOURCES solver_factory_test.cc
  LIBS wbp_solvers wbp_solver_test_problems)
wbp_add_test(solvers_conformance_test SOURCES conformance_test.cc
  LIBS wbp_solvers wbp_solver_test_problems)
if(WBP_WITH_IPOPT)
  wbp_add_test(solvers_ipopt_solver_test SOURCES ipopt_solver_test.cc
    LIBS wbp_solvers wbp_solver_test_problems)
  wbp_add_test(solvers_supernodal_ldl_test SOURCES supernodal_ldl_test.cc LIBS wbp_solvers)
  wbp_add_test(solvers_blas_threads_test SOURCES blas_threads_test.cc
    LIBS wbp_solvers wbp_solver_test_problems ${CMAKE_DL_LIBS})
endif()
if(WBP_WITH_CERES)
  wbp_add_test(solvers_ceres_feasibility_solver_test SOURCES ceres_feasibility_solver_test.cc
    LIBS wbp_solvers wbp_solver_test_problems)
endif()
if(TARGET wbp_test_problems)
  wbp_add_test(solvers_pipeline_solver_test SOURCES pipeline_solver_test.cc
    LIBS wbp_solvers wbp_solver_test_problems wbp_test_problems)
  wbp_add_test(solvers_shared_problems_test SOURCES shared_problems_test.cc
    LIBS wbp_solvers wbp_test_problems)
  wbp_add_test(solvers_multipliers_test SOURCES multipliers_test.cc
    LIBS wbp_solvers wbp_test_problems)
  wbp_add_test(solvers_warm_start_test SOURCES warm_start_test.cc
    LIBS wbp_solvers wbp_solver_test_problems wbp_test_problems)
  wbp_add_test(solvers_active_set_newton_test SOURCES active_set_newton_test.cc
    LIBS wbp_solvers)
endif()
# The MUMPS protection when wbp is loaded with RTLD_LOCAL after IPOPT: a module linking wbp's
# solvers, dlopen'ed by a test that does not link wbp.
if(WBP_WITH_IPOPT)
  find_library(WBP_IPOPT_LIBRARY NAMES ipopt HINTS ${IPOPT_LIBRARY_DIRS})
  add_library(wbp_mumps_probe_module MODULE mumps_probe_module.cc)
  target_link_libraries(wbp_mumps_probe_module PRIVATE wbp_solvers wbp_solver_test_problems
    wbp_options)
  wbp_add_test(solvers_mumps_rtld_local_test SOURCES mumps_rtld_local_test.cc
    LIBS ${CMAKE_DL_LIBS})
  add_dependencies(solvers_mumps_rtld_local_test wbp_mumps_probe_module)
  target_compile_definitions(solvers_mumps_rtld_local_test PRIVATE
    WBP_MUMPS_PROBE_MODULE="$<TARGET_FILE:wbp_mumps_probe_module>"
    WBP_IPOPT_LIBRARY="${WBP_IPOPT_LIBRARY}")
endif()
