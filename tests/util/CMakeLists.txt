# Tests of core/util: bounded input reading, atomic writing, one-line text, edit distance.
foreach(test file_io text edit_distance)
  wbp_add_test(test_${test} SOURCES test_${test}.cc LIBS wbp_core)
endforeach()
