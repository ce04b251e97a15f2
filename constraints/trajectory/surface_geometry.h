#pragma once
/// @file
/// The contact surface of a trajectory constraint entry (docs/trajectory.md, "Contacts"), in
/// world coordinates (m), read from an entry's `surface:` map, with its gap and region rows
/// written as templates on the scalar (double or jets) for KnotRows.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "constraints/second_order_jet.h"
#include "constraints/spec_reader.h"

namespace wbp {

/// A plane through `point` with unit outward normal `normal` (optionally restricted to the
/// convex polygon `region`, counter-clockwise seen from the normal), or a bar: the capsule of
/// radius `radius` around the segment [end_a, end_b]. World frame, m.
struct SurfaceGeometry {
  enum class Type { kPlane, kBar };
  Type type = Type::kPlane;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  std::vector<Eigen::Vector3d> region;
  /// Unit in-plane outward normal of region edge j (from vertex j to j + 1).
  std::vector<Eigen::Vector3d> edge_normals;
  Eigen::Vector3d end_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d end_b = Eigen::Vector3d::UnitX();
  double radius = 0.0;

  /// Number of region rows per point: polygon edges, 1 for a bar (axial position), 0 else.
  int num_region_rows() const {
    return type == Type::kBar ? 1 : static_cast<int>(edge_normals.size());
  }
  /// Length of the bar's axis (m).
  double bar_length() const { return (end_b - end_a).norm(); }
  /// A bar of radius 0: its axis. A point is on it when its two offsets across the axis are
  /// zero (AxisRow, linear), not when the distance |c - closest point| (a square root, not
  /// differentiable where it is 0) is: a grasp frame held on a bar's axis.
  bool is_axis() const { return type == Type::kBar && radius == 0.0; }
  /// Number of rows that put a point on the surface: 2 for an axis (AxisRow), else 1 (Gap).
  int num_on_surface_rows() const { return is_axis() ? 2 : 1; }

  /// Offset j (0, 1) of c across the axis (m): (c - a) . t_j with [t_1, t_2] the
  /// PlaneTangentBasis of the unit axis direction (b - a) / |b - a|. Both are 0 exactly on the
  /// axis line; with the axial region row in [0, |b - a|], on the segment.
  template <typename T>
  T AxisRow(int j, const Vec3<T>& c) const {
    return Dot(Constant3<T>(axis_tangents[j]), c - Constant3<T>(end_a));
  }
  /// The two directions across the bar's axis (set by ReadSurfaceGeometry for bars).
  Eigen::Vector3d axis_tangents[2] = {Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};

  /// Signed gap phi(c) (m): plane n . (c - p0); bar |c - closest point of [a, b]| - radius
  /// (which end or the interior is decided on the value; the gradient is undefined on the
  /// axis only).
  template <typename T>
  T Gap(const Vec3<T>& c) const {
    if (type == Type::kPlane) return Dot(Constant3<T>(normal), c - Constant3<T>(point));
    const Eigen::Vector3d d = end_b - end_a;
    const Vec3<T> w = c - Constant3<T>(end_a);
    const double t =
        (ValueOf(w.x) * d.x() + ValueOf(w.y) * d.y() + ValueOf(w.z) * d.z()) / d.squaredNorm();
    Vec3<T> r = w;
    if (t >= 1.0) {
      r = c - Constant3<T>(end_b);
    } else if (t > 0.0) {
      const T s = Dot(w, Constant3<T>(d)) * (1.0 / d.squaredNorm());
      r = {w.x - s * d.x(), w.y - s * d.y(), w.z - s * d.z()};
    }
    return Sqrt(Dot(r, r)) - radius;
  }

  /// Region row j of point c (m): polygon: m_j . (c - v_j) (<= 0 inside); bar: the axial
  /// position (c - a) . (b - a) / |b - a| (within [0, |b - a|]).
  template <typename T>
  T RegionRow(int j, const Vec3<T>& c) const {
    if (type == Type::kBar) {
      return Dot(Constant3<T>((end_b - end_a).normalized()), c - Constant3<T>(end_a));
    }
    return Dot(Constant3<T>(edge_normals[j]), c - Constant3<T>(region[j]));
  }
  /// Bounds of region row j: (-inf, 0] for a polygon edge, [0, |b - a|] for a bar.
  double RegionLower() const;
  double RegionUpper() const;
};

/// Reads the map `key` of the entry: {type: plane, point: [..], normal: [..], region: [[..],
/// ...]} or {type: bar, end_a: [..], end_b: [..], radius: r}. With `plane_only`, a bar is an
/// error. @throws SpecError naming `key.<field>` (missing or unknown field, zero normal, region
/// with fewer than 3 vertices, off the plane, not convex or not counter-clockwise, degenerate
/// bar, negative radius).
SurfaceGeometry ReadSurfaceGeometry(SpecReader& reader, const std::string& key, bool plane_only);

}  // namespace wbp
