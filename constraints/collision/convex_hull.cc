#include "constraints/collision/convex_hull.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

namespace wbp {
namespace {

struct Face {
  std::array<int, 3> v;
  Eigen::Vector3d normal;  // unit, outward
  double offset = 0.0;     // normal . x = offset on the plane
  bool alive = true;
};

Face MakeFace(const std::vector<Eigen::Vector3d>& p, int a, int b, int c) {
  Face face;
  face.v = {a, b, c};
  const Eigen::Vector3d n = (p[b] - p[a]).cross(p[c] - p[a]);
  const double norm = n.norm();
  face.normal = norm > 0.0 ? Eigen::Vector3d(n / norm) : Eigen::Vector3d::Zero();
  face.offset = face.normal.dot(p[a]);
  return face;
}

}  // namespace

ConvexHull ComputeConvexHull(const std::vector<Eigen::Vector3d>& points) {
  const int n = static_cast<int>(points.size());
  if (n < 4) {
    throw std::invalid_argument("convex hull needs at least 4 points, got " + std::to_string(n));
  }
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite()) throw std::invalid_argument("convex hull: a point is not finite");
  }
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const Eigen::Vector3d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double scale = (hi - lo).norm();
  const double eps = 1e-10 * std::max(scale, 1e-300);

  // Initial tetrahedron: two extreme points, the farthest from their line, the farthest from
  // their plane.
  int i0 = 0, i1 = 0;
  for (int i = 0; i < n; ++i) {
    if (points[i].x() < points[i0].x()) i0 = i;
  }
  double best = -1.0;
  for (int i = 0; i < n; ++i) {
    const double d = (points[i] - points[i0]).squaredNorm();
    if (d > best) best = d, i1 = i;
  }
  const Eigen::Vector3d axis = (points[i1] - points[i0]).normalized();
  int i2 = -1;
  best = eps;
  for (int i = 0; i < n; ++i) {
    const double d = (points[i] - points[i0]).cross(axis).norm();
    if (d > best) best = d, i2 = i;
  }
  if (best <= eps || i2 < 0 || (points[i1] - points[i0]).norm() <= eps) {
    throw std::invalid_argument("convex hull: all points are collinear (no solid hull)");
  }
  const Eigen::Vector3d plane_normal =
      (points[i1] - points[i0]).cross(points[i2] - points[i0]).normalized();
  int i3 = -1;
  best = eps;
  for (int i = 0; i < n; ++i) {
    const double d = std::abs(plane_normal.dot(points[i] - points[i0]));
    if (d > best) best = d, i3 = i;
  }
  if (i3 < 0) {
    throw std::invalid_argument("convex hull: all points are coplanar (no solid hull)");
  }

  std::vector<Face> faces;
  // Orient the tetrahedron so its normals point away from its centroid.
  const Eigen::Vector3d centroid = (points[i0] + points[i1] + points[i2] + points[i3]) / 4.0;
  auto add_oriented = [&](int a, int b, int c) {
    Face face = MakeFace(points, a, b, c);
    if (face.normal.dot(centroid) - face.offset > 0.0) face = MakeFace(points, a, c, b);
    faces.push_back(face);
  };
  add_oriented(i0, i1, i2);
  add_oriented(i0, i1, i3);
  add_oriented(i0, i2, i3);
  add_oriented(i1, i2, i3);

  std::vector<int> visible;
  std::set<std::pair<int, int>> visible_edges;
  for (int i = 0; i < n; ++i) {
    if (i == i0 || i == i1 || i == i2 || i == i3) continue;
    const Eigen::Vector3d& p = points[i];
    visible.clear();
    for (int f = 0; f < static_cast<int>(faces.size()); ++f) {
      if (faces[f].alive && faces[f].normal.dot(p) - faces[f].offset > eps) visible.push_back(f);
    }
    if (visible.empty()) continue;  // inside (or on) the current hull
    visible_edges.clear();
    for (int f : visible) {
      const auto& v = faces[f].v;
      for (int e = 0; e < 3; ++e) visible_edges.insert({v[e], v[(e + 1) % 3]});
    }
    // Horizon: directed edges of visible faces whose twin belongs to a face that stays.
    for (int f : visible) {
      const std::array<int, 3> v = faces[f].v;  // a copy: push_back below may reallocate
      for (int e = 0; e < 3; ++e) {
        const int a = v[e], b = v[(e + 1) % 3];
        if (!visible_edges.count({b, a})) faces.push_back(MakeFace(points, a, b, i));
      }
    }
    for (int f : visible) faces[f].alive = false;
    // Compact now and then so dead faces do not slow the visibility scan.
    if (faces.size() > 64 && faces.size() > 4 * visible.size()) {
      int dead = 0;
      for (const Face& face : faces) dead += face.alive ? 0 : 1;
      if (2 * dead > static_cast<int>(faces.size())) {
        faces.erase(std::remove_if(faces.begin(), faces.end(),
                                   [](const Face& face) { return !face.alive; }),
                    faces.end());
      }
    }
  }

  ConvexHull hull;
  std::vector<int> new_index(n, -1);
  for (const Face& face : faces) {
    if (!face.alive) continue;
    std::array<int, 3> tri;
    for (int k = 0; k < 3; ++k) {
      int& index = new_index[face.v[k]];
      if (index < 0) {
        index = static_cast<int>(hull.vertices.size());
        hull.vertices.push_back(points[face.v[k]]);
      }
      tri[k] = index;
    }
    hull.triangles.push_back(tri);
  }
  return hull;
}

}  // namespace wbp
