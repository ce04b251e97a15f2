# Collision avoidance (FCL, assimp for meshes): sources of wbp::constraints.
