# ctest script: fails if any C++ file of wbp's own folders differs from clang-format's output
# (.clang-format: Google style, 100 columns). Run: cmake -DCLANG_FORMAT=... -DSOURCE_DIR=... -P
set(files)
foreach(folder core constraints solvers planning messaging viewer tools tests bench examples)
  file(GLOB_RECURSE found "${SOURCE_DIR}/${folder}/*.h" "${SOURCE_DIR}/${folder}/*.cc")
  list(APPEND files ${found})
endforeach()
execute_process(COMMAND ${CLANG_FORMAT} --dry-run -Werror ${files}
  RESULT_VARIABLE result ERROR_VARIABLE errors)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "clang-format differences (run clang-format -i on these files):\n${errors}")
endif()
list(LENGTH files count)
message(STATUS "clang-format: ${count} files formatted")
