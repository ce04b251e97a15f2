# Runs `wbp ik` and checks its exit code and output: cmake -DWBP=... -DARGS="a;b" -DCODE=n
# -DREGEX=... [-DSTDERR_LINES=1] -P run_wbp_ik.cmake
execute_process(COMMAND ${WBP} ik ${ARGS} RESULT_VARIABLE code OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
if(NOT code EQUAL CODE)
  message(FATAL_ERROR "wbp ik ${ARGS}: exit ${code}, expected ${CODE}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(NOT "${out}${err}" MATCHES "${REGEX}")
  message(FATAL_ERROR "wbp ik ${ARGS}: output does not match '${REGEX}'\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(STDERR_LINES)
  string(REGEX MATCHALL "\n" newlines "${err}")
  list(LENGTH newlines count)
  if(NOT count EQUAL STDERR_LINES)
    message(FATAL_ERROR "wbp ik ${ARGS}: ${count} stderr lines, expected ${STDERR_LINES}:\n${err}")
  endif()
endif()
