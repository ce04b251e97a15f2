# Solver benchmark: every backend on the pendulum swing-up (tests/nlp/test_problems.h) over
# N knots. A CLI timing run printing a Markdown table (docs/benchmarks.md).
if(TARGET wbp_test_problems)
  wbp_add_bench(solver_benchmark SOURCES solver_benchmark.cc LIBS wbp_solvers wbp_test_problems)
  if(WBP_WITH_IPOPT)
    target_compile_definitions(solver_benchmark PRIVATE WBP_BENCH_HAVE_IPOPT)
  endif()
endif()
