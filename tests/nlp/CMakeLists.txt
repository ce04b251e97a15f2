# NLP layer tests and the shared test problems used by every solver backend's tests.
add_library(wbp_nlp_hand_problem STATIC hand_problem.cc)
target_link_libraries(wbp_nlp_hand_problem PUBLIC wbp_core PRIVATE wbp_options)

wbp_add_test(nlp_problem_test SOURCES problem_test.cc LIBS wbp_nlp_hand_problem wbp_core)
wbp_add_test(nlp_problem_no_malloc_test SOURCES problem_no_malloc_test.cc
  LIBS wbp_nlp_hand_problem wbp_core)

# The shared test problems (published optima, exact derivatives), linked by tests/solvers and
# bench/solvers.
add_library(wbp_test_problems STATIC test_problems.cc)
target_link_libraries(wbp_test_problems PUBLIC wbp_core PRIVATE wbp_options)
wbp_add_test(nlp_derivative_checker_test SOURCES derivative_checker_test.cc
  LIBS wbp_nlp_hand_problem wbp_core)
wbp_add_test(nlp_violation_report_test SOURCES violation_report_test.cc
  LIBS wbp_nlp_hand_problem wbp_core)
wbp_add_test(nlp_test_problems_test SOURCES test_problems_test.cc LIBS wbp_test_problems wbp_core)
if(WBP_WITH_NLOPT)
  wbp_add_test(nlp_slsqp_solver_test SOURCES slsqp_solver_test.cc
    LIBS wbp_test_problems wbp_solvers)
endif()
