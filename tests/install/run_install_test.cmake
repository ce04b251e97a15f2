# cmake -DWBP_BUILD_DIR=<build> -DWORK_DIR=<scratch> -DCONSUMER_SOURCE_DIR=<consumer>
#       -DGENERATOR=<generator> -DCXX_COMPILER=<c++> -P run_install_test.cmake
# Installs the wbp build into <scratch>/prefix, builds the consumer project against it with
# CMAKE_PREFIX_PATH, and runs it on the installed humanoid model. Fails with the failing step's
# output.
if(NOT DEFINED CONSUMER_SOURCE_DIR)
  message(FATAL_ERROR "run_install_test.cmake: -DCONSUMER_SOURCE_DIR=... is required")
endif()
include("${CMAKE_CURRENT_LIST_DIR}/install_and_build.cmake")

set(consumer_build "${WORK_DIR}/consumer-build")
wbp_install_and_build("install test" "${CONSUMER_SOURCE_DIR}" "${consumer_build}")
string(FIND "${configure_output}" "from ${prefix}/" found)
if(found EQUAL -1)
  message(FATAL_ERROR "install test: the consumer did not find wbp in ${prefix}:\n${configure_output}")
endif()

set(model "${prefix}/share/wbp/models/humanoid/humanoid.urdf")
if(NOT EXISTS "${model}")
  message(FATAL_ERROR "install test: ${model} was not installed")
endif()
wbp_run_step("install test" run_all "${consumer_build}/wbp_consumer_all" "${model}")
wbp_run_step("install test" run "${consumer_build}/wbp_consumer" "${model}")
message(STATUS "wbp_consumer: ${step_output}")
# 7 + 30 coordinates, frames beyond the 31 bodies (merged hands and the frames YAML), no warning.
if(NOT step_output MATCHES "nq 37 nv 36 frames ([0-9]+) warnings 0")
  message(FATAL_ERROR "install test: unexpected consumer output:\n${step_output}")
endif()
if(CMAKE_MATCH_1 LESS 46)
  message(FATAL_ERROR "install test: only ${CMAKE_MATCH_1} frames; the frames YAML was not "
                      "loaded from the installed model folder")
endif()
