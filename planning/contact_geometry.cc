#include "planning/contact_geometry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace wbp {
namespace {

// Closest point parameter s in [0, 1] of p on the segment [a, b] (0 for a degenerate segment).
double SegmentParameter(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = b - a;
  const double length2 = d.squaredNorm();
  if (length2 == 0.0) return 0.0;
  return std::clamp((p - a).dot(d) / length2, 0.0, 1.0);
}

double DistanceToSegment2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                           const Eigen::Vector2d& x) {
  const Eigen::Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  const double s = length2 == 0.0 ? 0.0 : std::clamp((x - a).dot(d) / length2, 0.0, 1.0);
  return (a + s * d - x).norm();
}

double Cross2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

double SurfaceGap(const ContactSurface& surface, const Eigen::Vector3d& p) {
  if (surface.type == ContactSurface::Type::kPlane) return surface.normal.dot(p - surface.point);
  const double s = SegmentParameter(surface.end_a, surface.end_b, p);
  const Eigen::Vector3d closest = surface.end_a + s * (surface.end_b - surface.end_a);
  return (p - closest).norm() - surface.radius;
}

double SurfaceRegionViolation(const ContactSurface& surface, const Eigen::Vector3d& p) {
  if (surface.type == ContactSurface::Type::kBar) {
    const Eigen::Vector3d d = surface.end_b - surface.end_a;
    const double length = d.norm();
    if (length == 0.0) return 0.0;
    const double along = (p - surface.end_a).dot(d / length);
    return std::max({0.0, -along, along - length});
  }
  if (surface.region.empty()) return 0.0;
  Eigen::Vector3d t1, t2;
  PlaneTangentBasis(surface.normal, t1, t2);
  std::vector<Eigen::Vector2d> polygon;
  polygon.reserve(surface.region.size());
  for (const Eigen::Vector3d& v : surface.region) {
    polygon.emplace_back(t1.dot(v - surface.point), t2.dot(v - surface.point));
  }
  return DistanceToConvexHull2d(
      polygon, Eigen::Vector2d(t1.dot(p - surface.point), t2.dot(p - surface.point)));
}

Eigen::Vector3d SurfaceNormal(const ContactSurface& surface, const Eigen::Vector3d& p) {
  if (surface.type == ContactSurface::Type::kPlane) return surface.normal;
  const double s = SegmentParameter(surface.end_a, surface.end_b, p);
  const Eigen::Vector3d away = p - (surface.end_a + s * (surface.end_b - surface.end_a));
  const double norm = away.norm();
  return norm > 0.0 ? Eigen::Vector3d(away / norm) : Eigen::Vector3d::Zero();
}

double FrictionConeViolation(const FrictionCone& cone, const Eigen::Vector3d& n,
                             const Eigen::Vector3d& F) {
  const double normal = n.dot(F);
  const Eigen::Vector3d tangential = F - normal * n;
  double violation = std::max(0.0, -normal);
  if (cone.type == FrictionCone::Type::kExact) {
    return std::max(violation, tangential.norm() - cone.mu * normal);
  }
  Eigen::Vector3d t1, t2;
  PlaneTangentBasis(n, t1, t2);
  const double inner = cone.mu * std::cos(M_PI / cone.edges) * normal;
  for (int i = 0; i < cone.edges; ++i) {
    const double angle = (2.0 * i + 1.0) * M_PI / cone.edges;
    const Eigen::Vector3d e = std::cos(angle) * t1 + std::sin(angle) * t2;
    violation = std::max(violation, tangential.dot(e) - inner);
  }
  return violation;
}

double DistanceToConvexHull2d(const std::vector<Eigen::Vector2d>& points,
                              const Eigen::Vector2d& x) {
  if (points.empty()) return 0.0;
  // Andrew's monotone chain: hull counter-clockwise, collinear points dropped.
  std::vector<Eigen::Vector2d> sorted = points;
  std::sort(sorted.begin(), sorted.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Eigen::Vector2d> hull(2 * sorted.size());
  std::size_t count = 0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    while (count >= 2 &&
           Cross2d(hull[count - 1] - hull[count - 2], sorted[i] - hull[count - 2]) <= 0.0) {
      --count;
    }
    hull[count++] = sorted[i];
  }
  for (std::size_t i = sorted.size() - 1, lower = count + 1; i-- > 0;) {
    while (count >= lower &&
           Cross2d(hull[count - 1] - hull[count - 2], sorted[i] - hull[count - 2]) <= 0.0) {
      --count;
    }
    hull[count++] = sorted[i];
  }
  if (count > 1) --count;  // the last point repeats the first
  hull.resize(count);
  if (hull.size() == 1) return (hull[0] - x).norm();
  bool inside = hull.size() >= 3;
  double distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    if (Cross2d(b - a, x - a) < 0.0) inside = false;
    distance = std::min(distance, DistanceToSegment2d(a, b, x));
  }
  return inside ? 0.0 : distance;
}

}  // namespace wbp
