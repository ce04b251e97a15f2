#pragma once
/// @file
/// Geometry of contact surfaces and friction cones (world frame, SI units), shared by the plan
/// reader (validation), the independent plan checker and the planner's rows. Definitions in
/// docs/trajectory.md, "Contacts".

#include <Eigen/Core>
#include <vector>

#include "core/geometry/plane_tangent_basis.h"  // PlaneTangentBasis
#include "planning/contact_model.h"

namespace wbp {

/// Signed gap phi (m) of world point p to the surface: plane n . (p - point); bar
/// |p - closest point of the segment| - radius. Positive outside, 0 on the surface.
double SurfaceGap(const ContactSurface& surface, const Eigen::Vector3d& p);

/// How far (m) world point p lies outside the surface's region, measured in the surface: plane
/// with a polygon: the distance of p's projection on the plane to the polygon (0 inside);
/// plane without region: 0; bar: how far p's projection on the axis lies beyond an end.
double SurfaceRegionViolation(const ContactSurface& surface, const Eigen::Vector3d& p);

/// Unit outward normal (world) of the surface at (near) world point p: plane: its normal; bar:
/// from the axis towards p (the zero vector if p is on the axis).
Eigen::Vector3d SurfaceNormal(const ContactSurface& surface, const Eigen::Vector3d& p);

/// Violation (N) of the friction cone by force F (world) with unit normal n: exact:
/// max(|F_t| - mu F_n, -F_n, 0); linear: max over facets of (F_t . e_i - mu cos(pi/edges) F_n),
/// -F_n and 0.
double FrictionConeViolation(const FrictionCone& cone, const Eigen::Vector3d& n,
                             const Eigen::Vector3d& F);

/// Distance (m) of a 2-D point to the convex hull of 2-D points (0 inside or on it). Works for
/// hulls of one point (distance to it) and collinear points (distance to the segment).
double DistanceToConvexHull2d(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& x);

}  // namespace wbp
