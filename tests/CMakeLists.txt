# Test suite: one gtest executable per unit. Tests that need ../shared/models find it through
# WBP_SHARED_DIR and skip with a message where it is absent.
# Test code: the glue optimisation level (WBP_GLUE_OPTIMIZATION, top-level CMakeLists.txt).
if(WBP_GLUE_OPTIMIZATION)
  add_compile_options(${WBP_GLUE_OPTIMIZATION})
endif()
set(WBP_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder (models, reference)")

# wbp_add_test(NAME SOURCES ... LIBS ...): a gtest executable registered with ctest.
function(wbp_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} wbp_options GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    WBP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WBP_SHARED_DIR="${WBP_SHARED_DIR}")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

foreach(area util model kinematics nlp solvers constraints planning viewer tools models install lcm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# Formatting is part of the suite: every C++ file must match .clang-format.
find_program(WBP_CLANG_FORMAT NAMES clang-format clang-format-14)
if(WBP_CLANG_FORMAT)
  add_test(NAME format_check COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${WBP_CLANG_FORMAT}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
else()
  message(STATUS "clang-format not found: the format_check test is not registered")
endif()
