#pragma once
/// @file
/// The FCL collision objects of a model's collision geometry (and of optional environment
/// geometry fixed in world), built once, with signed-distance queries between two of them.
/// FCL headers stay inside collision_shapes.cc.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "core/model/model.h"

namespace wbp {

/// Largest accepted size (m) of a collision shape: box side, radius, length, or a mesh's scaled
/// extent from its origin. FCL's distances lose precision with the scale (a box 1e18 m tall
/// reads 1e-2 m off); 1 km keeps them far below the solver tolerances.
inline constexpr double kMaxCollisionShapeSize = 1000.0;

/// One collision shape G: on body `body` at X_BG, or (body == -1) fixed in world at X_WG.
/// Its bounding sphere (centre p_GC in G, radius in m) and bounding box (centred at p_GC, half
/// extents `half_extents_G` along G's axes) give cheap lower bounds on distances.
struct CollisionShapeInfo {
  std::string name;
  int body = -1;
  Eigen::Isometry3d X_BG = Eigen::Isometry3d::Identity();  ///< X_WG for environment shapes.
  Eigen::Vector3d p_GC = Eigen::Vector3d::Zero();
  double bounding_radius = 0.0;
  Eigen::Vector3d half_extents_G = Eigen::Vector3d::Zero();
  /// The primitive (a mesh is its convex hull): radius (m; sphere, capsule, cylinder), length
  /// (m; the capsule's segment, the cylinder's height, along G's z) and box size (m).
  CollisionGeometry::Type type = CollisionGeometry::Type::kMesh;
  double radius = 0.0;
  double length = 0.0;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();
};

/// A lower bound (m) on the distance between shapes a and b at world poses X_WGa, X_WGb: the
/// larger of the bounding-sphere gap and the gap between their world-aligned bounding boxes.
double DistanceLowerBound(const CollisionShapeInfo& a, const Eigen::Isometry3d& X_WGa,
                          const CollisionShapeInfo& b, const Eigen::Isometry3d& X_WGb);

/// The signed distance between shapes A and B (m, negative when they overlap: minus the
/// penetration depth) and the witness points on each, in world. When separated,
/// |p_WA - p_WB| = distance; when overlapping, p_WA is A's deepest point inside B and p_WB is
/// B's deepest point inside A. In both cases n = (p_WA - p_WB) / distance is the direction in
/// which moving A increases the distance (first order).
struct ShapeDistance {
  double distance = 0.0;
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
};

/// The collision shapes of a model plus environment shapes, as FCL objects. Mesh geometry is
/// replaced by the convex hull of its vertices (constraints/collision/convex_hull.h): distances
/// to a mesh are distances to its hull. Immutable after construction; Distance is const and
/// thread-safe.
class CollisionShapes {
 public:
  /// @param environment shapes fixed in world; their X_BG is read as X_WG.
  /// @throws std::runtime_error naming the geometry if a size is not positive and finite or a
  /// mesh cannot be read or has no solid hull.
  CollisionShapes(const Model& model, const std::vector<CollisionGeometry>& environment = {});
  ~CollisionShapes();
  CollisionShapes(const CollisionShapes&) = delete;
  CollisionShapes& operator=(const CollisionShapes&) = delete;

  int size() const { return static_cast<int>(info_.size()); }
  const CollisionShapeInfo& info(int i) const { return info_[i]; }
  /// Indices of the model's shapes are 0..num_model_shapes()-1; environment shapes follow.
  int num_model_shapes() const { return num_model_shapes_; }

  /// Signed distance between shape a at world pose X_WGa and shape b at X_WGb. Separated:
  /// FCL's distance query (libccd GJK, tolerance 1e-14, or FCL's closed forms), accurate to
  /// ~1e-9 m in distance and ~1e-6 m in witness points. Overlapping: minus the penetration
  /// depth of FCL's collision query (libccd MPR or closed forms), less accurate (~1e-6 m);
  /// FCL's own signed-distance path is not used because it aborts on some overlaps.
  ShapeDistance Distance(int a, const Eigen::Isometry3d& X_WGa, int b,
                         const Eigen::Isometry3d& X_WGb) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<CollisionShapeInfo> info_;
  int num_model_shapes_ = 0;
};

}  // namespace wbp
