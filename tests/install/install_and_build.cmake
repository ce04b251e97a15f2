# Shared steps of the tests that use an installed wbp (included by run_install_test.cmake and
# tests/constraints/run_out_of_tree_test.cmake):
#   wbp_run_step(LABEL NAME COMMAND...)  runs a command, fails with its output, and sets
#                                        step_output in the caller's scope;
#   wbp_install_and_build(LABEL SOURCE_DIR BUILD_DIR)  installs WBP_BUILD_DIR into
#                                        WORK_DIR/prefix (sets `prefix`), then configures
#                                        SOURCE_DIR against it (find_package(wbp); its output
#                                        in `configure_output`) and builds it.
# Needs -DWBP_BUILD_DIR, -DWORK_DIR, -DGENERATOR and optionally -DCXX_COMPILER and
# -DSANITIZE_FLAGS (the sanitizer flags wbp was built with, passed to the project's build).
foreach(var WBP_BUILD_DIR WORK_DIR GENERATOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "${CMAKE_CURRENT_LIST_FILE}: -D${var}=... is required")
  endif()
endforeach()

function(wbp_run_step label name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${label}: step '${name}' failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

function(wbp_install_and_build label source_dir build_dir)
  set(prefix "${WORK_DIR}/prefix")
  file(REMOVE_RECURSE "${WORK_DIR}")
  wbp_run_step(${label} install ${CMAKE_COMMAND} --install "${WBP_BUILD_DIR}" --prefix "${prefix}")
  set(compiler_arg)
  if(CXX_COMPILER)
    set(compiler_arg "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
  endif()
  set(sanitize_args)
  if(SANITIZE_FLAGS)  # a sanitized wbp needs its runtime in the consumer too
    set(sanitize_args "-DCMAKE_CXX_FLAGS=${SANITIZE_FLAGS}"
        "-DCMAKE_EXE_LINKER_FLAGS=${SANITIZE_FLAGS}" "-DCMAKE_SHARED_LINKER_FLAGS=${SANITIZE_FLAGS}")
  endif()
  wbp_run_step(${label} configure ${CMAKE_COMMAND} -S "${source_dir}" -B "${build_dir}"
    -G "${GENERATOR}" ${compiler_arg} ${sanitize_args} -DCMAKE_BUILD_TYPE=Release
    "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
  set(configure_output "${step_output}" PARENT_SCOPE)
  wbp_run_step(${label} build ${CMAKE_COMMAND} --build "${build_dir}")
  set(prefix "${prefix}" PARENT_SCOPE)
endfunction()
