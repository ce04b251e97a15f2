#include "constraints/collision/pair_distance_model.h"

#include <cmath>

namespace wbp {
namespace {

using Type = CollisionGeometry::Type;
using Kind = PairDistanceModel::Kind;

// Witness points are accurate to ~1e-6 m (collision_shapes.h): features closer than this to a
// switch are treated as at the switch.
constexpr double kFeatureTolerance = 1e-6;

// A closest feature, in the shape frame G: a point, a line (point + unit direction), a box face
// (point + outward unit normal).
struct Feature {
  enum class Kind { kNone, kPoint, kLine, kFace } kind = Kind::kNone;
  Eigen::Vector3d p_G = Eigen::Vector3d::Zero();
  Eigen::Vector3d u_G = Eigen::Vector3d::Zero();
  double radius = 0.0;  // around the feature (core shapes)
};

// The feature of a sphere's or capsule's core (centre, segment) closest to the witness point.
Feature CoreFeature(const CollisionShapeInfo& info, const Eigen::Isometry3d& X_WG,
                    const Eigen::Vector3d& p_W) {
  Feature f;
  f.radius = info.radius;
  if (info.type == Type::kSphere) {
    f.kind = Feature::Kind::kPoint;
    return f;
  }
  if (info.type != Type::kCapsule) return f;
  const double half = 0.5 * info.length;
  const double t = (X_WG.inverse() * p_W).z();
  if (half > kFeatureTolerance && std::abs(t) < half - kFeatureTolerance) {
    f.kind = Feature::Kind::kLine;
    f.u_G = Eigen::Vector3d::UnitZ();
  } else if (std::abs(std::abs(t) - half) <= kFeatureTolerance && half > kFeatureTolerance) {
    return f;  // at the switch between the segment and an end cap
  } else {
    f.kind = Feature::Kind::kPoint;
    f.p_G = Eigen::Vector3d(0, 0, t < 0.0 ? -half : half);
  }
  return f;
}

// The feature of a box on which the witness point lies: a face, an edge or a vertex.
Feature BoxFeature(const CollisionShapeInfo& info, const Eigen::Isometry3d& X_WG,
                   const Eigen::Vector3d& p_W) {
  Feature f;
  const Eigen::Vector3d h = 0.5 * info.box_size;
  const Eigen::Vector3d p_G = X_WG.inverse() * p_W;
  int saturated = 0, free_axis = -1;
  for (int i = 0; i < 3; ++i) {
    const double gap = h[i] - std::abs(p_G[i]);
    if (std::abs(gap) <= kFeatureTolerance) {
      ++saturated;
      f.p_G[i] = p_G[i] < 0.0 ? -h[i] : h[i];
    } else if (gap < kFeatureTolerance) {
      return f;  // outside the box: not a witness on its surface
    } else if (gap < 2.0 * kFeatureTolerance) {
      return f;  // close to a switch
    } else {
      free_axis = i;
    }
  }
  if (saturated == 1) {
    f.kind = Feature::Kind::kFace;
    for (int i = 0; i < 3; ++i) {
      if (f.p_G[i] != 0.0) f.u_G[i] = f.p_G[i] < 0.0 ? -1.0 : 1.0;
    }
    // The face centre: only the saturated coordinate.
  } else if (saturated == 2) {
    f.kind = Feature::Kind::kLine;
    f.u_G = Eigen::Vector3d::Unit(free_axis);
  } else if (saturated == 3) {
    f.kind = Feature::Kind::kPoint;
  }
  return f;
}

DistanceInput Point(const CollisionShapeInfo& info, const Eigen::Vector3d& p_G) {
  return {true, info.body, info.X_BG * p_G};  // X_BG is X_WG for a world shape
}
DistanceInput Vector(const CollisionShapeInfo& info, const Eigen::Vector3d& u_G) {
  return {false, info.body, info.X_BG.linear() * u_G};
}

// Combines a point or line feature of each of two shapes.
PairDistanceModel CombineCores(const CollisionShapeInfo& a, const Feature& fa,
                               const CollisionShapeInfo& b, const Feature& fb,
                               const Eigen::Isometry3d& X_WGa, const Eigen::Isometry3d& X_WGb) {
  PairDistanceModel m;
  m.radius = fa.radius + fb.radius;
  using F = Feature::Kind;
  if (fa.kind == F::kPoint && fb.kind == F::kPoint) {
    m.kind = Kind::kPointPoint;
    m.num_inputs = 2;
    m.inputs[0] = Point(a, fa.p_G);
    m.inputs[1] = Point(b, fb.p_G);
  } else if (fa.kind == F::kPoint && fb.kind == F::kLine) {
    m.kind = Kind::kPointLine;
    m.num_inputs = 3;
    m.inputs[0] = Point(a, fa.p_G);
    m.inputs[1] = Point(b, fb.p_G);
    m.inputs[2] = Vector(b, fb.u_G);
  } else if (fa.kind == F::kLine && fb.kind == F::kPoint) {
    return CombineCores(b, fb, a, fa, X_WGb, X_WGa);
  } else if (fa.kind == F::kLine && fb.kind == F::kLine) {
    const Eigen::Vector3d u = X_WGa.linear() * fa.u_G, v = X_WGb.linear() * fb.u_G;
    if (u.cross(v).norm() <= kFeatureTolerance) return {};  // parallel: no unique closest points
    m.kind = Kind::kLineLine;
    m.num_inputs = 4;
    m.inputs[0] = Point(a, fa.p_G);
    m.inputs[1] = Vector(a, fa.u_G);
    m.inputs[2] = Point(b, fb.p_G);
    m.inputs[3] = Vector(b, fb.u_G);
  }
  return m;
}

// The face `face` of box F against shape O (centred at its origin) through O's support function,
// if that is smooth at the face normal.
PairDistanceModel FaceSupport(const CollisionShapeInfo& box, const Feature& face,
                              const Eigen::Isometry3d& X_WGbox, const CollisionShapeInfo& other,
                              const Eigen::Isometry3d& X_WGother) {
  const Eigen::Vector3d n_W = X_WGbox.linear() * face.u_G;
  const Eigen::Matrix3d R_WO = X_WGother.linear();
  PairDistanceModel m;
  m.kind = Kind::kFaceSupport;
  m.support_type = other.type;
  m.inputs[0] = Point(box, face.p_G);
  m.inputs[1] = Vector(box, face.u_G);
  m.inputs[2] = Point(other, Eigen::Vector3d::Zero());
  m.num_inputs = 3;
  switch (other.type) {
    case Type::kSphere:
      m.support_radius = other.radius;
      break;
    case Type::kCapsule:
    case Type::kCylinder: {
      const double c = n_W.dot(R_WO.col(2));
      // |n . a| is not smooth at 0 (a capsule's side, a cylinder's rim parallel to the face), a
      // cylinder's support not at |c| = 1 (its disc flat on the face).
      if (std::abs(c) <= kFeatureTolerance) return {};
      if (other.type == Type::kCylinder && 1.0 - c * c <= kFeatureTolerance) return {};
      m.support_radius = other.radius;
      m.support_half_length = 0.5 * other.length;
      m.inputs[3] = Vector(other, Eigen::Vector3d::UnitZ());
      m.num_inputs = 4;
      break;
    }
    case Type::kBox:
      for (int i = 0; i < 3; ++i) {
        if (std::abs(n_W.dot(R_WO.col(i))) <= kFeatureTolerance) return {};  // an edge or face
        m.inputs[3 + i] = Vector(other, Eigen::Vector3d::Unit(i));
      }
      m.support_half_extents = 0.5 * other.box_size;
      m.num_inputs = 6;
      break;
    case Type::kMesh:
      return {};
  }
  return m;
}

}  // namespace

PairDistanceModel ClassifyPair(const CollisionShapeInfo& a, const Eigen::Isometry3d& X_WGa,
                               const CollisionShapeInfo& b, const Eigen::Isometry3d& X_WGb,
                               const ShapeDistance& result) {
  const auto is_core = [](const CollisionShapeInfo& s) {
    return s.type == Type::kSphere || s.type == Type::kCapsule;
  };
  if (is_core(a) && is_core(b)) {
    // d + r is the distance of the cores: smooth while they do not touch (overlaps included).
    if (result.distance + a.radius + b.radius <= kFeatureTolerance) return {};
    return CombineCores(a, CoreFeature(a, X_WGa, result.p_WA), b,
                        CoreFeature(b, X_WGb, result.p_WB), X_WGa, X_WGb);
  }
  // A box against another shape, separated: a face through the other's support function, or an
  // edge / vertex against a sphere's or capsule's core.
  if (result.distance <= kFeatureTolerance) return {};
  for (int order = 0; order < 2; ++order) {
    const CollisionShapeInfo& box = order == 0 ? a : b;
    const CollisionShapeInfo& other = order == 0 ? b : a;
    const Eigen::Isometry3d& X_box = order == 0 ? X_WGa : X_WGb;
    const Eigen::Isometry3d& X_other = order == 0 ? X_WGb : X_WGa;
    if (box.type != Type::kBox) continue;
    const Feature feature = BoxFeature(box, X_box, order == 0 ? result.p_WA : result.p_WB);
    if (feature.kind == Feature::Kind::kFace) {
      const PairDistanceModel m = FaceSupport(box, feature, X_box, other, X_other);
      if (m.kind != Kind::kNone || other.type != Type::kBox) return m;
      continue;  // box against box: try the other box's face
    }
    if (feature.kind == Feature::Kind::kNone || !is_core(other)) continue;
    return CombineCores(box, feature, other,
                        CoreFeature(other, X_other, order == 0 ? result.p_WB : result.p_WA), X_box,
                        X_other);
  }
  return {};
}

}  // namespace wbp
