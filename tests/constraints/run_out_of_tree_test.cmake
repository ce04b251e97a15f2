# cmake -DWBP_BUILD_DIR=<build> -DWORK_DIR=<scratch> -DEXAMPLE_SOURCE_DIR=<examples/out_of_tree>
#       -DGENERATOR=<generator> [-DCXX_COMPILER=<c++>] -P run_out_of_tree_test.cmake
# Installs the wbp build into <scratch>/prefix, builds examples/out_of_tree against it
# (find_package(wbp)), runs it on the installed humanoid and checks that its custom constraint
# holds at the solution ("ok clearance <m>" with clearance >= 0.1).
if(NOT DEFINED EXAMPLE_SOURCE_DIR)
  message(FATAL_ERROR "run_out_of_tree_test.cmake: -DEXAMPLE_SOURCE_DIR=... is required")
endif()
include("${CMAKE_CURRENT_LIST_DIR}/../install/install_and_build.cmake")

set(example_build "${WORK_DIR}/example-build")
wbp_install_and_build("out-of-tree test" "${EXAMPLE_SOURCE_DIR}" "${example_build}")
set(model "${prefix}/share/wbp/models/humanoid/humanoid.urdf")
if(NOT EXISTS "${model}")
  message(FATAL_ERROR "out-of-tree test: ${model} was not installed")
endif()
wbp_run_step("out-of-tree test" run "${example_build}/hand_above_head" "${model}")
message(STATUS "hand_above_head: ${step_output}")
if(NOT step_output MATCHES "^ok clearance ([0-9.e+-]+)")
  message(FATAL_ERROR "out-of-tree test: unexpected output:\n${step_output}")
endif()
