# Load test of `wbp serve` (docs/benchmarks.md "LCM server"): run it on an isolated bus,
#   tests/lcm/run_isolated.sh build/bench/lcm/bench_lcm_load --workers 1
if(NOT WBP_WITH_LCM)
  return()
endif()
add_executable(bench_lcm_load bench_lcm_load.cc)
target_link_libraries(bench_lcm_load PRIVATE wbp_lcmtypes wbp_options)
target_compile_definitions(bench_lcm_load PRIVATE WBP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  WBP_EXE="$<TARGET_FILE:wbp>")
add_dependencies(bench_lcm_load wbp)
