# cmake -DWBP_BUILD_DIR=<build> -DWORK_DIR=<scratch> -DCONSUMER_SOURCE_DIR=<consumer>
#       -DGENERATOR=<generator> -DCXX_COMPILER=<c++> -P run_install_test.cmake
# Installs the wbp build into <scratch>/prefix, builds the consumer project against it with
# CMAKE_PREFIX_PATH, and runs it on the installed humanoid model. Fails with the failing step's
# output.
foreach(var WBP_BUILD_DIR WORK_DIR CONSUMER_SOURCE_DIR GENERATOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_install_test.cmake: -D${var}=... is required")
  endif()
endforeach()

set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/consumer-build")
file(REMOVE_RECURSE "${WORK_DIR}")

function(run_step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: step '${name}' failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

run_step(install ${CMAKE_COMMAND} --install "${WBP_BUILD_DIR}" --prefix "${prefix}")

set(compiler_arg)
if(CXX_COMPILER)
  set(compiler_arg "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()
run_step(configure ${CMAKE_COMMAND} -S "${CONSUMER_SOURCE_DIR}" -B "${consumer_build}"
  -G "${GENERATOR}" ${compiler_arg} -DCMAKE_BUILD_TYPE=Release
  "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
string(FIND "${step_output}" "from ${prefix}/" found)
if(found EQUAL -1)
  message(FATAL_ERROR "install test: the consumer did not find wbp in ${prefix}:\n${step_output}")
endif()

run_step(build ${CMAKE_COMMAND} --build "${consumer_build}")

set(model "${prefix}/share/wbp/models/humanoid/humanoid.urdf")
if(NOT EXISTS "${model}")
  message(FATAL_ERROR "install test: ${model} was not installed")
endif()
run_step(run_all "${consumer_build}/wbp_consumer_all" "${model}")
run_step(run "${consumer_build}/wbp_consumer" "${model}")
message(STATUS "wbp_consumer: ${step_output}")
# 7 + 30 coordinates, frames beyond the 31 bodies (merged hands and the frames YAML), no warning.
if(NOT step_output MATCHES "nq 37 nv 36 frames ([0-9]+) warnings 0")
  message(FATAL_ERROR "install test: unexpected consumer output:\n${step_output}")
endif()
if(CMAKE_MATCH_1 LESS 46)
  message(FATAL_ERROR "install test: only ${CMAKE_MATCH_1} frames; the frames YAML was not "
                      "loaded from the installed model folder")
endif()
