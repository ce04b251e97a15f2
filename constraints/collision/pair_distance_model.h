#pragma once
/// @file
/// The local smooth form of the signed distance of a pair of collision shapes: which closest
/// features the pair has at the current configuration, written as a formula of a few points
/// and unit vectors fixed on the shapes' bodies (for exact second derivatives).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "constraints/collision/collision_shapes.h"
#include "constraints/second_order_jet.h"

namespace wbp {

/// One 3-vector a distance formula reads: a point (m) or a unit vector fixed on body `body`,
/// given in the body frame, or fixed in world (body == -1, given in world).
struct DistanceInput {
  bool point = true;
  int body = -1;
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
};

/// The signed distance d (m) of a pair near the current configuration, as long as the closest
/// features stay the same, with y_k the world values of the inputs:
/// - kPointPoint  [a, b]:            d = |a - b| - r
/// - kPointLine   [p, l, u]:         d = |u x (p - l)| - r            (u unit: a line through l)
/// - kLineLine    [a, u, b, v]:      d = |(a - b) . (u x v)| / |u x v| - r
/// - kFaceSupport [p, n, c, axes..]: d = n . (c - p) - h(n): the plane through p with outward
///   unit normal n (a box face) and the other shape centred at c with support function h
///   (sphere: r; capsule: l |n . a| + r; cylinder: l |n . a| + r sqrt(1 - (n . a)^2), a its
///   axis, l its half length; box: sum_i h_i |n . e_i|, e_i its axes).
/// r is the sum of the radii around the shapes' cores (sphere centre, capsule segment).
/// kNone: no smooth form (features at a switch, parallel features, cylinders or meshes other
/// than against a box face, or overlapping boxes).
struct PairDistanceModel {
  enum class Kind { kNone, kPointPoint, kPointLine, kLineLine, kFaceSupport };
  Kind kind = Kind::kNone;
  int num_inputs = 0;
  DistanceInput inputs[6];
  double radius = 0.0;
  /// kFaceSupport: the other shape's type and sizes (half length along its axis, box half
  /// extents).
  CollisionGeometry::Type support_type = CollisionGeometry::Type::kSphere;
  double support_radius = 0.0;
  double support_half_length = 0.0;
  Eigen::Vector3d support_half_extents = Eigen::Vector3d::Zero();
};

/// Classifies the closest features of shapes a (at X_WGa) and b (at X_WGb) from their FCL
/// distance `result` (witness points). Features within 1e-6 m of a switch, or parallel within
/// 1e-6, give kNone.
PairDistanceModel ClassifyPair(const CollisionShapeInfo& a, const Eigen::Isometry3d& X_WGa,
                               const CollisionShapeInfo& b, const Eigen::Isometry3d& X_WGb,
                               const ShapeDistance& result);

namespace internal {
template <typename T>
T Abs(const T& x) {
  return ValueOf(x) < 0.0 ? -x : x;
}
template <typename T>
T Norm(const Vec3<T>& a) {
  return Sqrt(Dot(a, a));
}
}  // namespace internal

/// The model's distance (m) at the inputs' world values y (num_inputs of them), for T =
/// double, Jet1 or Jet2. @pre kind != kNone.
template <typename T>
T ModelDistance(const PairDistanceModel& model, const Vec3<T>* y) {
  using internal::Abs;
  using internal::Norm;
  using Kind = PairDistanceModel::Kind;
  switch (model.kind) {
    case Kind::kPointPoint:
      return Norm(y[0] - y[1]) - model.radius;
    case Kind::kPointLine:
      return Norm(Cross(y[2], y[0] - y[1])) - model.radius;
    case Kind::kLineLine: {
      const Vec3<T> c = Cross(y[1], y[3]);
      return Abs(Dot(y[0] - y[2], c)) / Norm(c) - model.radius;
    }
    case Kind::kFaceSupport: {
      const Vec3<T>& n = y[1];
      T h(0.0);
      switch (model.support_type) {
        case CollisionGeometry::Type::kSphere:
          h = h + model.support_radius;
          break;
        case CollisionGeometry::Type::kCapsule:
          h = model.support_half_length * Abs(Dot(n, y[3])) + model.support_radius;
          break;
        case CollisionGeometry::Type::kCylinder: {
          const T c = Dot(n, y[3]);
          h = model.support_half_length * Abs(c) + model.support_radius * Sqrt(1.0 - c * c);
          break;
        }
        default:  // box
          for (int i = 0; i < 3; ++i) {
            h = h + model.support_half_extents[i] * Abs(Dot(n, y[3 + i]));
          }
          break;
      }
      return Dot(n, y[2] - y[0]) - h;
    }
    case Kind::kNone:
      break;
  }
  return T(0.0);
}

}  // namespace wbp
