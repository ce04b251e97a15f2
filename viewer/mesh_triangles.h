#pragma once
/// @file
/// Triangle meshes for drawing: reading a mesh file (STL, OBJ, Collada/DAE and the other formats
/// assimp reads) into one indexed triangle list in the file's frame, scaled, and the mesh's
/// diffuse material colour if it has one.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace wbp::viewer {

/// An indexed triangle mesh: vertex positions (m, in the mesh frame G) and counter-clockwise
/// triangles (indices into `vertices`), with an optional RGBA colour in [0, 1].
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::optional<Eigen::Vector4f> rgba;

  int num_triangles() const { return static_cast<int>(triangles.size()); }
};

/// Reads every mesh of the file's node tree with the node transforms applied (Collada's up axis
/// is ignored, as URDF tools do), multiplied component-wise by `scale`; the colour is the
/// diffuse colour of the first mesh's material when it is not assimp's default.
/// @throws std::runtime_error naming the file if it cannot be read or has no triangles.
TriangleMesh LoadTriangleMesh(const std::string& path, const Eigen::Vector3d& scale);

}  // namespace wbp::viewer
