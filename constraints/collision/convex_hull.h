#pragma once
/// @file
/// The convex hull of a 3D point set (used to turn collision meshes into convex shapes).

#include <Eigen/Core>
#include <array>
#include <vector>

namespace wbp {

/// A closed convex polytope: vertices (m) and triangles whose vertex indices run
/// counter-clockwise seen from outside (outward normals by the right-hand rule).
struct ConvexHull {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// The convex hull of `points` by the incremental (beneath-beyond) algorithm: start from a
/// non-degenerate tetrahedron, then add each point that lies outside the current hull by more
/// than the tolerance 1e-10 x (bounding-box diagonal), replacing the faces it sees by a fan of
/// new faces on their horizon. Points within the tolerance of the hull are treated as inside,
/// so the result may be smaller than the exact hull by at most that tolerance. Only vertices
/// used by a triangle are kept. O(n h) for n points and h hull faces.
/// @throws std::invalid_argument if fewer than 4 points are given or all points are (within the
/// tolerance) coplanar, so there is no solid hull.
ConvexHull ComputeConvexHull(const std::vector<Eigen::Vector3d>& points);

}  // namespace wbp
