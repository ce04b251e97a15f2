#pragma once
/// @file
/// Rotation errors in radians, templated on the scalar (double, Jet1, Jet2) so that the
/// constraints built on them get exact first and second derivatives: the angle between two
/// orientations and the log map (rotation vector) of the relative rotation.

#include <algorithm>
#include <cmath>

#include "constraints/second_order_jet.h"

namespace wbp {

/// The relative rotation R_TF = R_WT' R_WF given the columns t_k of R_WT and f_k of R_WF
/// (world axes): cos_angle = (trace R_TF - 1) / 2 and sin_axis = vee(R_TF - R_TF') / 2
/// = sin(angle) * axis (axis in T axes).
template <typename T>
struct RotationError {
  T cos_angle;
  Vec3<T> sin_axis;
  double M[3][3];  ///< Values of R_TF (for the 180-degree case of RotationLog).
};

template <typename T>
RotationError<T> RelativeRotation(const Vec3<T> t[3], const Vec3<T> f[3]) {
  T M[3][3];
  RotationError<T> out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      M[i][j] = Dot(t[i], f[j]);
      out.M[i][j] = ValueOf(M[i][j]);
    }
  }
  out.cos_angle = 0.5 * (M[0][0] + M[1][1] + M[2][2] - 1.0);
  out.sin_axis = {0.5 * (M[2][1] - M[1][2]), 0.5 * (M[0][2] - M[2][0]), 0.5 * (M[1][0] - M[0][1])};
  return out;
}

/// The log map: rotation vector angle * axis (rad, T axes) = k sin_axis with
/// k = angle / sin(angle). k has a removable singularity at angle 0, evaluated there by its
/// series in x2 = sin^2 / cos^2 (smooth, so first and second derivatives are exact at and near
/// 0). Within 1e-4 rad of a half turn (sin_axis too small to carry the axis) the value is
/// angle * n with the axis n from the symmetric part of R_TF (sign from sin_axis) and the
/// derivatives are returned as 0 (the log map is not differentiable at a half turn); a
/// solver never converges there, it only must not read the half turn as zero error.
template <typename T>
Vec3<T> RotationLog(const RotationError<T>& e) {
  const T s2 = Dot(e.sin_axis, e.sin_axis);
  const double c = ValueOf(e.cos_angle);
  if (ValueOf(s2) < 1e-8 && c > 0.0) {
    const T x2 = s2 / (e.cos_angle * e.cos_angle);
    const T k = (1.0 - x2 * (1.0 / 3.0 - x2 * (1.0 / 5.0 - x2 * (1.0 / 7.0)))) / e.cos_angle;
    return k * e.sin_axis;
  }
  if (ValueOf(s2) >= 1e-8) {
    const T s = Sqrt(s2);
    const T k = Atan2(s, e.cos_angle) / s;
    return k * e.sin_axis;
  }
  // Near a half turn: (R_TF + R_TF') / 2 - c I = (1 - c) n n'.
  double S[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) S[i][j] = 0.5 * (e.M[i][j] + e.M[j][i]) - (i == j ? c : 0.0);
  }
  int j = 0;
  for (int i = 1; i < 3; ++i) {
    if (S[i][i] > S[j][j]) j = i;
  }
  const double njj = std::sqrt(std::max(S[j][j], 1e-300));
  double n[3];
  for (int i = 0; i < 3; ++i) n[i] = S[i][j] / njj;
  const double norm = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  const double w[3] = {ValueOf(e.sin_axis.x), ValueOf(e.sin_axis.y), ValueOf(e.sin_axis.z)};
  const double sign = n[0] * w[0] + n[1] * w[1] + n[2] * w[2] < 0.0 ? -1.0 : 1.0;
  const double angle = std::atan2(std::sqrt(ValueOf(s2)), c) * sign / norm;
  return {T(angle * n[0]), T(angle * n[1]), T(angle * n[2])};
}

/// The squared angle of the rotation (rad^2): |log(R_TF)|^2, smooth at angle 0 (no kink).
template <typename T>
T RotationAngleSquared(const RotationError<T>& e) {
  const Vec3<T> log = RotationLog(e);
  return Dot(log, log);
}

/// The shape parameter b / tolerance of ConeRow.
constexpr double kConeRowShape = 3.0;

/// The row of a cone "angle <= tolerance" (tolerance > 0), in rad, with b = 3 tolerance:
/// (sqrt(tolerance^2 + b^2) sqrt(angle^2 + b^2) - b^2) / tolerance <= tolerance. It equals the
/// tolerance exactly where the angle does, with unit slope there (an angle t beyond the
/// tolerance reads as a row violation between t and sqrt(10) t, ~t for t << tolerance: never
/// less than the real excess); it is smooth at angle 0 (the axis of the cone, where solvers
/// often sit, and where the angle itself has a kink); and beyond b it grows nearly linearly,
/// which Gauss-Newton steps on its violation need. (b -> infinity gives the quadratic
/// (angle^2 + tolerance^2) / (2 tolerance), which IPOPT prefers and Ceres' Gauss-Newton does not;
/// b = tolerance the reverse; b = 3 tolerance is measured best overall, docs/benchmarks.md.)
template <typename T>
T ConeRow(const T& angle_squared, double tolerance) {
  const double b2 = kConeRowShape * kConeRowShape * tolerance * tolerance;
  return (std::sqrt(tolerance * tolerance + b2) * Sqrt(angle_squared + b2) - b2) / tolerance;
}

}  // namespace wbp
