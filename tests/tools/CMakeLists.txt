# Tests of the `wbp` command: run the built binary and check its output and exit codes.
wbp_add_test(test_wbp_cli SOURCES test_wbp_cli.cc LIBS nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_definitions(test_wbp_cli PRIVATE WBP_EXE="$<TARGET_FILE:wbp>")
add_dependencies(test_wbp_cli wbp)
