# The `wbp` command-line tool (one file per subcommand).
# Command files: the glue optimisation level (WBP_GLUE_OPTIMIZATION, top-level CMakeLists.txt).
if(WBP_GLUE_OPTIMIZATION)
  add_compile_options(${WBP_GLUE_OPTIMIZATION})
endif()
add_subdirectory(wbp)
