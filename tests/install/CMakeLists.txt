# Install test: at test time, installs this build tree into a fresh prefix, then configures,
# builds and runs tests/install/consumer (find_package(wbp), wbp::core) against that prefix.
# Needs every installed target to be built (as after a full build).
add_test(NAME test_install_find_package
  COMMAND ${CMAKE_COMMAND}
    -DWBP_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    "-DSANITIZE_FLAGS=${WBP_SANITIZE_FLAGS_STRING}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
set_tests_properties(test_install_find_package PROPERTIES TIMEOUT 300)
