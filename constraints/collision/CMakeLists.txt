# Collision avoidance (FCL, assimp for meshes): sources of wbp::constraints. FCL and assimp
# headers are confined to the .cc files here, so they are private dependencies.
target_sources(wbp_constraints PRIVATE
  convex_hull.cc
  mesh_vertices.cc
  collision_shapes.cc
  pair_distance_model.cc
  collision_avoidance_constraint.cc
  collision_avoidance_type.cc)
target_link_libraries(wbp_constraints PRIVATE fcl assimp::assimp)
