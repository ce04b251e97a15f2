# Benchmarks (Google Benchmark or CLI timing runs); results are recorded in docs/benchmarks.md.
set(WBP_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder (models, reference)")
function(wbp_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} wbp_options benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE
    WBP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WBP_SHARED_DIR="${WBP_SHARED_DIR}")
endfunction()

foreach(area kinematics solvers ik nlp model lcm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
