# Solver backend tests: every backend on the shared problems (tests/nlp) and on the solvers
# helper's own small problems.
add_library(wbp_solver_test_problems STATIC solver_test_problems.cc)
target_link_libraries(wbp_solver_test_problems PUBLIC wbp_core PRIVATE wbp_options)

wbp_add_test(solvers_factory_test SOURCES solver_factory_test.cc
  LIBS wbp_solvers wbp_solver_test_problems)
if(WBP_WITH_IPOPT)
  wbp_add_test(solvers_ipopt_solver_test SOURCES ipopt_solver_test.cc
    LIBS wbp_solvers wbp_solver_test_problems)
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
endif()
