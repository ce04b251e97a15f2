#pragma once
/// @file
/// Contact descriptions of a trajectory plan (docs/plan_format.md, docs/trajectory.md): which
/// points of which frame touch which surface, how (point, surface or grasp), with which friction
/// cone or grasp limits, and on which knots (a fixed schedule or "free", i.e. decided by
/// complementarity). Plain data; geometry on these types is in planning/contact_geometry.h.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace wbp {

/// A contact surface in world coordinates (m).
/// - Plane: the points x with n . (x - point) = 0, unit normal n pointing out of the obstacle
///   (towards the robot); optionally restricted to a convex polygon `region` (world points on
///   the plane, counter-clockwise seen from the normal's side). No region: the whole plane.
/// - Bar: a capsule, the points at distance `radius` from the segment [end_a, end_b]; a hand
///   grasping a bar has its grasp point on the axis (radius 0) or on the capsule's skin.
struct ContactSurface {
  enum class Type { kPlane, kBar };
  Type type = Type::kPlane;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    ///< plane: a point on it (m, world)
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< plane: unit outward normal (world)
  std::vector<Eigen::Vector3d> region;                ///< plane: convex polygon, or empty
  Eigen::Vector3d end_a = Eigen::Vector3d::Zero();    ///< bar: segment start (m, world)
  Eigen::Vector3d end_b = Eigen::Vector3d::UnitX();   ///< bar: segment end (m, world)
  double radius = 0.0;                                ///< bar: capsule radius (m), >= 0
};

/// The friction cone of a point or surface contact: |F_t| <= mu F_n (exact, second-order cone),
/// or the inscribed pyramid with `edges` edges (the linearised cone; facets
/// F_t . e_i <= mu cos(pi/edges) F_n, e_i at angles (2i+1) pi/edges from the first tangent of
/// PlaneTangentBasis).
struct FrictionCone {
  enum class Type { kExact, kLinear };
  Type type = Type::kExact;
  double mu = 1.0;  ///< friction coefficient (-), > 0
  int edges = 4;    ///< kLinear: number of pyramid edges, >= 3
  /// Surface contacts: torsional friction, |n . tau| <= torsion * n . F with tau about the
  /// contact's reference point (m: a friction coefficient times a radius). Empty: the torque
  /// about the normal is not bounded.
  std::optional<double> torsion;
};

/// The limits of a grasp: |F| <= force_max (N); |tau_i| <= torque_max_i (N m), tau in the axes
/// of the contact frame.
struct GraspLimits {
  double force_max = 0.0;
  Eigen::Vector3d torque_max = Eigen::Vector3d::Zero();
};

/// One contact: points fixed on frame `frame` (p_FP, m) that touch `surface` when active.
/// The contact's force F (N, world) and torque tau (N m, world axes) act at its reference point,
/// the mean of its points' world positions.
/// - kPoint: one force, no torque (tau = 0), force in the friction cone.
/// - kSurface: a flat face (e.g. a sole's corners): every point on the plane, force in the cone,
///   centre of pressure (c + n x tau / F_n) inside the points' convex hull.
/// - kGrasp: a hand on a bar or edge: points on the surface, |F| and |tau_i| bounded.
struct ContactModel {
  enum class Kind { kPoint, kSurface, kGrasp };
  std::string name;
  std::string frame;
  std::vector<Eigen::Vector3d> points_on_frame;  ///< p_FP (m), at least one
  Kind kind = Kind::kPoint;
  ContactSurface surface;
  FrictionCone cone;                 ///< kPoint and kSurface
  GraspLimits grasp;                 ///< kGrasp
  bool free_schedule = false;        ///< true: activity decided by complementarity
  std::vector<bool> schedule;        ///< per knot, when !free_schedule
  std::optional<double> clearance;   ///< m above the surface when inactive (scheduled only)
  double complementarity_eps = 0.0;  ///< N m: phi F_n <= eps for a free schedule
};

/// Name of a kind, surface type or cone type as written in the plan file ("point", "plane", ...).
std::string ToString(ContactModel::Kind kind);
std::string ToString(ContactSurface::Type type);
std::string ToString(FrictionCone::Type type);

}  // namespace wbp
