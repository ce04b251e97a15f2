# The `wbp` command-line tool (one file per subcommand).
add_subdirectory(wbp)
