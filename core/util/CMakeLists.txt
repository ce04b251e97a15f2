#Sources of wbp::core's small utilities.
target_sources(wbp_core PRIVATE edit_distance.cc file_io.cc text.cc)
