# Constraint registry, spec reader, built-in constraints, plugins and the out-of-tree example.
# (test_collision* files belong to the collision constraint and have their own entries.)
add_library(wbp_constraints_test_support STATIC constraint_test_support.cc)
target_link_libraries(wbp_constraints_test_support
  PUBLIC wbp_constraints wbp_solvers wbp_core PRIVATE wbp_options)
target_compile_definitions(wbp_constraints_test_support PRIVATE
  WBP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

wbp_add_test(constraint_derivatives_test SOURCES constraint_derivatives_test.cc
  LIBS wbp_constraints_test_support)
wbp_add_test(builtin_constraint_values_test SOURCES builtin_constraint_values_test.cc
  LIBS wbp_constraints_test_support)
wbp_add_test(builtin_constraint_spec_errors_test SOURCES builtin_constraint_spec_errors_test.cc
  LIBS wbp_constraints_test_support)
wbp_add_test(shared_instance_test SOURCES shared_instance_test.cc
  LIBS wbp_constraints_test_support)

# Collision avoidance: hulls, FCL shapes, the constraint and its spec entry.
wbp_add_test(test_collision_convex_hull SOURCES test_collision_convex_hull.cc LIBS wbp_constraints)
wbp_add_test(test_collision_shapes SOURCES test_collision_shapes.cc LIBS wbp_constraints fcl)
wbp_add_test(test_collision_avoidance SOURCES test_collision_avoidance.cc
  LIBS wbp_constraints fcl)
wbp_add_test(builtin_constraint_solve_test SOURCES builtin_constraint_solve_test.cc
  LIBS wbp_constraints_test_support)

# Plugins: the example plugin (examples/plugin) and a library without the registration symbol.
add_library(wbp_plugin_without_symbol MODULE plugin_without_symbol.cc)
add_library(wbp_plugin_without_abi MODULE plugin_without_abi.cc)
add_library(wbp_plugin_other_abi MODULE plugin_other_abi.cc)
foreach(plugin wbp_plugin_without_symbol wbp_plugin_without_abi wbp_plugin_other_abi)
  target_link_libraries(${plugin} PRIVATE wbp_constraints wbp_options)
endforeach()
wbp_add_test(constraint_plugin_test SOURCES plugin_test.cc LIBS wbp_constraints_test_support)
add_dependencies(constraint_plugin_test wbp_frame_height_plugin wbp_plugin_without_symbol
  wbp_plugin_without_abi wbp_plugin_other_abi)
target_compile_definitions(constraint_plugin_test PRIVATE
  WBP_FRAME_HEIGHT_PLUGIN="$<TARGET_FILE:wbp_frame_height_plugin>"
  WBP_PLUGIN_WITHOUT_SYMBOL="$<TARGET_FILE:wbp_plugin_without_symbol>"
  WBP_PLUGIN_WITHOUT_ABI="$<TARGET_FILE:wbp_plugin_without_abi>"
  WBP_PLUGIN_OTHER_ABI="$<TARGET_FILE:wbp_plugin_other_abi>"
  WBP_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}")

# examples/out_of_tree built against an installed wbp (needs a full build, like
# tests/install).
add_test(NAME constraints_out_of_tree_example
  COMMAND ${CMAKE_COMMAND}
    -DWBP_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/out_of_tree_test
    -DEXAMPLE_SOURCE_DIR=${PROJECT_SOURCE_DIR}/examples/out_of_tree
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    "-DSANITIZE_FLAGS=${WBP_SANITIZE_FLAGS_STRING}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_out_of_tree_test.cmake)
set_tests_properties(constraints_out_of_tree_example PROPERTIES TIMEOUT 300)
wbp_add_test(constraint_no_malloc_test SOURCES constraint_no_malloc_test.cc
  LIBS wbp_constraints_test_support)
wbp_add_test(spec_reader_test SOURCES spec_reader_test.cc LIBS wbp_constraints_test_support)
# Rows in physical units at their boundary (every built-in type), and the exact raw-q Hessians.
wbp_add_test(constraint_conditioning_test SOURCES constraint_conditioning_test.cc
  LIBS wbp_constraints_test_support wbp_planning)
wbp_add_test(constraint_hessian_test SOURCES constraint_hessian_test.cc
  LIBS wbp_constraints_test_support)
# The trajectory dynamics types (constraints/trajectory/).
wbp_add_test(trajectory_dynamics_constraints_test
  SOURCES trajectory/dynamics_constraints_test.cc LIBS wbp_constraints_test_support)

# Trajectory constraint types.
add_subdirectory(trajectory)
