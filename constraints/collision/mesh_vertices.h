#pragma once
/// @file
/// Reading the vertices of a collision mesh file (STL, OBJ, DAE, ... through assimp).

#include <Eigen/Core>
#include <string>
#include <vector>

namespace wbp {

/// The vertices of every mesh in the file, in the file's own frame (node transforms of the
/// scene applied, COLLADA up-axis conversion disabled so DAE and STL of one model agree, as in
/// ROS tools), multiplied component-wise by `scale`. Units are those of the file (metres for
/// URDF meshes).
/// @throws std::runtime_error naming the file if assimp cannot read it or it has no vertices.
std::vector<Eigen::Vector3d> LoadMeshVertices(const std::string& path,
                                              const Eigen::Vector3d& scale);

}  // namespace wbp
