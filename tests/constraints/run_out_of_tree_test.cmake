# cmake -DWBP_BUILD_DIR=<build> -DWORK_DIR=<scratch> -DEXAMPLE_SOURCE_DIR=<examples/out_of_tree>
#       -DGENERATOR=<generator> [-DCXX_COMPILER=<c++>] -P run_out_of_tree_test.cmake
# Installs the wbp build into <scratch>/prefix, builds examples/out_of_tree against it
# (find_package(wbp)), runs it on the installed humanoid and checks that its custom constraint
# holds at the solution ("ok clearance <m>" with clearance >= 0.1).
foreach(var WBP_BUILD_DIR WORK_DIR EXAMPLE_SOURCE_DIR GENERATOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_out_of_tree_test.cmake: -D${var}=... is required")
  endif()
endforeach()

set(prefix "${WORK_DIR}/prefix")
set(example_build "${WORK_DIR}/example-build")
file(REMOVE_RECURSE "${WORK_DIR}")

function(run_step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "out-of-tree test: step '${name}' failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

run_step(install ${CMAKE_COMMAND} --install "${WBP_BUILD_DIR}" --prefix "${prefix}")
set(compiler_arg)
if(CXX_COMPILER)
  set(compiler_arg "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()
run_step(configure ${CMAKE_COMMAND} -S "${EXAMPLE_SOURCE_DIR}" -B "${example_build}"
  -G "${GENERATOR}" ${compiler_arg} -DCMAKE_BUILD_TYPE=Release
  "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
run_step(build ${CMAKE_COMMAND} --build "${example_build}")
set(model "${prefix}/share/wbp/models/humanoid/humanoid.urdf")
if(NOT EXISTS "${model}")
  message(FATAL_ERROR "out-of-tree test: ${model} was not installed")
endif()
run_step(run "${example_build}/hand_above_head" "${model}")
message(STATUS "hand_above_head: ${step_output}")
if(NOT step_output MATCHES "^ok clearance ([0-9.e+-]+)")
  message(FATAL_ERROR "out-of-tree test: unexpected output:\n${step_output}")
endif()
