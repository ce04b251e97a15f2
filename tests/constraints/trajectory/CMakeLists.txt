# The trajectory constraint types (constraints/trajectory/): derivatives, values, spec errors,
# allocation-free evaluation.
add_library(wbp_trajectory_test_support STATIC trajectory_test_support.cc)
target_link_libraries(wbp_trajectory_test_support PUBLIC wbp_constraints wbp_core PRIVATE wbp_options)
target_compile_definitions(wbp_trajectory_test_support PRIVATE
  WBP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(test trajectory_types_derivatives_test trajectory_types_values_test
    trajectory_types_spec_errors_test trajectory_types_no_malloc_test)
  wbp_add_test(${test} SOURCES ${test}.cc
    LIBS wbp_trajectory_test_support wbp_constraints_test_support)
endforeach()

wbp_add_test(interpolated_posture_test SOURCES interpolated_posture_test.cc
  LIBS wbp_trajectory_test_support wbp_constraints_test_support)
