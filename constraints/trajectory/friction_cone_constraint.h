#pragma once
/// @file
/// `friction_cone`: the contact force of a point or surface contact lies in its friction cone,
/// and for a contact with a torque block its centre of pressure lies in the convex hull of its
/// points (docs/trajectory.md, "Contacts"), at every knot where the contact has a force block.
/// Rows in N / W_g (cone, force sum) and N m / W_g = m (centre of pressure).

#include <Eigen/Core>
#include <vector>

#include "constraints/constraint_registry.h"
#include "constraints/second_order_jet.h"

namespace wbp {

/// The inscribed pyramid (locals [F], N): rows i < edges: (e_i . F - mu cos(pi/edges) n . F) / W_g
/// <= 0 with e_i = cos(a_i) t1 + sin(a_i) t2, a_i = (2i+1) pi / edges (PlaneTangentBasis), then
/// n . F / W_g >= 0.
struct LinearFrictionConeRows {
  static constexpr int kMaxLocals = 3;
  Eigen::Vector3d normal;
  std::vector<Eigen::Vector3d> directions;  ///< e_i
  double mu_cos = 1.0;                      ///< mu cos(pi / edges)
  double inv_weight = 1.0;                  ///< 1 / W_g
  template <typename T>
  void operator()(const T* y, T* out) const {
    const Vec3<T> F{y[0], y[1], y[2]};
    const T Fn = Dot(Constant3<T>(normal), F);
    const int n = static_cast<int>(directions.size());
    for (int i = 0; i < n; ++i)
      out[i] = (Dot(Constant3<T>(directions[i]), F) - mu_cos * Fn) * inv_weight;
    out[n] = Fn * inv_weight;
  }
};

/// The exact cone in a smooth form (locals [F]), with f = F / W_g (-) and s the smoothing (-,
/// a fraction of the weight): mu f_n - sqrt(|f_t|^2 + s^2) >= 0. It implies |F_t| <= mu F_n
/// (the row is below mu f_n - |f_t|) and F_n >= s W_g / mu; its gradient never vanishes and it
/// is smooth on the cone's axis, where |F_t| has a kink. On the boundary |F_t| = mu F_n it
/// reads -s^2 / (2 mu f_n) to first order: 0 for practical purposes.
struct ExactFrictionConeRows {
  static constexpr int kMaxLocals = 3;
  static constexpr int kMaxRowCount = 1;
  Eigen::Vector3d normal;
  double mu = 1.0;
  double smoothing = 1e-2;
  double inv_weight = 1.0;
  template <typename T>
  void operator()(const T* y, T* out) const {
    const Vec3<T> f{y[0] * inv_weight, y[1] * inv_weight, y[2] * inv_weight};
    const T fn = Dot(Constant3<T>(normal), f);
    const Vec3<T> ft{f.x - fn * normal.x(), f.y - fn * normal.y(), f.z - fn * normal.z()};
    out[0] = mu * fn - Sqrt(Dot(ft, ft) + smoothing * smoothing);
  }
};

/// The centre of pressure in the hull of the m points, without dividing by F_n, through the
/// normal force shares lambda_i >= 0 (N, an auxiliary block): locals [lambda (m), c (3 m),
/// F, tau]. Row 0: (sum_i lambda_i - n . F) / W_g = 0 (N / W_g); rows 1, 2:
/// t_a . (n x tau - sum_i lambda_i (c_i - c)) / W_g = 0 (m), c the points' mean. Together:
/// d = n x tau / F_n (the tangential part of tau is F_n (d x n)) is the convex combination
/// sum_i (lambda_i / F_n) (c_i - c) of the points, i.e. the CoP is in their hull.
struct CenterOfPressureRows {
  static constexpr int kMaxLocals = 32;
  static constexpr int kMaxRowCount = 3;
  Eigen::Vector3d normal, t1, t2;
  int num_points = 1;
  double inv_weight = 1.0;
  template <typename T>
  void operator()(const T* y, T* out) const {
    const int m = num_points;
    const T* lambda = y;
    const T* c = y + m;
    const Vec3<T> F{y[4 * m], y[4 * m + 1], y[4 * m + 2]};
    const Vec3<T> tau{y[4 * m + 3], y[4 * m + 4], y[4 * m + 5]};
    Vec3<T> mean{T(0.0), T(0.0), T(0.0)};
    T sum(0.0);
    for (int i = 0; i < m; ++i) {
      mean = mean + Vec3<T>{c[3 * i], c[3 * i + 1], c[3 * i + 2]};
      sum = sum + lambda[i];
    }
    mean = Scaled(1.0 / m, mean);
    Vec3<T> arm = Cross(Constant3<T>(normal), tau);
    for (int i = 0; i < m; ++i) {
      const Vec3<T> d = Vec3<T>{c[3 * i], c[3 * i + 1], c[3 * i + 2]} - mean;
      arm = arm - lambda[i] * d;
    }
    out[0] = (sum - Dot(Constant3<T>(normal), F)) * inv_weight;
    out[1] = Dot(Constant3<T>(t1), arm) * inv_weight;
    out[2] = Dot(Constant3<T>(t2), arm) * inv_weight;
  }
};

/// Torsional friction of a contact with a torque block (locals [F, tau]): the torque about the
/// normal within +-gamma times the normal force, |n . tau| <= gamma n . F, as the two rows
/// (gamma n . F - n . tau) / W_g >= 0 and (gamma n . F + n . tau) / W_g >= 0 (N m / W_g = m).
/// gamma (m) is a friction coefficient times a radius (the soft-finger model); tau is about the
/// contact's reference point (the points' mean). Linear.
struct TorsionalFrictionRows {
  static constexpr int kMaxLocals = 6;
  static constexpr int kMaxRowCount = 2;
  Eigen::Vector3d normal;
  double gamma = 0.0;       ///< m
  double inv_weight = 1.0;  ///< 1 / W_g
  template <typename T>
  void operator()(const T* y, T* out) const {
    const Vec3<T> n = Constant3<T>(normal);
    const T Fn = Dot(n, Vec3<T>{y[0], y[1], y[2]});
    const T tn = Dot(n, Vec3<T>{y[3], y[4], y[5]});
    out[0] = (gamma * Fn - tn) * inv_weight;
    out[1] = (gamma * Fn + tn) * inv_weight;
  }
};

/// The registry entry of `friction_cone`. Fields: contact, normal ([x, y, z], default
/// [0, 0, 1]) or surface (plane only), mu (> 0), cone (exact | linear), edges (linear, 3..15),
/// smoothing (exact, fraction of W_g, default 1e-2), center_of_pressure (default true), torsion
/// (m, >= 0, optional: TorsionalFrictionRows at every knot with a torque block, none where the
/// contact has none; without it the torque about the normal is not bounded).
ConstraintType FrictionConeConstraintType();

}  // namespace wbp
