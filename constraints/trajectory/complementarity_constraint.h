#pragma once
/// @file
/// `complementarity`: the rows that decide a free-schedule contact (docs/trajectory.md, "Free
/// schedules"): points not below the surface, normal force not negative, gap times normal
/// force at most eps, no slip (and no leaving the region) while loaded. eps (N m) is only in
/// the rows' bounds (eps / W_g), so a planner lowers it with Problem::SetConstraintBounds.

#include <Eigen/Core>

#include "constraints/constraint_registry.h"
#include "constraints/second_order_jet.h"
#include "constraints/trajectory/surface_geometry.h"

namespace wbp {

/// n . F / W_g (locals [F]; >= 0).
struct NormalForceRows {
  static constexpr int kMaxLocals = 3;
  Eigen::Vector3d normal;
  double inv_weight = 1.0;
  template <typename T>
  void operator()(const T* y, T* out) const {
    out[0] = (normal.x() * y[0] + normal.y() * y[1] + normal.z() * y[2]) * inv_weight;
  }
};

/// Locals [c (3), F (3)]: row 0: phi(c) F_n / W_g (m; <= eps / W_g); then, with a region,
/// F_n (m_j . (c - v_j)) / W_g per edge j (<= eps / W_g: no leaving the region while loaded).
struct GapForceRows {
  static constexpr int kMaxLocals = 6;
  SurfaceGeometry surface;
  double inv_weight = 1.0;
  template <typename T>
  void operator()(const T* y, T* out) const {
    const Vec3<T> c{y[0], y[1], y[2]};
    const T Fn =
        (surface.normal.x() * y[3] + surface.normal.y() * y[4] + surface.normal.z() * y[5]) *
        inv_weight;
    out[0] = surface.Gap(c) * Fn;
    for (int j = 0; j < surface.num_region_rows(); ++j) out[1 + j] = Fn * surface.RegionRow(j, c);
  }
};

/// The load of the step from k-1 to k, lambda (N, an auxiliary variable >= 0), is at least
/// min(F_n[k-1], F_n[k]): (lambda - F_n[k-1]) (lambda - F_n[k]) / W_g^2 <= 0 (-, i.e. lambda
/// between the two; locals [lambda, F[k-1], F[k]]). Exact: min(a, b) s <= eps holds iff some
/// such lambda has lambda s <= eps.
struct SlipLoadRows {
  static constexpr int kMaxLocals = 7;
  Eigen::Vector3d normal;
  double inv_weight = 1.0;
  template <typename T>
  void operator()(const T* y, T* out) const {
    const T a = normal.x() * y[1] + normal.y() * y[2] + normal.z() * y[3];
    const T b = normal.x() * y[4] + normal.y() * y[5] + normal.z() * y[6];
    out[0] = (y[0] - a) * (y[0] - b) * (inv_weight * inv_weight);
  }
};

/// lambda t_a . (c[k] - c[k-1]) / W_g for the plane's tangents t1, t2 (2 rows, m; within
/// +-eps / W_g): locals [lambda, c[k-1], c[k]].
struct LoadedSlipRows {
  static constexpr int kMaxLocals = 7;
  Eigen::Vector3d t1, t2;
  double inv_weight = 1.0;
  template <typename T>
  void operator()(const T* y, T* out) const {
    const Vec3<T> d{y[4] - y[1], y[5] - y[2], y[6] - y[3]};
    out[0] = y[0] * Dot(Constant3<T>(t1), d) * inv_weight;
    out[1] = y[0] * Dot(Constant3<T>(t2), d) * inv_weight;
  }
};

/// The registry entry of `complementarity`. Fields: contact (a force block at every knot of
/// the span), surface (plane only), eps (N m, > 0, default 1e-4).
ConstraintType ComplementarityConstraintType();

}  // namespace wbp
