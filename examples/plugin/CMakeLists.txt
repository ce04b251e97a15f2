# An example constraint plugin (a MODULE library loaded with ConstraintRegistry::LoadPlugin).
# Out of tree, the same two lines work after find_package(wbp) with wbp::constraints.
add_library(wbp_frame_height_plugin MODULE frame_height_plugin.cc)
target_link_libraries(wbp_frame_height_plugin PRIVATE wbp::constraints wbp_options)
