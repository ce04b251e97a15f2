# Tests of the `wbp` command: run the built binary and check its output and exit codes.
wbp_add_test(test_wbp_cli SOURCES test_wbp_cli.cc LIBS nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_definitions(test_wbp_cli PRIVATE WBP_EXE="$<TARGET_FILE:wbp>")
add_dependencies(test_wbp_cli wbp)
target_include_directories(test_wbp_cli PRIVATE ${PROJECT_SOURCE_DIR})

# `wbp ik --progress` prints one line per solver iteration (iteration, cost, worst violation).
add_test(NAME wbp_ik_progress
  COMMAND wbp ik ${PROJECT_SOURCE_DIR}/examples/ik/humanoid_reach.yaml --progress)
set_tests_properties(wbp_ik_progress PROPERTIES
  PASS_REGULAR_EXPRESSION "iteration +1 +cost [-+0-9.e]+ +worst violation [0-9.e+-]+ .*solved by")

# Hostile inputs (FIFOs, devices, overflowing numbers, newlines in names): one-line errors.
wbp_add_test(test_wbp_cli_inputs SOURCES test_wbp_cli_inputs.cc)
target_compile_definitions(test_wbp_cli_inputs PRIVATE WBP_EXE="$<TARGET_FILE:wbp>")
add_dependencies(test_wbp_cli_inputs wbp)
target_include_directories(test_wbp_cli_inputs PRIVATE ${PROJECT_SOURCE_DIR})
